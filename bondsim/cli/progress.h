#pragma once
// Progress of a long run on stderr: simulated time / t_end and wall time, at most once
// a second, starting after the first second (short runs print nothing).

#include <chrono>

#include "bondsim/solve/observer.h"

namespace bondsim::cli {

class Progress : public solve::Observer {
 public:
  bool needs_state() const override { return false; }
  void begin(const solve::RunHeader& h) override;
  void sample(const solve::Sample& s) override;
  void end(solve::RunEnd how, double t) override;

 private:
  void print(double t, bool final);
  std::chrono::steady_clock::time_point start_, last_;
  double t_end_ = 0.0;
  bool printed_ = false, tty_ = false;
};

}  // namespace bondsim::cli

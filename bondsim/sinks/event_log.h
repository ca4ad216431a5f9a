#pragma once
// The run's events (relation crossings found by root finding) as a CSV file: one row
// per event, `t_s,event`, with t to full double precision and the relation's text
// (source location, relation, "became true" or "became false").  `bondsim run --events`.

#include <fstream>
#include <string>

#include "bondsim/solve/observer.h"

namespace bondsim::sinks {

class EventLog : public solve::Observer {
 public:
  // Throws std::runtime_error if the file cannot be created.
  explicit EventLog(const std::string& path);

  bool needs_state() const override { return false; }
  void sample(const solve::Sample&) override {}
  void event(double t, const std::string& what) override;
  void end(solve::RunEnd, double) override;

 private:
  std::ofstream out_;
};

}  // namespace bondsim::sinks

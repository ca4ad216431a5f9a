#pragma once
// The run's events (relation crossings found by root finding) as a CSV file: one row
// per event, `t_s,location,relation,direction`: t to full double precision, where the
// model wrote the relation (FILE:LINE:COL), its text, and "became true" or "became
// false".  `bondsim run --events`.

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
  void relation_event(const solve::RelationEvent& e) override;
  void end(solve::RunEnd, double) override;

 private:
  std::ofstream out_;
};

}  // namespace bondsim::sinks

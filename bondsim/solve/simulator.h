#pragma once
// One simulation run of a compiled model: consistent initialisation, IDA to every output
// (and exchange) time, events by root finding with mode switching and clean restarts,
// samples to the observers, statistics.  The sequence is documented in docs/solver.md.

#include <memory>
#include <string>
#include <vector>

#include "bondsim/dae/compiled.h"
#include "bondsim/solve/observer.h"
#include "bondsim/solve/options.h"
#include "bondsim/solve/stats.h"

namespace bondsim::solve {

struct RunOutcome {
  RunEnd end = RunEnd::Completed;
  double t_reached = 0.0;
  std::string message;  // why it failed or stopped
};

class Simulator {
 public:
  Simulator(const dae::CompiledDae& model, SolverOptions options);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  void add_observer(Observer& o);
  void set_exchange(InputExchange* x);

  RunOutcome run();

  const RunStats& stats() const;
  // Non-fatal findings: fixed start values that initialisation had to change, ...
  const std::vector<std::string>& warnings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bondsim::solve

#pragma once
// One simulation run of a compiled model: consistent initialisation, IDA to every output
// (and exchange) time, events by root finding with mode switching and clean restarts,
// samples to the observers, statistics.  The sequence is documented in docs/solver.md.

#include <memory>
#include <span>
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

  // Stepwise use, for a caller that chooses the times (an FMU's communication points):
  // start() initialises at options.t_start as run() does, advance_to(t) integrates to t
  // and handles every event up to it.  IDA's last step may end beyond t: the state at t
  // comes from that step's interpolant and the next call goes on from the step's end, so
  // the steps taken are those of run() (options.t_end is IDA's stop time; infinity for
  // none).  Inputs changed between calls (inputs_changed()) take effect at time() with a
  // restart from the state there, as an exchange does.  Observers are not called.  A
  // failure throws std::runtime_error with the message run() would give.
  void start();
  void advance_to(double t);
  double time() const;
  std::span<const double> outputs() const;  // at time(), System::outputs order
  std::span<double> inputs();               // System::inputs order
  void inputs_changed();

  // The state at time() with the inputs and event modes: restore() goes back to it (from
  // a later time, or in another Simulator of the same model) with a restart there.
  struct Snapshot {
    double t = 0.0;
    std::vector<double> y, yp, inputs, modes;
  };
  Snapshot snapshot() const;
  void restore(const Snapshot& s);

  const RunStats& stats() const;
  // Non-fatal findings: fixed start values that initialisation had to change, ...
  const std::vector<std::string>& warnings() const;

 private:
  void stepped_outputs();  // the outputs at the stepwise run's time

  struct Impl;
  struct Stepping;
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<Stepping> stepping_;
};

}  // namespace bondsim::solve

#pragma once
// How the solver talks to the rest of the program during a run.
//
// Observers (result sinks: CSV, progress, the received IPC columns) receive every
// output sample in time order.  An InputExchange (the IPC runtime, bondsim/sinks/) is called
// at its exchange times with the values the model sends and may write new values of the
// model's inputs; the solver then restarts cleanly from the current state, since the
// inputs are piecewise constant signals in the equations.

#include <span>
#include <string>
#include <vector>

namespace bondsim::solve {

struct RunStats;

struct RunHeader {
  std::string model;
  std::vector<std::string> columns;  // output columns, without the leading t_s
  double t_start = 0.0, t_end = 0.0;
};

struct Sample {
  double t = 0.0;
  std::span<const double> outputs;  // parallel to RunHeader::columns
  std::span<const double> y, yp;    // the solver's unknowns (CompiledDae numbering)
};

enum class RunEnd { Completed, Interrupted, Failed };

// A relation that crossed (a root found by IDA), for observers that want its parts.
struct RelationEvent {
  double t = 0.0;
  std::string where;      // "FILE:LINE:COL" where the model wrote it ("" if unknown)
  std::string relation;   // as `bondsim check` prints it, e.g. "(height.q < 0)"
  bool became_true = false;
  // "FILE:LINE:COL: (height.q < 0) became true"
  std::string text() const {
    return (where.empty() ? "" : where + ": ") + relation + (became_true ? " became true" : " became false");
  }
};

class Observer {
 public:
  virtual ~Observer() = default;
  // Whether sample() reads Sample::y and yp.  The solver interpolates the whole state
  // for a sample only if some observer needs it; otherwise only what the outputs read
  // (Sample::y and yp then hold those entries only, the rest unspecified).
  virtual bool needs_state() const { return true; }
  virtual void begin(const RunHeader&) {}
  virtual void sample(const Sample& s) = 0;
  virtual void event(double /*t*/, const std::string& /*what*/) {}
  // The solver reports relation crossings here; by default as event(t, e.text()).
  virtual void relation_event(const RelationEvent& e) { event(e.t, e.text()); }
  virtual void end(RunEnd, double /*t_reached*/) {}
};

class InputExchange {
 public:
  virtual ~InputExchange() = default;
  // Seconds between exchanges; <= 0 means at every output time.
  virtual double interval() const = 0;
  // Whether exchange() may change inputs that the model's equations read.  If not, the
  // solver need not stop at exchange times: it interpolates the state there, as for
  // output rows (exchange() must then return false).
  virtual bool affects_solution() const { return true; }
  // sends: the model's IPC signals at t (IpcSpec::sends order); inputs: all of
  // System::inputs, to be updated in place.  Returns true if any input changed.
  virtual bool exchange(double t, std::span<const double> sends, std::span<double> inputs) = 0;
  // Whether the last exchange() brought an answer (false once the visualizer is lost
  // and the run continues without it).  The model's held values are taken only after
  // an answer, from the state at that exchange and the inputs it set.
  virtual bool answered() const { return true; }
  // Whether the solver also exchanges at every event (a root of a relation), between
  // the exchanges of the fixed interval: the model's contact onsets are events, and the
  // geometry is asked again at that instant.
  virtual bool exchange_at_events() const { return false; }
};

}  // namespace bondsim::solve

#pragma once
// When a run stops for its output rows and its exchanges, and the slack with which it
// compares times.  Rows are at t0 + k dt for k = 1, 2, ... (computed, not accumulated, so
// a long run does not drift off the grid) and the last row is at t_end itself: a grid
// time within 1e-9 dt of t_end (rounding of t0 + k dt) is t_end, and a run whose length
// is not a multiple of dt ends with a shorter interval.  Exchanges are at t0 + k dx on a
// grid of their own when the exchange has an interval dx, else with every row.  The row
// and the exchange at t0 are the caller's (the initial point is not a step's end).

#include <cstddef>

namespace bondsim::solve {

class OutputClock {
 public:
  // exchange_interval 0: exchanges go with the rows; has_exchange false: none.
  OutputClock(double t0, double t_end, double output_interval, bool has_exchange, double exchange_interval);

  // The next row's time; infinity once the row at t_end is written.
  double next_output() const;
  // The next exchange's time; infinity without an exchange.
  double next_exchange() const;
  bool outputs_done() const { return outputs_done_; }

  // The row at next_output() (the exchange at next_exchange()) has been made.
  void output_done();
  void exchange_done() { ++exchanges_; }

  // Whether a row or exchange at te belongs to the IDA step that ended at `limit` (its
  // end, or its stop time): up to it, or strictly before it when the step ended at a
  // root (the rows at the root show the state after the event).  Both within 64 ulps of
  // limit, the rounding of a time IDA computed.
  static bool inside_step(double te, double limit, bool ends_at_root);

  // The tout that sets IDA's first step size from t: the next row's time, not past
  // t_stop; t_stop when the next row is at t itself (within 1e-6 dt: a restart fell on a
  // row's time), which would give IDA no scale at all.
  double first_step_target(double t, double t_stop) const;

 private:
  double t0_, t_end_, dt_, dx_;
  bool has_exchange_;
  std::size_t outputs_ = 1, exchanges_ = 1;  // k of the next row and of the next exchange
  bool outputs_done_;
};

}  // namespace bondsim::solve

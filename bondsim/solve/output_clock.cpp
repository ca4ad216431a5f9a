#include "bondsim/solve/output_clock.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bondsim::solve {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

OutputClock::OutputClock(double t0, double t_end, double output_interval, bool has_exchange,
                         double exchange_interval)
    : t0_(t0),
      t_end_(t_end),
      dt_(output_interval),
      dx_(exchange_interval),
      has_exchange_(has_exchange),
      outputs_done_(t_end <= t0) {}

double OutputClock::next_output() const {
  if (outputs_done_) return kInf;
  const double tk = t0_ + static_cast<double>(outputs_) * dt_;
  return tk > t_end_ - 1e-9 * dt_ ? t_end_ : tk;
}

double OutputClock::next_exchange() const {
  if (!has_exchange_) return kInf;
  return dx_ > 0 ? t0_ + static_cast<double>(exchanges_) * dx_ : next_output();
}

void OutputClock::output_done() {
  const double te = next_output();
  ++outputs_;
  outputs_done_ = te >= t_end_;
}

bool OutputClock::inside_step(double te, double limit, bool ends_at_root) {
  const double fuzz = 64 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::fabs(limit));
  return ends_at_root ? te < limit - fuzz : te <= limit + fuzz;
}

double OutputClock::first_step_target(double t, double t_stop) const {
  const double tout = std::min(next_output(), t_stop);
  return tout > t + 1e-6 * dt_ ? tout : t_stop;
}

}  // namespace bondsim::solve

#include "bondsim/solve/simulator.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <limits>
#include <stdexcept>

#include "bondsim/solve/event_actions.h"
#include "bondsim/solve/ida_integrator.h"
#include "bondsim/solve/initial_conditions.h"
#include "bondsim/solve/output_clock.h"
#include "bondsim/solve/projection.h"
#include "bondsim/solve/step_polynomial.h"
#include "bondsim/solve/step_projection.h"

namespace bondsim::solve {

namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// Why a restart failed, as an exception inside the run loop.
struct RunFailure {
  std::string message;
};

}  // namespace

struct Simulator::Impl {
  const dae::CompiledDae& model;
  SolverOptions opt;
  std::vector<Observer*> observers;
  InputExchange* exchange = nullptr;
  RunStats stats;
  std::vector<std::string> warnings;

  std::vector<double> inputs, modes;
  std::unique_ptr<IdaIntegrator> ida;
  ConstraintProjection projection;
  StepProjection step_projection;
  EventActions actions;
  InitialConditions initial_conditions;
  dae::TapeWorkspace output_workspace, send_workspace, truth_workspace, hold_workspace, root_workspace;
  std::vector<double> outputs, sends;
  std::vector<double> y_plain, yp_plain;  // n == 0 or before IDA exists
  StepPolynomial poly;                    // the last step's interpolant
  std::vector<double> ybuf, ypbuf;        // interpolated unknowns at a sample
  std::vector<double> y_ahead;            // the state a moment ahead (settled_truth)
  bool full_state = false;                // some observer reads Sample::y / yp

  Impl(const dae::CompiledDae& m, SolverOptions o)
      : model(m),
        opt(std::move(o)),
        projection(m),
        step_projection(m),
        actions(m),
        initial_conditions(m),
        output_workspace(m.outputs()),
        send_workspace(m.sends()),
        truth_workspace(m.truth()),
        hold_workspace(m.holds()),
        root_workspace(m.roots()),
        outputs(m.dae().outputs.size()),
        sends(m.sends().root_slots().size()) {
    for (const auto& in : m.dae().inputs) inputs.push_back(in.initial);
    modes.assign(m.relations().size(), 0.0);
    y_plain.assign(m.size(), 0.0);
    yp_plain.assign(m.size(), 0.0);
    ybuf.assign(m.size(), 0.0);
    y_ahead.assign(m.size(), 0.0);
    ypbuf.assign(m.size(), 0.0);
    if (m.size() > 0) ida = std::make_unique<IdaIntegrator>(m, opt);
    stats.unknowns = m.size();
    stats.jacobian_nonzeros = m.jacobian_entries().size();
    stats.relations = m.relations().size();
    stats.constraints = m.dae().constraints.size();
    stats.linear_solver = ida ? ida->linear_solver() : "none";
  }

  double* y() { return ida ? ida->y() : y_plain.data(); }
  double* yp() { return ida ? ida->yp() : yp_plain.data(); }

  bool stop_requested() const {
    return opt.stop_request && opt.stop_request->load(std::memory_order_relaxed) != 0;
  }

  dae::EvalPoint at(double t) { return {t, y(), yp(), inputs.data(), modes.data()}; }
  HeldSignals held() const { return {inputs.data(), modes.data()}; }

  // Truth value of every relation, computed (not held) at the current point.
  std::vector<double> truth(double t) {
    truth_workspace.run(at(t));
    std::vector<double> v;
    for (std::size_t k = 0; k < truth_workspace.roots(); ++k) v.push_back(truth_workspace.root(k));
    return v;
  }

  // Truth of every relation at t, except for one on its boundary (what counts as on it:
  // below; a height of 0 moving down, sin(t) > 0 at t = 0, a velocity that just stopped
  // against friction), which takes the side the motion is heading for: the sign of
  // g(t + dt, y + dt y') - g(t, y).  If the motion does not leave the boundary,
  // the relation keeps its value (the mode at a restart, its value at t0).  IDA's root
  // finding ignores a root function that is zero where integration starts, so a mode
  // read on the boundary itself would never switch; and after an event, reading the
  // rounding error left in g (v = 1e-16 after a stop) would flip the mode back and forth.
  // crossed[k]: relation k was just crossed, so it is on its boundary whatever its g
  // reads (the rounding error left of a root found at t = 8 on a velocity of 4e5 m/s is
  // 4e-11 m/s).  heading[k]: relation k is on its boundary and the motion leaves it (to
  // the side now[k] says).
  std::vector<double> settled_truth(double t, bool initial, const std::vector<bool>& crossed,
                                    std::vector<bool>& heading) {
    std::vector<double> now = truth(t);
    heading.assign(now.size(), false);
    if (now.empty()) return now;
    root_workspace.run(at(t));
    std::vector<double> g0(now.size());
    for (std::size_t k = 0; k < now.size(); ++k) g0[k] = root_workspace.root(k);
    const double span = opt.t_end - t;
    const double dt = 1e-6 * (span > 0.0 ? std::min(opt.output_interval, span) : opt.output_interval);
    for (std::size_t i = 0; i < model.size(); ++i) y_ahead[i] = y()[i] + dt * yp()[i];
    root_workspace.run({t + dt, y_ahead.data(), yp(), inputs.data(), modes.data()});
    // Not on it: a relation merely about to cross (|g| / |g'| within rounding of t).
    // Counting those too gave a falling box's corner the mode of a push while its push was
    // -38 N (a pull) after an exchange; root finding takes a relation about to cross.
    for (std::size_t k = 0; k < now.size(); ++k) {
      const double dg = root_workspace.root(k) - g0[k];
      const bool on_boundary = (!crossed.empty() && crossed[k]) || std::fabs(g0[k]) <= opt.atol;
      if (!on_boundary) continue;
      heading[k] = dg != 0.0;
      if (dg > 0.0) now[k] = 1.0;
      else if (dg < 0.0) now[k] = 0.0;
      else if (!initial) now[k] = modes[k];
    }
    return now;
  }

  std::string equation_text(std::size_t row) const {
    const auto& e = model.dae().equations[row];
    return location_prefix(e.where) + "equation of " + e.origin;
  }

  // The equation IDA integrates for unknown i: the first whose iteration-matrix column i
  // has a derivative entry (a state's), else any entry.
  std::size_t equation_of(std::size_t i) const {
    std::size_t any = model.dae().equations.size();
    const auto& entries = model.jacobian_entries();
    const auto& starts = model.column_starts();
    for (auto k = starts[i]; k < starts[i + 1]; ++k) {
      const auto& e = entries[static_cast<std::size_t>(k)];
      if (e.dyp != dae::JacobianEntry::kZero) return e.row;
      if (any == model.dae().equations.size()) any = e.row;
    }
    return any;
  }

  // "largest error estimates: x (m.bgm:3:3: equation of ...), ..." from IDA's last step.
  std::string largest_errors() {
    if (!ida) return "";
    std::string s;
    for (std::size_t i : ida->largest_errors(3)) {
      const std::size_t row = equation_of(i);
      s += (s.empty() ? "; largest error estimates: " : ", ") + model.dae().unknowns[i].name;
      if (row < model.dae().equations.size()) s += " (" + equation_text(row) + ")";
    }
    return s;
  }

  // Why IDA's last call failed: the equation that went inf or NaN, if one did.
  std::string nonfinite_text() const {
    if (!ida || !ida->nonfinite().seen) return "";
    const auto& nf = ida->nonfinite();
    const std::string value = std::isnan(nf.value) ? "nan" : fmt(nf.value);  // not "-nan"
    return equation_text(nf.equation) + " is " + value + " at t = " + fmt(nf.t) + " s; ";
  }

  // Projection of the states onto the leftover constraints.  At t0 the model's fixed
  // start values are held and only the free states move; if that cannot satisfy the
  // constraints, the fixed ones may move too (a million times stiffer than the free
  // ones) and each one moved is reported.  At restarts every state weighs the same,
  // relative to its size: that removes the drift accumulated since the last restart.
  void project(double t, bool initial) {
    if (projection.empty()) return;
    const auto& states = model.states();
    std::vector<double> target(states.size()), weight(states.size());
    auto weigh = [&](bool hold_fixed) {
      for (std::size_t k = 0; k < states.size(); ++k) {
        const auto& u = model.dae().unknowns[states[k]];
        const double scale = 1.0 + std::fabs(target[k]);
        const bool fixed = initial && u.start_fixed;
        // A given state (an invariant's `given`) is held too, except as a last resort.
        weight[k] = (fixed || u.held) && hold_fixed ? std::numeric_limits<double>::infinity()
                                                     : (fixed ? 1e6 : 1.0) / (scale * scale);
      }
    };
    for (std::size_t k = 0; k < states.size(); ++k) target[k] = y()[states[k]];
    // Far below IDA's own accuracy, so the restart does not perturb the solution.
    const double tol = 1e-3 * opt.atol;
    weigh(true);
    ProjectionResult r =
        projection.project(t, y(), yp(), inputs.data(), modes.data(), target, weight, tol);
    if (!r.converged) {
      for (std::size_t k = 0; k < states.size(); ++k) y()[states[k]] = target[k];
      weigh(false);
      r = projection.project(t, y(), yp(), inputs.data(), modes.data(), target, weight, tol);
    }
    if (!r.converged) {
      const auto& c = model.dae().constraints[r.worst];
      throw RunFailure{location_prefix(c.where) + "cannot satisfy the constraint of " + c.origin +
                       " at t = " + fmt(t) + " s (residual " + fmt(r.residual) + ")"};
    }
    if (!initial) return;
    for (std::size_t k = 0; k < states.size(); ++k) {
      const auto& u = model.dae().unknowns[states[k]];
      const double moved = std::fabs(y()[states[k]] - target[k]);
      if (u.start_fixed && moved > 1e-9 * (1.0 + std::fabs(target[k])))
        warnings.push_back(location_prefix(u.start_where.file.empty() ? u.where : u.start_where) +
                           "initial value " + u.name + " = " +
                           fmt(target[k]) + " changed to " + fmt(y()[states[k]]) +
                           " to satisfy the model's constraints");
    }
  }

  // Consistent restart at t: projection, IDACalcIC, then event iteration until the
  // modes agree with the relations they hold.  Those in `exempt` were just set from the
  // direction of their crossing and are left alone (at their root they read either
  // way), unless the motion in the new mode heads straight back across the boundary: a
  // friction force that reverses the velocity it was opposing (sign(v) when v stops)
  // would otherwise cross again at once, and again, at the same instant.  With
  // `may_turn_back` false they keep their modes whatever the motion: the restart after an
  // exchange at the event, whose modes handle_roots has settled already (the exchange
  // moves the held contact points, which says nothing about the crossing's direction).
  void restart(double t, double tout1, bool initial, std::vector<bool> exempt, bool may_turn_back = true) {
    std::string flipping;  // the relations the last iteration switched
    const std::vector<bool> crossed = exempt;
    for (int iteration = 0;; ++iteration) {
      if (iteration > opt.max_event_iterations)
        throw RunFailure{"event iteration did not settle at t = " + fmt(t) + " s: " + flipping +
                         " keep switching (no mode is consistent with the motion)"};
      project(t, initial);
      if (ida) {
        // IDACalcIC only takes the scale of its trial step from tout1; it must not be t.
        if (!(tout1 - t > 1e-3 * opt.output_interval)) tout1 = t + opt.output_interval;
        ida->clear_nonfinite();
        step_projection.invalidate();
        if (ida->restart(t, tout1, held()))
          ++stats.restarts;
        else
          throw RunFailure{nonfinite_text() + "no consistent initial values at t = " + fmt(t) +
                           " s: " + ida->last_error() + largest_residuals(t)};
      }
      std::vector<bool> heading;
      const std::vector<double> now = settled_truth(t, initial, crossed, heading);
      // Crossed relations that turn straight back are undone one kind at a time: those
      // that would become false first (sign(v) at a stop: v < 0 just became true with
      // v = -1e-16, and the friction it switched on pushes v back up, while v > 0 just
      // became false and the same push heads it to true; undoing both at once would
      // only swap them).  Fewer relations true is the mode a stop settles in.
      std::vector<bool> turned(modes.size(), false);
      bool turns_off = false;
      for (std::size_t k = 0; k < modes.size(); ++k) {
        turned[k] = may_turn_back && !exempt.empty() && exempt[k] && heading[k] && now[k] != modes[k];
        turns_off = turns_off || (turned[k] && now[k] == 0.0);
      }
      bool changed = false;
      for (std::size_t k = 0; k < modes.size(); ++k) {
        if (!exempt.empty() && exempt[k]) {
          if (!turned[k] || (turns_off && now[k] != 0.0)) continue;
          exempt[k] = false;  // it turned back: from now on an ordinary relation
        }
        if (now[k] != modes[k]) {
          if (!changed) flipping.clear();
          const auto& r = model.relations()[k];
          flipping += (flipping.empty() ? "" : ", ") + location_prefix(r.where) + model.dae().text(r.node);
          modes[k] = now[k];
          changed = true;
        }
      }
      if (!changed) return;
    }
  }

  // "; largest residuals: ..." at the start values a failed initialisation began from.
  std::string largest_residuals(double t) {
    dae::TapeWorkspace w(model.residual());
    w.run(at(t));
    std::vector<std::size_t> rows(w.roots());
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
    const auto size = [&](std::size_t i) {
      const double r = std::fabs(w.root(i));
      return std::isnan(r) ? std::numeric_limits<double>::infinity() : r;
    };
    const std::size_t k = std::min<std::size_t>(3, rows.size());
    std::partial_sort(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(k), rows.end(),
                      [&](std::size_t a, std::size_t b) { return size(a) > size(b); });
    std::string s;
    for (std::size_t j = 0; j < k && size(rows[j]) > 0.0; ++j)
      s += (s.empty() ? "; largest residuals at the start values: " : ", ") + equation_text(rows[j]) +
           " (" + fmt(w.root(rows[j])) + ")";
    return s;
  }

  // An output row from given unknowns (the consistent ones after a restart, or values
  // interpolated from the step polynomial).
  void emit(double t, const double* yy, const double* yyp) {
    output_workspace.run({t, yy, yyp, inputs.data(), modes.data()});
    for (std::size_t i = 0; i < output_workspace.roots(); ++i) outputs[i] = output_workspace.root(i);
    Sample s;
    s.t = t;
    s.outputs = outputs;
    s.y = std::span<const double>(yy, model.size());
    s.yp = std::span<const double>(yyp, model.size());
    for (Observer* o : observers) o->sample(s);
    ++stats.outputs;
  }

  // ybuf/ypbuf at t from the step polynomial, for just the unknowns `tape` reads.
  void interpolate_for(const dae::Tape& tape, double t) {
    poly.eval(t, tape.var_reads(), tape.der_reads(), ybuf.data(), ypbuf.data());
  }

  void emit_interpolated(double t) {
    if (full_state)
      poly.eval_all(t, ybuf.data(), ypbuf.data());
    else
      interpolate_for(model.outputs(), t);
    emit(t, ybuf.data(), ypbuf.data());
  }

  // Index reduction's leftover constraints, measured at the end of every step.
  // After an accepted step (not one that ended at a root: a restart follows that), the
  // state IDA goes on from is moved back onto the constraints: IDA's interpolant moves
  // with it as a whole, and y, yp at tret are read again from it.  The rows inside the
  // step come from `poly` (loaded before), which takes the correction as a ramp from
  // the step's start, so they join the corrected ends of consecutive steps.  Then the
  // drift left.
  // True when it loaded `poly` (a projected step's rows need the polynomial from before
  // the correction, plus the correction's ramp).
  bool after_step(int flag, double tret) {
    if (!opt.project_steps || step_projection.empty() || !(flag == IDA_SUCCESS || flag == IDA_TSTOP_RETURN)) {
      measure_drift(tret);
      return false;
    }
    ida->load_polynomial(poly);
    const double tn = ida->current_time();
    double* x = ida->history_state();
    const auto& states = model.states();
    unprojected.resize(states.size());
    for (std::size_t k = 0; k < states.size(); ++k) unprojected[k] = x[states[k]];
    // Corrected once the residual passes atol, to 0.3 atol: the drift stays at the
    // tolerance (0.1 atol took twice the corrections for no gain at the IRB 1600's tip).
    const StepProjectionResult r =
        step_projection.correct(tn, x, yp(), inputs.data(), modes.data(), opt.atol, 0.3 * opt.atol);
    if (r.corrected) {
      ++stats.projected_steps;
      if (r.refreshed) ++stats.projection_refreshes;
      const double h = std::fabs(ida->last_step());
      for (std::size_t k = 0; k < states.size(); ++k) poly.add_ramp(states[k], x[states[k]] - unprojected[k], h);
      ida->reload(tret);
    }
    record_drift(tn, r.drift, r.worst);
    return true;
  }
  std::vector<double> unprojected;  // after_step's states before the correction

  void measure_drift(double t) {
    if (projection.empty()) return;
    const ProjectionResult d = projection.measure(t, y(), yp(), inputs.data(), modes.data());
    record_drift(t, d.residual, d.worst);
  }

  void record_drift(double t, double residual, std::size_t worst) {
    if (!(residual <= stats.constraint_drift)) {
      stats.constraint_drift = residual;
      stats.drift_time = t;
      stats.drift_constraint = model.dae().constraints[worst].origin;
    }
  }

  long steps_taken = 0;
  int small_steps = 0;

  // A run whose steps collapse (a singularity, chattering of a discontinuity that is not
  // an event) or that exceeds its step budget ends with the solver's time and the
  // unknowns with the largest error estimates, instead of running until a signal.
  void check_progress(double t) {
    ++steps_taken;
    if (opt.max_steps > 0 && steps_taken > opt.max_steps)
      throw RunFailure{nonfinite_text() + "step budget of " + std::to_string(opt.max_steps) +
                       " steps (--max-steps) used up at t = " + fmt(t) + " s" + largest_errors()};
    const double scale = std::max(std::fabs(t), opt.t_end - opt.t_start);
    const double h = std::fabs(ida->last_step());
    small_steps = h < opt.stagnation_step * scale ? small_steps + 1 : 0;
    if (small_steps >= opt.stagnation_steps)
      throw RunFailure{nonfinite_text() + "the run stagnates at t = " + fmt(t) + " s: " + std::to_string(small_steps) +
                       " steps in a row shorter than " + fmt(opt.stagnation_step * scale) + " s (last " +
                       fmt(h) + " s)" + largest_errors()};
  }

  bool has_holds() const { return !model.dae().holds.empty(); }

  // The held values from the point (t, yy, yyp) and the current inputs; all are
  // evaluated before any is set, so a hold that reads another reads its old value.
  // Returns true if one changed.
  bool take_holds(double t, const double* yy, const double* yyp) {
    if (!has_holds()) return false;
    hold_workspace.run({t, yy, yyp, inputs.data(), modes.data()});
    bool changed = false;
    const auto& holds = model.dae().holds;
    for (std::size_t i = 0; i < holds.size(); ++i) {
      const double v = hold_workspace.root(i);
      double& in = inputs[holds[i].input];
      if (in != v) changed = true;
      in = v;
    }
    return changed;
  }

  // Returns true if the inputs changed (received or held).  yy/yyp must hold every
  // unknown the sends and the holds read.
  bool do_exchange(double t, const double* yy, const double* yyp) {
    send_workspace.run({t, yy, yyp, inputs.data(), modes.data()});
    for (std::size_t i = 0; i < send_workspace.roots(); ++i) sends[i] = send_workspace.root(i);
    bool changed = exchange->exchange(t, sends, inputs);
    if (exchange->answered()) changed = take_holds(t, yy, yyp) || changed;
    return changed;
  }

  // The crossings IDA found at t: new modes from their directions, a consistent
  // restart, then the events (those whose mode the restart did not turn back).
  // Returns the relations whose modes were set from their crossing.
  std::vector<bool> handle_roots(double t, double tout1) {
    const std::vector<int> found = ida->roots_found();
    const std::vector<double> conditions_before = actions.conditions(at(t));
    const std::vector<double> before = modes;
    std::vector<bool> exempt(found.size(), false);
    for (std::size_t k = 0; k < found.size(); ++k) {
      if (found[k] == 0) continue;
      // g > 0 where the relation holds: rising means it just became true.
      modes[k] = found[k] > 0 ? 1.0 : 0.0;
      exempt[k] = true;
    }
    const std::size_t fired = actions.fire(conditions_before, at(t), y(), inputs.data());
    stats.when_fired += static_cast<long>(fired);
    ida->add_counters(stats);
    restart(t, tout1, false, exempt);
    // A crossing is an event when its mode stays switched, or when a `when` fired at it:
    // a reinit may send the motion back (a bounce), which turns the mode back at restart.
    for (std::size_t k = 0; k < found.size(); ++k) {
      if (found[k] == 0 || (modes[k] == before[k] && fired == 0)) {
        exempt[k] = false;
        continue;
      }
      ++stats.events;
      RelationEvent e;
      e.t = t;
      const auto& r = model.relations()[k];
      if (!r.where.file.empty()) e.where = format_location(r.where);
      e.relation = model.dae().text(r.node);
      e.became_true = found[k] > 0;
      for (Observer* o : observers) o->relation_event(e);
    }
    return exempt;
  }

  // The unknowns' start values and the modes they give, then the initial equations
  // (or the steady start) where the model has them: shared by run() and start().
  void set_start_values(double t0) {
    for (std::size_t i = 0; i < model.size(); ++i) y()[i] = model.dae().unknowns[i].start;
    modes = truth(t0);
    if (initial_conditions.active()) {
      const std::string failed = initial_conditions.solve(t0, y(), yp(), inputs.data(), modes.data());
      if (!failed.empty()) throw RunFailure{failed};
      modes = truth(t0);
    }
  }

  RunOutcome run() {
    const auto wall0 = std::chrono::steady_clock::now();
    RunOutcome out;
    RunHeader header;
    header.model = model.dae().name;
    for (const auto& o : model.dae().outputs) header.columns.push_back(o.column);
    header.t_start = opt.t_start;
    header.t_end = opt.t_end;
    for (Observer* o : observers) o->begin(header);

    const double t0 = opt.t_start, dt = opt.output_interval;
    double t = t0;
    for (Observer* o : observers) full_state = full_state || o->needs_state();
    try {
      if (!(dt > 0.0) || !(opt.t_end >= t0))
        throw RunFailure{"bad time grid: need output interval > 0 and t_end >= t_start"};
      set_start_values(t0);
      const double tout1 = t0 + std::min(dt, std::max(opt.t_end - t0, dt));
      restart(t0, tout1, true, {});
      if (exchange ? do_exchange(t0, y(), yp()) : take_holds(t0, y(), yp())) restart(t0, tout1, false, {});
      emit(t0, y(), yp());

      OutputClock clock(t0, opt.t_end, dt, exchange != nullptr,
                        exchange && exchange->interval() > 0 ? exchange->interval() : 0.0);
      int events_here = 0;
      double last_event_t = -std::numeric_limits<double>::infinity();
      bool interrupted = false;
      while (!clock.outputs_done()) {
        if (!ida) {  // nothing to integrate: outputs of t and inputs only
          const double te = std::min(clock.next_output(), clock.next_exchange());
          if (te == clock.next_exchange()) {
            do_exchange(te, y(), yp());  // new inputs are read by the next row as they are
            clock.exchange_done();
          }
          if (te == clock.next_output()) {
            emit(te, y(), yp());
            clock.output_done();
          }
          t = te;
          continue;
        }
        // One IDA step, never past the end or the next exchange (inputs may change there),
        // unless the exchange cannot change what the equations read (then it is
        // interpolated inside the step, like a row); nor past the next row when rows are
        // to be converged steps (stop_at_outputs).
        const bool stop_at_exchange = exchange && (exchange->affects_solution() || has_holds());
        double t_stop = stop_at_exchange ? std::min(opt.t_end, clock.next_exchange()) : opt.t_end;
        if (opt.stop_at_outputs) t_stop = std::min(t_stop, clock.next_output());
        ida->set_stop_time(t_stop);
        double tret = t_stop;
        // tout only sets IDA's first step size: the next row's time, not the end.
        const double tout = clock.first_step_target(t, t_stop);
        ida->clear_nonfinite();
        const int flag = ida->step(tout, tret, held());
        // (Before the flag: a stop makes the step fail.)
        if ((interrupted = stop_requested())) break;
        if (flag < 0)
          throw RunFailure{nonfinite_text() + "IDA failed at t = " + fmt(tret) + " s: " +
                           ida->last_error() + largest_errors()};
        check_progress(tret);
        const bool projected_poly = after_step(flag, tret);
        const bool root = flag == IDA_ROOT_RETURN;
        const double limit = flag == IDA_TSTOP_RETURN ? t_stop : tret;
        // Rows and exchanges inside the step, in time order.  The step's polynomial is
        // read from IDA only for a step that holds one: with rows every 10 ms and steps
        // of 2 ms, reading it after every step was 7% of a 6-DOF arm's run.
        bool restarted = false;
        bool poly_loaded = projected_poly;
        for (;;) {
          const double to = clock.next_output(), tx = clock.next_exchange();
          const double te = std::min(to, tx);
          if (!OutputClock::inside_step(te, limit, root)) break;
          if (!poly_loaded) {
            ida->load_polynomial(poly);
            poly_loaded = true;
          }
          bool changed = false;
          if (te == tx) {
            if (has_holds())
              poly.eval_all(te, ybuf.data(), ypbuf.data());
            else
              interpolate_for(model.sends(), te);
            changed = do_exchange(te, ybuf.data(), ypbuf.data());
            clock.exchange_done();
          }
          const bool row_here = te == to;
          t = te;
          if (changed && (row_here || !clock.outputs_done())) {
            // A row at this instant comes after the restart: the state, the new inputs and
            // the modes they set are then one consistent point (interpolated state with
            // new inputs and old modes showed forces no step ever saw).
            poly.eval_all(te, y(), yp());
            ida->add_counters(stats);
            restart(te, clock.next_output(), false, {});
            if (row_here) {
              emit(te, y(), yp());
              clock.output_done();
            }
            restarted = true;
            break;
          }
          if (row_here) {
            emit_interpolated(te);
            clock.output_done();
          }
          if (stop_requested()) break;
        }
        if ((interrupted = stop_requested())) break;
        if (restarted || clock.outputs_done() || !root) continue;
        t = tret;
        events_here = (t - last_event_t <= 1e-12 * (1.0 + std::fabs(t))) ? events_here + 1 : 0;
        last_event_t = t;
        if (events_here > 100)
          throw RunFailure{"events chatter at t = " + fmt(t) + " s (over 100 at one instant)"};
        const std::vector<bool> crossed = handle_roots(t, clock.next_output());
        // The exchange at the event, from the consistent state there (the relations
        // that just crossed keep the mode of their crossing); the next row and the
        // grid's exchanges follow as usual.
        if (exchange && exchange->exchange_at_events()) {
          ++stats.event_exchanges;
          if (do_exchange(t, y(), yp())) restart(t, clock.next_output(), false, crossed, false);
        }
      }
      if (interrupted) {
        out.end = RunEnd::Interrupted;
        out.message = "stopped at t = " + fmt(t) + " s";
      }
    } catch (const RunFailure& f) {
      out.end = RunEnd::Failed;
      out.message = f.message;
    }
    if (ida) ida->add_counters(stats);
    out.t_reached = t;
    stats.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    for (Observer* o : observers) o->end(out.end, t);
    return out;
  }
};

// Stepwise use (Simulator::start, advance_to): the state at the caller's time `now_t`
// (now_y, now_yp), and where IDA is (ida_t, the end of its last step, whose interpolant
// is `poly` while has_poly holds; read from IDA only once a time inside it is wanted,
// poly_loaded).
struct Simulator::Stepping {
  double now_t = 0.0, ida_t = 0.0;
  std::vector<double> now_y, now_yp;
  bool started = false;
  bool has_poly = false;
  bool poly_loaded = false;
  bool ends_at_root = false;  // the last step ended at a root not yet handled
  bool restart_pending = false;
  int events_here = 0;
  double last_event_t = -std::numeric_limits<double>::infinity();
};

void Simulator::start() {
  Impl& m = *impl_;
  Stepping& s = *stepping_;
  const double t0 = m.opt.t_start;
  try {
    if (!(m.opt.output_interval > 0.0)) throw RunFailure{"bad time grid: need output interval > 0"};
    m.set_start_values(t0);
    const double tout1 = t0 + m.opt.output_interval;
    m.restart(t0, tout1, true, {});
    if (m.take_holds(t0, m.y(), m.yp())) m.restart(t0, tout1, false, {});
  } catch (const RunFailure& f) {
    throw std::runtime_error(f.message);
  }
  s = Stepping{};
  s.started = true;
  s.now_t = s.ida_t = t0;
  s.now_y.assign(m.y(), m.y() + m.model.size());
  s.now_yp.assign(m.yp(), m.yp() + m.model.size());
  stepped_outputs();
}

void Simulator::advance_to(double t) {
  Impl& m = *impl_;
  Stepping& s = *stepping_;
  if (!s.started) throw std::runtime_error("advance_to before start");
  if (!(t >= s.now_t))
    throw std::runtime_error("found time " + fmt(t) + " s, expected a time at or after the current " +
                             fmt(s.now_t) + " s");
  try {
    if (s.restart_pending && m.ida) {
      std::copy(s.now_y.begin(), s.now_y.end(), m.y());
      std::copy(s.now_yp.begin(), s.now_yp.end(), m.yp());
      m.ida->add_counters(m.stats);
      m.restart(s.now_t, t > s.now_t ? t : s.now_t + m.opt.output_interval, false, {});
      s.ida_t = s.now_t;
      s.has_poly = s.ends_at_root = false;
    }
    s.restart_pending = false;
    while (m.ida) {
      // t is covered by the last step (strictly before its end if that is a root: the
      // state at a root is the one after the event, as run()'s rows show it).
      if (s.has_poly && OutputClock::inside_step(t, s.ida_t, s.ends_at_root)) break;
      // Just restarted at ida_t, and t is that time.
      if (!s.has_poly && !s.ends_at_root && OutputClock::inside_step(t, s.ida_t, false)) break;
      if (s.ends_at_root) {
        s.events_here = (s.ida_t - s.last_event_t <= 1e-12 * (1.0 + std::fabs(s.ida_t))) ? s.events_here + 1 : 0;
        s.last_event_t = s.ida_t;
        if (s.events_here > 100)
          throw RunFailure{"events chatter at t = " + fmt(s.ida_t) + " s (over 100 at one instant)"};
        m.handle_roots(s.ida_t, t);
        s.has_poly = s.ends_at_root = false;
        continue;
      }
      if (std::isfinite(m.opt.t_end)) m.ida->set_stop_time(m.opt.t_end);
      // tout only sets IDA's first step size after a restart (as in run(): the next time
      // wanted), and must not be the current time.
      const double tout = t - s.ida_t > 1e-6 * m.opt.output_interval ? t : s.ida_t + m.opt.output_interval;
      double tret = tout;
      const int flag = m.ida->step(tout, tret, m.held());
      if (flag < 0) throw RunFailure{"IDA failed at t = " + fmt(tret) + " s: " + m.ida->last_error()};
      const bool projected_poly = m.after_step(flag, tret);
      s.ida_t = tret;
      s.has_poly = true;
      s.poly_loaded = projected_poly;
      s.ends_at_root = flag == IDA_ROOT_RETURN;
      if (flag == IDA_TSTOP_RETURN && !(tret >= t) && !OutputClock::inside_step(t, tret, false))
        throw RunFailure{"found time " + fmt(t) + " s, expected at most the stop time " + fmt(tret) + " s"};
    }
  } catch (const RunFailure& f) {
    throw std::runtime_error(f.message);
  }
  if (s.has_poly) {
    if (!s.poly_loaded) m.ida->load_polynomial(m.poly);
    s.poly_loaded = true;
    m.poly.eval_all(t, s.now_y.data(), s.now_yp.data());
  }
  else {
    std::copy(m.y(), m.y() + m.model.size(), s.now_y.begin());
    std::copy(m.yp(), m.yp() + m.model.size(), s.now_yp.begin());
  }
  s.now_t = t;
  stepped_outputs();
}

void Simulator::stepped_outputs() {
  Impl& m = *impl_;
  Stepping& s = *stepping_;
  m.output_workspace.run({s.now_t, s.now_y.data(), s.now_yp.data(), m.inputs.data(), m.modes.data()});
  for (std::size_t i = 0; i < m.output_workspace.roots(); ++i) m.outputs[i] = m.output_workspace.root(i);
}

double Simulator::time() const { return stepping_->now_t; }
std::span<const double> Simulator::outputs() const { return impl_->outputs; }
std::span<double> Simulator::inputs() { return impl_->inputs; }
void Simulator::inputs_changed() { stepping_->restart_pending = true; }

Simulator::Snapshot Simulator::snapshot() const {
  const Stepping& s = *stepping_;
  return {s.now_t, s.now_y, s.now_yp, impl_->inputs, impl_->modes};
}

void Simulator::restore(const Snapshot& snap) {
  Impl& m = *impl_;
  Stepping& s = *stepping_;
  if (snap.y.size() != m.model.size() || snap.yp.size() != m.model.size() ||
      snap.inputs.size() != m.inputs.size() || snap.modes.size() != m.modes.size())
    throw std::runtime_error("found a state snapshot of another model, expected one of " + m.model.dae().name);
  s.started = true;
  s.now_t = s.ida_t = snap.t;
  s.now_y = snap.y;
  s.now_yp = snap.yp;
  m.inputs = snap.inputs;
  m.modes = snap.modes;
  s.has_poly = s.ends_at_root = false;
  s.restart_pending = true;
  s.events_here = 0;
  s.last_event_t = -std::numeric_limits<double>::infinity();
  // With nothing to integrate the outputs depend on t and the inputs only.
  if (!m.ida) s.restart_pending = false;
  stepped_outputs();
}

Simulator::Simulator(const dae::CompiledDae& model, SolverOptions options)
    : impl_(std::make_unique<Impl>(model, std::move(options))), stepping_(std::make_unique<Stepping>()) {}
Simulator::~Simulator() = default;
void Simulator::add_observer(Observer& o) { impl_->observers.push_back(&o); }
void Simulator::set_exchange(InputExchange* x) { impl_->exchange = x; }
RunOutcome Simulator::run() { return impl_->run(); }
const RunStats& Simulator::stats() const { return impl_->stats; }
const std::vector<std::string>& Simulator::warnings() const { return impl_->warnings; }

}  // namespace bondsim::solve

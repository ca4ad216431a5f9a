#include "bondsim/solve/step_projection.h"

#include <cmath>

namespace bondsim::solve {

namespace {

// A correction that leaves more than this share of the residual refactorises.  What one
// leaves joins the next step's drift, so the residual stays below a step's drift /
// (1 - kContraction): twice the drift of one step.
constexpr double kContraction = 0.5;
// At most this many corrections per step: the residual a step leaves is tiny, and one
// to three corrections take it below the tolerance.
constexpr int kMaxCorrections = 4;

}  // namespace

StepProjection::StepProjection(const dae::CompiledDae& model)
    : model_(model), constraint_workspace_(model.constraints()), jacobian_workspace_(model.constraint_jacobian()) {
  const auto& states = model.states();
  held_.assign(states.size(), false);
  for (std::size_t k = 0; k < states.size(); ++k) held_[k] = model.dae().unknowns[states[k]].held;
  std::vector<bool> movable(model.dae().constraints.size(), false);
  for (const dae::ConstraintEntry& e : model.constraint_entries())
    if (!held_[e.col]) movable[e.row] = true;
  position_.assign(movable.size(), -1);
  for (std::size_t i = 0; i < movable.size(); ++i)
    if (movable[i]) {
      position_[i] = static_cast<Eigen::Index>(rows_.size());
      rows_.push_back(i);
    }
  c_.resize(static_cast<Eigen::Index>(rows_.size()));
  dx_.resize(static_cast<Eigen::Index>(states.size()));
  start_.resize(static_cast<Eigen::Index>(states.size()));
  scale_.resize(static_cast<Eigen::Index>(states.size()));
}

double StepProjection::residual(double t, const double* y, const double* yp, const double* inputs,
                                const double* modes) {
  constraint_workspace_.run({t, y, yp, inputs, modes});
  double worst = 0.0;
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    const double c = constraint_workspace_.root(rows_[k]);
    c_(static_cast<Eigen::Index>(k)) = c;
    if (!(std::fabs(c) <= worst)) worst = std::fabs(c);  // NaN propagates
  }
  return worst;
}

void StepProjection::refresh(double t, const double* y, const double* yp, const double* inputs,
                             const double* modes) {
  const auto& states = model_.states();
  for (std::size_t k = 0; k < states.size(); ++k)
    scale_(static_cast<Eigen::Index>(k)) = held_[k] ? 0.0 : 1.0 + std::fabs(y[states[k]]);
  jacobian_workspace_.run({t, y, yp, inputs, modes});
  std::vector<Eigen::Triplet<double>> entries;
  for (const dae::ConstraintEntry& e : model_.constraint_entries()) {
    const Eigen::Index row = position_[e.row];
    const auto col = static_cast<Eigen::Index>(e.col);
    if (row >= 0 && !held_[e.col]) entries.emplace_back(row, col, jacobian_workspace_[e.slot] * scale_(col));
  }
  A_.resize(static_cast<Eigen::Index>(rows_.size()), static_cast<Eigen::Index>(states.size()));
  A_.setFromTriplets(entries.begin(), entries.end());
  // A A' is small (one row and column per constraint) and, for a chain, fills in
  // anyway: a dense factorisation solves it several times faster than a sparse one.
  normal_.compute(Eigen::MatrixXd(A_ * A_.transpose()));
  dense_ = true;
  if (normal_.info() == Eigen::Success) {
    const Eigen::VectorXd d = normal_.vectorD();
    const double largest = d.cwiseAbs().maxCoeff();
    // A pivot this far below the largest: (nearly) redundant constraints.
    dense_ = !(d.minCoeff() > 1e-12 * largest);
  }
  if (dense_)
    dense_correction_ = scale_.asDiagonal() * Eigen::MatrixXd(A_).completeOrthogonalDecomposition().pseudoInverse();
  valid_ = true;
}

void StepProjection::solve_correction() {
  if (dense_) {
    dx_.noalias() = dense_correction_ * c_;
    return;
  }
  z_ = normal_.solve(c_);
  dx_.noalias() = A_.transpose() * z_;
  dx_.array() *= scale_.array();
}

StepProjectionResult StepProjection::correct(double t, double* y, const double* yp, const double* inputs,
                                             const double* modes, double trigger, double tol) {
  StepProjectionResult r;
  if (rows_.empty()) return r;
  r = correct_movable(t, y, yp, inputs, modes, trigger, tol);
  // The workspace holds the constraints at the final point.
  for (std::size_t i = 0; i < model_.dae().constraints.size(); ++i) {
    const double c = std::fabs(constraint_workspace_.root(i));
    if (!(c <= r.drift)) {
      r.drift = c;
      r.worst = i;
    }
  }
  return r;
}

StepProjectionResult StepProjection::correct_movable(double t, double* y, const double* yp, const double* inputs,
                                                     const double* modes, double trigger, double tol) {
  StepProjectionResult r;
  r.before = r.after = residual(t, y, yp, inputs, modes);
  if (!std::isfinite(r.before) || r.before <= trigger) return r;
  const auto& states = model_.states();
  for (std::size_t k = 0; k < states.size(); ++k) start_(static_cast<Eigen::Index>(k)) = y[states[k]];
  auto apply = [&] {
    solve_correction();
    for (std::size_t k = 0; k < states.size(); ++k) y[states[k]] -= dx_(static_cast<Eigen::Index>(k));
    r.corrected = true;
    return residual(t, y, yp, inputs, modes);
  };
  if (!valid_) {
    refresh(t, y, yp, inputs, modes);
    r.refreshed = true;
  }
  // Corrections with the kept factorisation while each one contracts, a fresh one when
  // it does not.
  double last = r.before;
  for (int k = 0; k < kMaxCorrections && !(last <= tol); ++k) {
    r.after = apply();
    if (r.after <= kContraction * last) {
      last = r.after;
      continue;
    }
    if (r.refreshed) break;
    refresh(t, y, yp, inputs, modes);
    r.refreshed = true;
    last = r.after;
  }
  if (!(r.after <= r.before)) {  // worse (or NaN): back to where the step left the states
    for (std::size_t k = 0; k < states.size(); ++k) y[states[k]] = start_(static_cast<Eigen::Index>(k));
    r.after = residual(t, y, yp, inputs, modes);
    r.corrected = false;
    valid_ = false;
  }
  return r;
}

}  // namespace bondsim::solve

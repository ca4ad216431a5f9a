#include "bondsim/solve/projection.h"

#include <Eigen/Dense>
#include <cmath>

namespace bondsim::solve {

ConstraintProjection::ConstraintProjection(const dae::CompiledDae& model)
    : model_(model),
      m_(model.dae().constraints.size()),
      ns_(model.states().size()),
      constraint_workspace_(model.constraints()),
      jacobian_workspace_(model.constraint_jacobian()) {}

ProjectionResult ConstraintProjection::measure(double t, const double* y, const double* yp,
                                               const double* inputs, const double* modes) {
  ProjectionResult r;
  if (m_ == 0) {
    r.converged = true;
    return r;
  }
  constraint_workspace_.run({t, y, yp, inputs, modes});
  for (std::size_t i = 0; i < m_; ++i) {
    const double c = std::fabs(constraint_workspace_.root(i));
    if (!(c <= r.residual)) {  // also catches NaN
      r.residual = c;
      r.worst = i;
    }
  }
  return r;
}

ProjectionResult ConstraintProjection::project(double t, double* y, const double* yp,
                                               const double* inputs, const double* modes,
                                               const std::vector<double>& target,
                                               const std::vector<double>& weight, double tol) {
  ProjectionResult r = measure(t, y, yp, inputs, modes);
  if (m_ == 0) return r;
  const auto& states = model_.states();
  Eigen::VectorXd s(static_cast<Eigen::Index>(ns_)), dinv(static_cast<Eigen::Index>(ns_));
  for (std::size_t k = 0; k < ns_; ++k) {
    s(static_cast<Eigen::Index>(k)) = target[k];
    // An infinite weight holds the state: its column drops out of the solve.
    dinv(static_cast<Eigen::Index>(k)) = std::isinf(weight[k]) ? 0.0 : 1.0 / std::sqrt(weight[k]);
  }
  constexpr int kMaxIterations = 30;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(m_), static_cast<Eigen::Index>(ns_));
  Eigen::VectorXd b(static_cast<Eigen::Index>(m_)), dx(static_cast<Eigen::Index>(ns_));
  int iterations = 0;
  for (; iterations < kMaxIterations && !(r.residual <= tol); ++iterations) {
    // A = J D^-1,  b = J (x - s) - C(x);  new x = s + D^-1 A^+ b.
    jacobian_workspace_.run({t, y, yp, inputs, modes});
    A.setZero();
    for (const dae::ConstraintEntry& e : model_.constraint_entries()) {
      const auto col = static_cast<Eigen::Index>(e.col);
      A(static_cast<Eigen::Index>(e.row), col) = jacobian_workspace_[e.slot] * dinv(col);
    }
    for (std::size_t k = 0; k < ns_; ++k) {
      const auto ki = static_cast<Eigen::Index>(k);
      dx(ki) = dinv(ki) == 0.0 ? 0.0 : (y[states[k]] - s(ki)) / dinv(ki);
    }
    b = A * dx;
    for (std::size_t i = 0; i < m_; ++i) b(static_cast<Eigen::Index>(i)) -= constraint_workspace_.root(i);
    const Eigen::VectorXd z = A.completeOrthogonalDecomposition().solve(b);
    for (std::size_t k = 0; k < ns_; ++k) {
      const auto ki = static_cast<Eigen::Index>(k);
      y[states[k]] = s(ki) + dinv(ki) * z(ki);
    }
    r = measure(t, y, yp, inputs, modes);
    if (!std::isfinite(r.residual)) break;
  }
  r.iterations = iterations;
  r.converged = r.residual <= tol;
  return r;
}

}  // namespace bondsim::solve

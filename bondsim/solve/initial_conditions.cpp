#include "bondsim/solve/initial_conditions.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bondsim::solve {

namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

InitialConditions::InitialConditions(const dae::CompiledDae& model)
    : model_(model), residual_(model.residual()), initial_(model.initial_equations()) {
  const auto& dae = model.dae();
  std::vector<std::int64_t> position(dae.unknowns.size(), -1);
  for (std::uint32_t i = 0; i < dae.unknowns.size(); ++i)
    if (dae.unknowns[i].differential) {
      position[i] = static_cast<std::int64_t>(differential_.size());
      differential_.push_back(i);
    }
  freed_.assign(differential_.size(), dae.steady_start.has_value());
  // The states an initial equation reads (as a value or through its derivative).
  std::vector<bool> seen(dae.pool.size(), false);
  for (const auto& e : dae.initial_equations) {
    std::vector<dae::ExprId> stack{e.residual};
    while (!stack.empty()) {
      const dae::ExprId id = stack.back();
      stack.pop_back();
      if (seen[id]) continue;
      seen[id] = true;
      const dae::Node& n = dae.pool.node(id);
      if ((n.op == dae::Op::Var || n.op == dae::Op::Der) && position[n.a] >= 0)
        freed_[static_cast<std::size_t>(position[n.a])] = true;
      const int k = dae::arity(n.op);
      if (k >= 1) stack.push_back(n.a);
      if (k >= 2) stack.push_back(n.b);
      if (k >= 3) stack.push_back(n.c);
    }
  }
}

bool InitialConditions::active() const {
  return model_.dae().steady_start.has_value() || !model_.dae().initial_equations.empty();
}

void InitialConditions::residuals(double t, const std::vector<double>& z, const std::vector<double>& start,
                                  const double* u, const double* modes, std::vector<double>& r) {
  const std::size_t n = model_.size(), nd = differential_.size();
  std::copy(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(n), y_.begin());
  std::fill(yp_.begin(), yp_.end(), 0.0);
  for (std::size_t k = 0; k < nd; ++k) yp_[differential_[k]] = z[n + k];
  const dae::EvalPoint at{t, y_.data(), yp_.data(), u, modes};
  residual_.run(at);
  r.clear();
  for (std::size_t i = 0; i < residual_.roots(); ++i) r.push_back(residual_.root(i));
  if (model_.dae().steady_start) {
    for (std::size_t k = 0; k < nd; ++k) r.push_back(z[n + k]);
    return;
  }
  initial_.run(at);
  for (std::size_t i = 0; i < initial_.roots(); ++i) r.push_back(initial_.root(i));
  for (std::size_t k = 0; k < nd; ++k)
    if (!freed_[k]) r.push_back(z[differential_[k]] - start[k]);
}

std::string InitialConditions::solve(double t, double* y, double* yp, const double* u, const double* modes) {
  const auto& dae = model_.dae();
  const std::size_t n = model_.size(), nd = differential_.size();
  const std::size_t freed = static_cast<std::size_t>(std::count(freed_.begin(), freed_.end(), true));
  if (!dae.steady_start && freed != dae.initial_equations.size()) {
    std::string names;
    for (std::size_t k = 0; k < nd; ++k)
      if (freed_[k]) names += (names.empty() ? "" : ", ") + dae.unknowns[differential_[k]].name;
    return location_prefix(dae.initial_equations.front().where) + "found " +
           std::to_string(dae.initial_equations.size()) + " initial equation(s) reading " + std::to_string(freed) +
           " state(s) (" + names + "), expected as many initial equations as the states whose start values "
           "they replace";
  }
  y_.assign(n, 0.0);
  yp_.assign(n, 0.0);
  std::vector<double> z(n + nd), start(nd), r, r2;
  for (std::size_t i = 0; i < n; ++i) z[i] = y[i];
  for (std::size_t k = 0; k < nd; ++k) {
    z[n + k] = dae.steady_start ? 0.0 : yp[differential_[k]];
    start[k] = y[differential_[k]];
  }
  const std::size_t N = z.size();
  Eigen::MatrixXd J(N, N);
  Eigen::VectorXd rv(N);
  double norm = 0.0;
  for (int iteration = 0; iteration < 50; ++iteration) {
    residuals(t, z, start, u, modes, r);
    norm = 0.0;
    for (double v : r) norm = std::max(norm, std::fabs(v));
    if (!std::isfinite(norm)) break;
    double scale = 1.0;
    for (double v : z) scale = std::max(scale, std::fabs(v));
    if (norm <= 1e-13 * scale) break;
    for (std::size_t j = 0; j < N; ++j) {
      const double h = 1e-7 * (1.0 + std::fabs(z[j]));
      const double saved = z[j];
      z[j] += h;
      residuals(t, z, start, u, modes, r2);
      z[j] = saved;
      for (std::size_t i = 0; i < N; ++i) J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = (r2[i] - r[i]) / h;
    }
    for (std::size_t i = 0; i < N; ++i) rv[static_cast<Eigen::Index>(i)] = r[i];
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
    if (qr.rank() < static_cast<Eigen::Index>(N))
      return location_prefix(dae.steady_start ? *dae.steady_start : dae.initial_equations.front().where) +
             "found the start conditions singular (the equations, the " +
             (dae.steady_start ? std::string("steady state") : std::string("initial equations and the kept start values")) +
             " do not determine every unknown), expected a unique start";
    const Eigen::VectorXd dz = qr.solve(rv);
    for (std::size_t j = 0; j < N; ++j) z[j] -= dz[static_cast<Eigen::Index>(j)];
  }
  double scale = 1.0;
  for (double v : z) scale = std::max(scale, std::fabs(v));
  if (!(norm <= 1e-9 * scale))
    return location_prefix(dae.steady_start ? *dae.steady_start : dae.initial_equations.front().where) +
           "found no solution of the start conditions at t = " + fmt(t) + " s (largest residual " + fmt(norm) +
           "), expected the Newton iteration to converge";
  for (std::size_t i = 0; i < n; ++i) y[i] = z[i];
  for (std::size_t k = 0; k < nd; ++k) yp[differential_[k]] = z[n + k];
  return {};
}

}  // namespace bondsim::solve

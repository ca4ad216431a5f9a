#pragma once
// Test helper: evaluates a System's residuals at values given by variable name, so a
// test states the hand-derived physics (efforts, flows, rates) and checks that every
// generated equation holds there.  Unassigned variables are NaN, so a residual that
// uses one shows up as NaN rather than passing silently.

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "bondsim/dae/system.h"

namespace bondsim::testing {

struct Point {
  double t = 0.0;
  std::map<std::string, double> y;   // variable name -> value
  std::map<std::string, double> yp;  // variable name -> time derivative
  std::vector<double> inputs;
};

inline int var_index(const dae::System& s, const std::string& name) {
  for (std::size_t i = 0; i < s.vars.size(); ++i)
    if (s.vars[i].name == name) return static_cast<int>(i);
  return -1;
}

inline const dae::Variable& var(const dae::System& s, const std::string& name) {
  const int i = var_index(s, name);
  if (i < 0) throw std::out_of_range("no variable " + name);
  return s.vars[static_cast<std::size_t>(i)];
}

struct Evaluated {
  std::vector<double> residuals;
  double max_abs = 0.0;  // NaN if any residual is NaN
  std::string worst;     // origin of the largest residual
};

inline Evaluated evaluate_at(const dae::System& s, const Point& p) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> y(s.vars.size(), nan), yp(s.vars.size(), nan);
  for (const auto& [name, v] : p.y) {
    const int i = var_index(s, name);
    if (i < 0) throw std::out_of_range("no variable " + name);
    y[static_cast<std::size_t>(i)] = v;
  }
  for (const auto& [name, v] : p.yp) {
    const int i = var_index(s, name);
    if (i < 0) throw std::out_of_range("no variable " + name);
    yp[static_cast<std::size_t>(i)] = v;
  }
  Evaluated out;
  for (const auto& eq : s.eqs) {
    const double r = dae::evaluate(s.pool, eq.residual, p.t, y.data(), yp.data(), p.inputs.data());
    out.residuals.push_back(r);
    if (std::isnan(r) || std::fabs(r) > out.max_abs || std::isnan(out.max_abs)) {
      if (!std::isnan(out.max_abs)) {
        out.max_abs = std::isnan(r) ? nan : std::fabs(r);
        out.worst = eq.origin;
      }
    }
  }
  return out;
}

inline double output_at(const dae::System& s, const std::string& column, const Point& p) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> y(s.vars.size(), nan), yp(s.vars.size(), nan);
  for (const auto& [name, v] : p.y) y[static_cast<std::size_t>(var_index(s, name))] = v;
  for (const auto& [name, v] : p.yp) yp[static_cast<std::size_t>(var_index(s, name))] = v;
  for (const auto& o : s.outputs)
    if (o.column == column) return dae::evaluate(s.pool, o.value, p.t, y.data(), yp.data(), p.inputs.data());
  throw std::out_of_range("no output " + column);
}

}  // namespace bondsim::testing

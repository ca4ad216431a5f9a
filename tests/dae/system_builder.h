#pragma once
// Builds dae::System values by hand for the back end's unit tests (the front end's
// model files are exercised by tests/engine/).  Every equation gets a distinct fake
// source line so that diagnostics can be checked for their location.

#include <string>
#include <utility>

#include "bondsim/dae/system.h"

namespace bondsim::test {

class SystemBuilder {
 public:
  explicit SystemBuilder(std::string name = "test") { sys_.name = std::move(name); }

  dae::ExprPool& p() { return sys_.pool; }

  // An unknown; returns its Var leaf.
  dae::ExprId unknown(const std::string& name, double start = 0.0, bool fixed = false) {
    dae::Variable v;
    v.name = name;
    v.start = start;
    v.start_fixed = fixed;
    v.where = {"test.bgm", 100 + static_cast<int>(sys_.vars.size()), 3};
    sys_.vars.push_back(v);
    return sys_.pool.var(static_cast<std::uint32_t>(sys_.vars.size() - 1));
  }
  dae::ExprId der(dae::ExprId var_leaf) { return sys_.pool.der(sys_.pool.node(var_leaf).a); }
  dae::ExprId c(double v) { return sys_.pool.constant(v); }
  dae::ExprId t() { return sys_.pool.time(); }
  dae::ExprId input(const std::string& name, double initial) {
    sys_.inputs.push_back({name, initial, {}});
    return sys_.pool.input(static_cast<std::uint32_t>(sys_.inputs.size() - 1));
  }

  // Equation lhs = rhs, stored as residual lhs - rhs; line = 10 + its position.
  void eq(dae::ExprId lhs, dae::ExprId rhs, const std::string& origin = "") {
    dae::Equation e;
    e.residual = sys_.pool.sub(lhs, rhs);
    e.origin = origin.empty() ? "eq" + std::to_string(sys_.eqs.size()) : origin;
    e.where = {"test.bgm", 10 + static_cast<int>(sys_.eqs.size()), 5};
    sys_.eqs.push_back(e);
  }
  void output(const std::string& column, dae::ExprId value) {
    sys_.outputs.push_back({column, value, {}});
  }

  dae::ExprId add(dae::ExprId a, dae::ExprId b) { return p().add(a, b); }
  dae::ExprId sub(dae::ExprId a, dae::ExprId b) { return p().sub(a, b); }
  dae::ExprId mul(dae::ExprId a, dae::ExprId b) { return p().mul(a, b); }
  dae::ExprId div(dae::ExprId a, dae::ExprId b) { return p().div(a, b); }
  dae::ExprId neg(dae::ExprId a) { return p().neg(a); }
  dae::ExprId fn(dae::Op op, dae::ExprId a) { return p().unary(op, a); }
  dae::ExprId bin(dae::Op op, dae::ExprId a, dae::ExprId b) { return p().binary(op, a, b); }
  dae::ExprId select(dae::ExprId c, dae::ExprId a, dae::ExprId b) { return p().select(c, a, b); }

  dae::System& system() { return sys_; }
  dae::System take() { return std::move(sys_); }

 private:
  dae::System sys_;
};

}  // namespace bondsim::test

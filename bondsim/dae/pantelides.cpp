#include "bondsim/dae/pantelides.h"

#include <stdexcept>
#include <string>

#include "bondsim/dae/derivative.h"
#include "bondsim/dae/substitute.h"

namespace bondsim::dae {

namespace {

class Pantelides {
 public:
  Pantelides(ExprPool& pool, IndexReduction& r)
      : pool_(pool), r_(r), leaves_(pool),
        ddt_(pool, [this](ExprId leaf) { return leaf_derivative(leaf); }) {}

  void incidence(ExtEquation& e) {
    std::vector<ExprId> ls;
    leaves_.collect(e.residual, [](Op op) { return op == Op::Var; }, ls);
    e.unknowns.clear();
    for (ExprId l : ls) e.unknowns.push_back(pool_.node(l).a);
  }

  // The derivative of an extended unknown: created on first need.
  std::uint32_t next(std::uint32_t u) {
    if (r_.unknowns[u].derivative < 0) {
      ExtUnknown d;
      d.base = r_.unknowns[u].base;
      d.order = r_.unknowns[u].order + 1;
      r_.unknowns[u].derivative = static_cast<std::int64_t>(r_.unknowns.size());
      r_.unknowns.push_back(d);
      r_.assign.push_back(-1);
    }
    return static_cast<std::uint32_t>(r_.unknowns[u].derivative);
  }

  ExprId leaf_derivative(ExprId leaf) {
    const Node n = pool_.node(leaf);
    switch (n.op) {
      case Op::Var: return pool_.var(next(n.a));
      case Op::Time: return pool_.one();
      case Op::Input: return pool_.zero();  // piecewise constant between exchanges
      default: break;
    }
    throw std::logic_error("pantelides: Der leaf in the extended numbering");
  }

  bool highest(std::uint32_t u) const { return r_.unknowns[u].derivative < 0; }

  // Depth-first search for an augmenting path from equation i over highest derivatives.
  bool augment(std::uint32_t i) {
    eq_colour_[i] = true;
    colored_eqs_.push_back(i);
    for (std::uint32_t u : r_.equations[i].unknowns)
      if (highest(u) && r_.assign[u] < 0) {
        r_.assign[u] = i;
        return true;
      }
    for (std::uint32_t u : r_.equations[i].unknowns) {
      if (!highest(u) || var_colour_[u]) continue;
      var_colour_[u] = true;
      colored_vars_.push_back(u);
      const auto j = static_cast<std::uint32_t>(r_.assign[u]);
      if (!eq_colour_[j] && augment(j)) {
        r_.assign[u] = i;
        return true;
      }
    }
    return false;
  }

  void run(std::size_t original_equations) {
    // Each pass differentiates at least one equation; a structurally nonsingular
    // system of index k needs at most k differentiations of each equation.
    const std::size_t limit = 50 * (original_equations + 1);
    for (std::uint32_t k = 0; k < original_equations; ++k) {
      std::uint32_t i = k;
      for (;;) {
        eq_colour_.assign(r_.equations.size(), false);
        var_colour_.assign(r_.unknowns.size(), false);
        colored_eqs_.clear();
        colored_vars_.clear();
        if (augment(i)) break;
        if (r_.differentiations + colored_eqs_.size() > limit)
          throw std::runtime_error("index reduction: Pantelides' algorithm did not terminate");
        for (std::uint32_t u : colored_vars_) next(u);
        for (std::uint32_t l : colored_eqs_) {
          ExtEquation d;
          d.residual = ddt_.derivative(r_.equations[l].residual);
          d.origin = r_.equations[l].origin;
          d.order = r_.equations[l].order + 1;
          incidence(d);
          r_.equations[l].derivative = static_cast<std::int64_t>(r_.equations.size());
          r_.equations.push_back(std::move(d));
          ++r_.differentiations;
        }
        for (std::uint32_t u : colored_vars_) {
          const auto du = static_cast<std::size_t>(r_.unknowns[u].derivative);
          r_.assign[du] = r_.equations[static_cast<std::size_t>(r_.assign[u])].derivative;
        }
        i = static_cast<std::uint32_t>(r_.equations[i].derivative);
      }
    }
  }

 private:
  ExprPool& pool_;
  IndexReduction& r_;
  LeafCollector leaves_;
  Differentiator ddt_;
  std::vector<bool> eq_colour_, var_colour_;
  std::vector<std::uint32_t> colored_eqs_, colored_vars_;
};

}  // namespace

IndexReduction pantelides(ExprPool& pool, std::vector<ExprId> equations,
                          std::vector<ExtUnknown> unknowns) {
  IndexReduction r;
  r.unknowns = std::move(unknowns);
  r.assign.assign(r.unknowns.size(), -1);
  Pantelides algo(pool, r);
  for (std::size_t i = 0; i < equations.size(); ++i) {
    ExtEquation e;
    e.residual = equations[i];
    e.origin = static_cast<std::uint32_t>(i);
    algo.incidence(e);
    r.equations.push_back(std::move(e));
  }
  algo.run(equations.size());
  return r;
}

}  // namespace bondsim::dae

#include "bondsim/dae/explicit.h"

#include <algorithm>
#include <numeric>
#include <optional>

#include "bondsim/dae/substitute.h"

namespace bondsim::dae {

namespace {

// Above this product of (equations using x) and (unknowns of its definition) the
// substitution is not worth its fill-in.
constexpr std::size_t kMaxFill = 48;

struct Term {
  ExprId node;
  double sign;
};

void flatten(const ExprPool& p, ExprId e, double sign, std::vector<Term>& out) {
  const Node& n = p.node(e);
  switch (n.op) {
    case Op::Add: flatten(p, n.a, sign, out); flatten(p, n.b, sign, out); return;
    case Op::Sub: flatten(p, n.a, sign, out); flatten(p, n.b, -sign, out); return;
    case Op::Neg: flatten(p, n.a, -sign, out); return;
    default: out.push_back({e, sign}); return;
  }
}

// If term is c * Var(x) (or Var(x), x * c, x / c) returns x and c.
std::optional<std::pair<std::uint32_t, double>> linear_term(const ExprPool& p, ExprId t) {
  const Node& n = p.node(t);
  if (n.op == Op::Var) return std::make_pair(n.a, 1.0);
  if (n.op == Op::Mul) {
    const Node& a = p.node(n.a);
    const Node& b = p.node(n.b);
    if (a.op == Op::Const && b.op == Op::Var && a.value != 0.0) return std::make_pair(b.a, a.value);
    if (b.op == Op::Const && a.op == Op::Var && b.value != 0.0) return std::make_pair(a.a, b.value);
  }
  if (n.op == Op::Div) {
    const Node& a = p.node(n.a);
    const Node& b = p.node(n.b);
    if (a.op == Op::Var && b.op == Op::Const && b.value != 0.0) return std::make_pair(a.a, 1.0 / b.value);
  }
  return std::nullopt;
}

}  // namespace

ExplicitResult eliminate_explicit(ExprPool& pool, const std::vector<ExprId>& residuals,
                                  const std::vector<bool>& active,
                                  const std::vector<bool>& differentiated,
                                  const std::vector<bool>& keep) {
  const std::size_t nv = active.size(), ne = residuals.size();
  ExplicitResult res;
  res.eliminated.assign(nv, false);
  res.removed.assign(ne, false);
  res.defined_by.assign(nv, -1);

  LeafCollector leaves(pool);
  std::vector<std::vector<std::uint32_t>> unknowns(ne);  // distinct unknowns per equation
  std::vector<std::size_t> uses(nv, 0);                   // equations using Var(v)
  std::vector<bool> has_der(ne, false);
  for (std::size_t i = 0; i < ne; ++i) {
    std::vector<ExprId> ls;
    leaves.collect(residuals[i], [](Op op) { return op == Op::Var || op == Op::Der; }, ls);
    for (ExprId l : ls) {
      unknowns[i].push_back(pool.node(l).a);
      has_der[i] = has_der[i] || pool.node(l).op == Op::Der;
    }
    std::sort(unknowns[i].begin(), unknowns[i].end());
    unknowns[i].erase(std::unique(unknowns[i].begin(), unknowns[i].end()), unknowns[i].end());
    for (std::uint32_t v : unknowns[i]) ++uses[v];
  }

  std::vector<std::size_t> order(ne);
  std::iota(order.begin(), order.end(), 0);
  // Equations with derivatives last: an unknown then gets its algebraic definition
  // (F = -k x - c v) rather than one through a derivative (F = m der(v)), so outputs
  // of it are exact functions of the states instead of interpolated derivatives.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (has_der[a] != has_der[b]) return !has_der[a];
    return unknowns[a].size() < unknowns[b].size();
  });

  std::vector<std::optional<ExprId>> definition(nv);   // unresolved: over any unknowns
  std::vector<std::vector<std::uint32_t>> depends(nv); // unknowns of the definition
  std::vector<std::uint32_t> defined_order;
  std::vector<std::uint32_t> mark(nv, 0);
  std::uint32_t stamp = 0;
  // Does defining x in terms of `deps` close a cycle through earlier definitions?
  auto reaches = [&](const std::vector<std::uint32_t>& deps, std::uint32_t x) {
    ++stamp;
    std::vector<std::uint32_t> stack(deps.begin(), deps.end());
    while (!stack.empty()) {
      const std::uint32_t u = stack.back();
      stack.pop_back();
      if (u == x) return true;
      if (mark[u] == stamp || !definition[u]) continue;
      mark[u] = stamp;
      stack.insert(stack.end(), depends[u].begin(), depends[u].end());
    }
    return false;
  };

  for (std::size_t i : order) {
    std::vector<Term> terms;
    flatten(pool, residuals[i], 1.0, terms);
    // Candidates: a linear term c x of an algebraic unknown that no other term contains.
    std::optional<std::size_t> best;
    std::uint32_t best_x = 0;
    double best_c = 0.0;
    for (std::size_t k = 0; k < terms.size(); ++k) {
      const auto lt = linear_term(pool, terms[k].node);
      if (!lt) continue;
      const std::uint32_t x = lt->first;
      if (!active[x] || differentiated[x] || keep[x] || definition[x]) continue;
      bool elsewhere = false;
      for (std::size_t j = 0; j < terms.size() && !elsewhere; ++j) {
        if (j == k) continue;
        std::vector<ExprId> ls;
        leaves.collect(terms[j].node, [](Op op) { return op == Op::Var || op == Op::Der; }, ls);
        for (ExprId l : ls) elsewhere = elsewhere || pool.node(l).a == x;
      }
      if (elsewhere) continue;
      if ((uses[x] - 1) * (unknowns[i].size() - 1) > kMaxFill) continue;
      if (!best || uses[x] < uses[best_x]) {
        best = k;
        best_x = x;
        best_c = terms[k].sign * lt->second;
      }
    }
    if (!best) continue;
    std::vector<std::uint32_t> deps;
    for (std::uint32_t u : unknowns[i])
      if (u != best_x) deps.push_back(u);
    if (reaches(deps, best_x)) continue;
    // 0 = c x + rest  ->  x = rest / (-c)
    ExprId rest = pool.zero();
    for (std::size_t k = 0; k < terms.size(); ++k) {
      if (k == *best) continue;
      rest = terms[k].sign > 0 ? pool.add(rest, terms[k].node) : pool.sub(rest, terms[k].node);
    }
    definition[best_x] = best_c == -1.0 ? rest
                         : best_c == 1.0 ? pool.neg(rest)
                                         : pool.div(rest, pool.constant(-best_c));
    depends[best_x] = std::move(deps);
    defined_order.push_back(best_x);
    res.removed[i] = true;
    res.eliminated[best_x] = true;
    res.defined_by[best_x] = static_cast<std::int64_t>(i);
    ++res.count;
  }

  // Resolve the definitions dependencies first (a topological order of the DAG of
  // definitions), so one memoised substitution serves them all and the equations.
  std::vector<ExprId> resolved(nv);
  std::vector<bool> done(nv, false);
  for (std::uint32_t v = 0; v < nv; ++v) resolved[v] = pool.var(v);
  Substitution subst(pool, [&](ExprId leaf) {
    const Node& n = pool.node(leaf);
    if (n.op == Op::Var && res.eliminated[n.a]) return resolved[n.a];
    return leaf;
  });
  std::vector<std::uint32_t> topo;
  {
    std::vector<std::uint8_t> state(nv, 0);  // 0 new, 1 on stack, 2 done
    for (std::uint32_t root : defined_order) {
      std::vector<std::pair<std::uint32_t, std::size_t>> stack{{root, 0}};
      while (!stack.empty()) {
        auto& [v, next] = stack.back();
        if (state[v] == 2) {
          stack.pop_back();
          continue;
        }
        state[v] = 1;
        if (next < depends[v].size()) {
          const std::uint32_t u = depends[v][next++];
          if (definition[u] && state[u] == 0) stack.push_back({u, 0});
          continue;
        }
        state[v] = 2;
        topo.push_back(v);
        stack.pop_back();
      }
    }
  }
  for (std::uint32_t v : topo) resolved[v] = subst.apply(*definition[v]);
  res.value = resolved;
  res.residuals.resize(ne);
  for (std::size_t i = 0; i < ne; ++i) res.residuals[i] = res.removed[i] ? pool.zero() : subst.apply(residuals[i]);
  return res;
}

}  // namespace bondsim::dae

#include "bondsim/dae/compiled.h"

#include <algorithm>
#include <unordered_map>

#include "bondsim/dae/derivative.h"
#include "bondsim/dae/substitute.h"

namespace bondsim::dae {

namespace {

// Collects root expressions and hands out their position, deduplicating.
struct RootList {
  std::vector<ExprId> roots;
  std::unordered_map<ExprId, std::uint32_t> position;
  std::uint32_t add(ExprId e) {
    auto [it, fresh] = position.try_emplace(e, static_cast<std::uint32_t>(roots.size()));
    if (fresh) roots.push_back(e);
    return it->second;
  }
};

}  // namespace

CompiledDae::CompiledDae(IndexOneDae dae) : dae_(std::move(dae)) {
  ExprPool& pool = dae_.pool;
  const std::size_t n = dae_.unknowns.size();
  LeafCollector leaves(pool);

  // Event relations: every relation anywhere under a residual.
  for (const DaeEquation& eq : dae_.equations) {
    std::vector<ExprId> nodes;
    leaves.nodes(eq.residual, nodes);
    for (ExprId e : nodes) {
      const Op op = pool.node(e).op;
      if (!is_relation(op) || modes_.count(e)) continue;
      modes_.emplace(e, static_cast<std::uint32_t>(relations_.size()));
      relations_.push_back({e, op, eq.relation_where.file.empty() ? eq.where : eq.relation_where});
    }
  }

  // ... and every relation of a when's condition (an event whose root the solver finds).
  for (const When& w : dae_.whens) {
    std::vector<ExprId> nodes;
    leaves.nodes(w.condition, nodes);
    for (ExprId e : nodes) {
      const Op op = pool.node(e).op;
      if (!is_relation(op) || modes_.count(e)) continue;
      modes_.emplace(e, static_cast<std::uint32_t>(relations_.size()));
      relations_.push_back({e, op, w.where});
    }
  }

  std::vector<ExprId> residuals;
  for (const DaeEquation& eq : dae_.equations) residuals.push_back(eq.residual);
  residual_ = Tape(pool, residuals, modes_);

  // The iteration matrix, from symbolic partials.
  PartialDerivatives partials(pool);
  RootList jac_roots;
  struct Raw {
    std::uint32_t row, col;
    std::int64_t dy = -1, dyp = -1;  // positions in jac_roots
  };
  std::vector<Raw> raw;
  for (std::uint32_t i = 0; i < dae_.equations.size(); ++i) {
    const ExprId r = dae_.equations[i].residual;
    std::vector<ExprId> ls;
    leaves.collect(r, [](Op op) { return op == Op::Var || op == Op::Der; }, ls);
    std::unordered_map<std::uint32_t, std::size_t> by_col;
    for (ExprId l : ls) {
      const Node leaf = pool.node(l);
      const ExprId d = partials.partial(r, l);
      if (pool.is_const(d, 0.0)) continue;
      auto [it, fresh] = by_col.try_emplace(leaf.a, raw.size());
      if (fresh) raw.push_back({i, leaf.a});
      Raw& entry = raw[it->second];
      (leaf.op == Op::Var ? entry.dy : entry.dyp) = jac_roots.add(d);
    }
  }
  std::sort(raw.begin(), raw.end(),
            [](const Raw& a, const Raw& b) { return a.col != b.col ? a.col < b.col : a.row < b.row; });
  jacobian_ = Tape(pool, jac_roots.roots, modes_);
  const auto& slots = jacobian_.root_slots();
  col_start_.assign(n + 1, 0);
  for (const Raw& r : raw) {
    JacobianEntry e;
    e.row = r.row;
    e.col = r.col;
    if (r.dy >= 0) e.dy = slots[static_cast<std::size_t>(r.dy)];
    if (r.dyp >= 0) e.dyp = slots[static_cast<std::size_t>(r.dyp)];
    entries_.push_back(e);
    ++col_start_[r.col + 1];
  }
  for (std::size_t c = 0; c < n; ++c) col_start_[c + 1] += col_start_[c];

  // Root functions (positive where the relation holds) and truth values.
  std::vector<ExprId> g, truth;
  for (const EventRelation& rel : relations_) {
    const Node nd = pool.node(rel.node);
    const bool less = rel.op == Op::Lt || rel.op == Op::Le;
    g.push_back(less ? pool.sub(nd.b, nd.a) : pool.sub(nd.a, nd.b));
    truth.push_back(rel.node);
  }
  roots_ = Tape(pool, g, modes_);
  truth_ = Tape(pool, truth);

  std::vector<ExprId> outs, sends;
  for (const Output& o : dae_.outputs) outs.push_back(o.value);
  outputs_ = Tape(pool, outs, modes_);
  if (dae_.ipc)
    for (const auto& s : dae_.ipc->sends) sends.push_back(s.value);
  sends_ = Tape(pool, sends, modes_);
  std::vector<ExprId> held;
  for (const Hold& h : dae_.holds) held.push_back(h.value);
  holds_ = Tape(pool, held, modes_);
  std::vector<ExprId> conditions, actions;
  for (const When& w : dae_.whens) {
    conditions.push_back(w.condition);
    for (const WhenAction& a : w.actions) actions.push_back(a.value);
  }
  when_conditions_ = Tape(pool, conditions, modes_);
  when_actions_ = Tape(pool, actions, modes_);
  std::vector<ExprId> initial;
  for (const Equation& e : dae_.initial_equations) initial.push_back(e.residual);
  initial_equations_ = Tape(pool, initial, modes_);

  // Constraints and their Jacobian with respect to the differential unknowns.
  std::vector<std::int64_t> state_index(n, -1);
  for (std::uint32_t s = 0; s < n; ++s)
    if (dae_.unknowns[s].differential) {
      state_index[s] = static_cast<std::int64_t>(states_.size());
      states_.push_back(s);
    }
  std::vector<ExprId> cons;
  RootList cjac;
  struct RawC {
    std::uint32_t row, col, pos;
  };
  std::vector<RawC> craw;
  for (std::uint32_t i = 0; i < dae_.constraints.size(); ++i) {
    const ExprId r = dae_.constraints[i].residual;
    cons.push_back(r);
    std::vector<ExprId> ls;
    leaves.collect(r, [](Op op) { return op == Op::Var; }, ls);
    for (ExprId l : ls) {
      const std::uint32_t s = pool.node(l).a;
      if (state_index[s] < 0) continue;  // cannot happen: see analysis.h
      const ExprId d = partials.partial(r, l);
      if (pool.is_const(d, 0.0)) continue;
      craw.push_back({i, static_cast<std::uint32_t>(state_index[s]), cjac.add(d)});
    }
  }
  constraints_ = Tape(pool, cons, modes_);
  constraint_jacobian_ = Tape(pool, cjac.roots, modes_);
  for (const RawC& c : craw)
    constraint_entries_.push_back({c.row, c.col, constraint_jacobian_.root_slots()[c.pos]});
}

}  // namespace bondsim::dae

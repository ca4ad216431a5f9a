// Stage 4 of the analysis: the first-order form IDA integrates.  Every derivative order
// below the highest of an unknown becomes a slot of its own, linked by derivative-chain
// equations; of an equation differentiated k times the k-th derivative is integrated and
// the lower forms are kept as constraints, as are the model's invariants; outputs and
// IPC sends are rewritten over slots.
#include <algorithm>
#include <stdexcept>

#include "bondsim/dae/analysis_stages.h"

namespace bondsim::dae::analysis {

namespace {

std::string derivative_name(const std::string& name, std::uint32_t order) {
  std::string s = name;
  for (std::uint32_t k = 0; k < order; ++k) s = "der(" + s + ")";
  return s;
}

std::string differentiated_origin(const std::string& origin, std::uint32_t order) {
  if (order == 0) return origin;
  if (order == 1) return origin + ", differentiated";
  return origin + ", differentiated " + std::to_string(order) + " times";
}

}  // namespace

ExprId Slots::of_extended(ExprPool& pool, const IndexReduction& red, std::uint32_t e) const {
  const ExtUnknown& u = red.unknowns[e];
  const std::uint32_t m = max_order[u.base];
  if (u.order < m) return pool.var(slot_of[u.base][u.order]);
  if (m == 0) return pool.var(slot_of[u.base][0]);
  return pool.der(slot_of[u.base][m - 1]);
}

Slots assign_slots(const ReductionProblem& problem, const IndexReduction& red, IndexOneDae& out) {
  const std::vector<Variable>& cols = problem.cols;
  Slots s;
  s.max_order.assign(cols.size(), 0);
  for (const ExtUnknown& u : red.unknowns) s.max_order[u.base] = std::max(s.max_order[u.base], u.order);
  s.slot_of.resize(cols.size());
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const Variable& v = cols[c];
    DaeUnknown u;
    u.name = v.name;
    u.unit = v.unit;
    u.model_var = problem.col_model[c] >= 0 ? static_cast<std::uint32_t>(problem.col_model[c])
                                            : DaeUnknown::kNoModelVar;
    u.differential = s.max_order[c] > 0;
    u.start = v.start;
    u.start_fixed = v.start_fixed;
    u.where = v.where;
    u.start_where = v.start_where;
    s.slot_of[c].push_back(static_cast<std::uint32_t>(out.unknowns.size()));
    out.unknowns.push_back(u);
  }
  for (std::size_t c = 0; c < cols.size(); ++c)
    for (std::uint32_t k = 1; k < s.max_order[c]; ++k) {
      DaeUnknown u = out.unknowns[s.slot_of[c][0]];
      u.name = derivative_name(u.name, k);
      u.order = k;
      u.differential = true;
      u.start = 0.0;
      u.start_fixed = false;
      s.slot_of[c].push_back(static_cast<std::uint32_t>(out.unknowns.size()));
      out.unknowns.push_back(u);
    }
  return s;
}

void emit_equations(const ReductionProblem& problem, const IndexReduction& red, const Slots& slots,
                    IndexOneDae& out) {
  ExprPool& pool = out.pool;
  Substitution ext_to_slots(pool, [&](ExprId leaf) {
    const Node& n = pool.node(leaf);
    if (n.op == Op::Var) return slots.of_extended(pool, red, n.a);
    if (n.op == Op::Der) throw std::logic_error("analyse: Der leaf in extended numbering");
    return leaf;
  });
  for (std::size_t r = 0; r < problem.rows.size(); ++r) {
    const ReductionRow& src = problem.rows[r];
    std::size_t e = r;
    for (;;) {
      const ExtEquation& x = red.equations[e];
      DaeEquation d;
      d.residual = ext_to_slots.apply(x.residual);
      d.origin = differentiated_origin(src.origin, x.order);
      d.where = src.where;
      d.model_equation = src.model_equation;
      d.relation_where = src.relation_where;
      d.order = x.order;
      out.stats.max_differentiations = std::max<std::size_t>(out.stats.max_differentiations, x.order);
      if (x.derivative < 0) {
        out.equations.push_back(d);
        break;
      }
      out.constraints.push_back(d);
      e = static_cast<std::size_t>(x.derivative);
    }
  }
  for (std::size_t c = 0; c < problem.cols.size(); ++c)
    for (std::uint32_t k = 1; k < slots.max_order[c]; ++k) {
      const std::vector<std::uint32_t>& slot = slots.slot_of[c];
      DaeEquation d;
      d.residual = pool.sub(pool.der(slot[k - 1]), pool.var(slot[k]));
      d.origin = "derivative chain of " + out.unknowns[slot[0]].name;
      d.where = out.unknowns[slot[0]].where;
      out.equations.push_back(d);
      ++out.stats.chain_equations;
    }
}

void map_outputs(const System& sys, const ExplicitStage& ex, const IndexReduction& red, const Slots& slots,
                 EliminatedLeaves& leaves_of, IndexOneDae& out) {
  ExprPool& pool = out.pool;
  const std::vector<std::int64_t>& column = ex.columns.of_var;
  Substitution model_to_slots(pool, [&](ExprId leaf) -> ExprId {
    const Node n = pool.node(leaf);
    if (n.op == Op::Var) return slots.of_extended(pool, red, static_cast<std::uint32_t>(column[n.a]));
    if (n.op == Op::Der) {
      if (n.a == AliasResult::kNoDerivative) return leaf;
      const auto c = static_cast<std::size_t>(column[n.a]);
      const std::int64_t d = red.unknowns[c].derivative;
      if (d < 0) return pool.der(AliasResult::kNoDerivative);  // reported by to_slots
      return slots.of_extended(pool, red, static_cast<std::uint32_t>(d));
    }
    return leaf;
  });
  const ExprId no_derivative = pool.der(AliasResult::kNoDerivative);
  LeafCollector leaves(pool);
  auto to_slots = [&](ExprId e, const SourceLoc& where, const std::string& what) {
    const ExprId r = model_to_slots.apply(leaves_of.apply(e));
    std::vector<ExprId> ls;
    leaves.collect(r, [](Op op) { return op == Op::Der; }, ls);
    if (std::find(ls.begin(), ls.end(), no_derivative) != ls.end())
      throw SourceError(where, what + " uses der() of an unknown that is not a state, expected "
                                     "der() only of unknowns the equations differentiate");
    return r;
  };
  for (const Output& o : sys.outputs)
    out.outputs.push_back({o.column, to_slots(o.value, o.where, "output " + o.column), o.where});
  if (sys.ipc) {
    out.ipc = *sys.ipc;
    for (auto& s : out.ipc->sends) s.value = to_slots(s.value, sys.ipc->where, "IPC signal " + s.name);
  }
  for (const Hold& h : sys.holds)
    out.holds.push_back({h.input, to_slots(h.value, h.where, "held value " + sys.inputs[h.input].name), h.where});
  for (const When& w : sys.whens) {
    When m;
    m.where = w.where;
    m.condition = to_slots(w.condition, w.where, "the condition of 'when'");
    for (const WhenAction& a : w.actions) {
      WhenAction b = a;
      b.value = to_slots(a.value, a.where, "the new value of an action");
      if (a.reinit) {
        // An alias (x = -y) leaves the negated survivor: reinit that one with -value.
        ExprId target = to_slots(a.target, a.where, "reinit");
        if (pool.node(target).op == Op::Neg) {
          target = pool.node(target).a;
          b.value = pool.neg(b.value);
        }
        const Node tn = pool.node(target);
        if (tn.op != Op::Var || !out.unknowns[tn.a].differential)
          throw SourceError(a.where, "found reinit of " + model_text(sys, pool, a.target) +
                                         ", which is not a state of the system (the equations determine it from "
                                         "the others), expected reinit of an unknown whose der() is integrated");
        b.target = target;
      }
      m.actions.push_back(b);
    }
    out.whens.push_back(std::move(m));
  }
  for (const Equation& e : sys.initial_equations)
    out.initial_equations.push_back({to_slots(e.residual, e.where, "an initial equation"), e.origin, e.where});
  out.steady_start = sys.steady_start;
  // Invariants join the constraints: the projection moves the states onto them, so each
  // must be a relation among states (an algebraic unknown left in it would be held where
  // it is while the states move, and its equation would then no longer hold).
  for (const Equation& e : sys.invariants) {
    DaeEquation d;
    d.residual = to_slots(e.residual, e.where, "an invariant");
    d.origin = e.origin;
    d.where = e.where;
    std::vector<ExprId> ls;
    leaves.collect(d.residual, [](Op op) { return op == Op::Var; }, ls);
    for (ExprId l : ls)
      if (!out.unknowns[pool.node(l).a].differential)
        throw SourceError(e.where, "found " + out.unknowns[pool.node(l).a].name +
                                       " in an invariant, which the equations determine from the states, "
                                       "expected an invariant among states only (unknowns whose der() is integrated)");
    out.constraints.push_back(d);
  }
  for (const System::HeldState& h : sys.held_states) {
    ExprId e = to_slots(pool.var(h.var), h.where, "a given state");
    if (pool.node(e).op == Op::Neg) e = pool.node(e).a;  // an alias x = -y holds y
    const Node n = pool.node(e);
    if (n.op != Op::Var || !out.unknowns[n.a].differential)
      throw SourceError(h.where, "found " + sys.vars[h.var].name + " after 'given', which is not a state of the "
                                     "system, expected a state (an unknown whose der() is integrated)");
    out.unknowns[n.a].held = true;
  }
}

}  // namespace bondsim::dae::analysis

// Stage 2b of the analysis: algebraic unknowns that one equation defines explicitly are
// substituted by their definition; then the rows and columns index reduction sees,
// with an unknown w = der(v) for each derivative the outputs ask for and the equations
// do not provide.
#include <algorithm>
#include <stdexcept>

#include "bondsim/dae/analysis_stages.h"

namespace bondsim::dae::analysis {

namespace {

bool is_der(Op op) { return op == Op::Der; }

// Unknowns whose derivative an output or IPC send reads stay: der() of a substituted
// unknown would have no meaning in the system.
std::vector<bool> derivatives_read(const System& sys, const ExprPool& pool, const AliasResult& alias) {
  std::vector<bool> keep(sys.vars.size(), false);
  LeafCollector leaves(pool);
  std::vector<ExprId> values;
  for (const Output& o : sys.outputs) values.push_back(o.value);
  if (sys.ipc)
    for (const auto& s : sys.ipc->sends) values.push_back(s.value);
  for (const Hold& h : sys.holds) values.push_back(h.value);
  for (ExprId v : values) {
    std::vector<ExprId> ls;
    leaves.collect(v, is_der, ls);
    for (ExprId l : ls) {
      const ExprId d = alias.der_value[pool.node(l).a];
      std::vector<ExprId> roots;
      leaves.collect(d, is_der, roots);
      for (ExprId r : roots)
        if (pool.node(r).a != AliasResult::kNoDerivative) keep[pool.node(r).a] = true;
    }
  }
  return keep;
}

// The model equation (or substituted definition) that wrote a row's relations: the row
// itself if its own text has one, else the first definition substituted into it
// (transitively) that has one.
SourceLoc relation_source(const System& sys, const ExprPool& pool, const AliasResult& alias,
                          const ExplicitResult& ex, LeafCollector& leaves, std::size_t kept_row) {
  auto has_relation = [&](ExprId e) {
    std::vector<ExprId> nodes;
    leaves.nodes(e, nodes);
    return std::any_of(nodes.begin(), nodes.end(), [&](ExprId x) { return is_relation(pool.node(x).op); });
  };
  std::vector<std::size_t> todo{kept_row};
  std::vector<bool> seen(alias.kept.size(), false);
  while (!todo.empty()) {
    const std::size_t r = todo.front();
    todo.erase(todo.begin());
    if (seen[r]) continue;
    seen[r] = true;
    if (has_relation(alias.residuals[r])) return sys.eqs[alias.kept[r]].where;
    std::vector<ExprId> ls;
    leaves.collect(alias.residuals[r], [](Op op) { return op == Op::Var; }, ls);
    for (ExprId l : ls) {
      const std::int64_t d = ex.defined_by[pool.node(l).a];
      if (d >= 0 && static_cast<std::size_t>(d) != r) todo.push_back(static_cast<std::size_t>(d));
    }
  }
  return {};
}

}  // namespace

ExplicitStage eliminate_explicit_unknowns(const System& sys, ExprPool& pool, const AliasResult& alias,
                                          const Columns& columns, const std::vector<bool>& differentiated,
                                          IndexOneDae& out) {
  std::vector<bool> is_active(sys.vars.size(), false), der_model(sys.vars.size(), false);
  for (std::size_t c = 0; c < columns.vars.size(); ++c) {
    is_active[columns.vars[c]] = true;
    der_model[columns.vars[c]] = differentiated[c];
  }
  const std::vector<bool> keep = derivatives_read(sys, pool, alias);
  ExplicitStage st;
  st.result = eliminate_explicit(pool, alias.residuals, is_active, der_model, keep);
  const ExplicitResult& ex = st.result;
  out.stats.explicit_eliminated = ex.count;
  for (std::uint32_t v = 0; v < sys.vars.size(); ++v)
    if (ex.eliminated[v]) out.aliases.push_back(sys.vars[v].name + " = " + model_text(sys, pool, ex.value[v]));
  for (std::size_t r = 0; r < alias.kept.size(); ++r)
    if (!ex.removed[r]) st.residuals.push_back(ex.residuals[r]);
  st.columns.of_var.assign(sys.vars.size(), -1);
  for (std::uint32_t v = 0; v < sys.vars.size(); ++v)
    if (is_active[v] && !ex.eliminated[v]) {
      st.columns.of_var[v] = static_cast<std::int64_t>(st.columns.vars.size());
      st.columns.vars.push_back(v);
    }
  st.differentiated.assign(st.columns.vars.size(), false);
  LeafCollector leaves(pool);
  for (ExprId r : st.residuals) {
    std::vector<ExprId> ls;
    leaves.collect(r, is_der, ls);
    for (ExprId l : ls) {
      const std::int64_t c = st.columns.of_var[pool.node(l).a];
      if (c < 0) throw std::logic_error("analyse: eliminated unknown still differentiated");
      st.differentiated[static_cast<std::size_t>(c)] = true;
    }
  }
  return st;
}

EliminatedLeaves::EliminatedLeaves(ExprPool& pool, const AliasResult& alias, const ExplicitResult& ex)
    : through_aliases_(pool,
                       [&pool, &alias](ExprId leaf) {
                         const Node& n = pool.node(leaf);
                         if (n.op == Op::Var) return alias.value[n.a];
                         if (n.op == Op::Der) return alias.der_value[n.a];
                         return leaf;
                       }),
      through_explicit_(pool, [&pool, &ex](ExprId leaf) {
        const Node& n = pool.node(leaf);
        if (n.a == AliasResult::kNoDerivative) return leaf;
        if (n.op == Op::Var) return ex.value[n.a];
        if (n.op == Op::Der && ex.eliminated[n.a]) return pool.der(AliasResult::kNoDerivative);
        return leaf;
      }) {}

ReductionProblem reduction_problem(const System& sys, ExprPool& pool, const AliasResult& alias,
                                   const ExplicitStage& ex, EliminatedLeaves& leaves_of) {
  ReductionProblem p;
  LeafCollector leaves(pool);
  for (std::size_t r = 0; r < alias.kept.size(); ++r)
    if (!ex.result.removed[r])
      p.rows.push_back({sys.eqs[alias.kept[r]].origin, sys.eqs[alias.kept[r]].where,
                        static_cast<std::int64_t>(alias.kept[r]),
                        relation_source(sys, pool, alias, ex.result, leaves, r)});
  for (std::uint32_t v : ex.columns.vars) {
    p.cols.push_back(alias.vars[v]);
    p.col_model.push_back(v);
  }
  p.differentiated = ex.differentiated;
  auto request_derivatives = [&](ExprId value, const SourceLoc& where) {
    std::vector<ExprId> ls;
    leaves.collect(leaves_of.apply(value), is_der, ls);
    for (ExprId l : ls) {
      const std::uint32_t v = pool.node(l).a;
      if (v == AliasResult::kNoDerivative || ex.columns.of_var[v] < 0) continue;
      const auto c = static_cast<std::size_t>(ex.columns.of_var[v]);
      if (p.differentiated[c]) continue;
      p.differentiated[c] = true;
      Variable w;
      w.name = "der(" + p.cols[c].name + ")";
      w.where = where;
      p.requested.push_back({c, p.cols.size()});
      p.cols.push_back(w);
      p.col_model.push_back(-1);
      p.rows.push_back({"derivative of " + p.cols[c].name + " for the outputs", where, -1, {}});
    }
  };
  for (const Output& o : sys.outputs) request_derivatives(o.value, o.where);
  if (sys.ipc)
    for (const auto& s : sys.ipc->sends) request_derivatives(s.value, sys.ipc->where);
  for (const Hold& h : sys.holds) request_derivatives(h.value, h.where);
  p.differentiated.resize(p.cols.size(), false);
  return p;
}

}  // namespace bondsim::dae::analysis

#include "bondsim/dae/analysis.h"

#include <algorithm>
#include <stdexcept>

#include "bondsim/dae/alias.h"
#include "diagnostics/source_error.h"
#include "bondsim/dae/explicit.h"
#include "bondsim/dae/matching.h"
#include "bondsim/dae/pantelides.h"
#include "bondsim/dae/structure.h"
#include "bondsim/dae/substitute.h"

namespace bondsim::dae {

std::string IndexOneDae::leaf_name(Op op, std::uint32_t index) const {
  switch (op) {
    case Op::Var: return index < unknowns.size() ? unknowns[index].name : "?";
    case Op::Der: return "der(" + (index < unknowns.size() ? unknowns[index].name : "?") + ")";
    case Op::Input: return index < inputs.size() ? inputs[index].name : "?";
    default: return "?";
  }
}

std::string IndexOneDae::text(ExprId e) const {
  return pool.to_string(e, [this](Op op, std::uint32_t i) { return leaf_name(op, i); });
}

namespace {

constexpr std::size_t kMaxText = 240;

std::string shorten(std::string s) {
  if (s.size() > kMaxText) s = s.substr(0, kMaxText) + " ...";
  return s;
}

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

IndexOneDae analyse(const System& sys) {
  IndexOneDae out;
  out.name = sys.name;
  out.pool = sys.pool;
  out.inputs = sys.inputs;
  out.defaults = sys.defaults;
  out.parameters = sys.parameters;
  ExprPool& pool = out.pool;
  out.stats.model_unknowns = sys.vars.size();
  out.stats.model_equations = sys.eqs.size();

  // 1. Aliases.
  AliasResult alias = eliminate_aliases(sys, pool);
  out.warnings = alias.warnings;
  out.stats.aliases = alias.eliminated_count();
  auto model_leaf_name = [&](Op op, std::uint32_t i) -> std::string {
    if (op == Op::Var) return sys.vars[i].name;
    if (op == Op::Der) return "der(" + sys.vars[i].name + ")";
    if (op == Op::Input) return i < sys.inputs.size() ? sys.inputs[i].name : "?";
    return "?";
  };
  for (std::uint32_t v = 0; v < sys.vars.size(); ++v)
    if (alias.eliminated[v])
      out.aliases.push_back(sys.vars[v].name + " = " +
                            shorten(pool.to_string(alias.value[v], model_leaf_name)));

  // Surviving unknowns, numbered compactly: they are the order-0 extended unknowns.
  std::vector<std::int64_t> ext0(sys.vars.size(), -1);
  std::vector<std::uint32_t> active;
  for (std::uint32_t v = 0; v < sys.vars.size(); ++v)
    if (!alias.eliminated[v]) {
      ext0[v] = static_cast<std::int64_t>(active.size());
      active.push_back(v);
    }

  // 2. Structure: equations x unknowns, der(x) counted as x.
  Bipartite g;
  g.rows = alias.kept.size();
  g.cols = active.size();
  g.row_cols.resize(g.rows);
  std::vector<EquationInfo> eq_info(g.rows);
  std::vector<UnknownInfo> var_info(g.cols);
  for (std::size_t c = 0; c < active.size(); ++c)
    var_info[c] = {sys.vars[active[c]].name, sys.vars[active[c]].where};
  LeafCollector leaves(pool);
  std::vector<bool> differentiated(active.size(), false);
  for (std::size_t r = 0; r < g.rows; ++r) {
    const Equation& e = sys.eqs[alias.kept[r]];
    eq_info[r] = {e.origin, e.where,
                  "0 = " + shorten(pool.to_string(alias.residuals[r], model_leaf_name)), {}};
    {
      std::vector<ExprId> original;
      leaves.collect(e.residual, [](Op op) { return op == Op::Var || op == Op::Der; }, original);
      std::vector<std::size_t> used;
      for (ExprId l : original)
        for (std::size_t a : alias.eliminated_by[pool.node(l).a])
          if (std::find(used.begin(), used.end(), a) == used.end()) used.push_back(a);
      std::sort(used.begin(), used.end());
      for (std::size_t a : used)
        eq_info[r].through.push_back(
            {sys.eqs[a].origin, sys.eqs[a].where,
             "0 = " + shorten(pool.to_string(sys.eqs[a].residual, model_leaf_name)), {}});
    }
    std::vector<ExprId> ls;
    leaves.collect(alias.residuals[r], [](Op op) { return op == Op::Var || op == Op::Der; }, ls);
    for (ExprId l : ls) {
      const Node& n = pool.node(l);
      if (ext0[n.a] < 0) throw std::logic_error("analyse: eliminated unknown still referenced");
      const auto c = static_cast<std::uint32_t>(ext0[n.a]);
      if (n.op == Op::Der) differentiated[c] = true;
      if (g.row_cols[r].empty() || g.row_cols[r].back() != c) g.row_cols[r].push_back(c);
    }
    std::sort(g.row_cols[r].begin(), g.row_cols[r].end());
    g.row_cols[r].erase(std::unique(g.row_cols[r].begin(), g.row_cols[r].end()),
                        g.row_cols[r].end());
  }
  check_structure(g, eq_info, var_info);

  // 2b. Explicit algebraic unknowns (after the check, so its messages speak of the
  // equations as the model wrote them).
  std::vector<bool> is_active(sys.vars.size(), false), der_model(sys.vars.size(), false);
  for (std::size_t c = 0; c < active.size(); ++c) {
    is_active[active[c]] = true;
    der_model[active[c]] = differentiated[c];
  }
  // Unknowns whose derivative an output or IPC send reads stay: der() of a substituted
  // unknown would have no meaning in the system.
  std::vector<bool> keep(sys.vars.size(), false);
  {
    std::vector<ExprId> values;
    for (const Output& o : sys.outputs) values.push_back(o.value);
    if (sys.ipc)
      for (const auto& s : sys.ipc->sends) values.push_back(s.value);
    for (ExprId v : values) {
      std::vector<ExprId> ls;
      leaves.collect(v, [](Op op) { return op == Op::Der; }, ls);
      for (ExprId l : ls) {
        const ExprId d = alias.der_value[pool.node(l).a];
        std::vector<ExprId> roots;
        leaves.collect(d, [](Op op) { return op == Op::Der; }, roots);
        for (ExprId r : roots)
          if (pool.node(r).a != AliasResult::kNoDerivative) keep[pool.node(r).a] = true;
      }
    }
  }
  const ExplicitResult ex = eliminate_explicit(pool, alias.residuals, is_active, der_model, keep);
  out.stats.explicit_eliminated = ex.count;
  for (std::uint32_t v = 0; v < sys.vars.size(); ++v)
    if (ex.eliminated[v])
      out.aliases.push_back(sys.vars[v].name + " = " +
                            shorten(pool.to_string(ex.value[v], model_leaf_name)));
  std::vector<std::size_t> eq_source;  // index into sys.eqs
  std::vector<ExprId> eq_residual;
  for (std::size_t r = 0; r < alias.kept.size(); ++r)
    if (!ex.removed[r]) {
      eq_source.push_back(alias.kept[r]);
      eq_residual.push_back(ex.residuals[r]);
    }
  active.clear();
  std::fill(ext0.begin(), ext0.end(), -1);
  for (std::uint32_t v = 0; v < sys.vars.size(); ++v)
    if (is_active[v] && !ex.eliminated[v]) {
      ext0[v] = static_cast<std::int64_t>(active.size());
      active.push_back(v);
    }
  differentiated.assign(active.size(), false);
  for (ExprId r : eq_residual) {
    std::vector<ExprId> ls;
    leaves.collect(r, [](Op op) { return op == Op::Der; }, ls);
    for (ExprId l : ls) {
      const std::int64_t c = ext0[pool.node(l).a];
      if (c < 0) throw std::logic_error("analyse: eliminated unknown still differentiated");
      differentiated[static_cast<std::size_t>(c)] = true;
    }
  }

  Substitution through_aliases(pool, [&](ExprId leaf) {
    const Node& n = pool.node(leaf);
    if (n.op == Op::Var) return alias.value[n.a];
    if (n.op == Op::Der) return alias.der_value[n.a];
    return leaf;
  });
  // An explicit unknown's derivative is not an unknown of the system (it never was
  // differentiated): an output asking for it is reported below.
  Substitution through_explicit(pool, [&](ExprId leaf) {
    const Node& n = pool.node(leaf);
    if (n.a == AliasResult::kNoDerivative) return leaf;
    if (n.op == Op::Var) return ex.value[n.a];
    if (n.op == Op::Der && ex.eliminated[n.a]) return pool.der(AliasResult::kNoDerivative);
    return leaf;
  });

  // Derivatives that outputs or IPC sends ask for, of unknowns the equations do not
  // differentiate (an algebraic unknown, or one whose der() left with an explicit
  // definition): each gets an unknown w = der(v) of its own, so index reduction
  // differentiates whatever determines v and der(v) becomes available.
  struct Row {
    ExprId ext_residual = 0;
    std::string origin;
    SourceLoc where;
    std::int64_t model_equation = -1;
    SourceLoc relation_where;
  };
  // The model equation (or substituted definition) that wrote a row's relations: the
  // row itself if its own text has one, else the first definition substituted into it
  // (transitively) that has one.
  auto has_relation = [&](ExprId e) {
    std::vector<ExprId> nodes;
    leaves.nodes(e, nodes);
    return std::any_of(nodes.begin(), nodes.end(), [&](ExprId x) { return is_relation(pool.node(x).op); });
  };
  auto relation_source = [&](std::size_t kept_row) -> SourceLoc {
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
  };
  std::vector<Row> rows;
  for (std::size_t r = 0; r < alias.kept.size(); ++r)
    if (!ex.removed[r])
      rows.push_back({0, sys.eqs[alias.kept[r]].origin, sys.eqs[alias.kept[r]].where,
                      static_cast<std::int64_t>(alias.kept[r]), relation_source(r)});
  std::vector<Variable> cols;
  std::vector<std::int64_t> col_model;
  for (std::uint32_t v : active) {
    cols.push_back(alias.vars[v]);
    col_model.push_back(v);
  }
  std::vector<std::pair<std::size_t, std::size_t>> requested;  // (column of v, column of w)
  auto request_derivatives = [&](ExprId value, const SourceLoc& where) {
    std::vector<ExprId> ls;
    leaves.collect(through_explicit.apply(through_aliases.apply(value)),
                   [](Op op) { return op == Op::Der; }, ls);
    for (ExprId l : ls) {
      const std::uint32_t v = pool.node(l).a;
      if (v == AliasResult::kNoDerivative || ext0[v] < 0) continue;
      const auto c = static_cast<std::size_t>(ext0[v]);
      if (differentiated[c]) continue;
      differentiated[c] = true;
      Variable w;
      w.name = "der(" + cols[c].name + ")";
      w.where = where;
      requested.push_back({c, cols.size()});
      cols.push_back(w);
      col_model.push_back(-1);
      rows.push_back({0, "derivative of " + cols[c].name + " for the outputs", where, -1, {}});
    }
  };
  for (const Output& o : sys.outputs) request_derivatives(o.value, o.where);
  if (sys.ipc)
    for (const auto& s : sys.ipc->sends) request_derivatives(s.value, sys.ipc->where);
  differentiated.resize(cols.size(), false);

  // 3. Extended numbering and Pantelides.
  std::vector<ExtUnknown> ext;
  for (std::size_t c = 0; c < cols.size(); ++c)
    ext.push_back({static_cast<std::uint32_t>(c), 0, -1});
  for (std::size_t c = 0; c < cols.size(); ++c)
    if (differentiated[c]) {
      ext[c].derivative = static_cast<std::int64_t>(ext.size());
      ext.push_back({static_cast<std::uint32_t>(c), 1, -1});
    }
  Substitution to_ext(pool, [&](ExprId leaf) {
    const Node& n = pool.node(leaf);
    if (n.op == Op::Var) return pool.var(static_cast<std::uint32_t>(ext0[n.a]));
    if (n.op == Op::Der)
      return pool.var(static_cast<std::uint32_t>(ext[static_cast<std::size_t>(ext0[n.a])].derivative));
    return leaf;
  });
  std::vector<ExprId> ext_eqs;
  for (ExprId r : eq_residual) ext_eqs.push_back(to_ext.apply(r));
  for (const auto& [c, w] : requested)
    ext_eqs.push_back(pool.sub(pool.var(static_cast<std::uint32_t>(w)),
                               pool.var(static_cast<std::uint32_t>(ext[c].derivative))));
  IndexReduction red = pantelides(pool, std::move(ext_eqs), std::move(ext));
  out.stats.differentiated = red.differentiations;

  // 4. Slots: order 0 of every unknown first (model order), then derivative slots.
  std::vector<std::uint32_t> max_order(cols.size(), 0);
  for (const ExtUnknown& u : red.unknowns)
    max_order[u.base] = std::max(max_order[u.base], u.order);
  // slot_of[base][order] for order < max(max_order, 1)
  std::vector<std::vector<std::uint32_t>> slot_of(cols.size());
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const Variable& v = cols[c];
    DaeUnknown u;
    u.name = v.name;
    u.unit = v.unit;
    u.model_var = col_model[c] >= 0 ? static_cast<std::uint32_t>(col_model[c]) : DaeUnknown::kNoModelVar;
    u.differential = max_order[c] > 0;
    u.start = v.start;
    u.start_fixed = v.start_fixed;
    u.where = v.where;
    slot_of[c].push_back(static_cast<std::uint32_t>(out.unknowns.size()));
    out.unknowns.push_back(u);
  }
  for (std::size_t c = 0; c < cols.size(); ++c)
    for (std::uint32_t k = 1; k < max_order[c]; ++k) {
      DaeUnknown u = out.unknowns[slot_of[c][0]];
      u.name = derivative_name(u.name, k);
      u.order = k;
      u.differential = true;
      u.start = 0.0;
      u.start_fixed = false;
      slot_of[c].push_back(static_cast<std::uint32_t>(out.unknowns.size()));
      out.unknowns.push_back(u);
    }
  auto ext_to_slot = [&](std::uint32_t e) -> ExprId {
    const ExtUnknown& u = red.unknowns[e];
    const std::uint32_t m = max_order[u.base];
    if (u.order < m) return pool.var(slot_of[u.base][u.order]);
    if (m == 0) return pool.var(slot_of[u.base][0]);
    return pool.der(slot_of[u.base][m - 1]);
  };
  Substitution ext_to_slots(pool, [&](ExprId leaf) {
    const Node& n = pool.node(leaf);
    if (n.op == Op::Var) return ext_to_slot(n.a);
    if (n.op == Op::Der) throw std::logic_error("analyse: Der leaf in extended numbering");
    return leaf;
  });

  // Kept equations (the highest derivative of each) and constraints (the lower forms).
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Row& src = rows[r];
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
  for (std::size_t c = 0; c < cols.size(); ++c)
    for (std::uint32_t k = 1; k < max_order[c]; ++k) {
      DaeEquation d;
      d.residual = pool.sub(pool.der(slot_of[c][k - 1]), pool.var(slot_of[c][k]));
      d.origin = "derivative chain of " + out.unknowns[slot_of[c][0]].name;
      d.where = out.unknowns[slot_of[c][0]].where;
      out.equations.push_back(d);
      ++out.stats.chain_equations;
    }

  // Outputs and IPC sends: through the aliases, then into slots.
  Substitution model_to_slots(pool, [&](ExprId leaf) -> ExprId {
    const Node n = pool.node(leaf);
    if (n.op == Op::Var) return ext_to_slot(static_cast<std::uint32_t>(ext0[n.a]));
    if (n.op == Op::Der) {
      if (n.a == AliasResult::kNoDerivative) return leaf;
      const auto c = static_cast<std::size_t>(ext0[n.a]);
      const std::int64_t d = red.unknowns[c].derivative;
      if (d < 0) return pool.der(AliasResult::kNoDerivative);  // checked below
      return ext_to_slot(static_cast<std::uint32_t>(d));
    }
    return leaf;
  });
  const ExprId no_derivative = pool.der(AliasResult::kNoDerivative);
  auto to_slots = [&](ExprId e, const SourceLoc& where, const std::string& what) {
    const ExprId r = model_to_slots.apply(through_explicit.apply(through_aliases.apply(e)));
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
  return out;
}

}  // namespace bondsim::dae

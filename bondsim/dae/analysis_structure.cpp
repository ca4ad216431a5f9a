// Stage 2 of the analysis: the structural check on the equations alias elimination left,
// equations x unknowns with der(x) counted as x.  It runs before explicit elimination so
// that its messages speak of the equations as the model wrote them.
#include <algorithm>
#include <stdexcept>

#include "bondsim/dae/analysis_stages.h"
#include "bondsim/dae/matching.h"
#include "bondsim/dae/structure.h"

namespace bondsim::dae::analysis {

namespace {

bool var_or_der(Op op) { return op == Op::Var || op == Op::Der; }

// The alias equations whose substitution shaped model equation e, in model order.
std::vector<EquationInfo> aliases_through(const System& sys, const ExprPool& pool, const AliasResult& alias,
                                          LeafCollector& leaves, const Equation& e) {
  std::vector<ExprId> original;
  leaves.collect(e.residual, var_or_der, original);
  std::vector<std::size_t> used;
  for (ExprId l : original)
    for (std::size_t a : alias.eliminated_by[pool.node(l).a])
      if (std::find(used.begin(), used.end(), a) == used.end()) used.push_back(a);
  std::sort(used.begin(), used.end());
  std::vector<EquationInfo> through;
  for (std::size_t a : used)
    through.push_back({sys.eqs[a].origin, sys.eqs[a].where, "0 = " + model_text(sys, pool, sys.eqs[a].residual), {}});
  return through;
}

}  // namespace

std::vector<bool> check_model_structure(const System& sys, const ExprPool& pool,
                                        const AliasResult& alias, const Columns& columns) {
  Bipartite g;
  g.rows = alias.kept.size();
  g.cols = columns.vars.size();
  g.row_cols.resize(g.rows);
  std::vector<EquationInfo> eq_info(g.rows);
  std::vector<UnknownInfo> var_info(g.cols);
  for (std::size_t c = 0; c < columns.vars.size(); ++c)
    var_info[c] = {sys.vars[columns.vars[c]].name, sys.vars[columns.vars[c]].where};
  LeafCollector leaves(pool);
  std::vector<bool> differentiated(columns.vars.size(), false);
  for (std::size_t r = 0; r < g.rows; ++r) {
    const Equation& e = sys.eqs[alias.kept[r]];
    eq_info[r] = {e.origin, e.where, "0 = " + model_text(sys, pool, alias.residuals[r]), {}};
    eq_info[r].through = aliases_through(sys, pool, alias, leaves, e);
    std::vector<ExprId> ls;
    leaves.collect(alias.residuals[r], var_or_der, ls);
    for (ExprId l : ls) {
      const Node& n = pool.node(l);
      if (columns.of_var[n.a] < 0) throw std::logic_error("analyse: eliminated unknown still referenced");
      const auto c = static_cast<std::uint32_t>(columns.of_var[n.a]);
      if (n.op == Op::Der) differentiated[c] = true;
      if (g.row_cols[r].empty() || g.row_cols[r].back() != c) g.row_cols[r].push_back(c);
    }
    std::sort(g.row_cols[r].begin(), g.row_cols[r].end());
    g.row_cols[r].erase(std::unique(g.row_cols[r].begin(), g.row_cols[r].end()), g.row_cols[r].end());
  }
  check_structure(g, eq_info, var_info);
  return differentiated;
}

}  // namespace bondsim::dae::analysis

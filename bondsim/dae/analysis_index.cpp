// Stage 3 of the analysis: index reduction.  Every column and the derivative of each
// differentiated one get an extended number; the equations (and w - der(v) for each
// requested derivative) are rewritten over them and handed to Pantelides' algorithm.
#include "bondsim/dae/analysis_stages.h"

namespace bondsim::dae::analysis {

IndexReduction reduce_index(ExprPool& pool, const ExplicitStage& ex, const ReductionProblem& problem,
                            IndexOneDae& out) {
  std::vector<ExtUnknown> ext;
  for (std::size_t c = 0; c < problem.cols.size(); ++c) ext.push_back({static_cast<std::uint32_t>(c), 0, -1});
  for (std::size_t c = 0; c < problem.cols.size(); ++c)
    if (problem.differentiated[c]) {
      ext[c].derivative = static_cast<std::int64_t>(ext.size());
      ext.push_back({static_cast<std::uint32_t>(c), 1, -1});
    }
  const std::vector<std::int64_t>& column = ex.columns.of_var;
  Substitution to_ext(pool, [&](ExprId leaf) {
    const Node& n = pool.node(leaf);
    if (n.op == Op::Var) return pool.var(static_cast<std::uint32_t>(column[n.a]));
    if (n.op == Op::Der)
      return pool.var(static_cast<std::uint32_t>(ext[static_cast<std::size_t>(column[n.a])].derivative));
    return leaf;
  });
  std::vector<ExprId> ext_eqs;
  for (ExprId r : ex.residuals) ext_eqs.push_back(to_ext.apply(r));
  for (const auto& [c, w] : problem.requested)
    ext_eqs.push_back(pool.sub(pool.var(static_cast<std::uint32_t>(w)),
                               pool.var(static_cast<std::uint32_t>(ext[c].derivative))));
  IndexReduction red = pantelides(pool, std::move(ext_eqs), std::move(ext));
  out.stats.differentiated = red.differentiations;
  return red;
}

}  // namespace bondsim::dae::analysis

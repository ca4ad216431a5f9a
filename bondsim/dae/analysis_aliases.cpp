// Stage 1 of the analysis: alias elimination, and the unknowns that survive it.
#include "bondsim/dae/analysis_stages.h"

namespace bondsim::dae::analysis {

namespace {

constexpr std::size_t kMaxText = 240;

}  // namespace

std::string model_text(const System& sys, const ExprPool& pool, ExprId e) {
  std::string s = pool.to_string(e, [&](Op op, std::uint32_t i) -> std::string {
    if (op == Op::Var) return sys.vars[i].name;
    if (op == Op::Der) return "der(" + sys.vars[i].name + ")";
    if (op == Op::Input) return i < sys.inputs.size() ? sys.inputs[i].name : "?";
    return "?";
  }, kMaxText + 1);
  if (s.size() > kMaxText) s = s.substr(0, kMaxText) + " ...";
  return s;
}

AliasResult eliminate_model_aliases(const System& sys, IndexOneDae& out) {
  AliasResult alias = eliminate_aliases(sys, out.pool);
  out.warnings = alias.warnings;
  out.stats.aliases = alias.eliminated_count();
  for (std::uint32_t v = 0; v < sys.vars.size(); ++v)
    if (alias.eliminated[v]) out.aliases.push_back(sys.vars[v].name + " = " + model_text(sys, out.pool, alias.value[v]));
  return alias;
}

Columns alias_survivors(const AliasResult& alias) {
  Columns c;
  c.of_var.assign(alias.eliminated.size(), -1);
  for (std::uint32_t v = 0; v < alias.eliminated.size(); ++v)
    if (!alias.eliminated[v]) {
      c.of_var[v] = static_cast<std::int64_t>(c.vars.size());
      c.vars.push_back(v);
    }
  return c;
}

}  // namespace bondsim::dae::analysis

#include "bondsim/dae/analysis.h"

#include "bondsim/dae/analysis_stages.h"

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

// The stages (analysis_stages.h) in order; every one of them builds in out.pool.
IndexOneDae analyse(const System& sys) {
  using namespace analysis;
  IndexOneDae out;
  out.name = sys.name;
  out.pool = sys.pool;
  out.inputs = sys.inputs;
  out.defaults = sys.defaults;
  out.parameters = sys.parameters;
  out.stats.model_unknowns = sys.vars.size();
  out.stats.model_equations = sys.eqs.size();

  const AliasResult alias = eliminate_model_aliases(sys, out);
  const Columns survivors = alias_survivors(alias);
  const std::vector<bool> differentiated = check_model_structure(sys, out.pool, alias, survivors);
  const ExplicitStage ex = eliminate_explicit_unknowns(sys, out.pool, alias, survivors, differentiated, out);
  EliminatedLeaves leaves_of(out.pool, alias, ex.result);
  const ReductionProblem problem = reduction_problem(sys, out.pool, alias, ex, leaves_of);
  const IndexReduction red = reduce_index(out.pool, ex, problem, out);
  const Slots slots = assign_slots(problem, red, out);
  emit_equations(problem, red, slots, out);
  map_outputs(sys, ex, red, slots, leaves_of, out);
  // Valid, but almost certainly not what was meant (a model whose body is still to come,
  // or a misspelt import): say so instead of running silently.
  if (sys.eqs.empty() && sys.outputs.empty())
    out.warnings.push_back("model " + sys.name + " is empty: no equations and no outputs (a run writes only t_s)");
  return out;
}

}  // namespace bondsim::dae

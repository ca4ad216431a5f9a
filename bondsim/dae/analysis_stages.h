#pragma once
// The stages of analyse() (analysis.h), one function each, in the order it runs them.
// Each stage takes what the earlier ones produced and returns what the later ones need;
// all of them build expressions in the one pool of the result (IndexOneDae::pool), so
// they must run in this order for the pool, and with it the compiled tapes, to be the
// same from run to run.
//   1. analysis_aliases.cpp    alias elimination, the unknowns that survive it
//   2. analysis_structure.cpp  the structural check on the model's equations
//   2b. analysis_explicit.cpp  explicit algebraic unknowns; derivatives outputs ask for
//   3. analysis_index.cpp      index reduction (Pantelides)
//   4. analysis_slots.cpp      IDA's unknowns (slots), equations, constraints, outputs

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bondsim/dae/alias.h"
#include "bondsim/dae/analysis.h"
#include "bondsim/dae/explicit.h"
#include "bondsim/dae/pantelides.h"
#include "bondsim/dae/substitute.h"

namespace bondsim::dae::analysis {

// The model's text of an expression over the System's leaves, cut to a printable length.
std::string model_text(const System& sys, const ExprPool& pool, ExprId e);

// The model unknowns still in the system after a stage, numbered compactly.
struct Columns {
  std::vector<std::int64_t> of_var;  // per model unknown: its column, -1 if eliminated
  std::vector<std::uint32_t> vars;   // per column: the model unknown
};

// 1. Removes alias equations; records the aliases and warnings in `out`.
AliasResult eliminate_model_aliases(const System& sys, IndexOneDae& out);
Columns alias_survivors(const AliasResult& alias);

// 2. Throws SourceError (naming the equations as the model wrote them) if the equations
// left by alias elimination cannot be matched to the unknowns.  Returns, per column,
// whether der() of that unknown appears.
std::vector<bool> check_model_structure(const System& sys, const ExprPool& pool,
                                        const AliasResult& alias, const Columns& columns);

// 2b. What explicit elimination leaves: the equations' residuals, the unknowns (and
// which of them are differentiated).
struct ExplicitStage {
  ExplicitResult result;
  std::vector<ExprId> residuals;  // of the equations kept, over Var/Der of model unknowns
  Columns columns;
  std::vector<bool> differentiated;  // per column
};
ExplicitStage eliminate_explicit_unknowns(const System& sys, ExprPool& pool, const AliasResult& alias,
                                          const Columns& columns, const std::vector<bool>& differentiated,
                                          IndexOneDae& out);

// A value the model wrote (an output, an IPC send) in the leaves of the system after
// both eliminations.  An explicit unknown's derivative is not an unknown of the system
// (it never was differentiated): it becomes Der(kNoDerivative), which stage 4 reports.
class EliminatedLeaves {
 public:
  EliminatedLeaves(ExprPool& pool, const AliasResult& alias, const ExplicitResult& ex);
  ExprId apply(ExprId model_value) { return through_explicit_.apply(through_aliases_.apply(model_value)); }

 private:
  Substitution through_aliases_;
  Substitution through_explicit_;
};

// The rows and columns index reduction sees: the kept equations, then one row w = der(v)
// per derivative that outputs or IPC sends ask for of an unknown the equations do not
// differentiate (so index reduction differentiates whatever determines v).
struct ReductionRow {
  std::string origin;
  SourceLoc where;
  std::int64_t model_equation = -1;
  // The model equation (or substituted definition) that wrote the row's relations.
  SourceLoc relation_where;
};
struct ReductionProblem {
  std::vector<ReductionRow> rows;
  std::vector<Variable> cols;
  std::vector<std::int64_t> col_model;  // per column: model unknown, -1 for a w
  std::vector<std::pair<std::size_t, std::size_t>> requested;  // (column of v, column of w)
  std::vector<bool> differentiated;     // per column
};
ReductionProblem reduction_problem(const System& sys, ExprPool& pool, const AliasResult& alias,
                                   const ExplicitStage& ex, EliminatedLeaves& leaves_of);

// 3. Pantelides on the extended numbering (every unknown, and the derivative of each
// differentiated one).
IndexReduction reduce_index(ExprPool& pool, const ExplicitStage& ex, const ReductionProblem& problem,
                            IndexOneDae& out);

// 4. Slots: order 0 of every unknown first (model order), then the derivative slots.
struct Slots {
  std::vector<std::uint32_t> max_order;             // per column
  std::vector<std::vector<std::uint32_t>> slot_of;  // [column][order], order < max(max_order, 1)
  // The slot leaf (Var, or Der of the highest slot) of an extended unknown.
  ExprId of_extended(ExprPool& pool, const IndexReduction& red, std::uint32_t e) const;
};
Slots assign_slots(const ReductionProblem& problem, const IndexReduction& red, IndexOneDae& out);

// The highest derivative of each row is an equation, its lower forms are constraints;
// then the derivative chains der(x^(k-1)) = x^(k).
void emit_equations(const ReductionProblem& problem, const IndexReduction& red, const Slots& slots,
                    IndexOneDae& out);

// Outputs and IPC sends over slot leaves.  Throws SourceError for one that uses der() of
// an unknown that is not a state.
void map_outputs(const System& sys, const ExplicitStage& ex, const IndexReduction& red, const Slots& slots,
                 EliminatedLeaves& leaves_of, IndexOneDae& out);

}  // namespace bondsim::dae::analysis

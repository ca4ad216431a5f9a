#pragma once
// From the front end's System to the index-1 DAE that IDA integrates:
//   1. alias elimination (alias.h),
//   2. structural check by bipartite matching (structure.h): a singular model is a
//      SourceError that names its equations; then explicit algebraic unknowns are
//      substituted by their defining equations (explicit.h),
//   3. index reduction by Pantelides' algorithm (pantelides.h) with symbolic total
//      derivatives (derivative.h),
//   4. the first-order form: every derivative order below the highest becomes an IDA
//      unknown ("slot"), linked by derivative-chain equations der(x) = x'.
//
// Of an equation differentiated k times only the k-th derivative is integrated; its
// lower forms (the constraints the model wrote, e.g. a joint's velocity constraint)
// involve differential unknowns only and are kept as `constraints`: the solver enforces
// them at initialisation and every restart, and measures their drift while it runs
// (docs/solver.md explains this choice and its cost).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bondsim/dae/system.h"

namespace bondsim::dae {

struct DaeUnknown {
  std::string name;        // the model's name; derivative slots are named der(name)
  std::string unit;
  static constexpr std::uint32_t kNoModelVar = 0xffffffffu;
  std::uint32_t model_var = 0;  // index into System::vars (kNoModelVar: added by the
                                // analysis for a derivative an output asks for)
  std::uint32_t order = 0;      // which time derivative of that unknown this slot holds
  bool differential = false;    // its time derivative appears (IDA id 1)
  double start = 0.0;
  bool start_fixed = false;
  SourceLoc where;
  SourceLoc start_where;   // Variable::start_where
  bool held = false;       // an invariant's `given`: the projection does not move it
};

struct DaeEquation {
  ExprId residual = 0;     // over Var/Der leaves of slots
  std::string origin;
  SourceLoc where;
  std::int64_t model_equation = -1;  // index into System::eqs; -1 for derivative chains
  std::uint32_t order = 0;           // times differentiated by index reduction
  // Where the model wrote the relations (if() conditions) this equation contains: its
  // own location, or that of a substituted explicit definition that had them.
  SourceLoc relation_where;
};

struct AnalysisStats {
  std::size_t model_unknowns = 0, model_equations = 0;
  std::size_t aliases = 0;            // unknowns removed with their alias equations
  std::size_t explicit_eliminated = 0;  // algebraic unknowns substituted by their definition
  std::size_t differentiated = 0;     // equations created by index reduction
  std::size_t chain_equations = 0;
  std::size_t max_differentiations = 0;  // most times one equation was differentiated
};

struct IndexOneDae {
  std::string name;
  ExprPool pool;
  std::vector<DaeUnknown> unknowns;
  std::vector<DaeEquation> equations;    // as many as unknowns
  std::vector<DaeEquation> constraints;  // lower forms of differentiated equations,
                                         // then the invariants
  std::vector<Output> outputs;           // values over slot leaves
  std::vector<Input> inputs;
  std::vector<Hold> holds;               // values over slot leaves
  std::vector<When> whens;               // over slot leaves; a reinit's target is the
                                         // Var leaf of a differential slot
  std::vector<Equation> initial_equations;  // over slot leaves
  std::optional<SourceLoc> steady_start;
  std::optional<IpcSpec> ipc;            // sends over slot leaves
  RunDefaults defaults;
  std::vector<std::string> parameters;
  std::vector<std::string> warnings;
  std::vector<std::string> aliases;      // "name = value" for each eliminated unknown
                                         // (aliases first, then explicit ones)
  AnalysisStats stats;

  // Names for printing expressions over slot leaves.
  std::string leaf_name(Op op, std::uint32_t index) const;
  std::string text(ExprId e) const;
};

// Throws SourceError for structurally singular models (and for outputs that need a
// derivative the system does not have).
IndexOneDae analyse(const System& sys);

}  // namespace bondsim::dae

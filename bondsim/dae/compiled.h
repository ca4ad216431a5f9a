#pragma once
// Everything the solver evaluates, compiled once from the index-1 DAE:
//  - the residual F(t, y, y', u) (one tape),
//  - the analytic iteration matrix dF/dy + cj dF/dy' (symbolic partials, one tape, with
//    a fixed sparsity pattern in compressed-column order for KLU or a dense fill),
//  - the event relations: their root functions and their truth values,
//  - outputs and IPC sends,
//  - the constraints left over by index reduction and their Jacobian with respect to
//    the differential unknowns (for the projection at initialisation and restarts).

#include <cstdint>
#include <vector>

#include "bondsim/dae/analysis.h"
#include "bondsim/dae/tape.h"

namespace bondsim::dae {

// One structurally nonzero entry of the iteration matrix: value = dy + cj * dyp, where
// dy and dyp are slots of the Jacobian tape (kZero when that partial is identically 0).
struct JacobianEntry {
  static constexpr std::uint32_t kZero = 0xffffffffu;
  std::uint32_t row = 0, col = 0;
  std::uint32_t dy = kZero, dyp = kZero;
};

// An entry of d(constraint)/d(differential unknown): slot in the constraint-Jacobian tape.
struct ConstraintEntry {
  std::uint32_t row = 0, col = 0;  // col indexes CompiledDae::states()
  std::uint32_t slot = 0;
};

// A relation held fixed between events.  The root function g is positive where the
// relation is true (b - a for < and <=, a - b for > and >=).
struct EventRelation {
  ExprId node = 0;
  Op op = Op::Lt;
  SourceLoc where;  // of the first equation that uses it
};

class CompiledDae {
 public:
  explicit CompiledDae(IndexOneDae dae);

  const IndexOneDae& dae() const { return dae_; }
  std::size_t size() const { return dae_.unknowns.size(); }

  const Tape& residual() const { return residual_; }

  const Tape& jacobian() const { return jacobian_; }
  // In compressed-column order (by column, then row).
  const std::vector<JacobianEntry>& jacobian_entries() const { return entries_; }
  const std::vector<std::int64_t>& column_starts() const { return col_start_; }

  const std::vector<EventRelation>& relations() const { return relations_; }
  const ModeMap& modes() const { return modes_; }
  const Tape& roots() const { return roots_; }          // g_k, mode-held relations inside
  const Tape& truth() const { return truth_; }          // relation values, all computed

  const Tape& outputs() const { return outputs_; }
  const Tape& sends() const { return sends_; }
  const Tape& holds() const { return holds_; }          // IndexOneDae::holds' values
  // The whens' conditions (over the modes) and their actions' values, in order.
  const Tape& when_conditions() const { return when_conditions_; }
  const Tape& when_actions() const { return when_actions_; }
  const Tape& initial_equations() const { return initial_equations_; }  // IndexOneDae's, in order

  // Differential unknowns (IDA id 1), as slot indices.
  const std::vector<std::uint32_t>& states() const { return states_; }
  const Tape& constraints() const { return constraints_; }
  const Tape& constraint_jacobian() const { return constraint_jacobian_; }
  const std::vector<ConstraintEntry>& constraint_entries() const { return constraint_entries_; }

 private:
  IndexOneDae dae_;
  Tape residual_, jacobian_;
  std::vector<JacobianEntry> entries_;
  std::vector<std::int64_t> col_start_;
  std::vector<EventRelation> relations_;
  ModeMap modes_;
  Tape roots_, truth_, outputs_, sends_, holds_, when_conditions_, when_actions_, initial_equations_;
  std::vector<std::uint32_t> states_;
  Tape constraints_, constraint_jacobian_;
  std::vector<ConstraintEntry> constraint_entries_;
};

}  // namespace bondsim::dae

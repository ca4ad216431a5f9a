#pragma once
// A compiled expression DAG: a linear list of instructions over a flat array of slots,
// evaluated in one pass without recursion or allocation.  Hash-consing makes every
// shared sub-expression one instruction.  Instructions are ordered by their level in
// the DAG (leaves 0, an operation one above its deepest operand) and, within a level,
// by operator, and run as blocks of one operator each: a tight loop per block instead
// of a branch per instruction (the indirect branch of a per-instruction switch, badly
// predicted, cost more than the arithmetic itself).
//
// Relations listed in `modes` are not computed: they load the solver's current truth
// value for that relation (the event mode), so a residual stays smooth between events.

#include <cstdint>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

#include "bondsim/dae/expr.h"

namespace bondsim::dae {

// Where a tape reads its leaves from.
struct EvalPoint {
  double t = 0.0;
  const double* y = nullptr;
  const double* yp = nullptr;
  const double* u = nullptr;      // inputs
  const double* modes = nullptr;  // event modes, 1.0 true / 0.0 false
};

using ModeMap = std::unordered_map<ExprId, std::uint32_t>;

class TapeWorkspace;

class Tape {
 public:
  enum class Code : std::uint8_t {
    Var, Der, Input, Time, Mode,
    Add, Sub, Mul, Div, Pow, Neg,
    Sqrt, Exp, Log, Sin, Cos, Tan, Asin, Acos, Atan, Atan2, Sinh, Cosh, Tanh, Abs, Sign,
    Min, Max, Lt, Le, Gt, Ge, And, Or, Not, Select,
    Table,  // a: the operand's slot, b: the table, c: the derivative order
  };
  struct Instr {
    Code code;
    std::uint32_t dst, a, b, c;
  };

  Tape() = default;
  Tape(const ExprPool& pool, std::span<const ExprId> roots, const ModeMap& modes = {});

  // Evaluated through a TapeWorkspace (below), which owns the slots of one evaluator.
  // Slot of each root, in the order given to the constructor.
  const std::vector<std::uint32_t>& root_slots() const { return roots_; }
  std::size_t instructions() const { return code_.size(); }
  std::size_t slots() const { return constants_.size(); }
  std::size_t blocks() const { return blocks_.size(); }
  // The unknowns the tape reads (Var leaves) and those whose derivative it reads (Der
  // leaves), sorted: the solver interpolates only these for output rows.
  const std::vector<std::uint32_t>& var_reads() const { return var_reads_; }
  const std::vector<std::uint32_t>& der_reads() const { return der_reads_; }
  // The slot values before a run: the constants, zeros elsewhere.
  const std::vector<double>& initial_slots() const { return constants_; }

 private:
  friend class TapeWorkspace;
  // Evaluates every instruction into `slots`, which hold the constants in place.
  void run(const EvalPoint& at, double* slots) const;

  struct Block {
    Code code;
    std::uint32_t begin, end;  // range in code_
  };
  std::vector<Instr> code_;
  std::vector<Block> blocks_;
  std::vector<double> constants_;  // initial slot values: constants, zeros elsewhere
  std::vector<std::uint32_t> roots_;
  std::vector<std::uint32_t> var_reads_, der_reads_;
  std::vector<std::shared_ptr<const InterpolationTable>> tables_;  // the pool's, if read
};

// The slots one evaluation of a tape writes, for one evaluator (the residual, the
// Jacobian, the outputs, ... each have their own, so none overwrites another's values).
// It refers to its tape, which must outlive it (the CompiledDae's tapes outlive a run).
class TapeWorkspace {
 public:
  explicit TapeWorkspace(const Tape& tape) : tape_(&tape), slots_(tape.initial_slots()) {}

  void run(const EvalPoint& at) { tape_->run(at, slots_.data()); }
  // The i-th root's value after run() (roots in the order given to the Tape).
  double root(std::size_t i) const { return slots_[tape_->root_slots()[i]]; }
  std::size_t roots() const { return tape_->root_slots().size(); }
  // Any slot's value after run() (a Jacobian entry names the slot of its partial).
  double operator[](std::uint32_t slot) const { return slots_[slot]; }

 private:
  const Tape* tape_;
  std::vector<double> slots_;
};

}  // namespace bondsim::dae

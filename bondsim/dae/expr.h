#pragma once
// Symbolic scalar expressions shared by the whole engine.
//
// The front end (lang/ -> graph/) builds every constitutive relation and junction
// balance as an expression DAG in one ExprPool; the back end (dae/ -> solve/)
// differentiates those DAGs (Jacobian, index reduction) and compiles them to a flat
// tape for IDA.  Nodes are hash-consed, so a sub-expression used by many equations
// (a rotation matrix entry, say) exists once and is evaluated once per residual call.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace bondsim::dae {

using ExprId = std::uint32_t;

enum class Op : std::uint8_t {
  // leaves
  Const,   // value
  Time,    // t
  Var,     // unknown a (index into System::vars)
  Der,     // time derivative of unknown a
  Input,   // external input a (System::inputs), piecewise constant between exchanges
  // arithmetic
  Add, Sub, Mul, Div, Pow, Neg,
  // elementary functions (one argument a, Atan2/Min/Max take a and b)
  Sqrt, Exp, Log, Sin, Cos, Tan, Asin, Acos, Atan, Atan2, Sinh, Cosh, Tanh, Abs, Sign,
  Min, Max,
  // relations and logic: value 1.0 for true, 0.0 for false
  Lt, Le, Gt, Ge, And, Or, Not,
  // Select(c, a, b): a where c is true, else b.  Every relation under a Select's
  // condition is an event: the solver holds its truth value fixed between root-found
  // crossings, so residuals stay smooth inside a mode.
  Select,
  // Table(x): derivative c (0: the value) of interpolation table b (ExprPool::table_data)
  // at a; one operand.
  Table,
};

// Number of operands of an operator (0 for leaves).
int arity(Op op);
// Human-readable operator name, for printing and diagnostics.
const char* op_name(Op op);
bool is_relation(Op op);  // Lt, Le, Gt, Ge

class InterpolationTable;

struct Node {
  Op op = Op::Const;
  std::uint32_t a = 0, b = 0, c = 0;  // operands (ExprId) or, for Var/Der/Input, the index
                                      // (Table: a the operand, b the table, c the order)
  double value = 0.0;                 // for Const
  bool operator==(const Node&) const = default;
};

// An append-only pool of hash-consed nodes.  Builders fold constants and apply the
// identities that keep symbolic matrix algebra small (x+0, x*1, x*0, --x, ...);
// they never reorder floating-point operations otherwise.
class ExprPool {
 public:
  ExprPool();

  ExprId constant(double v);
  ExprId time();
  ExprId var(std::uint32_t index);
  ExprId der(std::uint32_t index);
  ExprId input(std::uint32_t index);
  ExprId unary(Op op, ExprId a);
  ExprId binary(Op op, ExprId a, ExprId b);
  ExprId select(ExprId cond, ExprId if_true, ExprId if_false);
  // Tables are added once and referred to by index; table(k, order, x) is the order-th
  // derivative of table k at x (constant 0 above the table's max_order()).
  std::uint32_t add_table(std::shared_ptr<const InterpolationTable> table);
  ExprId table(std::uint32_t table, std::uint32_t order, ExprId x);
  const InterpolationTable& table_data(std::uint32_t table) const { return *tables_[table]; }
  const std::vector<std::shared_ptr<const InterpolationTable>>& tables() const { return tables_; }

  // Convenience wrappers.
  ExprId add(ExprId a, ExprId b) { return binary(Op::Add, a, b); }
  ExprId sub(ExprId a, ExprId b) { return binary(Op::Sub, a, b); }
  ExprId mul(ExprId a, ExprId b) { return binary(Op::Mul, a, b); }
  ExprId div(ExprId a, ExprId b) { return binary(Op::Div, a, b); }
  ExprId neg(ExprId a) { return unary(Op::Neg, a); }

  const Node& node(ExprId id) const { return nodes_[id]; }
  std::size_t size() const { return nodes_.size(); }

  bool is_const(ExprId id) const { return nodes_[id].op == Op::Const; }
  bool is_const(ExprId id, double v) const { return is_const(id) && nodes_[id].value == v; }
  ExprId zero() const { return zero_; }
  ExprId one() const { return one_; }

  // Infix text of an expression, for `bondsim check` and diagnostics.  leaf_name
  // names a Var, Der or Input leaf from its operator and index.
  using LeafNamer = std::function<std::string(Op, std::uint32_t)>;
  std::string to_string(ExprId id, const LeafNamer& leaf_name) const;
  // The first `limit` characters (or more: the text stops growing once it has them) of
  // the same text.  A DAG written out as a tree can be exponentially long (a joint-space
  // arm's six equations printed to gigabytes), and a message shows only its start.
  std::string to_string(ExprId id, const LeafNamer& leaf_name, std::size_t limit) const;

 private:
  void append_text(ExprId id, const LeafNamer& leaf_name, std::size_t limit, std::string& out) const;
  struct NodeHash {
    std::size_t operator()(const Node& n) const;
  };
  ExprId intern(const Node& n);

  std::vector<Node> nodes_;
  std::unordered_map<Node, ExprId, NodeHash> index_;
  std::vector<std::shared_ptr<const InterpolationTable>> tables_;
  ExprId zero_ = 0, one_ = 0;
};

// Evaluates a single expression by recursion.  For tests, constant folding and
// one-off evaluations at elaboration time; the solver uses the compiled tape.
double evaluate(const ExprPool& pool, ExprId id, double t, const double* y, const double* yp,
                const double* inputs);

}  // namespace bondsim::dae

#include "bondsim/dae/expr.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include "bondsim/dae/table.h"

namespace bondsim::dae {

int arity(Op op) {
  switch (op) {
    case Op::Const: case Op::Time: case Op::Var: case Op::Der: case Op::Input:
      return 0;
    case Op::Neg: case Op::Sqrt: case Op::Exp: case Op::Log: case Op::Sin: case Op::Cos:
    case Op::Tan: case Op::Asin: case Op::Acos: case Op::Atan: case Op::Sinh: case Op::Cosh:
    case Op::Tanh: case Op::Abs: case Op::Sign: case Op::Not: case Op::Table:
      return 1;
    case Op::Select:
      return 3;
    default:
      return 2;
  }
}

const char* op_name(Op op) {
  switch (op) {
    case Op::Const: return "const";
    case Op::Time: return "t";
    case Op::Var: return "var";
    case Op::Der: return "der";
    case Op::Input: return "input";
    case Op::Add: return "+";
    case Op::Sub: return "-";
    case Op::Mul: return "*";
    case Op::Div: return "/";
    case Op::Pow: return "^";
    case Op::Neg: return "neg";
    case Op::Sqrt: return "sqrt";
    case Op::Exp: return "exp";
    case Op::Log: return "log";
    case Op::Sin: return "sin";
    case Op::Cos: return "cos";
    case Op::Tan: return "tan";
    case Op::Asin: return "asin";
    case Op::Acos: return "acos";
    case Op::Atan: return "atan";
    case Op::Atan2: return "atan2";
    case Op::Sinh: return "sinh";
    case Op::Cosh: return "cosh";
    case Op::Tanh: return "tanh";
    case Op::Abs: return "abs";
    case Op::Sign: return "sign";
    case Op::Min: return "min";
    case Op::Max: return "max";
    case Op::Lt: return "<";
    case Op::Le: return "<=";
    case Op::Gt: return ">";
    case Op::Ge: return ">=";
    case Op::And: return "and";
    case Op::Or: return "or";
    case Op::Not: return "not";
    case Op::Select: return "if";
    case Op::Table: return "table";
  }
  return "?";
}

bool is_relation(Op op) { return op == Op::Lt || op == Op::Le || op == Op::Gt || op == Op::Ge; }

std::size_t ExprPool::NodeHash::operator()(const Node& n) const {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &n.value, sizeof bits);
  std::uint64_t h = static_cast<std::uint64_t>(n.op);
  for (std::uint64_t v : {std::uint64_t{n.a}, std::uint64_t{n.b}, std::uint64_t{n.c}, bits})
    h = (h ^ v) * 0x100000001b3ULL + (h >> 29);
  return static_cast<std::size_t>(h);
}

ExprPool::ExprPool() {
  zero_ = constant(0.0);
  one_ = constant(1.0);
}

ExprId ExprPool::intern(const Node& n) {
  auto [it, inserted] = index_.try_emplace(n, static_cast<ExprId>(nodes_.size()));
  if (inserted) nodes_.push_back(n);
  return it->second;
}

ExprId ExprPool::constant(double v) {
  if (v == 0.0) v = 0.0;  // one zero: -0.0 and 0.0 hash alike
  Node n;
  n.op = Op::Const;
  n.value = v;
  return intern(n);
}

ExprId ExprPool::time() { return intern(Node{Op::Time, 0, 0, 0, 0.0}); }
ExprId ExprPool::var(std::uint32_t index) { return intern(Node{Op::Var, index, 0, 0, 0.0}); }
ExprId ExprPool::der(std::uint32_t index) { return intern(Node{Op::Der, index, 0, 0, 0.0}); }
ExprId ExprPool::input(std::uint32_t index) { return intern(Node{Op::Input, index, 0, 0, 0.0}); }

namespace {
double apply(Op op, double a, double b, double c) {
  switch (op) {
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return a / b;
    case Op::Pow: return std::pow(a, b);
    case Op::Neg: return -a;
    case Op::Sqrt: return std::sqrt(a);
    case Op::Exp: return std::exp(a);
    case Op::Log: return std::log(a);
    case Op::Sin: return std::sin(a);
    case Op::Cos: return std::cos(a);
    case Op::Tan: return std::tan(a);
    case Op::Asin: return std::asin(a);
    case Op::Acos: return std::acos(a);
    case Op::Atan: return std::atan(a);
    case Op::Atan2: return std::atan2(a, b);
    case Op::Sinh: return std::sinh(a);
    case Op::Cosh: return std::cosh(a);
    case Op::Tanh: return std::tanh(a);
    case Op::Abs: return std::fabs(a);
    case Op::Sign: return a > 0 ? 1.0 : (a < 0 ? -1.0 : 0.0);
    case Op::Min: return std::fmin(a, b);
    case Op::Max: return std::fmax(a, b);
    case Op::Lt: return a < b ? 1.0 : 0.0;
    case Op::Le: return a <= b ? 1.0 : 0.0;
    case Op::Gt: return a > b ? 1.0 : 0.0;
    case Op::Ge: return a >= b ? 1.0 : 0.0;
    case Op::And: return (a != 0.0 && b != 0.0) ? 1.0 : 0.0;
    case Op::Or: return (a != 0.0 || b != 0.0) ? 1.0 : 0.0;
    case Op::Not: return a == 0.0 ? 1.0 : 0.0;
    case Op::Select: return a != 0.0 ? b : c;
    default: break;
  }
  throw std::logic_error(std::string("expr: apply() on leaf operator ") + op_name(op));
}
}  // namespace

ExprId ExprPool::unary(Op op, ExprId a) {
  if (arity(op) != 1) throw std::logic_error(std::string("expr: not unary: ") + op_name(op));
  if (is_const(a)) return constant(apply(op, node(a).value, 0.0, 0.0));
  if (op == Op::Neg && node(a).op == Op::Neg) return node(a).a;  // --x = x exactly
  return intern(Node{op, a, 0, 0, 0.0});
}

ExprId ExprPool::binary(Op op, ExprId a, ExprId b) {
  if (arity(op) != 2) throw std::logic_error(std::string("expr: not binary: ") + op_name(op));
  if (is_const(a) && is_const(b)) return constant(apply(op, node(a).value, node(b).value, 0.0));
  // Identities that are exact in IEEE arithmetic for finite operands.  They matter:
  // a 3x3 rotation times a vector with zeros would otherwise leave dozens of dead nodes.
  switch (op) {
    case Op::Add:
      if (is_const(a, 0.0)) return b;
      if (is_const(b, 0.0)) return a;
      if (node(b).op == Op::Neg) return binary(Op::Sub, a, node(b).a);
      break;
    case Op::Sub:
      if (is_const(b, 0.0)) return a;
      if (is_const(a, 0.0)) return unary(Op::Neg, b);
      if (a == b) return zero_;
      if (node(b).op == Op::Neg) return binary(Op::Add, a, node(b).a);
      break;
    case Op::Mul:
      if (is_const(a, 0.0) || is_const(b, 0.0)) return zero_;
      if (is_const(a, 1.0)) return b;
      if (is_const(b, 1.0)) return a;
      if (is_const(a, -1.0)) return unary(Op::Neg, b);
      if (is_const(b, -1.0)) return unary(Op::Neg, a);
      break;
    case Op::Div:
      if (is_const(a, 0.0) && !is_const(b, 0.0)) return zero_;
      if (is_const(b, 1.0)) return a;
      if (is_const(b, -1.0)) return unary(Op::Neg, a);
      break;
    case Op::Pow:
      if (is_const(b, 1.0)) return a;
      if (is_const(b, 0.0)) return one_;
      break;
    default:
      break;
  }
  // Commutative operators get a canonical operand order so that a*b and b*a share a node.
  if ((op == Op::Add || op == Op::Mul || op == Op::Min || op == Op::Max || op == Op::And ||
       op == Op::Or) && b < a)
    std::swap(a, b);
  return intern(Node{op, a, b, 0, 0.0});
}

ExprId ExprPool::select(ExprId cond, ExprId if_true, ExprId if_false) {
  if (is_const(cond)) return node(cond).value != 0.0 ? if_true : if_false;
  if (if_true == if_false) return if_true;
  return intern(Node{Op::Select, cond, if_true, if_false, 0.0});
}

std::uint32_t ExprPool::add_table(std::shared_ptr<const InterpolationTable> table) {
  tables_.push_back(std::move(table));
  return static_cast<std::uint32_t>(tables_.size() - 1);
}

ExprId ExprPool::table(std::uint32_t table, std::uint32_t order, ExprId x) {
  const InterpolationTable& t = *tables_.at(table);
  if (order > t.max_order()) return zero_;
  if (is_const(x)) return constant(t.value(node(x).value, order));
  return intern(Node{Op::Table, x, table, order, 0.0});
}

double evaluate(const ExprPool& pool, ExprId id, double t, const double* y, const double* yp,
                const double* inputs) {
  const Node& n = pool.node(id);
  switch (n.op) {
    case Op::Const: return n.value;
    case Op::Time: return t;
    case Op::Var: return y[n.a];
    case Op::Der: return yp[n.a];
    case Op::Input: return inputs[n.a];
    case Op::Select:
      return evaluate(pool, n.a, t, y, yp, inputs) != 0.0 ? evaluate(pool, n.b, t, y, yp, inputs)
                                                           : evaluate(pool, n.c, t, y, yp, inputs);
    case Op::Table: return pool.table_data(n.b).value(evaluate(pool, n.a, t, y, yp, inputs), n.c);
    default: break;
  }
  const int k = arity(n.op);
  const double a = evaluate(pool, n.a, t, y, yp, inputs);
  const double b = k > 1 ? evaluate(pool, n.b, t, y, yp, inputs) : 0.0;
  return apply(n.op, a, b, 0.0);
}

std::string ExprPool::to_string(ExprId id, const LeafNamer& leaf_name) const {
  return to_string(id, leaf_name, std::string::npos);
}

std::string ExprPool::to_string(ExprId id, const LeafNamer& leaf_name, std::size_t limit) const {
  std::string out;
  append_text(id, leaf_name, limit, out);
  return out;
}

void ExprPool::append_text(ExprId id, const LeafNamer& leaf_name, std::size_t limit, std::string& out) const {
  // Once the text has `limit` characters nothing more is written, so what there is stays
  // the start of the whole text.
  auto put = [&](std::string_view piece) {
    if (out.size() < limit) out += piece;
  };
  auto sub = [&](ExprId e) {
    if (out.size() < limit) append_text(e, leaf_name, limit, out);
  };
  const Node& n = node(id);
  switch (n.op) {
    case Op::Const: {  // the shortest text that reads back to the same double
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, n.value);
      put(std::string_view(buf, static_cast<std::size_t>(r.ptr - buf)));
      return;
    }
    case Op::Time: put("t"); return;
    case Op::Var: case Op::Der: case Op::Input: put(leaf_name(n.op, n.a)); return;
    case Op::Neg:
      put("-(");
      sub(n.a);
      put(")");
      return;
    case Op::Add: case Op::Sub: case Op::Mul: case Op::Div: case Op::Pow:
    case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge:
    case Op::And: case Op::Or:
      put("(");
      sub(n.a);
      put(" ");
      put(op_name(n.op));
      put(" ");
      sub(n.b);
      put(")");
      return;
    case Op::Select:
      put("if(");
      sub(n.a);
      put(", ");
      sub(n.b);
      put(", ");
      sub(n.c);
      put(")");
      return;
    case Op::Table:  // the order-th derivative as primes: table(...)''(x)
      put(table_data(n.b).name() + std::string(n.c, '\'') + "(");
      sub(n.a);
      put(")");
      return;
    default: break;
  }
  put(op_name(n.op));
  put("(");
  sub(n.a);
  if (arity(n.op) > 1) {
    put(", ");
    sub(n.b);
  }
  put(")");
}

}  // namespace bondsim::dae

#include "bondsim/graph/value.h"

#include <cmath>
#include <stdexcept>

#include "diagnostics/source_error.h"

namespace bondsim::graph {

using dae::Op;

std::string shape_text(int rows, int cols) {
  if (rows == 1 && cols == 1) return "a scalar";
  if (cols == 1) return "a " + std::to_string(rows) + "-vector";
  return "a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix";
}

std::string shape_text(const Value& v) {
  if (v.is_string) return "a string";
  return shape_text(v.rows, v.cols);
}

bool is_constant(const ExprPool& pool, const Value& v) {
  if (v.is_string) return true;
  for (ExprId id : v.e)
    if (!pool.is_const(id)) return false;
  return true;
}

std::vector<double> constant_values(const ExprPool& pool, const Value& v) {
  std::vector<double> out;
  out.reserve(v.e.size());
  for (ExprId id : v.e) {
    if (!pool.is_const(id)) throw std::logic_error("constant_values: not a constant");
    out.push_back(pool.node(id).value);
  }
  return out;
}

void require_finite(const ExprPool& pool, const Value& v, const std::string& what, const SourceLoc& loc) {
  if (v.is_string) return;
  for (std::size_t i = 0; i < v.e.size(); ++i) {
    if (!pool.is_const(v.e[i])) continue;
    const double x = pool.node(v.e[i]).value;
    if (std::isfinite(x)) continue;
    std::string entry;
    if (v.size() > 1)
      entry = v.cols == 1 ? "[" + std::to_string(i + 1) + "]"
                          : "[" + std::to_string(i / static_cast<std::size_t>(v.cols) + 1) + "," +
                                std::to_string(i % static_cast<std::size_t>(v.cols) + 1) + "]";
    const char* text = std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
    throw SourceError(loc, "found " + what + entry + " = " + text + ", expected a finite number");
  }
}

void Algebra::require_numeric(const Value& v, const std::string& what, const SourceLoc& loc) const {
  if (v.is_string)
    throw SourceError(loc, "found a string as " + what + ", expected a number, vector or matrix");
}

void Algebra::require_scalar(const Value& v, const std::string& what, const SourceLoc& loc) const {
  if (!v.is_scalar()) throw SourceError(loc, "found " + shape_text(v) + " as " + what + ", expected a scalar");
}

Value Algebra::elementwise(Op op, const Value& a, const Value& b, const char* sym,
                           const SourceLoc& loc) {
  require_numeric(a, std::string("left operand of '") + sym + "'", loc);
  require_numeric(b, std::string("right operand of '") + sym + "'", loc);
  if (!a.same_shape(b))
    throw SourceError(loc, "found operands " + shape_text(a) + " and " + shape_text(b) + " of '" +
                              sym + "', expected operands of the same shape");
  Value r = Value::matrix(a.rows, a.cols, {});
  r.e.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) r.e.push_back(pool_.binary(op, a.e[i], b.e[i]));
  return r;
}

Value Algebra::add(const Value& a, const Value& b, const SourceLoc& loc) {
  return elementwise(Op::Add, a, b, "+", loc);
}

Value Algebra::sub(const Value& a, const Value& b, const SourceLoc& loc) {
  return elementwise(Op::Sub, a, b, "-", loc);
}

Value Algebra::scale(ExprId s, const Value& a) {
  Value r = Value::matrix(a.rows, a.cols, {});
  r.e.reserve(a.size());
  for (ExprId x : a.e) r.e.push_back(pool_.mul(s, x));
  return r;
}

Value Algebra::mul(const Value& a, const Value& b, const SourceLoc& loc) {
  require_numeric(a, "left operand of '*'", loc);
  require_numeric(b, "right operand of '*'", loc);
  if (a.is_scalar()) return scale(a.e[0], b);
  if (b.is_scalar()) {
    Value r = Value::matrix(a.rows, a.cols, {});
    for (ExprId x : a.e) r.e.push_back(pool_.mul(x, b.e[0]));
    return r;
  }
  if (a.cols != b.rows)
    throw SourceError(loc, "found " + shape_text(a) + " times " + shape_text(b) +
                              ", expected the left operand's column count (" +
                              std::to_string(a.cols) + ") to equal the right's row count (" +
                              std::to_string(b.rows) + ")");
  Value r = Value::matrix(a.rows, b.cols, {});
  r.e.reserve(static_cast<std::size_t>(a.rows * b.cols));
  for (int i = 0; i < a.rows; ++i)
    for (int j = 0; j < b.cols; ++j) {
      ExprId s = pool_.zero();
      for (int k = 0; k < a.cols; ++k) s = pool_.add(s, pool_.mul(a.at(i, k), b.at(k, j)));
      r.e.push_back(s);
    }
  return r;
}

Value Algebra::div(const Value& a, const Value& b, const SourceLoc& loc) {
  require_numeric(a, "left operand of '/'", loc);
  require_numeric(b, "right operand of '/'", loc);
  if (!b.is_scalar())
    throw SourceError(loc, "found a division by " + shape_text(b) + ", expected a scalar divisor");
  Value r = Value::matrix(a.rows, a.cols, {});
  for (ExprId x : a.e) r.e.push_back(pool_.div(x, b.e[0]));
  return r;
}

Value Algebra::pow(const Value& a, const Value& b, const SourceLoc& loc) {
  require_scalar(a, "base of '^'", loc);
  require_scalar(b, "exponent of '^'", loc);
  return Value::scalar(pool_.binary(Op::Pow, a.e[0], b.e[0]));
}

Value Algebra::neg(const Value& a, const SourceLoc& loc) {
  require_numeric(a, "operand of unary '-'", loc);
  Value r = Value::matrix(a.rows, a.cols, {});
  for (ExprId x : a.e) r.e.push_back(pool_.neg(x));
  return r;
}

Value Algebra::transpose(const Value& a, const SourceLoc& loc) {
  require_numeric(a, "operand of transpose", loc);
  Value r = Value::matrix(a.cols, a.rows, {});
  for (int i = 0; i < a.cols; ++i)
    for (int j = 0; j < a.rows; ++j) r.e.push_back(a.at(j, i));
  return r;
}

Value Algebra::map(Op op, const Value& a, const SourceLoc& loc) {
  require_numeric(a, std::string("argument of ") + dae::op_name(op), loc);
  Value r = Value::matrix(a.rows, a.cols, {});
  for (ExprId x : a.e) r.e.push_back(pool_.unary(op, x));
  return r;
}

Value Algebra::compare(Op op, const Value& a, const Value& b, const SourceLoc& loc) {
  const std::string sym = dae::op_name(op);
  require_scalar(a, "left operand of '" + sym + "'", loc);
  require_scalar(b, "right operand of '" + sym + "'", loc);
  return Value::scalar(pool_.binary(op, a.e[0], b.e[0]));
}

Value Algebra::equal(const Value& a, const Value& b, bool negate, const SourceLoc& loc) {
  const char* sym = negate ? "!=" : "==";
  require_scalar(a, std::string("left operand of '") + sym + "'", loc);
  require_scalar(b, std::string("right operand of '") + sym + "'", loc);
  const ExprId eq = pool_.binary(Op::And, pool_.binary(Op::Le, a.e[0], b.e[0]),
                                 pool_.binary(Op::Ge, a.e[0], b.e[0]));
  return Value::scalar(negate ? pool_.unary(Op::Not, eq) : eq);
}

Value Algebra::logic(Op op, const Value& a, const Value& b, const SourceLoc& loc) {
  const std::string sym = op == Op::And ? "and" : "or";
  require_scalar(a, "left operand of '" + sym + "'", loc);
  require_scalar(b, "right operand of '" + sym + "'", loc);
  return Value::scalar(pool_.binary(op, a.e[0], b.e[0]));
}

Value Algebra::logic_not(const Value& a, const SourceLoc& loc) {
  require_scalar(a, "operand of 'not'", loc);
  return Value::scalar(pool_.unary(Op::Not, a.e[0]));
}

Value Algebra::select(const Value& c, const Value& a, const Value& b, const SourceLoc& loc) {
  require_scalar(c, "condition of if()", loc);
  require_numeric(a, "second argument of if()", loc);
  require_numeric(b, "third argument of if()", loc);
  if (!a.same_shape(b))
    throw SourceError(loc, "found branches " + shape_text(a) + " and " + shape_text(b) +
                              " in if(), expected branches of the same shape");
  Value r = Value::matrix(a.rows, a.cols, {});
  for (std::size_t i = 0; i < a.size(); ++i) r.e.push_back(pool_.select(c.e[0], a.e[i], b.e[i]));
  return r;
}

}  // namespace bondsim::graph

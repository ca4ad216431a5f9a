// The language's own functions: elementwise math, if(), der(), integral(), and the
// matrix algebra 3D mechanics needs (cross, skew, dot, norm, eye, diag, hcat, vcat,
// inv, det, rotx/roty/rotz, ...), as a table from name to the number of arguments it
// takes and its evaluator.  Unknown names go to the builtin registry.
#include <limits>
#include <map>

#include "bondsim/graph/elaborator.h"
#include "diagnostics/source_error.h"

namespace bondsim::graph::detail {

using dae::Op;

// One call of a language function: its arguments, evaluated when the function asks for
// them (so errors come in argument order), and the checks the functions share.
class FunctionCall {
 public:
  FunctionCall(Elaborator& el, const Expr& e, Instance& scope) : el_(el), e_(e), scope_(scope) {}

  const std::string& name() const { return e_.text; }
  std::size_t count() const { return e_.args.size(); }
  const SourceLoc& where() const { return e_.loc; }
  ExprPool& pool() { return el_.sys_.pool; }
  Algebra& algebra() { return el_.alg_; }
  dae::Differentiator& time_derivative() { return el_.ddt_; }

  Value arg(std::size_t i) { return el_.eval(*e_.args[i], scope_); }
  SourceLoc loc(std::size_t i) const { return lang::first_loc(*e_.args[i]); }
  // A column vector of `len` rows (any length when len is 0).
  Value vector_arg(std::size_t i, int len, const char* what) {
    Value v = arg(i);
    algebra().require_numeric(v, std::string(what) + " of " + name(), loc(i));
    if (v.cols != 1 || (len > 0 && v.rows != len))
      throw SourceError(loc(i), "found " + shape_text(v) + " as " + what + " of " + name() + ", expected " +
                                    (len > 0 ? shape_text(len, 1) : std::string("a vector")));
    return v;
  }
  Value square_arg(std::size_t i, int max_n) {
    Value v = arg(i);
    algebra().require_numeric(v, "the argument of " + name(), loc(i));
    if (v.rows != v.cols || v.rows > max_n)
      throw SourceError(loc(i), "found " + shape_text(v) + " as the argument of " + name() +
                                    ", expected a square matrix of size 1 to " + std::to_string(max_n));
    return v;
  }
  int size_arg(std::size_t i) { return el_.eval_int(*e_.args[i], scope_, "a size argument of " + name(), 1); }
  Value integral() { return el_.integral(e_, scope_); }
  Value registry_call() { return el_.registry_call(e_, scope_); }
  Value table() { return el_.table_call(e_, scope_); }

 private:
  Elaborator& el_;
  const Expr& e_;
  Instance& scope_;
};

namespace {

constexpr std::size_t kAny = std::numeric_limits<std::size_t>::max();

struct Builtin {
  std::size_t min_args = 0, max_args = kAny;
  std::string signature;             // what a call with the wrong number of arguments expected
  Value (*evaluate)(FunctionCall&) = nullptr;
};

const std::map<std::string, Op>& elementwise_functions() {
  static const std::map<std::string, Op> table = {
      {"sqrt", Op::Sqrt}, {"exp", Op::Exp},   {"log", Op::Log},   {"sin", Op::Sin},
      {"cos", Op::Cos},   {"tan", Op::Tan},   {"asin", Op::Asin}, {"acos", Op::Acos},
      {"atan", Op::Atan}, {"sinh", Op::Sinh}, {"cosh", Op::Cosh}, {"tanh", Op::Tanh},
      {"abs", Op::Abs},   {"sign", Op::Sign}};
  return table;
}

Value elementwise(FunctionCall& c) {
  return c.algebra().map(elementwise_functions().at(c.name()), c.arg(0), c.where());
}

// atan2, min, max: of two scalars.
Value scalar_binary(FunctionCall& c) {
  const Value a = c.arg(0), b = c.arg(1);
  c.algebra().require_scalar(a, "the first argument of " + c.name(), c.loc(0));
  c.algebra().require_scalar(b, "the second argument of " + c.name(), c.loc(1));
  const Op op = c.name() == "atan2" ? Op::Atan2 : c.name() == "min" ? Op::Min : Op::Max;
  return Value::scalar(c.pool().binary(op, a.e[0], b.e[0]));
}

Value conditional(FunctionCall& c) {
  return c.algebra().select(c.arg(0), c.arg(1), c.arg(2), c.where());
}

Value der(FunctionCall& c) {
  const Value v = c.arg(0);
  c.algebra().require_numeric(v, "the argument of der", c.loc(0));
  Value r = Value::matrix(v.rows, v.cols, {});
  try {
    for (ExprId x : v.e) r.e.push_back(c.time_derivative().derivative(x));
  } catch (const std::domain_error&) {
    throw SourceError(c.loc(0), "found der() of an expression that already contains der(), expected a "
                                "first derivative (introduce a variable for the rate)");
  }
  return r;
}

Value integral(FunctionCall& c) { return c.integral(); }

Value lookup_table(FunctionCall& c) { return c.table(); }

Value transpose(FunctionCall& c) { return c.algebra().transpose(c.arg(0), c.where()); }

Value cross(FunctionCall& c) {
  ExprPool& P = c.pool();
  const Value a = c.vector_arg(0, 3, "the first argument"), b = c.vector_arg(1, 3, "the second argument");
  auto k = [&](std::size_t i, std::size_t j) { return P.sub(P.mul(a.e[i], b.e[j]), P.mul(a.e[j], b.e[i])); };
  return Value::matrix(3, 1, {k(1, 2), k(2, 0), k(0, 1)});
}

// dot(a, b) and norm(v) = sqrt(dot(v, v)).
Value dot_or_norm(FunctionCall& c) {
  ExprPool& P = c.pool();
  const bool dot = c.name() == "dot";
  Value a, b;
  if (dot) {
    a = c.vector_arg(0, 0, "the first argument");
    b = c.vector_arg(1, a.rows, "the second argument");
  } else {
    a = b = c.vector_arg(0, 0, "the argument");
  }
  ExprId s = P.zero();
  for (std::size_t i = 0; i < a.e.size(); ++i) s = P.add(s, P.mul(a.e[i], b.e[i]));
  return Value::scalar(dot ? s : P.unary(Op::Sqrt, s));
}

Value skew(FunctionCall& c) {
  ExprPool& P = c.pool();
  const Value v = c.vector_arg(0, 3, "the argument");
  const ExprId z = P.zero();
  const ExprId x = v.e[0], y = v.e[1], w = v.e[2];
  // skew(v) * u == cross(v, u)
  return Value::matrix(3, 3, {z, P.neg(w), y, w, z, P.neg(x), P.neg(y), x, z});
}

// eye(n), zeros(rows[, cols]), ones(rows[, cols]).
Value constant_matrix(FunctionCall& c) {
  ExprPool& P = c.pool();
  const std::string& f = c.name();
  const int r = c.size_arg(0);
  const int cols = c.count() > 1 ? c.size_arg(1) : (f == "eye" ? r : 1);
  Value m = Value::matrix(r, cols, {});
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < cols; ++j) m.e.push_back(f == "ones" || (f == "eye" && i == j) ? P.one() : P.zero());
  return m;
}

Value diag(FunctionCall& c) {
  ExprPool& P = c.pool();
  std::vector<ExprId> d;
  if (c.count() == 1) {
    d = c.vector_arg(0, 0, "the argument").e;
  } else {
    for (std::size_t i = 0; i < c.count(); ++i) {
      const Value v = c.arg(i);
      c.algebra().require_scalar(v, "argument " + std::to_string(i + 1) + " of diag", c.loc(i));
      d.push_back(v.e[0]);
    }
  }
  const int k = static_cast<int>(d.size());
  Value m = Value::matrix(k, k, {});
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) m.e.push_back(i == j ? d[static_cast<std::size_t>(i)] : P.zero());
  return m;
}

// hcat (side by side, equal rows) and vcat (stacked, equal columns).
Value concatenate(FunctionCall& c) {
  const bool horizontal = c.name() == "hcat";
  std::vector<Value> parts;
  for (std::size_t i = 0; i < c.count(); ++i) {
    parts.push_back(c.arg(i));
    c.algebra().require_numeric(parts.back(), "argument " + std::to_string(i + 1) + " of " + c.name(), c.loc(i));
    const bool ok = horizontal ? parts.back().rows == parts[0].rows : parts.back().cols == parts[0].cols;
    if (!ok)
      throw SourceError(c.loc(i), "found " + shape_text(parts.back()) + " in " + c.name() + ", expected " +
                                      (horizontal ? std::to_string(parts[0].rows) + " rows"
                                                  : std::to_string(parts[0].cols) + " columns") +
                                      " like its first argument");
  }
  if (!horizontal) {
    Value m = Value::matrix(0, parts[0].cols, {});
    for (const auto& p : parts) {
      m.rows += p.rows;
      m.e.insert(m.e.end(), p.e.begin(), p.e.end());
    }
    return m;
  }
  int cols = 0;
  for (const auto& p : parts) cols += p.cols;
  Value m = Value::matrix(parts[0].rows, cols, {});
  for (int i = 0; i < m.rows; ++i)
    for (const auto& p : parts)
      for (int j = 0; j < p.cols; ++j) m.e.push_back(p.at(i, j));
  return m;
}

Value trace(FunctionCall& c) {
  ExprPool& P = c.pool();
  const Value m = c.square_arg(0, 1 << 20);
  ExprId s = P.zero();
  for (int i = 0; i < m.rows; ++i) s = P.add(s, m.at(i, i));
  return Value::scalar(s);
}

// det(M) and inv(M) of a 1x1, 2x2 or 3x3 matrix, by cofactor expansion: exact and small
// for the sizes mechanics needs.
Value det_or_inv(FunctionCall& c) {
  ExprPool& P = c.pool();
  const Value m = c.square_arg(0, 3);
  auto a = [&](int i, int j) { return m.at(i, j); };
  auto minor2 = [&](int r0, int r1, int c0, int c1) {
    return P.sub(P.mul(a(r0, c0), a(r1, c1)), P.mul(a(r0, c1), a(r1, c0)));
  };
  std::vector<ExprId> cof;
  ExprId det;
  if (m.rows == 1) {
    cof = {P.one()};
    det = a(0, 0);
  } else if (m.rows == 2) {
    cof = {a(1, 1), P.neg(a(1, 0)), P.neg(a(0, 1)), a(0, 0)};
    det = minor2(0, 1, 0, 1);
  } else {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int r0 = i == 0 ? 1 : 0, r1 = i == 2 ? 1 : 2, c0 = j == 0 ? 1 : 0, c1 = j == 2 ? 1 : 2;
        const ExprId mn = minor2(r0, r1, c0, c1);
        cof.push_back((i + j) % 2 ? P.neg(mn) : mn);
      }
    det = P.add(P.add(P.mul(a(0, 0), cof[0]), P.mul(a(0, 1), cof[1])), P.mul(a(0, 2), cof[2]));
  }
  if (c.name() == "det") return Value::scalar(det);
  if (P.is_const(det, 0.0)) throw SourceError(c.loc(0), "found a singular matrix in inv(), expected an invertible one");
  const int k = m.rows;
  Value r = Value::matrix(k, k, {});
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)  // inverse = adjugate / det, adjugate = transposed cofactors
      r.e.push_back(P.div(cof[static_cast<std::size_t>(j * k + i)], det));
  return r;
}

// rotx, roty, rotz: the rotation about one axis by an angle in rad.
Value rotation(FunctionCall& c) {
  ExprPool& P = c.pool();
  const Value a = c.arg(0);
  c.algebra().require_scalar(a, "the angle of " + c.name(), c.loc(0));
  const ExprId co = P.unary(Op::Cos, a.e[0]), s = P.unary(Op::Sin, a.e[0]);
  const ExprId z = P.zero(), o = P.one(), ms = P.neg(s);
  if (c.name() == "rotx") return Value::matrix(3, 3, {o, z, z, z, co, ms, z, s, co});
  if (c.name() == "roty") return Value::matrix(3, 3, {co, z, s, z, o, z, ms, z, co});
  return Value::matrix(3, 3, {co, ms, z, s, co, z, z, z, o});
}

// rows(M), cols(M): a shape as a number.
Value dimension(FunctionCall& c) {
  const Value v = c.arg(0);
  c.algebra().require_numeric(v, "the argument of " + c.name(), c.loc(0));
  return Value::scalar(c.pool().constant(c.name() == "rows" ? v.rows : v.cols));
}

const std::map<std::string, Builtin>& builtins() {
  static const std::map<std::string, Builtin> table = [] {
    std::map<std::string, Builtin> t;
    for (const auto& [name, op] : elementwise_functions()) t[name] = {1, 1, name + "(x)", elementwise};
    for (const char* f : {"atan2", "min", "max"}) t[f] = {2, 2, std::string(f) + "(a, b)", scalar_binary};
    t["if"] = {3, 3, "if(condition, value if true, value if false)", conditional};
    t["der"] = {1, 1, "der(x)", der};
    t["integral"] = {0, kAny, "", integral};  // integral() checks its own arguments
    t["table"] = {4, 5, "table(file, x column, y column, x) or table(file, x column, y column, x, \"cubic\")",
                  lookup_table};
    t["transpose"] = {1, 1, "transpose(M)", transpose};
    t["cross"] = {2, 2, "cross(a, b) of two 3-vectors", cross};
    t["dot"] = {2, 2, "dot(a, b) of two vectors of one length", dot_or_norm};
    t["norm"] = {1, 1, "norm(v) of a vector", dot_or_norm};
    t["skew"] = {1, 1, "skew(v) of a 3-vector", skew};
    t["eye"] = {1, 1, "eye(n)", constant_matrix};
    for (const char* f : {"zeros", "ones"})
      t[f] = {1, 2, std::string(f) + "(rows) or " + f + "(rows, cols)", constant_matrix};
    t["diag"] = {1, kAny, "diag(v) of a vector or diag(a, b, ...) of scalars", diag};
    for (const char* f : {"hcat", "vcat"}) t[f] = {1, kAny, std::string(f) + "(a, b, ...)", concatenate};
    t["trace"] = {1, 1, "trace(M) of a square matrix", trace};
    for (const char* f : {"det", "inv"}) t[f] = {1, 1, std::string(f) + "(M) of a 1x1, 2x2 or 3x3 matrix", det_or_inv};
    for (const char* f : {"rotx", "roty", "rotz"}) t[f] = {1, 1, std::string(f) + "(angle in rad)", rotation};
    for (const char* f : {"rows", "cols"}) t[f] = {1, 1, std::string(f) + "(M)", dimension};
    return t;
  }();
  return table;
}

}  // namespace

Value Elaborator::eval_call(const Expr& e, Instance& scope) {
  FunctionCall call(*this, e, scope);
  const auto it = builtins().find(e.text);
  if (it == builtins().end()) return call.registry_call();
  const Builtin& b = it->second;
  const std::size_t n = call.count();
  if (n < b.min_args || n > b.max_args)
    throw SourceError(e.loc, "found " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") + " to " + e.text +
                                 ", expected " + b.signature);
  return b.evaluate(call);
}

}  // namespace bondsim::graph::detail

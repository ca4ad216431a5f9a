// The language's own functions: elementwise math, if(), der(), integral(), and the
// matrix algebra 3D mechanics needs (cross, skew, dot, norm, eye, diag, hcat, vcat,
// inv, det, rotx/roty/rotz, ...).  Unknown names go to the builtin registry.
#include <map>

#include "diagnostics/source_error.h"
#include "bondsim/graph/elaborator.h"

namespace bondsim::graph::detail {

using dae::Op;

namespace {

const std::map<std::string, Op>& elementwise_functions() {
  static const std::map<std::string, Op> table = {
      {"sqrt", Op::Sqrt}, {"exp", Op::Exp},   {"log", Op::Log},   {"sin", Op::Sin},
      {"cos", Op::Cos},   {"tan", Op::Tan},   {"asin", Op::Asin}, {"acos", Op::Acos},
      {"atan", Op::Atan}, {"sinh", Op::Sinh}, {"cosh", Op::Cosh}, {"tanh", Op::Tanh},
      {"abs", Op::Abs},   {"sign", Op::Sign}};
  return table;
}

}  // namespace

Value Elaborator::eval_call(const Expr& e, Instance& scope) {
  ExprPool& P = sys_.pool;
  const std::string& f = e.text;
  const std::size_t n = e.args.size();
  auto arity = [&](std::size_t lo, std::size_t hi, const char* signature) {
    if (n < lo || n > hi)
      throw SourceError(e.loc, "found " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") + " to " + f +
                                  ", expected " + signature);
  };
  auto arg = [&](std::size_t i) { return eval(*e.args[i], scope); };
  auto loc = [&](std::size_t i) { return lang::first_loc(*e.args[i]); };
  auto vector_arg = [&](std::size_t i, int len, const char* what) {
    Value v = arg(i);
    alg_.require_numeric(v, std::string(what) + " of " + f, loc(i));
    if (v.cols != 1 || (len > 0 && v.rows != len))
      throw SourceError(loc(i), "found " + shape_text(v) + " as " + what + " of " + f + ", expected " +
                                   (len > 0 ? shape_text(len, 1) : std::string("a vector")));
    return v;
  };
  auto square_arg = [&](std::size_t i, int max_n) {
    Value v = arg(i);
    alg_.require_numeric(v, "the argument of " + f, loc(i));
    if (v.rows != v.cols || v.rows > max_n)
      throw SourceError(loc(i), "found " + shape_text(v) + " as the argument of " + f + ", expected a square matrix"
                               " of size 1 to " + std::to_string(max_n));
    return v;
  };
  auto size_arg = [&](std::size_t i) { return eval_int(*e.args[i], scope, "a size argument of " + f, 1); };

  if (auto it = elementwise_functions().find(f); it != elementwise_functions().end()) {
    arity(1, 1, (f + "(x)").c_str());
    return alg_.map(it->second, arg(0), e.loc);
  }
  if (f == "atan2" || f == "min" || f == "max") {
    arity(2, 2, (f + "(a, b)").c_str());
    const Value a = arg(0), b = arg(1);
    alg_.require_scalar(a, "the first argument of " + f, loc(0));
    alg_.require_scalar(b, "the second argument of " + f, loc(1));
    const Op op = f == "atan2" ? Op::Atan2 : f == "min" ? Op::Min : Op::Max;
    return Value::scalar(P.binary(op, a.e[0], b.e[0]));
  }
  if (f == "if") {
    arity(3, 3, "if(condition, value if true, value if false)");
    return alg_.select(arg(0), arg(1), arg(2), e.loc);
  }
  if (f == "der") {
    arity(1, 1, "der(x)");
    const Value v = arg(0);
    alg_.require_numeric(v, "the argument of der", loc(0));
    Value r = Value::matrix(v.rows, v.cols, {});
    try {
      for (ExprId x : v.e) r.e.push_back(ddt_(x));
    } catch (const std::domain_error&) {
      throw SourceError(loc(0), "found der() of an expression that already contains der(), expected a "
                               "first derivative (introduce a variable for the rate)");
    }
    return r;
  }
  if (f == "integral") return integral(e, scope);
  if (f == "transpose") {
    arity(1, 1, "transpose(M)");
    return alg_.transpose(arg(0), e.loc);
  }
  if (f == "cross") {
    arity(2, 2, "cross(a, b) of two 3-vectors");
    const Value a = vector_arg(0, 3, "the first argument"), b = vector_arg(1, 3, "the second argument");
    auto c = [&](int i, int j) { return P.sub(P.mul(a.e[static_cast<std::size_t>(i)], b.e[static_cast<std::size_t>(j)]),
                                              P.mul(a.e[static_cast<std::size_t>(j)], b.e[static_cast<std::size_t>(i)])); };
    return Value::matrix(3, 1, {c(1, 2), c(2, 0), c(0, 1)});
  }
  if (f == "dot" || f == "norm") {
    Value a, b;
    if (f == "dot") {
      arity(2, 2, "dot(a, b) of two vectors of one length");
      a = vector_arg(0, 0, "the first argument");
      b = vector_arg(1, a.rows, "the second argument");
    } else {
      arity(1, 1, "norm(v) of a vector");
      a = b = vector_arg(0, 0, "the argument");
    }
    ExprId s = P.zero();
    for (std::size_t i = 0; i < a.e.size(); ++i) s = P.add(s, P.mul(a.e[i], b.e[i]));
    return Value::scalar(f == "dot" ? s : P.unary(Op::Sqrt, s));
  }
  if (f == "skew") {
    arity(1, 1, "skew(v) of a 3-vector");
    const Value v = vector_arg(0, 3, "the argument");
    const ExprId z = P.zero();
    const ExprId x = v.e[0], y = v.e[1], w = v.e[2];
    // skew(v) * u == cross(v, u)
    return Value::matrix(3, 3, {z, P.neg(w), y, w, z, P.neg(x), P.neg(y), x, z});
  }
  if (f == "eye" || f == "zeros" || f == "ones") {
    if (f == "eye") arity(1, 1, "eye(n)");
    else arity(1, 2, (f + "(rows) or " + f + "(rows, cols)").c_str());
    const int r = size_arg(0);
    const int c = n > 1 ? size_arg(1) : (f == "eye" ? r : 1);
    Value m = Value::matrix(r, c, {});
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j)
        m.e.push_back(f == "ones" || (f == "eye" && i == j) ? P.one() : P.zero());
    return m;
  }
  if (f == "diag") {
    if (n == 0) arity(1, 1, "diag(v) of a vector or diag(a, b, ...) of scalars");
    std::vector<ExprId> d;
    if (n == 1) {
      d = vector_arg(0, 0, "the argument").e;
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        const Value v = arg(i);
        alg_.require_scalar(v, "argument " + std::to_string(i + 1) + " of diag", loc(i));
        d.push_back(v.e[0]);
      }
    }
    const int k = static_cast<int>(d.size());
    Value m = Value::matrix(k, k, {});
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) m.e.push_back(i == j ? d[static_cast<std::size_t>(i)] : P.zero());
    return m;
  }
  if (f == "hcat" || f == "vcat") {
    if (n == 0) arity(1, 64, (f + "(a, b, ...)").c_str());
    std::vector<Value> parts;
    for (std::size_t i = 0; i < n; ++i) {
      parts.push_back(arg(i));
      alg_.require_numeric(parts.back(), "argument " + std::to_string(i + 1) + " of " + f, loc(i));
      const bool ok = f == "hcat" ? parts.back().rows == parts[0].rows : parts.back().cols == parts[0].cols;
      if (!ok)
        throw SourceError(loc(i), "found " + shape_text(parts.back()) + " in " + f + ", expected " +
                                     (f == "hcat" ? std::to_string(parts[0].rows) + " rows"
                                                  : std::to_string(parts[0].cols) + " columns") +
                                     " like its first argument");
    }
    if (f == "vcat") {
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
  if (f == "trace") {
    arity(1, 1, "trace(M) of a square matrix");
    const Value m = square_arg(0, 1 << 20);
    ExprId s = P.zero();
    for (int i = 0; i < m.rows; ++i) s = P.add(s, m.at(i, i));
    return Value::scalar(s);
  }
  if (f == "det" || f == "inv") {
    arity(1, 1, (f + "(M) of a 1x1, 2x2 or 3x3 matrix").c_str());
    const Value m = square_arg(0, 3);
    auto a = [&](int i, int j) { return m.at(i, j); };
    auto minor2 = [&](int r0, int r1, int c0, int c1) {
      return P.sub(P.mul(a(r0, c0), a(r1, c1)), P.mul(a(r0, c1), a(r1, c0)));
    };
    // Cofactor expansion: exact and small for the sizes mechanics needs.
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
    if (f == "det") return Value::scalar(det);
    if (P.is_const(det, 0.0)) throw SourceError(loc(0), "found a singular matrix in inv(), expected an invertible one");
    const int k = m.rows;
    Value r = Value::matrix(k, k, {});
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j)  // inverse = adjugate / det, adjugate = transposed cofactors
        r.e.push_back(P.div(cof[static_cast<std::size_t>(j * k + i)], det));
    return r;
  }
  if (f == "rotx" || f == "roty" || f == "rotz") {
    arity(1, 1, (f + "(angle in rad)").c_str());
    const Value a = arg(0);
    alg_.require_scalar(a, "the angle of " + f, loc(0));
    const ExprId c = P.unary(Op::Cos, a.e[0]), s = P.unary(Op::Sin, a.e[0]);
    const ExprId z = P.zero(), o = P.one(), ms = P.neg(s);
    if (f == "rotx") return Value::matrix(3, 3, {o, z, z, z, c, ms, z, s, c});
    if (f == "roty") return Value::matrix(3, 3, {c, z, s, z, o, z, ms, z, c});
    return Value::matrix(3, 3, {c, ms, z, s, c, z, z, z, o});
  }
  if (f == "rows" || f == "cols") {
    arity(1, 1, (f + "(M)").c_str());
    const Value v = arg(0);
    alg_.require_numeric(v, "the argument of " + f, loc(0));
    return Value::scalar(P.constant(f == "rows" ? v.rows : v.cols));
  }
  return registry_call(e, scope);
}

}  // namespace bondsim::graph::detail

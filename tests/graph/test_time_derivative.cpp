// The total time derivative der() of expressions: along a known trajectory y(t), the
// symbolic d/dt f(t, y(t)) evaluated with y' = dy/dt must match a central difference
// of f(t, y(t)).  Step h = 1e-5: the difference's truncation error is ~h^2 f''' ~ 1e-10
// and its rounding ~1e-16/h ~ 1e-11, so 1e-8 is a safe bound that still catches any
// wrong derivative rule (those are off by O(1)).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "bondsim/dae/expr.h"
#include "bondsim/dae/derivative.h"

namespace {

using bondsim::dae::ExprId;
using bondsim::dae::ExprPool;
using bondsim::dae::Op;

// y0(t) = sin(2t) + 1.5, y1(t) = exp(-t/3) + 0.2  (both stay inside every domain below)
double y0(double t) { return std::sin(2 * t) + 1.5; }
double y1(double t) { return std::exp(-t / 3) + 0.2; }
double dy0(double t) { return 2 * std::cos(2 * t); }
double dy1(double t) { return -std::exp(-t / 3) / 3; }

using Build = std::function<ExprId(ExprPool&, ExprId, ExprId, ExprId)>;

// Sample times: y0 - 1.5 = sin(2t) and y0 - 2 y1 both change sign among them, three or
// more times on each side and never closer to zero than 0.09, far beyond the step h.
constexpr double kTimes[] = {0.1, 0.7, 1.3, 1.9, 2.3, 2.9, 3.4, 4.1};
// Each piece of a piecewise rule (abs, min, max, if) must be sampled this often, or a
// wrong rule for the piece never seen passes.
constexpr int kMinSamplesPerPiece = 3;

// piece, if given, builds the expression whose sign picks the piece of f.
void check(const Build& build, const char* what, const Build& piece = nullptr) {
  ExprPool P;
  const ExprId a = P.var(0), b = P.var(1), t = P.time();
  const ExprId f = build(P, a, b, t);
  bondsim::dae::Differentiator ddt = bondsim::dae::model_time_derivative(P);
  const ExprId df = ddt.derivative(f);
  const ExprId s = piece ? piece(P, a, b, t) : P.zero();
  int below = 0, above = 0;
  for (double tt : kTimes) {
    const double h = 1e-5;
    auto at = [&](ExprId e, double time) {
      const double y[2] = {y0(time), y1(time)};
      return bondsim::dae::evaluate(P, e, time, y, nullptr, nullptr);
    };
    const double y[2] = {y0(tt), y1(tt)}, yp[2] = {dy0(tt), dy1(tt)};
    const double symbolic = bondsim::dae::evaluate(P, df, tt, y, yp, nullptr);
    const double numeric = (at(f, tt + h) - at(f, tt - h)) / (2 * h);
    EXPECT_NEAR(symbolic, numeric, 1e-8) << what << " at t = " << tt;
    ++(at(s, tt) < 0 ? below : above);
  }
  if (piece) {
    EXPECT_GE(below, kMinSamplesPerPiece) << what << ": too few samples on the negative piece";
    EXPECT_GE(above, kMinSamplesPerPiece) << what << ": too few samples on the positive piece";
  }
}

TEST(TimeDerivative, EveryOperatorAgainstCentralDifferences) {
  check([](ExprPool& P, ExprId a, ExprId b, ExprId) { return P.mul(a, b); }, "a*b");
  check([](ExprPool& P, ExprId a, ExprId b, ExprId) { return P.div(a, b); }, "a/b");
  check([](ExprPool& P, ExprId a, ExprId b, ExprId) { return P.sub(P.neg(a), b); }, "-a-b");
  check([](ExprPool& P, ExprId a, ExprId, ExprId t) { return P.add(P.mul(t, t), a); }, "t^2+a");
  check([](ExprPool& P, ExprId a, ExprId, ExprId) { return P.binary(Op::Pow, a, P.constant(3.5)); }, "a^3.5");
  check([](ExprPool& P, ExprId a, ExprId b, ExprId) { return P.binary(Op::Pow, a, b); }, "a^b");
  for (Op op : {Op::Sqrt, Op::Exp, Op::Log, Op::Sin, Op::Cos, Op::Atan, Op::Sinh, Op::Cosh, Op::Tanh})
    check([op](ExprPool& P, ExprId a, ExprId, ExprId) { return P.unary(op, a); }, bondsim::dae::op_name(op));
  // tan of a/2: a runs over (0.5, 2.5), which would cross tan's pole at pi/2.
  check([](ExprPool& P, ExprId a, ExprId, ExprId) { return P.unary(Op::Tan, P.mul(P.constant(0.5), a)); }, "tan");
  for (Op op : {Op::Asin, Op::Acos})  // b stays in (0.2, 1.2): scale into (-1, 1)
    check([op](ExprPool& P, ExprId, ExprId b, ExprId) { return P.unary(op, P.mul(P.constant(0.7), b)); },
          bondsim::dae::op_name(op));
  check([](ExprPool& P, ExprId a, ExprId b, ExprId) { return P.binary(Op::Atan2, a, b); }, "atan2");
  // Piecewise rules on both of their pieces: abs of a negative argument, min and max
  // taking either operand, if() taking either branch, sign() on either side of zero.
  const Build a_minus_1_5 = [](ExprPool& P, ExprId a, ExprId, ExprId) { return P.sub(a, P.constant(1.5)); };
  const Build a_minus_2b = [](ExprPool& P, ExprId a, ExprId b, ExprId) {
    return P.sub(a, P.mul(P.constant(2), b));
  };
  check([&](ExprPool& P, ExprId a, ExprId b, ExprId t) { return P.unary(Op::Abs, a_minus_1_5(P, a, b, t)); },
        "abs", a_minus_1_5);
  check([](ExprPool& P, ExprId a, ExprId b, ExprId) { return P.binary(Op::Min, a, P.mul(P.constant(2), b)); },
        "min", a_minus_2b);
  check([](ExprPool& P, ExprId a, ExprId b, ExprId) { return P.binary(Op::Max, a, P.mul(P.constant(2), b)); },
        "max", a_minus_2b);
  check([](ExprPool& P, ExprId a, ExprId b, ExprId) {
    return P.select(P.binary(Op::Gt, a, P.constant(1.5)), P.mul(a, a), P.unary(Op::Sin, b));
  }, "if", a_minus_1_5);
  check([&](ExprPool& P, ExprId a, ExprId b, ExprId t) {
    return P.mul(P.unary(Op::Sign, a_minus_1_5(P, a, b, t)), a);
  }, "sign(a - 1.5)*a", a_minus_1_5);
}

TEST(TimeDerivative, InputsAreConstantDerIsRejectedConditionsAreNotDifferentiated) {
  ExprPool P;
  bondsim::dae::Differentiator ddt = bondsim::dae::model_time_derivative(P);
  EXPECT_EQ(ddt.derivative(P.input(0)), P.zero());
  EXPECT_EQ(ddt.derivative(P.constant(4)), P.zero());
  EXPECT_EQ(ddt.derivative(P.var(3)), P.der(3));
  EXPECT_THROW(ddt.derivative(P.mul(P.der(0), P.var(1))), std::domain_error);
  // An if() condition is held fixed inside a mode and never differentiated, so a der()
  // in it is no second derivative: if(x' > 0, x^2, x)' = if(x' > 0, 2 x x', x').
  const ExprId x = P.var(0), cond = P.binary(Op::Gt, P.der(0), P.zero());
  const ExprId numeric_cond = P.der(0);  // if(x', ...): a number as the condition
  EXPECT_EQ(ddt.derivative(P.select(cond, P.mul(x, x), x)),
            P.select(cond, P.add(P.mul(P.der(0), x), P.mul(x, P.der(0))), P.der(0)));
  EXPECT_EQ(ddt.derivative(P.select(numeric_cond, P.unary(Op::Sin, x), x)),
            P.select(numeric_cond, P.mul(P.unary(Op::Cos, x), P.der(0)), P.der(0)));
}

}  // namespace

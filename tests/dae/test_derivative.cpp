// Symbolic differentiation (dae/derivative.h) against central differences of the
// recursive evaluator, for every elementary function, and the total time derivative
// along a known trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

#include "bondsim/dae/derivative.h"

using namespace bondsim::dae;

namespace {

// Central difference of f at x with step h: error h^2 f'''/6 + eps |f| / h.  With
// h = 1e-5 and the smooth, O(1) functions below both terms are below 1e-9, so 1e-7
// (relative to 1 + |f'|) separates a right derivative from a wrong one by orders of
// magnitude without flaking.
constexpr double kStep = 1e-5;
constexpr double kTol = 1e-7;
// A central difference straddles a kink (abs, min, max, if) only where the switching
// expression s is within kStep * |grad s| of zero; |grad s| < 5 on the sample box, so
// samples with |s| < 1e-3 are left out and every other one sees a smooth piece.
constexpr double kKinkGap = 1e-3;
// Each piece of a piecewise rule must be sampled this often, or a wrong rule for the
// piece never seen passes.
constexpr int kMinSamplesPerPiece = 4;

double eval_at(const ExprPool& p, ExprId e, double t, double x0, double x1, double dx0) {
  const double y[2] = {x0, x1};
  const double yp[1] = {dx0};
  return evaluate(p, e, t, y, yp, nullptr);
}

struct Case {
  const char* name;
  ExprId e;
  // For a piecewise rule: the expression whose sign picks the piece.
  std::optional<ExprId> piece{};
};

}  // namespace

TEST(Derivative, PartialsOfEveryOperatorMatchCentralDifferences) {
  ExprPool p;
  const ExprId x = p.var(0), y = p.var(1), dx = p.der(0), t = p.time();
  auto c = [&](double v) { return p.constant(v); };
  // Arguments kept inside each function's domain for the sample box below.
  const ExprId pos = p.add(c(2.0), p.mul(x, x));  // >= 2
  const ExprId small = p.mul(c(0.3), p.unary(Op::Sin, y));  // in [-0.3, 0.3]
  std::vector<Case> cases = {
      {"add", p.add(x, y)},
      {"sub", p.sub(x, p.mul(c(3.0), y))},
      {"mul", p.mul(p.mul(x, y), dx)},
      {"div", p.div(p.add(x, t), pos)},
      {"pow const", p.binary(Op::Pow, pos, c(2.5))},
      {"pow var", p.binary(Op::Pow, pos, p.mul(c(0.5), y))},
      {"neg", p.neg(p.mul(x, dx))},
      {"sqrt", p.unary(Op::Sqrt, pos)},
      {"exp", p.unary(Op::Exp, p.mul(x, y))},
      {"log", p.unary(Op::Log, pos)},
      {"sin", p.unary(Op::Sin, p.mul(x, t))},
      {"cos", p.unary(Op::Cos, p.add(x, dx))},
      {"tan", p.unary(Op::Tan, small)},
      {"asin", p.unary(Op::Asin, small)},
      {"acos", p.unary(Op::Acos, small)},
      {"atan", p.unary(Op::Atan, p.mul(x, y))},
      {"atan2", p.binary(Op::Atan2, y, pos)},
      {"sinh", p.unary(Op::Sinh, y)},
      {"cosh", p.unary(Op::Cosh, p.mul(x, dx))},
      {"tanh", p.unary(Op::Tanh, p.sub(x, y))},
      // Piecewise rules, with arguments that change sign on the box: abs of a negative
      // argument, min and max taking either operand, and if() taking either branch.
      {"abs", p.unary(Op::Abs, p.sub(p.mul(x, dx), y)), p.sub(p.mul(x, dx), y)},
      {"min", p.binary(Op::Min, p.mul(x, t), y), p.sub(p.mul(x, t), y)},
      {"max", p.binary(Op::Max, p.mul(x, t), y), p.sub(p.mul(x, t), y)},
      {"select",
       p.select(p.binary(Op::Gt, p.mul(x, y), c(0.1)), p.mul(p.mul(x, x), t),
                p.mul(p.unary(Op::Sin, y), dx)),
       p.sub(p.mul(x, y), c(0.1))},
      {"nested", p.div(p.unary(Op::Sin, p.mul(x, y)), p.unary(Op::Sqrt, pos))},
  };
  PartialDerivatives d(p);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (const Case& k : cases) {
    const ExprId ddx = d.partial(k.e, x), ddy = d.partial(k.e, y);
    const ExprId dddx = d.partial(k.e, dx), ddt = d.partial(k.e, t);
    int below = 0, above = 0;
    for (int trial = 0; trial < 20; ++trial) {
      const double T = u(rng), X = u(rng), Y = u(rng), DX = u(rng);
      if (k.piece) {
        const double s = eval_at(p, *k.piece, T, X, Y, DX);
        if (std::fabs(s) < kKinkGap) continue;
        ++(s < 0 ? below : above);
      }
      auto f = [&](double tt, double xx, double yy, double dd) {
        return eval_at(p, k.e, tt, xx, yy, dd);
      };
      const double fd[4] = {
          (f(T, X + kStep, Y, DX) - f(T, X - kStep, Y, DX)) / (2 * kStep),
          (f(T, X, Y + kStep, DX) - f(T, X, Y - kStep, DX)) / (2 * kStep),
          (f(T, X, Y, DX + kStep) - f(T, X, Y, DX - kStep)) / (2 * kStep),
          (f(T + kStep, X, Y, DX) - f(T - kStep, X, Y, DX)) / (2 * kStep)};
      const ExprId sym[4] = {ddx, ddy, dddx, ddt};
      for (int i = 0; i < 4; ++i) {
        const double s = eval_at(p, sym[i], T, X, Y, DX);
        EXPECT_NEAR(s, fd[i], kTol * (1 + std::fabs(fd[i])))
            << k.name << " d/d" << "xyvt"[i] << " at t=" << T << " x=" << X << " y=" << Y;
      }
    }
    if (k.piece) {
      EXPECT_GE(below, kMinSamplesPerPiece) << k.name << ": too few samples on the negative piece";
      EXPECT_GE(above, kMinSamplesPerPiece) << k.name << ": too few samples on the positive piece";
    }
  }
}

TEST(Derivative, PiecewiseConstantPartsHaveZeroDerivative) {
  ExprPool p;
  const ExprId x = p.var(0);
  PartialDerivatives d(p);
  for (Op op : {Op::Lt, Op::Le, Op::Gt, Op::Ge})
    EXPECT_EQ(d.partial(p.binary(op, x, p.constant(1.0)), x), p.zero()) << op_name(op);
  EXPECT_EQ(d.partial(p.unary(Op::Sign, x), x), p.zero());
  EXPECT_EQ(d.partial(p.unary(Op::Not, p.binary(Op::Lt, x, p.zero())), x), p.zero());
  // Leaves that do not occur give an exact zero, so Jacobian sparsity is exact.
  EXPECT_EQ(d.partial(p.unary(Op::Sin, x), p.var(1)), p.zero());
  // The derivative of a Select keeps the condition: if(x > 0, x^2, -x) -> if(x > 0, 2x, -1).
  const ExprId cond = p.binary(Op::Gt, x, p.zero());
  const ExprId e = p.select(cond, p.mul(x, x), p.neg(x));
  const ExprId de = d.partial(e, x);
  ASSERT_EQ(p.node(de).op, Op::Select);
  EXPECT_EQ(p.node(de).a, cond);
  const double yneg[1] = {-2.0}, ypos[1] = {3.0};
  EXPECT_DOUBLE_EQ(evaluate(p, de, 0, ypos, nullptr, nullptr), 6.0);
  EXPECT_DOUBLE_EQ(evaluate(p, de, 0, yneg, nullptr, nullptr), -1.0);
}

TEST(Derivative, TotalTimeDerivativeAlongATrajectory) {
  // Extended numbering as index reduction uses it: Var(0) = x, Var(1) = x', Var(2) = x''.
  ExprPool p;
  const ExprId x = p.var(0), xd = p.var(1), t = p.time();
  Differentiator ddt(p, [&](ExprId leaf) {
    const Node& n = p.node(leaf);
    if (n.op == Op::Time) return p.one();
    return p.var(n.a + 1);
  });
  // F = sin(x) * x' + t * x^2 / (1 + x'^2)
  const ExprId F = p.add(p.mul(p.unary(Op::Sin, x), xd),
                         p.div(p.mul(t, p.mul(x, x)), p.add(p.one(), p.mul(xd, xd))));
  const ExprId dF = ddt.derivative(F);
  const ExprId d2F = ddt.derivative(dF);
  // Trajectory x(t) = sin(2t) + t^2 with its exact derivatives up to order 4.
  auto traj = [](double tt, double* v) {
    v[0] = std::sin(2 * tt) + tt * tt;
    v[1] = 2 * std::cos(2 * tt) + 2 * tt;
    v[2] = -4 * std::sin(2 * tt) + 2;
    v[3] = -8 * std::cos(2 * tt);
  };
  auto along = [&](ExprId e, double tt) {
    double v[4];
    traj(tt, v);
    return evaluate(p, e, tt, v, nullptr, nullptr);
  };
  for (double T : {-0.7, 0.1, 0.9, 1.6}) {
    const double fd1 = (along(F, T + kStep) - along(F, T - kStep)) / (2 * kStep);
    EXPECT_NEAR(along(dF, T), fd1, kTol * (1 + std::fabs(fd1))) << "t=" << T;
    const double fd2 = (along(dF, T + kStep) - along(dF, T - kStep)) / (2 * kStep);
    EXPECT_NEAR(along(d2F, T), fd2, kTol * (1 + std::fabs(fd2))) << "t=" << T;
  }
}

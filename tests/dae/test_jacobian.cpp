// The analytic iteration matrix dF/dy + cj dF/dy' (dae/compiled.h) against central
// differences of the compiled residual at random points, including the entries the
// sparsity pattern leaves out (they must be zero).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bondsim/dae/analysis.h"
#include "bondsim/dae/compiled.h"
#include "tests/dae/system_builder.h"

using namespace bondsim::dae;
using bondsim::test::SystemBuilder;

namespace {

// A nonlinear index-1 DAE with a mode-held relation, five unknowns, dense-ish coupling.
System nonlinear_dae() {
  SystemBuilder b;
  const ExprId x0 = b.unknown("x0", 0.1, true), x1 = b.unknown("x1", 0.2, true);
  const ExprId x2 = b.unknown("x2"), x3 = b.unknown("x3"), x4 = b.unknown("x4", 0.3, true);
  b.eq(b.der(x0), b.mul(b.fn(Op::Sin, x1), x2));
  b.eq(b.mul(b.add(b.c(2.0), b.fn(Op::Cos, x0)), b.der(x1)),
       b.sub(b.mul(x0, x0), b.fn(Op::Exp, b.neg(x3))));
  // x2 given implicitly (it appears twice), so explicit elimination keeps it.
  b.eq(b.add(x2, b.mul(b.c(0.1), b.fn(Op::Sin, x2))),
       b.div(b.fn(Op::Tanh, b.add(x0, x4)), b.add(b.c(1.0), b.mul(x1, x1))));
  b.eq(b.add(b.mul(x3, b.mul(x3, x3)), x3), b.add(b.t(), b.mul(x4, b.der(x0))));
  b.eq(b.der(x4), b.select(b.bin(Op::Gt, x0, b.c(0.0)), b.mul(b.c(-2.0), b.mul(x4, x2)),
                           b.fn(Op::Sqrt, b.add(b.c(1.0), b.mul(x1, x1)))));
  return b.take();
}

}  // namespace

TEST(Jacobian, MatchesCentralDifferencesOfTheResidualAtRandomPoints) {
  const CompiledDae m(analyse(nonlinear_dae()));
  const std::size_t n = m.size();
  ASSERT_EQ(n, 5u);
  TapeWorkspace residual_ws(m.residual()), jacobian_ws(m.jacobian());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // Step and tolerance as in test_derivative.cpp: h = 1e-6 keeps the truncation error
  // (h^2 |F'''|) and the rounding error (eps |F| / h) below 1e-9 for these O(1) terms.
  constexpr double h = 1e-6, tol = 1e-7;
  for (int trial = 0; trial < 25; ++trial) {
    std::vector<double> y(n), yp(n);
    for (std::size_t i = 0; i < n; ++i) {
      y[i] = u(rng);
      yp[i] = u(rng);
    }
    const double t = u(rng), cj = 10.0 * (1.0 + u(rng));
    const double modes[1] = {trial % 2 ? 1.0 : 0.0};
    auto residual = [&](const std::vector<double>& yy, const std::vector<double>& yyp) {
      residual_ws.run({t, yy.data(), yyp.data(), nullptr, modes});
      std::vector<double> F(n);
      for (std::size_t i = 0; i < n; ++i) F[i] = residual_ws.root(i);
      return F;
    };
    std::vector<double> dense(n * n, 0.0);
    jacobian_ws.run({t, y.data(), yp.data(), nullptr, modes});
    for (const JacobianEntry& e : m.jacobian_entries()) {
      double v = 0.0;
      if (e.dy != JacobianEntry::kZero) v += jacobian_ws[e.dy];
      if (e.dyp != JacobianEntry::kZero) v += cj * jacobian_ws[e.dyp];
      dense[e.row * n + e.col] = v;
    }
    for (std::size_t j = 0; j < n; ++j) {
      auto yplus = y, yminus = y, ypplus = yp, ypminus = yp;
      yplus[j] += h;
      yminus[j] -= h;
      ypplus[j] += h;
      ypminus[j] -= h;
      const auto Fyp = residual(yplus, yp), Fym = residual(yminus, yp);
      const auto Fdp = residual(y, ypplus), Fdm = residual(y, ypminus);
      for (std::size_t i = 0; i < n; ++i) {
        const double fd = (Fyp[i] - Fym[i]) / (2 * h) + cj * (Fdp[i] - Fdm[i]) / (2 * h);
        EXPECT_NEAR(dense[i * n + j], fd, tol * (1.0 + std::fabs(fd)))
            << "entry (" << i << "," << j << ") trial " << trial;
      }
    }
  }
}

TEST(Jacobian, PatternIsCompressedColumnOrdered) {
  const CompiledDae m(analyse(nonlinear_dae()));
  const auto& entries = m.jacobian_entries();
  const auto& starts = m.column_starts();
  ASSERT_EQ(starts.size(), m.size() + 1);
  EXPECT_EQ(static_cast<std::size_t>(starts.back()), entries.size());
  for (std::size_t c = 0; c < m.size(); ++c)
    for (auto k = starts[c]; k < starts[c + 1]; ++k) {
      EXPECT_EQ(entries[static_cast<std::size_t>(k)].col, c);
      if (k > starts[c]) {
        EXPECT_LT(entries[static_cast<std::size_t>(k - 1)].row,
                  entries[static_cast<std::size_t>(k)].row);
      }
    }
}

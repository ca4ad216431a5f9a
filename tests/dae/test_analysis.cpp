// The whole analysis (dae/analysis.h) on a bond-graph shaped system: what reaches the
// solver, and outputs of eliminated unknowns still evaluate to the right values.
#include <gtest/gtest.h>

#include "bondsim/dae/analysis.h"
#include "bondsim/dae/compiled.h"
#include "diagnostics/source_error.h"
#include "tests/dae/system_builder.h"

using namespace bondsim::dae;
using bondsim::test::SystemBuilder;

TEST(Analysis, MassSpringDamperBondGraphShrinksToItsTwoStates) {
  // Se -> 1-junction -> I (m), C (k), R (c): every bond has an effort and a flow.
  SystemBuilder b;
  const ExprId p = b.unknown("I.p", 0.0, true), q = b.unknown("C.q", 0.1, true);
  const ExprId eS = b.unknown("Se.e"), fS = b.unknown("Se.f");
  const ExprId eI = b.unknown("I.e"), fI = b.unknown("I.f");
  const ExprId eC = b.unknown("C.e"), fC = b.unknown("C.f");
  const ExprId eR = b.unknown("R.e"), fR = b.unknown("R.f");
  b.eq(eS, b.c(1.5), "Se");
  b.eq(fI, fS, "j1 flow");
  b.eq(fC, fS, "j1 flow");
  b.eq(fR, fS, "j1 flow");
  b.eq(eS, b.add(b.add(eI, eC), eR), "j1 effort");
  b.eq(eI, b.der(p), "I");
  b.eq(fI, b.div(p, b.c(2.0)), "I");
  b.eq(fC, b.der(q), "C");
  b.eq(eC, b.div(q, b.c(0.25)), "C");
  b.eq(eR, b.mul(b.c(0.3), fR), "R");
  b.output("x_m", q);
  b.output("v_mps", fR);           // an eliminated unknown
  b.output("F_spring_N", eC);
  b.output("a_mps2", b.div(b.der(p), b.c(2.0)));
  const IndexOneDae d = analyse(b.take());
  // Aliases: Se.e = 1.5; I.f, C.f, R.f = Se.f; I.e = der(p); Se.f = der(q).  Then the
  // explicit ones: C.e = q / 0.25, R.e = 0.3 der(q).  Left: p and q, two equations.
  EXPECT_EQ(d.stats.aliases, 6u);
  EXPECT_EQ(d.stats.explicit_eliminated, 2u);
  ASSERT_EQ(d.unknowns.size(), 2u);
  EXPECT_EQ(d.equations.size(), 2u);
  EXPECT_EQ(d.constraints.size(), 0u);
  std::size_t states = 0;
  for (const auto& u : d.unknowns) states += u.differential ? 1 : 0;
  EXPECT_EQ(states, 2u);

  const CompiledDae m(d);
  // On a consistent point: p = 0.4 (v = 0.2), q = 0.1 (F = 0.4), R.e = 0.06.
  // der(q) = v = 0.2; der(p) = 1.5 - 0.4 - 0.06 = 1.04.
  std::vector<double> y(2), yp(2, 0.0);
  auto slot = [&](const std::string& name) {
    for (std::size_t i = 0; i < d.unknowns.size(); ++i)
      if (d.unknowns[i].name == name) return i;
    ADD_FAILURE() << "no unknown " << name;
    return std::size_t{0};
  };
  y[slot("I.p")] = 0.4;
  y[slot("C.q")] = 0.1;
  yp[slot("I.p")] = 1.04;
  yp[slot("C.q")] = 0.2;
  TapeWorkspace residual(m.residual());
  residual.run({0.0, y.data(), yp.data(), nullptr, nullptr});
  for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(residual.root(i), 0.0, 1e-15) << d.equations[i].origin;
  TapeWorkspace outputs(m.outputs());
  outputs.run({0.0, y.data(), yp.data(), nullptr, nullptr});
  EXPECT_DOUBLE_EQ(outputs.root(0), 0.1);
  EXPECT_DOUBLE_EQ(outputs.root(1), 0.2);
  EXPECT_DOUBLE_EQ(outputs.root(2), 0.4);
  EXPECT_DOUBLE_EQ(outputs.root(3), 1.04 / 2.0);
}

TEST(Analysis, OutputOfADerivativeTheSystemDoesNotHaveIsAModelError) {
  SystemBuilder b;
  const ExprId q = b.unknown("q", 1.0, true), f = b.unknown("f");
  b.eq(f, b.der(q));                 // f is an alias of der(q): der(f) would be q''
  b.eq(f, b.neg(b.mul(q, q)));
  b.output("df", b.der(f));
  System sys = b.take();
  sys.outputs[0].where = {"m.bgm", 7, 9};
  try {
    analyse(sys);
    FAIL() << "expected a SourceError";
  } catch (const bondsim::SourceError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("m.bgm:7:9: error: output df uses der()", 0), 0u)
        << e.what();
  }
}

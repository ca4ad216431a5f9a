// The compiled tape (dae/tape.h) against the recursive evaluator on random DAGs, and
// mode-held relations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bondsim/dae/substitute.h"
#include "bondsim/dae/tape.h"

using namespace bondsim::dae;

namespace {

// Random expression DAG over 3 unknowns, 3 derivatives, 1 input and t, with operands
// kept in each function's domain (guards like 1 + a^2), so every value is finite.
std::vector<ExprId> random_dag(ExprPool& p, std::mt19937& rng, int nodes) {
  std::vector<ExprId> pool_ids = {p.var(0), p.var(1), p.var(2), p.der(0), p.der(1),
                                  p.der(2), p.input(0), p.time(), p.constant(0.75)};
  auto pick = [&] {
    std::uniform_int_distribution<std::size_t> d(0, pool_ids.size() - 1);
    return pool_ids[d(rng)];
  };
  std::uniform_int_distribution<int> which(0, 13);
  for (int i = 0; i < nodes; ++i) {
    const ExprId a = pick(), b = pick();
    const ExprId pos = p.add(p.one(), p.mul(b, b));
    ExprId e = a;
    switch (which(rng)) {
      case 0: e = p.add(a, b); break;
      case 1: e = p.sub(a, b); break;
      case 2: e = p.mul(a, b); break;
      case 3: e = p.div(a, pos); break;
      case 4: e = p.unary(Op::Sin, a); break;
      case 5: e = p.unary(Op::Cos, a); break;
      case 6: e = p.unary(Op::Sqrt, pos); break;
      case 7: e = p.unary(Op::Log, pos); break;
      case 8: e = p.unary(Op::Tanh, a); break;
      case 9: e = p.binary(Op::Atan2, a, pos); break;
      case 10: e = p.binary(Op::Max, a, b); break;
      case 11: e = p.select(p.binary(Op::Lt, a, b), a, p.neg(b)); break;
      case 12: e = p.binary(Op::Pow, pos, p.constant(1.5)); break;
      default: e = p.unary(Op::Abs, p.sub(a, b)); break;
    }
    pool_ids.push_back(e);
  }
  return std::vector<ExprId>(pool_ids.end() - 10, pool_ids.end());
}

}  // namespace

TEST(Tape, MatchesRecursiveEvaluationOnRandomDags) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int dag = 0; dag < 50; ++dag) {
    ExprPool p;
    const std::vector<ExprId> roots = random_dag(p, rng, 60);
    const Tape tape(p, roots);
    TapeWorkspace ws(tape);
    for (int point = 0; point < 5; ++point) {
      const double y[3] = {u(rng), u(rng), u(rng)}, yp[3] = {u(rng), u(rng), u(rng)};
      const double in[1] = {u(rng)};
      const double t = u(rng);
      ws.run({t, y, yp, in, nullptr});
      for (std::size_t r = 0; r < roots.size(); ++r) {
        // Same IEEE operations in the same order: the results agree to the bit.
        EXPECT_EQ(ws.root(r), evaluate(p, roots[r], t, y, yp, in))
            << "dag " << dag << " root " << r;
      }
    }
  }
}

TEST(Tape, ModeHeldRelationsReadTheModeNotTheirOperands) {
  ExprPool p;
  const ExprId x = p.var(0);
  const ExprId rel = p.binary(Op::Gt, x, p.zero());
  const ExprId e = p.select(rel, p.mul(p.constant(10.0), x), p.neg(x));
  const ExprId roots[1] = {e};
  const Tape tape(p, roots, ModeMap{{rel, 0}});
  TapeWorkspace ws(tape);
  const double y[1] = {2.0};
  const double held_false[1] = {0.0}, held_true[1] = {1.0};
  ws.run({0.0, y, nullptr, nullptr, held_false});
  EXPECT_EQ(ws.root(0), -2.0);  // x > 0 is true, but the mode says false
  ws.run({0.0, y, nullptr, nullptr, held_true});
  EXPECT_EQ(ws.root(0), 20.0);
}

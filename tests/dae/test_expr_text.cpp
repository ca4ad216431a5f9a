// The infix text of an expression (ExprPool::to_string), whole and bounded: the bounded
// text is the whole text's start, and a DAG whose tree is far too long to write out
// still gives its start.
#include <gtest/gtest.h>

#include <string>

#include "bondsim/dae/expr.h"

using namespace bondsim::dae;

namespace {

std::string name_leaf(Op op, std::uint32_t i) {
  return std::string(op == Op::Der ? "dx" : "x") + std::to_string(i);
}

// e_0 = sin(x0) * der(x1) - 2.5, e_{k+1} = e_k / (e_k + x0): each level doubles the tree.
// (The pool orders the operands of + and * by node id: der(x1) * sin(x0), x0 + e_k.)
ExprId doubling(ExprPool& p, int levels) {
  ExprId e = p.sub(p.mul(p.unary(Op::Sin, p.var(0)), p.der(1)), p.constant(2.5));
  for (int k = 0; k < levels; ++k) e = p.div(e, p.add(e, p.var(0)));
  return e;
}

}  // namespace

TEST(ExprText, WholeTextOfASmallExpression) {
  ExprPool p;
  EXPECT_EQ(p.to_string(doubling(p, 1), name_leaf),
            "(((dx1 * sin(x0)) - 2.5) / (x0 + ((dx1 * sin(x0)) - 2.5)))");
}

TEST(ExprText, BoundedTextIsTheStartOfTheWholeText) {
  ExprPool p;
  const ExprId e = doubling(p, 10);  // about 40 kB of text
  const std::string whole = p.to_string(e, name_leaf);
  for (std::size_t limit : {0u, 1u, 17u, 240u, 241u, 5000u}) {
    const std::string start = p.to_string(e, name_leaf, limit);
    EXPECT_GE(start.size(), limit);
    EXPECT_EQ(start, whole.substr(0, start.size())) << limit;
  }
  EXPECT_EQ(p.to_string(e, name_leaf, whole.size() + 10), whole);
}

TEST(ExprText, BoundedTextOfAnExponentialTree) {
  ExprPool p;
  const ExprId e = doubling(p, 60);  // 2^60 leaves written out as a tree
  const std::string start = p.to_string(e, name_leaf, 241);
  // It stops within one leaf's or operator's text past the limit.
  EXPECT_GE(start.size(), 241u);
  EXPECT_LT(start.size(), 241u + 16u);
  EXPECT_EQ(start.substr(0, 8), "((((((((");
}

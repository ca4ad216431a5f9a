#include "bondsim/dae/derivative.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace bondsim::dae {

Differentiator::Differentiator(ExprPool& pool, LeafDerivative leaf_derivative)
    : pool_(pool), leaf_derivative_(std::move(leaf_derivative)) {}

ExprId Differentiator::derivative(ExprId root) {
  // Iterative post-order: junction sums over hundreds of bonds make deep DAGs, and a
  // recursion per node would tie the depth of the stack to the model size.
  if (auto it = memo_.find(root); it != memo_.end()) return it->second;
  std::vector<std::pair<ExprId, bool>> stack{{root, false}};
  while (!stack.empty()) {
    auto [e, children_done] = stack.back();
    stack.pop_back();
    if (memo_.count(e)) continue;
    const Node& n = pool_.node(e);
    const int k = arity(n.op);
    // Relations, logic and sign are piecewise constant: no need to visit operands.
    const bool flat = is_relation(n.op) || n.op == Op::And || n.op == Op::Or ||
                      n.op == Op::Not || n.op == Op::Sign;
    if (flat) {
      memo_.emplace(e, pool_.zero());
      continue;
    }
    if (k == 0 || children_done) {
      memo_.emplace(e, rule(e));
      continue;
    }
    stack.push_back({e, true});
    const ExprId kids[3] = {n.a, n.b, n.c};
    // A Select's condition is held fixed inside a mode: only its branches are needed.
    const int first = n.op == Op::Select ? 1 : 0;
    for (int i = first; i < k; ++i)
      if (!memo_.count(kids[i])) stack.push_back({kids[i], false});
  }
  return memo_.at(root);
}

// The derivative of node e, given the memoised derivatives of its operands.
ExprId Differentiator::rule(ExprId e) {
  ExprPool& p = pool_;
  const Node n = p.node(e);  // copy: building nodes may reallocate the pool
  switch (n.op) {
    case Op::Const: return p.zero();
    case Op::Time: case Op::Var: case Op::Der: case Op::Input: return leaf_derivative_(e);
    case Op::Select: return p.select(n.a, memo_.at(n.b), memo_.at(n.c));
    case Op::Table: return p.mul(p.table(n.b, n.c + 1, n.a), memo_.at(n.a));
    default: break;
  }
  const ExprId a = n.a, b = n.b;
  const ExprId da = memo_.at(a);
  const ExprId db = arity(n.op) >= 2 ? memo_.at(b) : p.zero();
  const ExprId zero = p.zero();
  auto sq = [&](ExprId x) { return p.mul(x, x); };
  switch (n.op) {
    case Op::Add: return p.add(da, db);
    case Op::Sub: return p.sub(da, db);
    case Op::Neg: return p.neg(da);
    case Op::Mul: return p.add(p.mul(da, b), p.mul(a, db));
    case Op::Div:
      // (da - (a/b) db) / b reuses the quotient node e = a/b.
      if (db == zero) return p.div(da, b);
      return p.div(p.sub(da, p.mul(e, db)), b);
    case Op::Pow:
      if (p.is_const(b)) {
        const double c = p.node(b).value;
        return p.mul(p.mul(p.constant(c), p.binary(Op::Pow, a, p.constant(c - 1.0))), da);
      }
      // d(a^b) = a^b (db log a + b da / a)
      return p.mul(e, p.add(p.mul(db, p.unary(Op::Log, a)), p.div(p.mul(b, da), a)));
    case Op::Sqrt: return da == zero ? zero : p.div(da, p.mul(p.constant(2.0), e));
    case Op::Exp: return p.mul(e, da);
    case Op::Log: return p.div(da, a);
    case Op::Sin: return p.mul(p.unary(Op::Cos, a), da);
    case Op::Cos: return p.neg(p.mul(p.unary(Op::Sin, a), da));
    case Op::Tan: return p.mul(p.add(p.one(), sq(e)), da);
    case Op::Asin: return p.div(da, p.unary(Op::Sqrt, p.sub(p.one(), sq(a))));
    case Op::Acos: return p.neg(p.div(da, p.unary(Op::Sqrt, p.sub(p.one(), sq(a)))));
    case Op::Atan: return p.div(da, p.add(p.one(), sq(a)));
    case Op::Atan2:  // atan2(y = a, x = b)
      return p.div(p.sub(p.mul(b, da), p.mul(a, db)), p.add(sq(a), sq(b)));
    case Op::Sinh: return p.mul(p.unary(Op::Cosh, a), da);
    case Op::Cosh: return p.mul(p.unary(Op::Sinh, a), da);
    case Op::Tanh: return p.mul(p.sub(p.one(), sq(e)), da);
    case Op::Abs: return p.mul(p.unary(Op::Sign, a), da);
    case Op::Sign: return zero;
    case Op::Min: return p.select(p.binary(Op::Le, a, b), da, db);
    case Op::Max: return p.select(p.binary(Op::Ge, a, b), da, db);
    case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge:
    case Op::And: case Op::Or: case Op::Not:
      return zero;
    default: break;
  }
  throw std::logic_error(std::string("derivative: unhandled operator ") + op_name(n.op));
}

Differentiator model_time_derivative(ExprPool& pool) {
  ExprPool* p = &pool;
  return Differentiator(pool, [p](ExprId leaf) {
    const Node n = p->node(leaf);
    switch (n.op) {
      case Op::Time: return p->one();
      case Op::Var: return p->der(n.a);
      case Op::Input: return p->zero();
      default: break;
    }
    throw std::domain_error("der() of an expression that already contains der()");
  });
}

ExprId PartialDerivatives::partial(ExprId e, ExprId leaf) {
  auto it = by_leaf_.find(leaf);
  if (it == by_leaf_.end()) {
    ExprPool* pool = &pool_;
    it = by_leaf_
             .emplace(leaf, Differentiator(pool_, [leaf, pool](ExprId x) {
                        return x == leaf ? pool->one() : pool->zero();
                      }))
             .first;
  }
  return it->second.derivative(e);
}

}  // namespace bondsim::dae

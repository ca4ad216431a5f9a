#include "bondsim/graph/time_derivative.h"

#include <stdexcept>

namespace bondsim::graph {

using dae::ExprId;
using dae::Op;

ExprId TimeDerivative::operator()(ExprId id) {
  if (auto it = memo_.find(id); it != memo_.end()) return it->second;
  const dae::Node n = pool_.node(id);  // copy: the pool grows below
  auto& P = pool_;
  auto d = [this](ExprId x) { return (*this)(x); };
  ExprId r = P.zero();
  switch (n.op) {
    case Op::Const: case Op::Input: break;
    case Op::Time: r = P.one(); break;
    case Op::Var: r = P.der(n.a); break;
    case Op::Der: throw std::domain_error("der() of an expression that already contains der()");
    case Op::Add: r = P.add(d(n.a), d(n.b)); break;
    case Op::Sub: r = P.sub(d(n.a), d(n.b)); break;
    case Op::Neg: r = P.neg(d(n.a)); break;
    case Op::Mul: r = P.add(P.mul(d(n.a), n.b), P.mul(n.a, d(n.b))); break;
    case Op::Div:  // (a/b)' = a'/b - a b'/b^2
      r = P.sub(P.div(d(n.a), n.b), P.div(P.mul(id, d(n.b)), n.b));
      break;
    case Op::Pow:
      if (P.is_const(n.b)) {
        const ExprId e1 = P.constant(P.node(n.b).value - 1.0);
        r = P.mul(P.mul(n.b, P.binary(Op::Pow, n.a, e1)), d(n.a));
      } else {  // (a^b)' = a^b (b' log a + b a'/a)
        r = P.mul(id, P.add(P.mul(d(n.b), P.unary(Op::Log, n.a)),
                            P.div(P.mul(n.b, d(n.a)), n.a)));
      }
      break;
    case Op::Sqrt: r = P.div(d(n.a), P.mul(P.constant(2.0), id)); break;
    case Op::Exp: r = P.mul(id, d(n.a)); break;
    case Op::Log: r = P.div(d(n.a), n.a); break;
    case Op::Sin: r = P.mul(P.unary(Op::Cos, n.a), d(n.a)); break;
    case Op::Cos: r = P.neg(P.mul(P.unary(Op::Sin, n.a), d(n.a))); break;
    case Op::Tan: {
      const ExprId c = P.unary(Op::Cos, n.a);
      r = P.div(d(n.a), P.mul(c, c));
      break;
    }
    case Op::Asin: case Op::Acos: {
      const ExprId s = P.unary(Op::Sqrt, P.sub(P.one(), P.mul(n.a, n.a)));
      r = P.div(d(n.a), s);
      if (n.op == Op::Acos) r = P.neg(r);
      break;
    }
    case Op::Atan: r = P.div(d(n.a), P.add(P.one(), P.mul(n.a, n.a))); break;
    case Op::Atan2:  // atan2(a, b)' = (b a' - a b') / (a^2 + b^2)
      r = P.div(P.sub(P.mul(n.b, d(n.a)), P.mul(n.a, d(n.b))),
                P.add(P.mul(n.a, n.a), P.mul(n.b, n.b)));
      break;
    case Op::Sinh: r = P.mul(P.unary(Op::Cosh, n.a), d(n.a)); break;
    case Op::Cosh: r = P.mul(P.unary(Op::Sinh, n.a), d(n.a)); break;
    case Op::Tanh: r = P.mul(P.sub(P.one(), P.mul(id, id)), d(n.a)); break;
    case Op::Abs: r = P.mul(P.unary(Op::Sign, n.a), d(n.a)); break;
    case Op::Sign: break;
    case Op::Min: r = P.select(P.binary(Op::Le, n.a, n.b), d(n.a), d(n.b)); break;
    case Op::Max: r = P.select(P.binary(Op::Ge, n.a, n.b), d(n.a), d(n.b)); break;
    case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge: case Op::And: case Op::Or: case Op::Not:
      break;
    case Op::Select: r = P.select(n.a, d(n.b), d(n.c)); break;
  }
  memo_.emplace(id, r);
  return r;
}

}  // namespace bondsim::graph

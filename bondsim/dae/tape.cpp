#include "bondsim/dae/tape.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace bondsim::dae {

namespace {

Tape::Code code_of(Op op) {
  switch (op) {
    case Op::Var: return Tape::Code::Var;
    case Op::Der: return Tape::Code::Der;
    case Op::Input: return Tape::Code::Input;
    case Op::Time: return Tape::Code::Time;
    case Op::Add: return Tape::Code::Add;
    case Op::Sub: return Tape::Code::Sub;
    case Op::Mul: return Tape::Code::Mul;
    case Op::Div: return Tape::Code::Div;
    case Op::Pow: return Tape::Code::Pow;
    case Op::Neg: return Tape::Code::Neg;
    case Op::Sqrt: return Tape::Code::Sqrt;
    case Op::Exp: return Tape::Code::Exp;
    case Op::Log: return Tape::Code::Log;
    case Op::Sin: return Tape::Code::Sin;
    case Op::Cos: return Tape::Code::Cos;
    case Op::Tan: return Tape::Code::Tan;
    case Op::Asin: return Tape::Code::Asin;
    case Op::Acos: return Tape::Code::Acos;
    case Op::Atan: return Tape::Code::Atan;
    case Op::Atan2: return Tape::Code::Atan2;
    case Op::Sinh: return Tape::Code::Sinh;
    case Op::Cosh: return Tape::Code::Cosh;
    case Op::Tanh: return Tape::Code::Tanh;
    case Op::Abs: return Tape::Code::Abs;
    case Op::Sign: return Tape::Code::Sign;
    case Op::Min: return Tape::Code::Min;
    case Op::Max: return Tape::Code::Max;
    case Op::Lt: return Tape::Code::Lt;
    case Op::Le: return Tape::Code::Le;
    case Op::Gt: return Tape::Code::Gt;
    case Op::Ge: return Tape::Code::Ge;
    case Op::And: return Tape::Code::And;
    case Op::Or: return Tape::Code::Or;
    case Op::Not: return Tape::Code::Not;
    case Op::Select: return Tape::Code::Select;
    case Op::Const: break;
  }
  throw std::logic_error(std::string("tape: no instruction for ") + op_name(op));
}

}  // namespace

Tape::Tape(const ExprPool& pool, std::span<const ExprId> roots, const ModeMap& modes) {
  // Reachable nodes; a mode-held relation is a leaf (its operands are not needed).
  std::vector<ExprId> order;
  std::unordered_map<ExprId, std::uint32_t> slot;
  {
    std::vector<bool> seen(pool.size(), false);
    std::vector<ExprId> stack(roots.begin(), roots.end());
    while (!stack.empty()) {
      const ExprId e = stack.back();
      stack.pop_back();
      if (seen[e]) continue;
      seen[e] = true;
      order.push_back(e);
      if (modes.count(e)) continue;
      const Node& n = pool.node(e);
      const int k = arity(n.op);
      if (k >= 1) stack.push_back(n.a);
      if (k >= 2) stack.push_back(n.b);
      if (k >= 3) stack.push_back(n.c);
    }
  }
  std::sort(order.begin(), order.end());  // operands before users
  slot.reserve(order.size());
  for (ExprId e : order) {
    const auto s = static_cast<std::uint32_t>(constants_.size());
    slot.emplace(e, s);
    const Node& n = pool.node(e);
    constants_.push_back(n.op == Op::Const ? n.value : 0.0);
  }
  for (ExprId e : order) {
    const Node& n = pool.node(e);
    if (n.op == Op::Const) continue;
    Instr in{};
    in.dst = slot.at(e);
    if (auto m = modes.find(e); m != modes.end()) {
      in.code = Code::Mode;
      in.a = m->second;
    } else if (arity(n.op) == 0) {
      in.code = code_of(n.op);
      in.a = n.a;
    } else {
      in.code = code_of(n.op);
      const int k = arity(n.op);
      in.a = slot.at(n.a);
      if (k >= 2) in.b = slot.at(n.b);
      if (k >= 3) in.c = slot.at(n.c);
    }
    code_.push_back(in);
  }
  for (ExprId r : roots) roots_.push_back(slot.at(r));
}

void Tape::run(const EvalPoint& at, double* s) const {
  for (const Instr& in : code_) {
    double& d = s[in.dst];
    switch (in.code) {
      case Code::Var: d = at.y[in.a]; break;
      case Code::Der: d = at.yp[in.a]; break;
      case Code::Input: d = at.u[in.a]; break;
      case Code::Time: d = at.t; break;
      case Code::Mode: d = at.modes[in.a]; break;
      case Code::Add: d = s[in.a] + s[in.b]; break;
      case Code::Sub: d = s[in.a] - s[in.b]; break;
      case Code::Mul: d = s[in.a] * s[in.b]; break;
      case Code::Div: d = s[in.a] / s[in.b]; break;
      case Code::Pow: d = std::pow(s[in.a], s[in.b]); break;
      case Code::Neg: d = -s[in.a]; break;
      case Code::Sqrt: d = std::sqrt(s[in.a]); break;
      case Code::Exp: d = std::exp(s[in.a]); break;
      case Code::Log: d = std::log(s[in.a]); break;
      case Code::Sin: d = std::sin(s[in.a]); break;
      case Code::Cos: d = std::cos(s[in.a]); break;
      case Code::Tan: d = std::tan(s[in.a]); break;
      case Code::Asin: d = std::asin(s[in.a]); break;
      case Code::Acos: d = std::acos(s[in.a]); break;
      case Code::Atan: d = std::atan(s[in.a]); break;
      case Code::Atan2: d = std::atan2(s[in.a], s[in.b]); break;
      case Code::Sinh: d = std::sinh(s[in.a]); break;
      case Code::Cosh: d = std::cosh(s[in.a]); break;
      case Code::Tanh: d = std::tanh(s[in.a]); break;
      case Code::Abs: d = std::fabs(s[in.a]); break;
      case Code::Sign: d = s[in.a] > 0 ? 1.0 : (s[in.a] < 0 ? -1.0 : 0.0); break;
      case Code::Min: d = std::fmin(s[in.a], s[in.b]); break;
      case Code::Max: d = std::fmax(s[in.a], s[in.b]); break;
      case Code::Lt: d = s[in.a] < s[in.b] ? 1.0 : 0.0; break;
      case Code::Le: d = s[in.a] <= s[in.b] ? 1.0 : 0.0; break;
      case Code::Gt: d = s[in.a] > s[in.b] ? 1.0 : 0.0; break;
      case Code::Ge: d = s[in.a] >= s[in.b] ? 1.0 : 0.0; break;
      case Code::And: d = (s[in.a] != 0.0 && s[in.b] != 0.0) ? 1.0 : 0.0; break;
      case Code::Or: d = (s[in.a] != 0.0 || s[in.b] != 0.0) ? 1.0 : 0.0; break;
      case Code::Not: d = s[in.a] == 0.0 ? 1.0 : 0.0; break;
      case Code::Select: d = s[in.a] != 0.0 ? s[in.b] : s[in.c]; break;
    }
  }
}

}  // namespace bondsim::dae

#include "bondsim/dae/tape.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "bondsim/dae/table.h"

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
    case Op::Table: return Tape::Code::Table;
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
  std::unordered_map<ExprId, std::uint32_t> level;
  level.reserve(order.size());
  std::vector<std::pair<std::uint32_t, Instr>> staged;  // (level, instruction)
  for (ExprId e : order) {
    const Node& n = pool.node(e);
    if (n.op == Op::Const) {
      level.emplace(e, 0);
      continue;
    }
    Instr in{};
    in.dst = slot.at(e);
    std::uint32_t lv = 0;
    if (auto m = modes.find(e); m != modes.end()) {
      in.code = Code::Mode;
      in.a = m->second;
    } else if (arity(n.op) == 0) {
      in.code = code_of(n.op);
      in.a = n.a;
      if (n.op == Op::Var) var_reads_.push_back(n.a);
      if (n.op == Op::Der) der_reads_.push_back(n.a);
    } else {
      in.code = code_of(n.op);
      const int k = arity(n.op);
      in.a = slot.at(n.a);
      lv = level.at(n.a);
      if (n.op == Op::Table) {  // b: the table, c: the derivative order
        in.b = n.b;
        in.c = n.c;
        tables_ = pool.tables();
      } else if (k >= 2) {
        in.b = slot.at(n.b);
        lv = std::max(lv, level.at(n.b));
      }
      if (k >= 3) {
        in.c = slot.at(n.c);
        lv = std::max(lv, level.at(n.c));
      }
      ++lv;
    }
    level.emplace(e, lv);
    staged.emplace_back(lv, in);
  }
  // Operands are always on a lower level, so this order keeps every dependency.
  std::stable_sort(staged.begin(), staged.end(), [](const auto& x, const auto& y) {
    if (x.first != y.first) return x.first < y.first;
    return x.second.code < y.second.code;
  });
  for (std::size_t i = 0; i < staged.size(); ++i) {
    const Instr& in = staged[i].second;
    if (i == 0 || staged[i - 1].first != staged[i].first || staged[i - 1].second.code != in.code)
      blocks_.push_back({in.code, static_cast<std::uint32_t>(code_.size()), 0});
    code_.push_back(in);
    blocks_.back().end = static_cast<std::uint32_t>(code_.size());
  }
  for (ExprId r : roots) roots_.push_back(slot.at(r));
  std::sort(var_reads_.begin(), var_reads_.end());
  std::sort(der_reads_.begin(), der_reads_.end());
}

// One loop per block; EACH(expr) runs expr for every instruction `in` of the block.
#define EACH(expr)                                                      \
  for (const Instr* in = first; in != last; ++in) s[in->dst] = (expr); \
  break

void Tape::run(const EvalPoint& at, double* s) const {
  const Instr* base = code_.data();
  for (const Block& blk : blocks_) {
    const Instr* first = base + blk.begin;
    const Instr* last = base + blk.end;
    switch (blk.code) {
      case Code::Var: EACH(at.y[in->a]);
      case Code::Der: EACH(at.yp[in->a]);
      case Code::Input: EACH(at.u[in->a]);
      case Code::Time: EACH(at.t);
      case Code::Mode: EACH(at.modes[in->a]);
      case Code::Add: EACH(s[in->a] + s[in->b]);
      case Code::Sub: EACH(s[in->a] - s[in->b]);
      case Code::Mul: EACH(s[in->a] * s[in->b]);
      case Code::Div: EACH(s[in->a] / s[in->b]);
      case Code::Pow: EACH(std::pow(s[in->a], s[in->b]));
      case Code::Neg: EACH(-s[in->a]);
      case Code::Sqrt: EACH(std::sqrt(s[in->a]));
      case Code::Exp: EACH(std::exp(s[in->a]));
      case Code::Log: EACH(std::log(s[in->a]));
      case Code::Sin: EACH(std::sin(s[in->a]));
      case Code::Cos: EACH(std::cos(s[in->a]));
      case Code::Tan: EACH(std::tan(s[in->a]));
      case Code::Asin: EACH(std::asin(s[in->a]));
      case Code::Acos: EACH(std::acos(s[in->a]));
      case Code::Atan: EACH(std::atan(s[in->a]));
      case Code::Atan2: EACH(std::atan2(s[in->a], s[in->b]));
      case Code::Sinh: EACH(std::sinh(s[in->a]));
      case Code::Cosh: EACH(std::cosh(s[in->a]));
      case Code::Tanh: EACH(std::tanh(s[in->a]));
      case Code::Abs: EACH(std::fabs(s[in->a]));
      case Code::Sign: EACH(s[in->a] > 0 ? 1.0 : (s[in->a] < 0 ? -1.0 : 0.0));
      case Code::Min: EACH(std::fmin(s[in->a], s[in->b]));
      case Code::Max: EACH(std::fmax(s[in->a], s[in->b]));
      case Code::Lt: EACH(s[in->a] < s[in->b] ? 1.0 : 0.0);
      case Code::Le: EACH(s[in->a] <= s[in->b] ? 1.0 : 0.0);
      case Code::Gt: EACH(s[in->a] > s[in->b] ? 1.0 : 0.0);
      case Code::Ge: EACH(s[in->a] >= s[in->b] ? 1.0 : 0.0);
      case Code::And: EACH((s[in->a] != 0.0 && s[in->b] != 0.0) ? 1.0 : 0.0);
      case Code::Or: EACH((s[in->a] != 0.0 || s[in->b] != 0.0) ? 1.0 : 0.0);
      case Code::Not: EACH(s[in->a] == 0.0 ? 1.0 : 0.0);
      case Code::Select: EACH(s[in->a] != 0.0 ? s[in->b] : s[in->c]);
      case Code::Table: EACH(tables_[in->b]->value(s[in->a], in->c));
    }
  }
}

#undef EACH

}  // namespace bondsim::dae

// Named bonds: `bond NAME: a -> b;` names one bond, whose effort NAME.e and flow NAME.f
// (in the direction of its half-arrow) can be read like a sensor and output.
#include "bondsim/graph/elaborator.h"
#include "diagnostics/source_error.h"

namespace bondsim::graph::detail {

void Elaborator::declare_named_bond(Instance& inst, const Stmt& s) {
  Symbol sym;
  sym.kind = Symbol::Kind::Bond;
  sym.loc = s.name_loc;
  sym.stmt = &s;
  declare_symbol(inst, s.name, std::move(sym));
}

Value Elaborator::named_bond_value(int edge, const std::string& field, const std::string& text, const SourceLoc& loc) {
  if (field != "e" && field != "f")
    throw SourceError(loc, "found member '" + field + "' of bond " + text + ", expected e or f");
  if (edge < 0 || stage_ == Stage::Structure) throw NotYet{};
  const Edge& ed = edges_[static_cast<std::size_t>(edge)];
  if (ed.bond < 0) throw NotYet{};
  NetBond& b = bonds_[static_cast<std::size_t>(ed.bond)];
  ensure_bond_vars(b);
  // The merged bond may run against this segment: its flow is then negated (the effort
  // is common).
  const bool effort = field == "e";
  const std::vector<std::uint32_t>& vars = effort ? b.e : b.f;
  Value v = Value::matrix(static_cast<int>(vars.size()), 1, {});
  for (auto i : vars) {
    const ExprId x = sys_.pool.var(i);
    v.e.push_back(effort || ed.sign > 0 ? x : sys_.pool.neg(x));
  }
  return v;
}

}  // namespace bondsim::graph::detail

// Bond variables and the port quantities elements see.  Every bond carries an effort
// and a flow vector; an element reads them in its own reference direction (into I, C,
// R and a TF/GY's p1; out of Se, Sf and a TF/GY's p2; into a component through a port
// unless it is declared `out`): the effort as is, the flow negated when the bond's
// half-arrow points the other way.
#include <stdexcept>

#include "diagnostics/source_error.h"
#include "bondsim/graph/elaborator.h"

namespace bondsim::graph::detail {

namespace {

// True if the element's reference power direction at `slot` is into the element.
bool reference_in(Kind k, int slot) {
  switch (k) {
    case Kind::Se: case Kind::Sf: return false;
    case Kind::TF: case Kind::GY: case Kind::MTF: case Kind::MGY: return slot == 0;
    default: return true;
  }
}

}  // namespace

void Elaborator::ensure_bond_vars(NetBond& b) {
  if (b.vars) return;
  const int dim = dim_of(b.dim_class);
  if (dim == 0) {
    if (stage_ == Stage::Final) throw std::logic_error("bond without a dimension in the final stage");
    throw NotYet{};
  }
  const Domain* d = domain_of(b.domain_class);
  b.e = new_vars(b.name + ".e", dim, 1, d ? d->effort : "", {}, false, b.loc);
  b.f = new_vars(b.name + ".f", dim, 1, d ? d->flow : "", {}, false, b.loc);
  b.vars = true;
}

namespace {
Value vars_value(ExprPool& P, const std::vector<std::uint32_t>& ids, int sign) {
  Value v = Value::matrix(static_cast<int>(ids.size()), 1, {});
  for (auto i : ids) v.e.push_back(sign > 0 ? P.var(i) : P.neg(P.var(i)));
  return v;
}
}  // namespace

Value Elaborator::port_e(int node, int slot) {
  if (const_mode_) throw NotConstant{nodes_[static_cast<std::size_t>(node)].loc, "an effort"};
  RawNode& n = nodes_[static_cast<std::size_t>(node)];
  if (stage_ == Stage::Structure) throw NotYet{};
  NetBond& b = bonds_[static_cast<std::size_t>(n.slot_bond[static_cast<std::size_t>(slot)])];
  ensure_bond_vars(b);
  return vars_value(sys_.pool, b.e, 1);
}

Value Elaborator::port_f(int node, int slot) {
  if (const_mode_) throw NotConstant{nodes_[static_cast<std::size_t>(node)].loc, "a flow"};
  RawNode& n = nodes_[static_cast<std::size_t>(node)];
  if (stage_ == Stage::Structure) throw NotYet{};
  const auto s = static_cast<std::size_t>(slot);
  NetBond& b = bonds_[static_cast<std::size_t>(n.slot_bond[s])];
  ensure_bond_vars(b);
  const bool in = n.slot_sigma[s] > 0;
  return vars_value(sys_.pool, b.f, in == reference_in(n.kind, slot) ? 1 : -1);
}

Value Elaborator::pass_e(int node) {
  RawNode& n = nodes_[static_cast<std::size_t>(node)];
  if (stage_ == Stage::Structure || n.bond < 0) throw NotYet{};
  NetBond& b = bonds_[static_cast<std::size_t>(n.bond)];
  ensure_bond_vars(b);
  return vars_value(sys_.pool, b.e, 1);
}

Value Elaborator::pass_f(int node) {
  RawNode& n = nodes_[static_cast<std::size_t>(node)];
  if (stage_ == Stage::Structure || n.bond < 0) throw NotYet{};
  NetBond& b = bonds_[static_cast<std::size_t>(n.bond)];
  ensure_bond_vars(b);
  const int sign = n.port_out ? -n.sigma : n.sigma;
  return vars_value(sys_.pool, b.f, sign);
}

Value Elaborator::state_of(int node) {
  RawNode& n = nodes_[static_cast<std::size_t>(node)];
  if (stage_ == Stage::Structure) throw NotYet{};
  const int dim = dim_of(n.slot_class[0]);
  if (dim == 0) throw NotYet{};
  if (n.kind == Kind::I && n.args.count("I")) {
    // Only the inertia decides the form (its other arguments may use x.p itself).
    ElemArg& a = n.args.at("I");
    if (!a.value) {
      a.value = eval(*a.expr, *a.scope);
      apply_arg_dims(node, "I", *a.value);
    }
    if (is_constant(sys_.pool, *a.value))  // linear: the state is the flow, p = I f
      return alg_.mul(square_param(n, "I", dim), port_f(node, 0), n.loc);
  }
  if (n.state < 0) {
    const bool is_c = n.kind == Kind::C;
    const std::string init = is_c ? "q0" : "p0";
    std::vector<double> start;
    bool fixed = false;
    if (n.args.count(init)) {
      const Value& v = *n.args.at(init).value;
      check_vector_arg(n, init, v, dim);
      start = constant_values(sys_.pool, v);
      fixed = true;
    }
    const Domain* d = domain_of(n.slot_domain[0]);
    const std::string unit = d ? (is_c ? d->displacement : d->momentum) : "";
    const auto ids = new_vars(n.path + (is_c ? ".q" : ".p"), dim, 1, unit, start, fixed, n.loc);
    if (fixed)
      for (auto i : ids) sys_.vars[i].start_where = n.args.at(init).loc;
    n.state = static_cast<int>(ids[0]);
  }
  Value v = Value::matrix(dim, 1, {});
  for (int i = 0; i < dim; ++i) v.e.push_back(sys_.pool.var(static_cast<std::uint32_t>(n.state + i)));
  return v;
}

}  // namespace bondsim::graph::detail

// Element arguments: evaluated as constants when they are (stage 1, so their shapes fix
// bond dimensions early), else once the dimensions they depend on are known (stage 3).
#include "diagnostics/source_error.h"
#include "bondsim/graph/elaborator.h"

namespace bondsim::graph::detail {


namespace {

bool must_be_constant(Kind k, const std::string& name) {
  if (name == "q0" || name == "f0" || name == "p0") return true;
  return (k == Kind::TF && name == "m") || (k == Kind::GY && name == "r");
}

std::string arg_role(Kind k, const std::string& name) {
  if (name == "q0") return "the initial displacement q0";
  if (name == "f0") return "the initial flow f0";
  if (name == "p0") return "the initial momentum p0";
  if (name == "m" || name == "r")
    return std::string("the modulus of the ") + kind_name(k) +
           ((k == Kind::TF || k == Kind::GY) ? std::string(" (use M") + kind_name(k) + " for a varying modulus)" : "");
  if (name == "e") return "the effort";
  if (name == "f") return "the flow";
  return "parameter " + name;
}

}  // namespace

void Elaborator::apply_arg_dims(int node, const std::string& name, const Value& v) {
  RawNode& n = nodes_[static_cast<std::size_t>(node)];
  const ElemArg& a = n.args.at(name);
  const std::string what = arg_role(n.kind, name) + " of " + kind_name(n.kind) + " element " + n.path;
  if (v.is_string) throw SourceError(a.loc, "found a string as " + what + ", expected a number, vector or matrix");
  require_finite(sys_.pool, v, what, lang::first_loc(*a.expr));
  const std::string why = what + " is " + shape_text(v);
  if (name == "m" || name == "r") {  // TF, GY, MTF, MGY
    if (v.is_scalar()) unify(n.slot_class[0], n.slot_class[1], a.loc, "p1 and p2 of " + n.path);
    else {
      set_dim(n.slot_class[0], v.cols, a.loc, why + " (its columns give p1)");
      set_dim(n.slot_class[1], v.rows, a.loc, why + " (its rows give p2)");
    }
    return;
  }
  if (name == "I" || name == "C" || name == "k" || name == "R") {
    if (v.is_scalar()) return;  // a scalar applies to every component of the bond
    if (v.rows != v.cols)
      throw SourceError(a.loc, "found " + shape_text(v) + " as " + what + ", expected a scalar or a square matrix");
    set_dim(n.slot_class[0], v.rows, a.loc, why);
    return;
  }
  // e, f, q0, f0, p0: vectors
  if (v.cols != 1)
    throw SourceError(a.loc, "found " + shape_text(v) + " as " + what + ", expected a scalar or a vector");
  const bool initial = name == "q0" || name == "f0" || name == "p0";
  if (initial && v.is_scalar()) return;  // broadcast
  set_dim(n.slot_class[0], v.rows, a.loc, why);
}

void Elaborator::constant_element_args(RawNode& n) {
  const int id = static_cast<int>(&n - nodes_.data());
  for (auto& [name, a] : n.args) {
    if (a.value) continue;
    if (must_be_constant(n.kind, name)) {
      a.value = eval_const(*a.expr, *a.scope, arg_role(n.kind, name) + " of " + n.path);
    } else {
      ConstGuard guard(*this, true);
      try {
        a.value = eval(*a.expr, *a.scope);
      } catch (const NotConstant&) {
        continue;  // depends on time or variables: stage 3
      }
    }
    apply_arg_dims(id, name, *a.value);
  }
}

bool Elaborator::try_element_args(RawNode& n) {
  const int id = static_cast<int>(&n - nodes_.data());
  bool all = true;
  for (auto& [name, a] : n.args) {
    if (a.value) continue;
    try {
      a.value = eval(*a.expr, *a.scope);
    } catch (const NotYet&) {
      all = false;
      continue;
    }
    apply_arg_dims(id, name, *a.value);
  }
  return all;
}

void Elaborator::ensure_args(int node) {
  RawNode& n = nodes_[static_cast<std::size_t>(node)];
  bool complete = true;
  for (const auto& [name, a] : n.args) complete = complete && a.value.has_value();
  if (complete) return;
  if (args_busy_.size() < nodes_.size()) args_busy_.resize(nodes_.size(), false);
  if (args_busy_[static_cast<std::size_t>(node)])
    throw SourceError(n.loc, "found the arguments of " + n.path + " depending on themselves, expected "
                            "an explicit dependence (use a variable and an equation)");
  args_busy_[static_cast<std::size_t>(node)] = true;
  struct Reset {
    std::vector<bool>& v;
    std::size_t i;
    ~Reset() { v[i] = false; }
  } reset{args_busy_, static_cast<std::size_t>(node)};
  if (!try_element_args(n)) throw NotYet{};
}

void Elaborator::evaluate_element_args() {
  stage_ = Stage::Dims;
  // Each pass can fix dimensions that let more arguments be evaluated.
  auto evaluated = [&](const RawNode& n) {
    std::size_t c = 0;
    for (const auto& [name, a] : n.args) c += a.value ? 1u : 0u;
    return c;
  };
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const std::size_t before = evaluated(nodes_[i]);
      if (before == nodes_[i].args.size()) continue;
      try {
        ensure_args(static_cast<int>(i));
      } catch (const NotYet&) {
        // waits for a dimension; arguments evaluated so far still count as progress
      }
      progress = progress || evaluated(nodes_[i]) > before;
    }
  }
  default_dims();
  stage_ = Stage::Final;
  for (std::size_t i = 0; i < nodes_.size(); ++i) ensure_args(static_cast<int>(i));
}

Value Elaborator::arg(const RawNode& n, const std::string& name) const { return *n.args.at(name).value; }

bool Elaborator::has_arg(const RawNode& n, const std::string& name) const { return n.args.count(name) > 0; }

Value Elaborator::square_param(const RawNode& n, const std::string& name, int dim) {
  const Value v = arg(n, name);
  if (v.is_scalar()) {
    Value m = Value::matrix(dim, dim, {});
    for (int i = 0; i < dim; ++i)
      for (int j = 0; j < dim; ++j) m.e.push_back(i == j ? v.e[0] : sys_.pool.zero());
    return m;
  }
  if (v.rows != dim || v.cols != dim)
    throw SourceError(n.args.at(name).loc, "found " + shape_text(v) + " as " + name + " of " + n.path +
                                              ", expected a scalar or " + shape_text(dim, dim));
  return v;
}

void Elaborator::check_vector_arg(const RawNode& n, const std::string& name, const Value& v, int dim) {
  if (v.is_scalar() && (dim == 1 || name == "q0" || name == "f0" || name == "p0")) return;
  if (v.cols != 1 || v.rows != dim)
    throw SourceError(n.args.at(name).loc, "found " + shape_text(v) + " as " + arg_role(n.kind, name) + " of " +
                                              n.path + ", expected " + shape_text(dim, 1) +
                                              " (the dimension of its bond)");
}

}  // namespace bondsim::graph::detail

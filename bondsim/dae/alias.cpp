#include "bondsim/dae/alias.h"

#include <cmath>
#include <cstdio>
#include <optional>

#include "bondsim/dae/substitute.h"

namespace bondsim::dae {

std::size_t AliasResult::eliminated_count() const {
  std::size_t n = 0;
  for (bool e : eliminated) n += e ? 1 : 0;
  return n;
}

namespace {

constexpr std::int64_t kConst = -1;

// value(v) = scale * value(root) + offset, or just offset when root == kConst.
// Scales are always +-1, so every inversion below is exact.
struct Affine {
  std::int64_t root = kConst;
  double scale = 1.0;
  double offset = 0.0;
};

// An equation of one of the recognised shapes: lhs = sigma * rhs + k (rhs optional).
struct AliasEq {
  std::uint32_t lhs = 0;
  std::optional<std::uint32_t> rhs;
  double sigma = 1.0;
  double k = 0.0;
  bool rhs_is_der = false;  // lhs = sigma * der(rhs)
};

std::optional<AliasEq> recognise(const ExprPool& pool, ExprId r) {
  const Node& n = pool.node(r);
  auto leaf = [&](ExprId id, Op op) { return pool.node(id).op == op; };
  AliasEq eq;
  if (n.op == Op::Var) {  // x = 0
    eq.lhs = n.a;
    return eq;
  }
  if (n.op == Op::Neg && leaf(n.a, Op::Var)) {
    eq.lhs = pool.node(n.a).a;
    return eq;
  }
  if (n.op != Op::Add && n.op != Op::Sub) return std::nullopt;
  const bool sub = n.op == Op::Sub;
  const Node& a = pool.node(n.a);
  const Node& b = pool.node(n.b);
  if (a.op == Op::Var && b.op == Op::Var) {  // a -+ b = 0  ->  a = +-b
    eq.lhs = a.a;
    eq.rhs = b.a;
    eq.sigma = sub ? 1.0 : -1.0;
    return eq;
  }
  if (a.op == Op::Var && b.op == Op::Const) {  // a -+ c = 0
    eq.lhs = a.a;
    eq.k = sub ? b.value : -b.value;
    return eq;
  }
  if (a.op == Op::Const && b.op == Op::Var) {  // c -+ b = 0
    eq.lhs = b.a;
    eq.k = sub ? a.value : -a.value;
    return eq;
  }
  if (a.op == Op::Var && b.op == Op::Der) {  // y -+ der(x) = 0
    eq.lhs = a.a;
    eq.rhs = b.a;
    eq.sigma = sub ? 1.0 : -1.0;
    eq.rhs_is_der = true;
    return eq;
  }
  if (a.op == Op::Der && b.op == Op::Var) {  // der(x) -+ y = 0
    eq.lhs = b.a;
    eq.rhs = a.a;
    eq.sigma = sub ? 1.0 : -1.0;
    eq.rhs_is_der = true;
    return eq;
  }
  return std::nullopt;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

class AliasSets {
 public:
  explicit AliasSets(std::size_t n) : parent_(n) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = {static_cast<std::int64_t>(i), 1.0, 0.0};
  }
  bool is_root(std::uint32_t v) const { return parent_[v].root == v; }
  Affine resolve(std::uint32_t v) {
    const Affine p = parent_[v];
    if (p.root == kConst || p.root == v) return p;
    const Affine r = resolve(static_cast<std::uint32_t>(p.root));
    Affine out;
    out.root = r.root;
    out.scale = r.root == kConst ? 0.0 : p.scale * r.scale;
    out.offset = p.scale * r.offset + p.offset;
    parent_[v] = out;  // path compression
    return out;
  }
  void set(std::uint32_t v, Affine a) { parent_[v] = a; }

 private:
  std::vector<Affine> parent_;
};

}  // namespace

AliasResult eliminate_aliases(const System& sys, ExprPool& pool) {
  const std::size_t nv = sys.vars.size();
  AliasResult res;
  res.vars = sys.vars;
  res.eliminated.assign(nv, false);

  // Which unknowns are differentiated anywhere: they must stay (or be replaced by
  // another unknown whose derivative then stands for theirs).
  std::vector<bool> differentiated(nv, false);
  LeafCollector leaves(pool);
  for (const Equation& e : sys.eqs) {
    std::vector<ExprId> ls;
    leaves.collect(e.residual, [](Op op) { return op == Op::Der; }, ls);
    for (ExprId l : ls) differentiated[pool.node(l).a] = true;
  }

  AliasSets sets(nv);
  std::vector<bool> consumed(sys.eqs.size(), false);
  // by_equation[v]: the equation that eliminated v and what v was tied to then.
  std::vector<std::int64_t> by_equation(nv, -1), tied_to(nv, -1);
  auto record = [&](std::uint32_t gone, std::size_t eq, std::int64_t to) {
    by_equation[gone] = static_cast<std::int64_t>(eq);
    tied_to[gone] = to;
  };
  auto score = [&](std::uint32_t v) {
    return (differentiated[v] ? 2 : 0) + (res.vars[v].start_fixed ? 1 : 0);
  };
  auto warn_start = [&](std::uint32_t lost, const std::string& why) {
    const Variable& v = res.vars[lost];
    res.warnings.push_back(location_prefix(v.start_where.file.empty() ? v.where : v.start_where) +
                           "initial value " + res.vars[lost].name + " = " +
                           number(res.vars[lost].start) + " is not kept: " + why);
  };

  // Pass 1: x = +-y and x = c.
  for (std::size_t i = 0; i < sys.eqs.size(); ++i) {
    auto eq = recognise(pool, sys.eqs[i].residual);
    if (!eq || eq->rhs_is_der) continue;
    const Affine ax = sets.resolve(eq->lhs);
    if (ax.root == kConst) continue;  // already a constant: redundant or contradictory
    const auto X = static_cast<std::uint32_t>(ax.root);
    // scale_x * X + off_x = sigma * (scale_y * Y + off_y) + k
    if (!eq->rhs) {
      const double value = (eq->k - ax.offset) / ax.scale;
      if (res.vars[X].start_fixed && res.vars[X].start != value)
        warn_start(X, "the model fixes it to " + number(value));
      sets.set(X, {kConst, 0.0, value});
      record(X, i, -1);
      consumed[i] = true;
      continue;
    }
    const Affine ay = sets.resolve(*eq->rhs);
    if (ay.root == X) continue;  // x = y within one set already: leave it to the checks
    if (ay.root == kConst) {
      const double value = (eq->sigma * ay.offset + eq->k - ax.offset) / ax.scale;
      if (res.vars[X].start_fixed && res.vars[X].start != value)
        warn_start(X, "the model fixes it to " + number(value));
      sets.set(X, {kConst, 0.0, value});
      record(X, i, static_cast<std::int64_t>(*eq->rhs));
      consumed[i] = true;
      continue;
    }
    const auto Y = static_cast<std::uint32_t>(ay.root);
    // X = s * Y + c
    const double s = eq->sigma * ay.scale / ax.scale;
    const double c = (eq->sigma * ay.offset + eq->k - ax.offset) / ax.scale;
    const bool keep_x = score(X) > score(Y) || (score(X) == score(Y) && X < Y);
    const std::uint32_t gone = keep_x ? Y : X, kept = keep_x ? X : Y;
    // gone = s2 * kept + c2
    const double s2 = keep_x ? 1.0 / s : s;
    const double c2 = keep_x ? -c / s : c;
    if (res.vars[gone].start_fixed) {
      const double implied = (res.vars[gone].start - c2) / s2;
      if (!res.vars[kept].start_fixed) {
        res.vars[kept].start = implied;
        res.vars[kept].start_fixed = true;
        res.vars[kept].start_where =
            res.vars[gone].start_where.file.empty() ? res.vars[gone].where : res.vars[gone].start_where;
      } else if (implied != res.vars[kept].start) {
        warn_start(gone, "it is an alias of " + res.vars[kept].name + " = " +
                             number(res.vars[kept].start));
      }
    }
    differentiated[kept] = differentiated[kept] || differentiated[gone];
    sets.set(gone, {kept, s2, c2});
    record(gone, i, kept);
    consumed[i] = true;
  }

  // Pass 2: y = +-der(x) for an algebraic y.
  std::vector<std::optional<Affine>> der_alias(nv);  // y = scale * der(root) + offset
  for (std::size_t i = 0; i < sys.eqs.size(); ++i) {
    if (consumed[i]) continue;
    auto eq = recognise(pool, sys.eqs[i].residual);
    if (!eq || !eq->rhs_is_der) continue;
    const Affine ay = sets.resolve(eq->lhs);
    const Affine ax = sets.resolve(*eq->rhs);
    if (ay.root == kConst || ax.root == kConst || ay.root == ax.root) continue;
    const auto Y = static_cast<std::uint32_t>(ay.root);
    const auto X = static_cast<std::uint32_t>(ax.root);
    if (differentiated[Y] || der_alias[Y]) continue;
    // scale_y * Y + off_y = sigma * scale_x * der(X)
    der_alias[Y] = Affine{X, eq->sigma * ax.scale / ay.scale, -ay.offset / ay.scale};
    record(Y, i, X);
    consumed[i] = true;
  }

  res.eliminated_by.resize(nv);
  for (std::uint32_t v = 0; v < nv; ++v) {
    std::int64_t u = v;
    for (std::size_t guard = 0; u >= 0 && by_equation[static_cast<std::size_t>(u)] >= 0 && guard <= nv; ++guard) {
      res.eliminated_by[v].push_back(static_cast<std::size_t>(by_equation[static_cast<std::size_t>(u)]));
      u = tied_to[static_cast<std::size_t>(u)];
    }
  }

  // The value of every unknown in terms of the survivors.
  res.value.resize(nv);
  std::vector<ExprId>& der_value = res.der_value;
  der_value.resize(nv);
  for (std::uint32_t v = 0; v < nv; ++v) {
    const Affine a = sets.resolve(v);
    if (a.root == kConst) {
      res.value[v] = pool.constant(a.offset);
      der_value[v] = pool.zero();
      res.eliminated[v] = true;
      continue;
    }
    const auto R = static_cast<std::uint32_t>(a.root);
    ExprId base = pool.var(R);
    if (der_alias[R]) {
      const Affine& d = *der_alias[R];
      base = pool.add(pool.mul(pool.constant(d.scale),
                               pool.der(static_cast<std::uint32_t>(d.root))),
                      pool.constant(d.offset));
    }
    res.value[v] = pool.add(pool.mul(pool.constant(a.scale), base), pool.constant(a.offset));
    // The derivative of a derivative alias would be a second derivative, which only an
    // output could ask for (equations never differentiate it): the analysis reports it.
    der_value[v] = der_alias[R] ? pool.der(AliasResult::kNoDerivative)
                                : pool.mul(pool.constant(a.scale), pool.der(R));
    res.eliminated[v] = R != v || der_alias[R].has_value();
  }

  Substitution subst(pool, [&](ExprId leaf) {
    const Node& n = pool.node(leaf);
    if (n.op == Op::Var) return res.value[n.a];
    if (n.op == Op::Der) return der_value[n.a];
    return leaf;
  });
  for (std::size_t i = 0; i < sys.eqs.size(); ++i) {
    if (consumed[i]) {
      res.removed.push_back(i);
      continue;
    }
    res.kept.push_back(i);
    res.residuals.push_back(subst.apply(sys.eqs[i].residual));
  }
  // Outputs and IPC sends are rewritten by the caller with the same values.
  return res;
}

}  // namespace bondsim::dae

// Stage 4 of elaboration: every element's constitutive relation and every junction's
// balance as residuals, written with respect to the element's reference directions
// (ports.cpp); then the model's own statements (equations, outputs, annotations, ipc,
// run defaults).
#include <cmath>

#include "diagnostics/source_error.h"
#include "bondsim/dae/contact_signals.h"
#include "bondsim/graph/elaborator.h"

namespace bondsim::graph::detail {

using lang::StmtKind;

namespace {

// Solves A x = b for a small constant system (Gaussian elimination, partial pivoting).
bool solve_small(std::vector<double> a, std::vector<double>& b, int n) {
  const auto N = static_cast<std::size_t>(n);
  for (std::size_t k = 0; k < N; ++k) {
    std::size_t piv = k;
    for (std::size_t i = k + 1; i < N; ++i)
      if (std::fabs(a[i * N + k]) > std::fabs(a[piv * N + k])) piv = i;
    if (a[piv * N + k] == 0.0) return false;
    for (std::size_t j = 0; j < N; ++j) std::swap(a[k * N + j], a[piv * N + j]);
    std::swap(b[k], b[piv]);
    for (std::size_t i = k + 1; i < N; ++i) {
      const double m = a[i * N + k] / a[k * N + k];
      for (std::size_t j = k; j < N; ++j) a[i * N + j] -= m * a[k * N + j];
      b[i] -= m * b[k];
    }
  }
  for (std::size_t k = N; k-- > 0;) {
    for (std::size_t j = k + 1; j < N; ++j) b[k] -= a[k * N + j] * b[j];
    b[k] /= a[k * N + k];
  }
  return true;
}

}  // namespace

void Elaborator::add_residuals(const Value& r, const std::string& origin, const SourceLoc& loc) {
  for (std::size_t i = 0; i < r.e.size(); ++i) {
    const ExprId id = r.e[i];
    if (sys_.pool.is_const(id)) {
      if (sys_.pool.node(id).value == 0.0) continue;  // an identity such as 0 = 0
      throw SourceError(loc, "found an equation that can never hold (" + origin + " reduces to " +
                                std::to_string(sys_.pool.node(id).value) + " = 0), expected a relation between unknowns");
    }
    dae::Equation eq;
    eq.residual = id;
    eq.origin = origin + element_name(i, r.rows, r.cols);
    eq.where = loc;
    sys_.eqs.push_back(std::move(eq));
  }
}

void Elaborator::add_equation(const Value& lhs, const Value& rhs, const std::string& origin,
                              const SourceLoc& loc) {
  alg_.require_numeric(lhs, "the left side of an equation", loc);
  alg_.require_numeric(rhs, "the right side of an equation", loc);
  if (!lhs.same_shape(rhs))
    throw SourceError(loc, "found an equation between " + shape_text(lhs) + " and " + shape_text(rhs) + " (" + origin +
                              "), expected both sides of the same shape");
  add_residuals(alg_.sub(lhs, rhs, loc), origin, loc);
}

void Elaborator::element_equations(RawNode& n) {
  const int id = static_cast<int>(&n - nodes_.data());
  const std::string origin = n.path + " (" + kind_name(n.kind) + ")";
  const int d0 = dim_of(n.slot_class[0]);
  auto der = [&](const Value& v) {
    Value r = Value::matrix(v.rows, v.cols, {});
    for (ExprId x : v.e) r.e.push_back(ddt_.derivative(x));
    return r;
  };
  auto vec = [&](const std::string& name) {
    const Value v = arg(n, name);
    check_vector_arg(n, name, v, d0);
    return v;
  };
  switch (n.kind) {
    case Kind::Se: add_equation(port_e(id, 0), vec("e"), origin + ": e = source", n.loc); return;
    case Kind::Sf: add_equation(port_f(id, 0), vec("f"), origin + ": f = source", n.loc); return;
    case Kind::I: {
      const Value e = port_e(id, 0), f = port_f(id, 0);
      const bool linear = has_arg(n, "I") && is_constant(sys_.pool, arg(n, "I"));
      if (linear) {
        const Value M = square_param(n, "I", d0);
        add_equation(e, alg_.mul(M, der(f), n.loc), origin + ": e = I*der(f)", n.loc);
        if (has_arg(n, "f0") || has_arg(n, "p0")) {
          const bool by_p = has_arg(n, "p0");
          const Value v0 = vec(by_p ? "p0" : "f0");
          std::vector<double> f0 = constant_values(sys_.pool, v0);
          if (f0.size() == 1 && d0 > 1) f0.assign(static_cast<std::size_t>(d0), f0[0]);
          if (by_p && !solve_small(constant_values(sys_.pool, M), f0, d0))
            throw SourceError(n.args.at("p0").loc, "found p0 for " + n.path + " with a singular inertia, expected an invertible I");
          // The state is the bond's flow itself: its start is the initial flow.
          const NetBond& b = bonds_[static_cast<std::size_t>(n.slot_bond[0])];
          for (std::size_t i = 0; i < f0.size(); ++i) {
            const ExprId fi = f.e[i];
            const double sign = sys_.pool.node(fi).op == dae::Op::Neg ? -1.0 : 1.0;
            dae::Variable& var = sys_.vars[b.f[i]];
            const double start = sign * f0[i];
            if (var.start_fixed && var.start != start)
              throw SourceError(n.loc, "found a second initial flow for bond " + b.name + " (from " + n.path +
                                          "), expected one initial value per bond");
            var.start = start;
            var.start_fixed = true;
            var.start_where = n.args.at(by_p ? "p0" : "f0").loc;
          }
        }
        return;
      }
      if (has_arg(n, "f0"))
        throw SourceError(n.args.at("f0").loc, "found f0 for " + n.path + ", whose inertia is not constant, "
                                              "expected p0 (the initial momentum)");
      const Value p = state_of(id);
      add_equation(e, der(p), origin + ": e = der(p)", n.loc);
      if (has_arg(n, "I")) add_equation(p, alg_.mul(square_param(n, "I", d0), f, n.loc), origin + ": p = I*f", n.loc);
      else add_equation(f, vec("f"), origin + ": f = f(p)", n.loc);
      return;
    }
    case Kind::C: {
      const Value e = port_e(id, 0), f = port_f(id, 0);
      const Value q = state_of(id);
      add_equation(der(q), f, origin + ": der(q) = f", n.loc);
      if (has_arg(n, "C")) add_equation(q, alg_.mul(square_param(n, "C", d0), e, n.loc), origin + ": q = C*e", n.loc);
      else if (has_arg(n, "k")) add_equation(e, alg_.mul(square_param(n, "k", d0), q, n.loc), origin + ": e = k*q", n.loc);
      else add_equation(e, vec("e"), origin + ": e = e(q)", n.loc);
      return;
    }
    case Kind::R: {
      const Value e = port_e(id, 0), f = port_f(id, 0);
      if (has_arg(n, "R")) add_equation(e, alg_.mul(square_param(n, "R", d0), f, n.loc), origin + ": e = R*f", n.loc);
      else if (has_arg(n, "e")) add_equation(e, vec("e"), origin + ": e = e(f)", n.loc);
      else add_equation(f, vec("f"), origin + ": f = f(e)", n.loc);
      return;
    }
    case Kind::TF: case Kind::MTF: case Kind::GY: case Kind::MGY: {
      const bool tf = n.kind == Kind::TF || n.kind == Kind::MTF;
      const std::string name = tf ? "m" : "r";
      const int d1 = dim_of(n.slot_class[1]);
      Value M = arg(n, name);
      if (M.is_scalar()) M = square_param(n, name, d0);
      if (M.rows != d1 || M.cols != d0)
        throw SourceError(n.args.at(name).loc, "found " + shape_text(M) + " as the modulus of " + n.path +
                                                  ", expected " + shape_text(d1, d0) + " (rows: p2, columns: p1)");
      const Value e1 = port_e(id, 0), f1 = port_f(id, 0), e2 = port_e(id, 1), f2 = port_f(id, 1);
      const Value Mt = alg_.transpose(M, n.loc);
      if (tf) {
        add_equation(e1, alg_.mul(Mt, e2, n.loc), origin + ": p1.e = m' * p2.e", n.loc);
        add_equation(f2, alg_.mul(M, f1, n.loc), origin + ": p2.f = m * p1.f", n.loc);
      } else {
        add_equation(e1, alg_.mul(Mt, f2, n.loc), origin + ": p1.e = r' * p2.f", n.loc);
        add_equation(e2, alg_.mul(M, f1, n.loc), origin + ": p2.e = r * p1.f", n.loc);
      }
      return;
    }
    default: return;
  }
}

void Elaborator::junction_equations(RawNode& n) {
  const bool zero = n.kind == Kind::Zero;
  const std::string origin = n.path + " (" + kind_name(n.kind) + "-junction)";
  std::vector<NetBond*> bs;
  for (int b : n.slot_bond) {
    bs.push_back(&bonds_[static_cast<std::size_t>(b)]);
    ensure_bond_vars(*bs.back());
  }
  ExprPool& P = sys_.pool;
  auto vec = [&](const std::vector<std::uint32_t>& ids) {
    Value v = Value::matrix(static_cast<int>(ids.size()), 1, {});
    for (auto i : ids) v.e.push_back(P.var(i));
    return v;
  };
  // Common variable: equal on every bond.
  const Value first = vec(zero ? bs[0]->e : bs[0]->f);
  for (std::size_t k = 1; k < bs.size(); ++k)
    add_equation(vec(zero ? bs[k]->e : bs[k]->f), first,
                 origin + (zero ? ": common effort (" : ": common flow (") + bs[k]->name + ")", n.loc);
  // Balance: the other variable sums to zero with + for bonds pointing in.
  Value sum = Value::matrix(first.rows, 1, std::vector<ExprId>(first.size(), P.zero()));
  for (std::size_t k = 0; k < bs.size(); ++k) {
    const Value v = vec(zero ? bs[k]->f : bs[k]->e);
    sum = n.slot_sigma[k] > 0 ? alg_.add(sum, v, n.loc) : alg_.sub(sum, v, n.loc);
  }
  add_residuals(sum, origin + (zero ? ": flow balance" : ": effort balance"), n.loc);
}

void Elaborator::statement_equations(Instance& inst) {
  std::function<void(const Stmt&)> loop_body = [&](const Stmt& s) {
    if (s.kind == StmtKind::For) for_each_index(inst, s, loop_body);
    if (s.kind != StmtKind::Equation) return;
    add_equation(eval(*s.lhs, inst), eval(*s.value, inst), (inst.path.empty() ? inst.type : inst.path) + ": equation",
                 s.loc);
  };
  for (const Stmt& s : inst.def->body) {
    switch (s.kind) {
      case StmtKind::For: loop_body(s); break;
      case StmtKind::Equation: {
        const Value lhs = eval(*s.lhs, inst);
        const Value rhs = eval(*s.value, inst);
        add_equation(lhs, rhs, (inst.path.empty() ? inst.type : inst.path) + ": equation", s.loc);
        break;
      }
      case StmtKind::Output: {
        const Value v = eval(*s.value, inst);
        if (v.is_string)
          throw SourceError(lang::first_loc(*s.value), "found a string for result column " + inst.sub(s.name) +
                                                           ", expected a number, vector or matrix");
        // A vector or matrix gives one column per element: NAME[i], NAME[i,j].
        for (std::size_t k = 0; k < v.e.size(); ++k) {
          const std::string column = inst.sub(s.name) + element_name(k, v.rows, v.cols);
          if (column == "t_s" || !columns_.insert(column).second)
            throw SourceError(s.name_loc, "found a second result column " + column + ", expected unique column names" +
                                             (column == "t_s" ? " (t_s is the time column)" : ""));
          sys_.outputs.push_back({column, v.e[k], s.name_loc});
        }
        break;
      }
      case StmtKind::Signal:
      case StmtKind::Input:
        to_value(lookup(inst, s.name, s.name_loc), s.name_loc);  // evaluates it: errors show even if unused
        break;
      case StmtKind::Annotate: annotation(inst, s); break;
      case StmtKind::Run: run_defaults(inst, s); break;
      case StmtKind::Ipc: ipc_block(inst, s); break;
      case StmtKind::Hold: hold_value(inst, s); break;
      case StmtKind::When: when_block(inst, s); break;
      case StmtKind::InitialEquation:
      case StmtKind::Steady: initial_statement(inst, s); break;
      case StmtKind::Invariant: invariant_statement(inst, s); break;
      default: break;
    }
  }
  for (auto& c : inst.children) statement_equations(*c);
}

void Elaborator::hold_value(Instance& inst, const Stmt& s) {
  const Value held = to_value(lookup(inst, s.name, s.name_loc), s.name_loc);
  const Value v = eval(*s.value, inst);
  if (v.is_string || v.rows != held.rows || v.cols != held.cols)
    throw SourceError(lang::first_loc(*s.value), "found " + shape_text(v) + " held as " + inst.sub(s.name) +
                                                     ", expected " + shape_text(held.rows, held.cols));
  for (std::size_t k = 0; k < v.e.size(); ++k)
    sys_.holds.push_back({sys_.pool.node(held.e[k]).a, v.e[k], s.name_loc});
}

void Elaborator::run_defaults(Instance& inst, const Stmt& s) {
  if (inst.parent)
    throw SourceError(s.loc, "found run settings in component " + inst.type + ", expected them only in the model");
  if (run_at_)
    throw SourceError(s.loc, "found a second 'run' statement, expected one", {"first at " + format_location(*run_at_)});
  run_at_ = s.loc;
  for (const lang::Arg& a : s.args) {
    const double v = eval_number(*a.value, inst, "run setting " + a.name);
    std::optional<double>* slot = nullptr;
    if (a.name == "t_end") slot = &sys_.defaults.t_end;
    else if (a.name == "output_interval") slot = &sys_.defaults.output_interval;
    else if (a.name == "rtol") slot = &sys_.defaults.rtol;
    else if (a.name == "atol") slot = &sys_.defaults.atol;
    else if (a.name == "max_step") slot = &sys_.defaults.max_step;
    else
      throw SourceError(a.loc, "found unknown run setting '" + a.name +
                                  "', expected one of: t_end, output_interval, rtol, atol, max_step");
    if (!(v > 0.0) || !std::isfinite(v))
      throw SourceError(lang::first_loc(*a.value), "found " + std::to_string(v) + " for run setting " + a.name + ", expected a positive number");
    if (slot->has_value()) throw SourceError(a.loc, "found a second value for run setting " + a.name + ", expected one");
    *slot = v;
  }
}

void Elaborator::ipc_block(Instance& inst, const Stmt& s) {
  dae::IpcSpec spec;
  spec.where = s.loc;
  for (const lang::Arg& a : s.args) {
    if (a.name == "server") {
      const Value v = eval_const(*a.value, inst, "the ipc server");
      if (!v.is_string)
        throw SourceError(lang::first_loc(*a.value), "found " + shape_text(v) + " as the ipc server, expected a string: "
                                       "\"\" (this computer, named pipes) or \"HOST:PORT\" (TCP)");
      spec.server = v.str;
    } else if (a.name == "interval") {
      spec.interval = eval_number(*a.value, inst, "the ipc exchange interval");
      if (!(spec.interval >= 0.0))
        throw SourceError(lang::first_loc(*a.value), "found a negative ipc interval, expected seconds >= 0 (0: every output)");
    } else {
      throw SourceError(a.loc, "found unknown ipc setting '" + a.name + "', expected server or interval");
    }
  }
  for (const lang::Arg& snd : s.sends) {
    for (const auto& other : spec.sends)
      if (other.name == snd.name)
        throw SourceError(snd.loc, "found a second send '" + snd.name + "', expected unique names");
    const Value v = eval(*snd.value, inst);
    if (!v.is_scalar())
      throw SourceError(lang::first_loc(*snd.value), "found " + shape_text(v) + " sent as " + snd.name + ", expected a scalar");
    spec.sends.push_back({snd.name, v.e[0]});
  }
  for (const lang::Arg& r : s.receives) {
    for (std::uint32_t i = 0; i < sys_.inputs.size(); ++i) {
      if (sys_.inputs[i].name != r.name) continue;
      spec.receives.push_back(i);
      // A received signal is also a result column, so a run records what came back.
      if (!columns_.insert(r.name).second)
        throw SourceError(r.loc, "found received " + r.name + " that is also a result column, expected unique names");
      sys_.outputs.push_back({r.name, sys_.pool.input(i), r.loc});
    }
  }
  for (const lang::Arg& c : s.contacts) {
    spec.contacts.push_back(c.name);
    for (std::string_view suffix : dae::kContactSignalSuffixes) {
      const std::string name = c.name + std::string(suffix);
      for (std::uint32_t i = 0; i < sys_.inputs.size(); ++i) {
        if (sys_.inputs[i].name != name) continue;
        spec.receives.push_back(i);
        if (!columns_.insert(name).second)
          throw SourceError(c.loc, "found received " + name + " (of contact " + c.name +
                                      ") that is also a result column, expected unique names");
        sys_.outputs.push_back({name, sys_.pool.input(i), c.loc});
      }
    }
  }
  sys_.ipc = std::move(spec);
}

void Elaborator::annotation(Instance& inst, const Stmt& s) {
  dae::Annotation an;
  an.kind = s.name;
  an.path = inst.path;
  an.where = s.loc;
  for (const lang::Arg& a : s.args) {
    const Value v = eval_const(*a.value, inst, "annotation field " + a.name);
    dae::Annotation::Value out;
    if (v.is_string) out = v.str;
    else if (v.is_scalar()) out = sys_.pool.node(v.e[0]).value;
    else out = dae::Annotation::Matrix{v.rows, v.cols, constant_values(sys_.pool, v)};
    if (!an.fields.emplace(a.name, std::move(out)).second)
      throw SourceError(a.loc, "found a second field " + a.name + " in annotation " + s.name + ", expected one");
  }
  sys_.annotations.push_back(std::move(an));
}

}  // namespace bondsim::graph::detail

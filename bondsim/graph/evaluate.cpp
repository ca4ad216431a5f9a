// Evaluation of model expressions against an instance's scope: names, members
// (sensors such as m.f, c.q, tf.p1.e), operators, the language's functions, der(),
// integral() and the compile-time builtins of the registry.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "diagnostics/source_error.h"
#include "bondsim/graph/builtins.h"
#include "bondsim/graph/elaborator.h"

namespace bondsim::graph::detail {

using dae::Op;
using lang::ExprKind;

namespace {

struct BusyGuard {
  explicit BusyGuard(bool& b) : b_(b) { b_ = true; }
  ~BusyGuard() { b_ = false; }
  BusyGuard(const BusyGuard&) = delete;
  BusyGuard& operator=(const BusyGuard&) = delete;
  bool& b_;
};

std::string scope_name(const Instance& s) {
  return s.path.empty() ? "model " + s.type : s.path + " (component " + s.type + ")";
}

}  // namespace

Value Elaborator::eval_const(const Expr& e, Instance& scope, const std::string& what) {
  ConstGuard guard(*this, true);
  try {
    return eval(e, scope);
  } catch (const NotConstant& nc) {
    throw SourceError(nc.loc, "found " + nc.what + " in " + what +
                                 ", expected a constant expression (numbers, parameters, constant signals)");
  }
}

double Elaborator::eval_number(const Expr& e, Instance& scope, const std::string& what) {
  const Value v = eval_const(e, scope, what);
  if (!v.is_scalar())
    throw SourceError(e.loc, "found " + shape_text(v) + " as " + what + ", expected a number");
  return sys_.pool.node(v.e[0]).value;
}

int Elaborator::eval_int(const Expr& e, Instance& scope, const std::string& what, int min_value) {
  const double d = eval_number(e, scope, what);
  if (d != std::floor(d) || d < min_value || d > 1e6)
    throw SourceError(e.loc, "found " + std::to_string(d) + " as " + what + ", expected an integer >= " +
                                std::to_string(min_value));
  return static_cast<int>(d);
}

Value Elaborator::eval(const Expr& e, Instance& scope) {
  ExprPool& P = sys_.pool;
  switch (e.kind) {
    case ExprKind::Number: return Value::scalar(P.constant(e.number));
    case ExprKind::String: return Value::text(e.text);
    case ExprKind::Name:
    case ExprKind::Member: return to_value(resolve(e, scope), e.loc);
    case ExprKind::Call: return eval_call(e, scope);
    case ExprKind::Unary: {
      const Value a = eval(*e.args[0], scope);
      return e.un == lang::UnOp::Neg ? alg_.neg(a, e.loc) : alg_.logic_not(a, e.loc);
    }
    case ExprKind::Binary: {
      const Value a = eval(*e.args[0], scope);
      const Value b = eval(*e.args[1], scope);
      switch (e.bin) {
        case lang::BinOp::Add: return alg_.add(a, b, e.loc);
        case lang::BinOp::Sub: return alg_.sub(a, b, e.loc);
        case lang::BinOp::Mul: return alg_.mul(a, b, e.loc);
        case lang::BinOp::Div: return alg_.div(a, b, e.loc);
        case lang::BinOp::Pow: return alg_.pow(a, b, e.loc);
        case lang::BinOp::Lt: return alg_.compare(Op::Lt, a, b, e.loc);
        case lang::BinOp::Le: return alg_.compare(Op::Le, a, b, e.loc);
        case lang::BinOp::Gt: return alg_.compare(Op::Gt, a, b, e.loc);
        case lang::BinOp::Ge: return alg_.compare(Op::Ge, a, b, e.loc);
        case lang::BinOp::Eq: return alg_.equal(a, b, false, e.loc);
        case lang::BinOp::Ne: return alg_.equal(a, b, true, e.loc);
        case lang::BinOp::And: return alg_.logic(Op::And, a, b, e.loc);
        case lang::BinOp::Or: return alg_.logic(Op::Or, a, b, e.loc);
      }
      break;
    }
    case ExprKind::Index: return eval_index(e, scope);
    case ExprKind::Range:
      throw SourceError(e.loc, "found a range 'a:b' outside an index, expected it only inside v[...]");
    case ExprKind::Matrix: return eval_matrix(e, scope);
    case ExprKind::Transpose: return alg_.transpose(eval(*e.args[0], scope), e.loc);
  }
  throw std::logic_error("eval: unknown expression kind");
}

Ref Elaborator::lookup(Instance& scope, const std::string& name, const SourceLoc& loc) {
  Ref r;
  r.text = name;
  auto it = scope.symbols.find(name);
  if (it == scope.symbols.end()) {
    if (name == "t") {
      if (const_mode_) throw NotConstant{loc, "the time t"};
      r.value = Value::scalar(sys_.pool.time());
      return r;
    }
    if (name == "pi") {
      r.value = Value::scalar(sys_.pool.constant(std::numbers::pi));
      return r;
    }
    // Parameters are bound in the order they are written: name one written further down.
    if (scope.def)
      for (const Stmt& s : scope.def->body)
        if (s.kind == lang::StmtKind::Parameter && s.name == name)
          throw SourceError(loc, "found parameter '" + name + "' before its definition at " +
                                    format_line_column(s.name_loc) +
                                    ", expected parameters to be defined before they are used",
                            {"defined at " + format_location(s.name_loc)});
    throw SourceError(loc, "found unknown name '" + name + "', expected a parameter, signal, variable, "
                          "element, port or sub-component of " + scope_name(scope));
  }
  Symbol& sym = it->second;
  switch (sym.kind) {
    case Symbol::Kind::Parameter:
      r.value = sym.value;
      return r;
    case Symbol::Kind::Variable:
      if (const_mode_) throw NotConstant{loc, "variable " + scope.sub(name)};
      r.value = sym.value;
      return r;
    case Symbol::Kind::Receive:
      if (const_mode_) throw NotConstant{loc, "received signal " + name};
      r.value = sym.value;
      return r;
    case Symbol::Kind::ModelInput:
      if (const_mode_) throw NotConstant{loc, "input " + name + " of the model"};
      r.value = sym.value;
      return r;
    case Symbol::Kind::Hold:
      if (const_mode_)
        throw NotConstant{loc, (sym.stmt && sym.stmt->kind == lang::StmtKind::Discrete ? "discrete variable "
                                                                                         : "held value ") +
                                   scope.sub(name)};
      r.value = sym.value;
      return r;
    case Symbol::Kind::Signal:
      r.value = eval_signal(scope, sym, name);
      return r;
    case Symbol::Kind::Input:
      r.value = eval_input(scope, sym, name);
      return r;
    case Symbol::Kind::Node:
      r.kind = Ref::Kind::Node;
      r.node = sym.node;
      return r;
    case Symbol::Kind::Port:
      r.kind = Ref::Kind::Port;
      r.node = sym.node;
      return r;
    case Symbol::Kind::Child:
      r.kind = Ref::Kind::Instance;
      r.inst = sym.child;
      return r;
    case Symbol::Kind::Bond:
      r.kind = Ref::Kind::Bond;
      r.node = sym.node;
      return r;
  }
  throw std::logic_error("lookup: unknown symbol kind");
}

Ref Elaborator::resolve(const Expr& e, Instance& scope) {
  if (e.kind == ExprKind::Name) return lookup(scope, e.text, e.loc);
  // s[k] of an array of components s (its elements are named s[1], s[2], ...).
  if (e.kind == ExprKind::Index && e.args.size() == 2 && e.args[0]->kind == ExprKind::Name &&
      !scope.symbols.count(e.args[0]->text) && scope.symbols.count(e.args[0]->text + "[1]")) {
    Ref r = lookup(scope, array_element(scope, e.args[0]->text, *e.args[1]), e.loc);
    r.text = e.args[0]->text + "[...]";
    return r;
  }
  if (e.kind == ExprKind::Member) {
    Ref base = resolve(*e.args[0], scope);
    Ref r = member(base, e.text, e.loc);
    r.text = base.text + "." + e.text;
    return r;
  }
  Ref r;
  r.value = eval(e, scope);
  return r;
}

Ref Elaborator::member(const Ref& r, const std::string& field, const SourceLoc& loc) {
  Ref out;
  auto sensor = [&](const std::string& what) {
    if (const_mode_) throw NotConstant{loc, "the " + what + " of " + r.text};
  };
  switch (r.kind) {
    case Ref::Kind::Instance: return lookup(*r.inst, field, loc);
    case Ref::Kind::Value:
      throw SourceError(loc, "found '." + field + "' after '" + r.text +
                                "', which is a value, expected an element, port or sub-component before '.'");
    case Ref::Kind::Port: {
      if (field == "e") { sensor("effort"); out.value = pass_e(r.node); return out; }
      if (field == "f") { sensor("flow"); out.value = pass_f(r.node); return out; }
      throw SourceError(loc, "found member '" + field + "' of port " + r.text + ", expected e or f");
    }
    case Ref::Kind::Slot: {
      if (field == "e") { sensor("effort"); out.value = port_e(r.node, r.slot); return out; }
      if (field == "f") { sensor("flow"); out.value = port_f(r.node, r.slot); return out; }
      throw SourceError(loc, "found member '" + field + "' of port " + r.text + ", expected e or f");
    }
    case Ref::Kind::Bond:
      sensor(field == "e" ? "effort" : "flow");
      out.value = named_bond_value(r.node, field, r.text, loc);
      return out;
    case Ref::Kind::Node: break;
  }
  const RawNode& n = nodes_[static_cast<std::size_t>(r.node)];
  if (n.kind == Kind::Zero || n.kind == Kind::One) {
    const bool zero = n.kind == Kind::Zero;
    if (field == (zero ? "e" : "f")) {
      sensor(zero ? "effort" : "flow");
      // Sensors on a junction read its common variable from its first bond.
      if (n.slot_bond.empty() || n.slot_bond[0] < 0) throw NotYet{};
      NetBond& b = bonds_[static_cast<std::size_t>(n.slot_bond[0])];
      ensure_bond_vars(b);
      Value v = Value::matrix(static_cast<int>(b.e.size()), 1, {});
      for (auto i : zero ? b.e : b.f) v.e.push_back(sys_.pool.var(i));
      out.value = std::move(v);
      return out;
    }
    throw SourceError(loc, std::string("found member '") + field + "' of " + (zero ? "0" : "1") +
                              "-junction " + n.path + ", expected " +
                              (zero ? "e (its common effort)" : "f (its common flow)"));
  }
  if (is_two_port(n.kind)) {
    if (field == "p1" || field == "p2") {
      out.kind = Ref::Kind::Slot;
      out.node = r.node;
      out.slot = field == "p1" ? 0 : 1;
      return out;
    }
    throw SourceError(loc, "found member '" + field + "' of " + kind_name(n.kind) + " element " + n.path +
                              ", expected p1 or p2 (then .e or .f)");
  }
  if (field == "e") { sensor("effort"); out.value = port_e(r.node, 0); return out; }
  if (field == "f") { sensor("flow"); out.value = port_f(r.node, 0); return out; }
  if (field == "q" && n.kind == Kind::C) { sensor("displacement"); out.value = state_of(r.node); return out; }
  if (field == "p" && n.kind == Kind::I) { sensor("momentum"); out.value = state_of(r.node); return out; }
  throw SourceError(loc, "found member '" + field + "' of " + kind_name(n.kind) + " element " + n.path +
                            ", expected e or f" +
                            (n.kind == Kind::C ? std::string(" or q") : n.kind == Kind::I ? std::string(" or p") : std::string()));
}

Value Elaborator::to_value(const Ref& r, const SourceLoc& loc) {
  switch (r.kind) {
    case Ref::Kind::Value: return r.value;
    case Ref::Kind::Instance:
      throw SourceError(loc, "found sub-component '" + r.text + "' where a value is expected, expected one of its "
                            "signals, parameters or element variables, e.g. " + r.text + ".NAME");
    case Ref::Kind::Port:
    case Ref::Kind::Slot:
      throw SourceError(loc, "found port '" + r.text + "' where a value is expected, expected " + r.text +
                                ".e or " + r.text + ".f");
    case Ref::Kind::Bond:
      throw SourceError(loc, "found bond '" + r.text + "' where a value is expected, expected " + r.text +
                                ".e or " + r.text + ".f");
    case Ref::Kind::Node: {
      const RawNode& n = nodes_[static_cast<std::size_t>(r.node)];
      std::string members = n.kind == Kind::Zero ? ".e" : n.kind == Kind::One ? ".f" :
                            is_two_port(n.kind) ? ".p1.e, .p2.f, ..." :
                            n.kind == Kind::C ? ".e, .f or .q" : n.kind == Kind::I ? ".e, .f or .p" : ".e or .f";
      throw SourceError(loc, std::string("found ") + kind_name(n.kind) + (is_junction(n.kind) ? "-junction '" : " element '") +
                                r.text + "' where a value is expected, expected " + r.text + members);
    }
  }
  throw std::logic_error("to_value");
}

Value Elaborator::eval_signal(Instance& scope, Symbol& sym, const std::string& name) {
  if (sym.memo) return *sym.memo;
  if (sym.busy)
    throw SourceError(sym.loc, "found signal " + scope.sub(name) + " defined in terms of itself, expected an "
                              "explicit definition (use a variable and an equation for an implicit relation)");
  BusyGuard busy(sym.busy);
  const Expr& body = *sym.stmt->value;
  if (body.kind == ExprKind::Call && body.text == "integral") integral_names_[&body] = scope.sub(name);
  Value v = eval(body, scope);
  sym.memo = v;
  return v;
}

Value Elaborator::eval_input(Instance& scope, Symbol& sym, const std::string& name) {
  if (sym.memo) return *sym.memo;
  if (sym.busy)
    throw SourceError(sym.loc, "found input " + scope.sub(name) + " bound to an expression that depends on "
                              "itself, expected an explicit value");
  BusyGuard busy(sym.busy);
  const Stmt& decl = *sym.stmt;
  Value v = sym.bound ? eval(*sym.bound, *sym.bound_scope) : eval(*decl.value, scope);
  if (!decl.shape.empty()) {
    const int rows = eval_int(*decl.shape[0], scope, "the size of input " + scope.sub(name), 1);
    const int cols = decl.shape.size() > 1 ? eval_int(*decl.shape[1], scope, "the size of input " + scope.sub(name), 1) : 1;
    if (v.is_string || v.rows != rows || v.cols != cols)
      throw SourceError(lang::first_loc(sym.bound ? *sym.bound : *decl.value),
                       "found " + shape_text(v) + " for input " + scope.sub(name) + ", expected " +
                           shape_text(rows, cols));
  }
  sym.memo = v;
  return v;
}

Value Elaborator::eval_index(const Expr& e, Instance& scope) {
  const Value base = eval(*e.args[0], scope);
  alg_.require_numeric(base, "the indexed value", e.loc);
  const std::size_t nidx = e.args.size() - 1;
  if (nidx > 2) throw SourceError(e.loc, "found " + std::to_string(nidx) + " indices, expected one or two");
  auto range = [&](const Expr& ix, int extent, const char* what) {
    int lo, hi;
    if (ix.kind == ExprKind::Range) {
      lo = eval_int(*ix.args[0], scope, std::string("a ") + what + " index", 1);
      hi = eval_int(*ix.args[1], scope, std::string("a ") + what + " index", 1);
    } else {
      lo = hi = eval_int(ix, scope, std::string("a ") + what + " index", 1);
    }
    if (hi > extent || lo > hi)
      throw SourceError(ix.loc, "found " + std::string(what) + " index " + std::to_string(lo) +
                                   (lo != hi ? ":" + std::to_string(hi) : "") + " into " + shape_text(base) +
                                   ", expected 1.." + std::to_string(extent));
    return std::pair<int, int>{lo - 1, hi - 1};
  };
  std::pair<int, int> rr, cr{0, 0};
  if (nidx == 1) {
    if (base.cols != 1 && base.rows != 1)
      throw SourceError(e.loc, "found one index into " + shape_text(base) + ", expected [row, column]");
    if (base.cols == 1) rr = range(*e.args[1], base.rows, "vector");
    else { rr = {0, 0}; cr = range(*e.args[1], base.cols, "vector"); }
  } else {
    rr = range(*e.args[1], base.rows, "row");
    cr = range(*e.args[2], base.cols, "column");
  }
  Value r = Value::matrix(rr.second - rr.first + 1, cr.second - cr.first + 1, {});
  for (int i = rr.first; i <= rr.second; ++i)
    for (int j = cr.first; j <= cr.second; ++j) r.e.push_back(base.at(i, j));
  return r;
}

Value Elaborator::eval_matrix(const Expr& e, Instance& scope) {
  std::vector<std::vector<ExprId>> rows;
  for (const auto& row : e.rows) {
    rows.emplace_back();
    for (const auto& x : row) {
      const Value v = eval(*x, scope);
      if (!v.is_scalar())
        throw SourceError(lang::first_loc(*x), "found " + shape_text(v) + " inside [...], expected scalars "
                                 "(build from vectors with hcat(...) or vcat(...))");
      rows.back().push_back(v.e[0]);
    }
    if (rows.back().size() != rows.front().size())
      throw SourceError(lang::first_loc(*row.front()), "found a row of " + std::to_string(rows.back().size()) +
                                             " entries, expected " + std::to_string(rows.front().size()) +
                                             " like the first row");
  }
  if (!e.row_form) return Value::matrix(static_cast<int>(rows[0].size()), 1, rows[0]);  // [a, b, c]
  Value m = Value::matrix(static_cast<int>(rows.size()), static_cast<int>(rows[0].size()), {});
  for (auto& r : rows) m.e.insert(m.e.end(), r.begin(), r.end());
  return m;
}

Value Elaborator::integral(const Expr& call, Instance& scope) {
  if (const_mode_) throw NotConstant{call.loc, "integral()"};
  if (call.args.size() != 2)
    throw SourceError(call.loc, "found " + std::to_string(call.args.size()) +
                                   " arguments to integral, expected 2: integral(rate, initial value)");
  const auto key = std::make_pair(&call, static_cast<const Instance*>(&scope));
  if (auto it = integrals_.find(key); it != integrals_.end()) return it->second;
  const Value u = eval(*call.args[0], scope);
  alg_.require_numeric(u, "the rate of integral()", call.args[0]->loc);
  const Value x0 = eval_const(*call.args[1], scope, "the initial value of integral()");
  require_finite(sys_.pool, x0, "the initial value of integral()", lang::first_loc(*call.args[1]));
  if (!x0.is_scalar() && !x0.same_shape(u))
    throw SourceError(lang::first_loc(*call.args[1]), "found " + shape_text(x0) + " as the initial value of integral() of " +
                                            shape_text(u) + ", expected the same shape or a scalar");
  std::string name;
  if (auto it = integral_names_.find(&call); it != integral_names_.end()) name = it->second;
  else name = scope.sub("integral@" + std::to_string(call.loc.line) + ":" + std::to_string(call.loc.column));
  const auto ids = new_vars(name, u.rows, u.cols, "", constant_values(sys_.pool, x0), true, call.loc);
  Value x = Value::matrix(u.rows, u.cols, {});
  Value dx = Value::matrix(u.rows, u.cols, {});
  for (auto i : ids) {
    x.e.push_back(sys_.pool.var(i));
    dx.e.push_back(sys_.pool.der(i));
  }
  add_equation(dx, u, name + " (integral)", call.loc);
  integrals_.emplace(key, x);
  return x;
}

Value Elaborator::registry_call(const Expr& e, Instance& scope) {
  const Builtin* b = builtin_registry().find(e.text);
  if (!b)
    throw SourceError(e.loc, "found unknown function '" + e.text + "', expected a function of the language "
                            "(sin, cos, cross, skew, ...) or a registered builtin");
  const int n = static_cast<int>(e.args.size());
  if (n < b->min_args || n > b->max_args)
    throw SourceError(e.loc, "found " + std::to_string(n) + (n == 1 ? " argument" : " arguments") + " to " +
                                e.text + ", expected " + b->signature);
  std::vector<BuiltinArg> args;
  for (int i = 0; i < n; ++i) {
    const Expr& a = *e.args[static_cast<std::size_t>(i)];
    const Value v = eval_const(a, scope, "argument " + std::to_string(i + 1) + " of " + e.text + "()");
    BuiltinArg ba;
    ba.is_string = v.is_string;
    ba.text = v.str;
    if (!v.is_string) ba.number = ConstMatrix{v.rows, v.cols, constant_values(sys_.pool, v)};
    args.push_back(std::move(ba));
  }
  BuiltinContext ctx{e.loc, model_file_, opts_.library_path};
  ConstMatrix m;
  try {
    m = b->fn(args, ctx);
  } catch (const SourceError&) {
    throw;
  } catch (const std::exception& ex) {
    throw SourceError(e.loc, std::string("found an error in ") + e.text + "(): " + ex.what() +
                                ", expected " + b->signature + " to succeed");
  }
  if (m.rows < 1 || m.cols < 1 || m.values.size() != static_cast<std::size_t>(m.rows * m.cols))
    throw std::logic_error("builtin " + e.text + " returned a malformed matrix");
  Value v = Value::matrix(m.rows, m.cols, {});
  for (double x : m.values) v.e.push_back(sys_.pool.constant(x));
  return v;
}

}  // namespace bondsim::graph::detail

// Event actions: `discrete NAME = START;` declares piecewise-constant unknowns that only
// `when` actions change (inputs of the System, like held values), and
// `when CONDITION { reinit(x, v); d = v; }` becomes a dae::When.  Also the other
// statements that are equations but not integrated ones: `initial equation` (the start
// only) and `invariant` (kept by the solver's projection).
#include <cmath>

#include "bondsim/graph/elaborator.h"
#include "diagnostics/source_error.h"

namespace bondsim::graph::detail {

using lang::StmtKind;

namespace {

bool has_relation(const ExprPool& pool, ExprId e) {
  std::vector<ExprId> stack{e};
  while (!stack.empty()) {
    const dae::Node& n = pool.node(stack.back());
    stack.pop_back();
    if (dae::is_relation(n.op)) return true;
    const int k = dae::arity(n.op);
    if (k >= 1) stack.push_back(n.a);
    if (k >= 2) stack.push_back(n.b);
    if (k >= 3) stack.push_back(n.c);
  }
  return false;
}

}  // namespace

void Elaborator::declare_discrete(Instance& inst, const Stmt& s) {
  const std::string path = inst.sub(s.name);
  int rows = 1, cols = 1;
  if (!s.shape.empty()) {
    rows = eval_int(*s.shape[0], inst, "the size of " + path, 1);
    if (s.shape.size() > 1) cols = eval_int(*s.shape[1], inst, "the size of " + path, 1);
  }
  const Value start = eval_const(*s.value, inst, "the initial value of discrete variable " + path);
  if (start.is_string || !(start.is_scalar() || (start.rows == rows && start.cols == cols)))
    throw SourceError(lang::first_loc(*s.value), "found " + shape_text(start) + " as the initial value of " + path +
                                                     ", expected " + shape_text(rows, cols) + " or a scalar");
  const std::vector<double> values = constant_values(sys_.pool, start);
  Value val = Value::matrix(rows, cols, {});
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double v = values[start.is_scalar() ? 0 : static_cast<std::size_t>(r * cols + c)];
      if (!std::isfinite(v))
        throw SourceError(lang::first_loc(*s.value), "found a non-finite initial value of " + path +
                                                         ", expected a finite number");
      dae::Input in;
      in.name = path + element_name(static_cast<std::size_t>(r * cols + c), rows, cols);
      in.initial = v;
      in.where = s.name_loc;
      const auto idx = static_cast<std::uint32_t>(sys_.inputs.size());
      sys_.inputs.push_back(std::move(in));
      val.e.push_back(sys_.pool.input(idx));
    }
  Symbol sym;
  sym.kind = Symbol::Kind::Hold;  // piecewise constant, like a held value
  sym.loc = s.name_loc;
  sym.stmt = &s;
  sym.value = std::move(val);
  declare_symbol(inst, s.name, std::move(sym));
}

void Elaborator::when_block(Instance& inst, const Stmt& s) {
  const SourceLoc& cond_at = lang::first_loc(*s.value);
  const Value c = eval(*s.value, inst);
  if (!c.is_scalar() || !has_relation(sys_.pool, c.e[0]))
    throw SourceError(cond_at, "found " + (c.is_scalar() ? std::string("a condition without a relation of the "
                                                                       "unknowns or time")
                                                         : shape_text(c)) +
                                   " after 'when', expected a relation such as 'x < 0' (an event the solver finds)");
  dae::When w;
  w.condition = c.e[0];
  w.where = cond_at;
  for (const Stmt& a : s.body) {
    const Value v = eval(*a.value, inst);
    Value target;
    if (a.kind == StmtKind::Reinit) {
      target = eval(*a.lhs, inst);
      for (ExprId e : target.e)
        if (target.is_string || sys_.pool.node(e).op != dae::Op::Var)
          throw SourceError(lang::first_loc(*a.lhs), "found an expression that is not an unknown as the target of "
                                                     "reinit, expected a state (e.g. a mass's flow m.f, a spring's q, "
                                                     "a declared state)");
    } else {
      const auto it = inst.symbols.find(a.name);
      if (it == inst.symbols.end() || it->second.kind != Symbol::Kind::Hold || !it->second.stmt ||
          it->second.stmt->kind != StmtKind::Discrete)
        throw SourceError(a.name_loc, "found '" + a.name + "' assigned in 'when', expected a discrete variable of " +
                                          (inst.path.empty() ? "the model" : inst.path) +
                                          " (declared 'discrete " + a.name + " = START;')");
      target = it->second.value;
    }
    if (v.is_string || v.rows != target.rows || v.cols != target.cols)
      throw SourceError(lang::first_loc(*a.value), "found " + shape_text(v) + " as the new value, expected " +
                                                       shape_text(target.rows, target.cols) + " like its target");
    for (std::size_t k = 0; k < v.e.size(); ++k) {
      dae::WhenAction act;
      act.reinit = a.kind == StmtKind::Reinit;
      act.target = target.e[k];
      act.input = act.reinit ? 0 : sys_.pool.node(target.e[k]).a;
      act.value = v.e[k];
      act.where = a.loc;
      w.actions.push_back(act);
    }
  }
  sys_.whens.push_back(std::move(w));
}

void Elaborator::initial_statement(Instance& inst, const Stmt& s) {
  if (s.kind == StmtKind::Steady) {
    if (inst.parent)
      throw SourceError(s.loc, "found 'initial steady' in component " + inst.type +
                                   ", expected it only in the model (it concerns every state)");
    if (sys_.steady_start)
      throw SourceError(s.loc, "found a second 'initial steady', expected one",
                        {"first at " + format_location(*sys_.steady_start)});
    sys_.steady_start = s.loc;
    return;
  }
  const Value lhs = eval(*s.lhs, inst);
  const Value rhs = eval(*s.value, inst);
  const std::size_t first = sys_.eqs.size();
  add_equation(lhs, rhs, (inst.path.empty() ? inst.type : inst.path) + ": initial equation", s.loc);
  // add_equation appends to the model's equations: move them to the initial ones.
  for (std::size_t i = first; i < sys_.eqs.size(); ++i) sys_.initial_equations.push_back(sys_.eqs[i]);
  sys_.eqs.resize(first);
}

void Elaborator::invariant_statement(Instance& inst, const Stmt& s) {
  const Value lhs = eval(*s.lhs, inst);
  const Value rhs = eval(*s.value, inst);
  const std::size_t first = sys_.eqs.size();
  add_equation(lhs, rhs, (inst.path.empty() ? inst.type : inst.path) + ": invariant", s.loc);
  // add_equation appends to the model's equations: move them to the invariants.
  for (std::size_t i = first; i < sys_.eqs.size(); ++i) sys_.invariants.push_back(sys_.eqs[i]);
  sys_.eqs.resize(first);
  for (const lang::Arg& a : s.args) {
    const Value v = eval(*a.value, inst);
    for (std::size_t k = 0; !v.is_string && k < v.e.size(); ++k)
      if (sys_.pool.node(v.e[k]).op != dae::Op::Var)
        throw SourceError(a.loc, "found " + shape_text(v) + " that is not an unknown after 'given', expected "
                                     "the states the projection onto the invariant is not to move");
    if (v.is_string)
      throw SourceError(a.loc, "found a string after 'given', expected the states the projection is not to move");
    for (ExprId e : v.e) sys_.held_states.push_back({sys_.pool.node(e).a, a.loc});
  }
}

}  // namespace bondsim::graph::detail

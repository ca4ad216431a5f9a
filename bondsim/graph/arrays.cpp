// Arrays of components and loops: `Section s[N] (...)` declares instances s[1] ... s[N]
// (instantiate.cpp); `for i in LO:HI { ... }` runs its bonds and equations once per i,
// with i a constant of the enclosing body.
#include <cmath>

#include "bondsim/graph/elaborator.h"
#include "diagnostics/source_error.h"

namespace bondsim::graph::detail {

void Elaborator::for_each_index(Instance& inst, const Stmt& s, const std::function<void(const Stmt&)>& body) {
  const std::string what = "the range of 'for " + s.name + "'";
  const double lo = eval_number(*s.lhs, inst, what), hi = eval_number(*s.value, inst, what);
  if (lo != std::floor(lo) || hi != std::floor(hi))
    throw SourceError(lang::first_loc(*s.lhs), "found a range " + std::to_string(lo) + ":" + std::to_string(hi) +
                                                   " in 'for', expected integer bounds");
  if (inst.symbols.count(s.name))
    throw SourceError(s.name_loc, "found loop variable '" + s.name + "', which is already a name of " +
                                      (inst.path.empty() ? "the model" : inst.path) + ", expected a new name");
  for (double i = lo; i <= hi; ++i) {
    Symbol sym;
    sym.kind = Symbol::Kind::Parameter;
    sym.loc = s.name_loc;
    sym.value = Value::scalar(sys_.pool.constant(i));
    inst.symbols[s.name] = std::move(sym);
    try {
      for (const Stmt& b : s.body) body(b);
    } catch (...) {
      inst.symbols.erase(s.name);
      throw;
    }
    inst.symbols.erase(s.name);
  }
}

std::string Elaborator::array_element(Instance& inst, const std::string& name, const Expr& index) {
  const int k = eval_int(index, inst, "the index into array " + name, 1);
  const std::string element = name + "[" + std::to_string(k) + "]";
  if (!inst.symbols.count(element)) {
    int n = 0;
    while (inst.symbols.count(name + "[" + std::to_string(n + 1) + "]")) ++n;
    throw SourceError(index.loc, "found index " + std::to_string(k) + " into array " + name + ", expected " +
                                     (n > 0 ? "1 to " + std::to_string(n) : std::string("an array of components")));
  }
  return element;
}

}  // namespace bondsim::graph::detail

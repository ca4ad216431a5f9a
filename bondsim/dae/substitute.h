#pragma once
// Rewriting expressions: replace leaves (Var, Der, Input, Time) by other expressions and
// rebuild the DAG through the pool's builders, so constants fold again.  Alias
// elimination and the mapping between variable numberings of the analysis use it.

#include <functional>
#include <unordered_map>
#include <vector>

#include "bondsim/dae/expr.h"

namespace bondsim::dae {

class Substitution {
 public:
  // leaf_map(leaf) returns the replacement for a leaf node (or the leaf itself).
  using LeafMap = std::function<ExprId(ExprId leaf)>;
  Substitution(ExprPool& pool, LeafMap leaf_map);

  ExprId apply(ExprId e);

 private:
  ExprId rebuild(ExprId e);
  ExprPool& pool_;
  LeafMap leaf_map_;
  std::unordered_map<ExprId, ExprId> memo_;
};

// The distinct leaves of the given kinds under root(s), in increasing node order.
// `stamp` is scratch space indexed by node id, reused between calls to avoid clearing.
class LeafCollector {
 public:
  explicit LeafCollector(const ExprPool& pool) : pool_(pool) {}
  // Appends to out the leaf node ids under e whose operator satisfies want(op).
  void collect(ExprId e, const std::function<bool(Op)>& want, std::vector<ExprId>& out);
  // Every node under e (including e), in increasing id order, appended to out.
  void nodes(ExprId e, std::vector<ExprId>& out);

 private:
  void walk(ExprId e, std::vector<ExprId>& visited);
  const ExprPool& pool_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
};

}  // namespace bondsim::dae

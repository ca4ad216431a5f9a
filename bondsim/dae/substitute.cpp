#include "bondsim/dae/substitute.h"

#include <algorithm>

namespace bondsim::dae {

Substitution::Substitution(ExprPool& pool, LeafMap leaf_map)
    : pool_(pool), leaf_map_(std::move(leaf_map)) {}

ExprId Substitution::apply(ExprId root) {
  if (auto it = memo_.find(root); it != memo_.end()) return it->second;
  std::vector<std::pair<ExprId, bool>> stack{{root, false}};
  while (!stack.empty()) {
    auto [e, children_done] = stack.back();
    stack.pop_back();
    if (memo_.count(e)) continue;
    const Node& n = pool_.node(e);
    const int k = arity(n.op);
    if (k == 0 || children_done) {
      memo_.emplace(e, rebuild(e));
      continue;
    }
    stack.push_back({e, true});
    const ExprId kids[3] = {n.a, n.b, n.c};
    for (int i = 0; i < k; ++i)
      if (!memo_.count(kids[i])) stack.push_back({kids[i], false});
  }
  return memo_.at(root);
}

ExprId Substitution::rebuild(ExprId e) {
  const Node n = pool_.node(e);
  switch (arity(n.op)) {
    case 0:
      return n.op == Op::Const ? e : leaf_map_(e);
    case 1:
      if (n.op == Op::Table) return pool_.table(n.b, n.c, memo_.at(n.a));
      return pool_.unary(n.op, memo_.at(n.a));
    case 2:
      return pool_.binary(n.op, memo_.at(n.a), memo_.at(n.b));
    default:
      return pool_.select(memo_.at(n.a), memo_.at(n.b), memo_.at(n.c));
  }
}

void LeafCollector::walk(ExprId root, std::vector<ExprId>& visited) {
  if (stamp_.size() < pool_.size()) stamp_.resize(pool_.size(), 0);
  if (++generation_ == 0) {  // wrapped: clear once every 2^32 walks
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
  std::vector<ExprId> stack{root};
  while (!stack.empty()) {
    const ExprId e = stack.back();
    stack.pop_back();
    if (stamp_[e] == generation_) continue;
    stamp_[e] = generation_;
    visited.push_back(e);
    const Node& n = pool_.node(e);
    const int k = arity(n.op);
    if (k >= 1) stack.push_back(n.a);
    if (k >= 2) stack.push_back(n.b);
    if (k >= 3) stack.push_back(n.c);
  }
}

void LeafCollector::collect(ExprId e, const std::function<bool(Op)>& want,
                            std::vector<ExprId>& out) {
  std::vector<ExprId> visited;
  walk(e, visited);
  const std::size_t first = out.size();
  for (ExprId v : visited)
    if (arity(pool_.node(v).op) == 0 && want(pool_.node(v).op)) out.push_back(v);
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

void LeafCollector::nodes(ExprId e, std::vector<ExprId>& out) {
  const std::size_t first = out.size();
  walk(e, out);
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

}  // namespace bondsim::dae

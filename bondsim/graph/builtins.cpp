#include "bondsim/graph/builtins.h"

namespace bondsim::graph {

void BuiltinRegistry::add(Builtin b) {
  std::string key = b.name;
  table_[key] = std::move(b);
}

const Builtin* BuiltinRegistry::find(const std::string& name) const {
  auto it = table_.find(name);
  return it == table_.end() ? nullptr : &it->second;
}

std::vector<std::string> BuiltinRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : table_) out.push_back(k);
  return out;
}

BuiltinRegistry& builtin_registry() {
  static BuiltinRegistry registry;
  return registry;
}

}  // namespace bondsim::graph

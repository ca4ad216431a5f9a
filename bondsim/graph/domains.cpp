#include "bondsim/graph/domains.h"

namespace bondsim::graph {

namespace {

const Domain kDomains[] = {
    {"translation", "N", "m/s", "m", "N*s"},
    {"rotation", "N*m", "rad/s", "rad", "N*m*s"},
    {"electrical", "V", "A", "C", "V*s"},
    {"hydraulic", "Pa", "m^3/s", "m^3", "Pa*s"},
    {"thermal", "K", "W/K", "J/K", "K*s"},
};

}  // namespace

const Domain* find_domain(const std::string& name) {
  for (const Domain& d : kDomains)
    if (name == d.name) return &d;
  return nullptr;
}

std::vector<std::string> domain_names() {
  std::vector<std::string> out;
  for (const Domain& d : kDomains) out.emplace_back(d.name);
  return out;
}

}  // namespace bondsim::graph

#pragma once
// Physical domains of bonds: they give bond variables and element states their units.
// A domain is declared on an element, a junction or a component port and spreads along
// bonds and through junctions (not through TF/GY, which may join two domains).

#include <string>
#include <vector>

namespace bondsim::graph {

struct Domain {
  const char* name;
  const char* effort;        // unit of e
  const char* flow;          // unit of f
  const char* displacement;  // unit of q = integral of f
  const char* momentum;      // unit of p = integral of e
};

// nullptr if `name` is not a known domain.
const Domain* find_domain(const std::string& name);
std::vector<std::string> domain_names();

}  // namespace bondsim::graph

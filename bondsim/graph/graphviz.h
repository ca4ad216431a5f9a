#pragma once
// A BondGraph as Graphviz dot text, drawn like the paper's Figs. 4 and 10: elements as
// labels ("I:mass"), junctions as "0"/"1", bonds as half-arrow edges pointing where
// positive power flows (vector bonds drawn thicker with their dimension), component
// instances as nested clusters, components that define their own equations as boxes.

#include <string>

#include "bondsim/graph/bond_graph.h"

namespace bondsim::graph {

std::string to_dot(const BondGraph& g, const std::string& title);

}  // namespace bondsim::graph

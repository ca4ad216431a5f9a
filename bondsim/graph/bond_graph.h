#pragma once
// The elaborated bond graph of a model, kept beside the dae::System for tools that show
// or inspect the structure (`bondsim graph` draws it like the paper's Figs. 4 and 10).
// Bonds that cross component ports are already merged: each Bond joins two terminal
// nodes (elements, junctions, or a component that defines its own equations).

#include <cstdint>
#include <string>
#include <vector>

#include "bondsim/dae/system.h"

namespace bondsim::graph {

enum class NodeKind : std::uint8_t {
  Se, Sf, I, C, R, TF, GY, MTF, MGY,
  Zero,       // 0-junction: common effort, flows sum to zero
  One,        // 1-junction: common flow, efforts sum to zero
  Equations,  // a component instance whose ports are constrained by its own equations
};

const char* node_kind_name(NodeKind k);  // "Se", ..., "0", "1", "eq"

// A component instance (the model itself is cluster 0, parent -1).
struct Cluster {
  std::string path;       // "" for the model, "robot.link2" ...
  std::string component;  // the component's (or model's) name
  int parent = -1;
  SourceLoc where;
};

struct Node {
  NodeKind kind = NodeKind::Zero;
  std::string path;                // hierarchical name, e.g. "link2.m"
  std::string name;                // the last part of path (label)
  int cluster = 0;
  std::vector<std::string> ports;  // port names; junctions get one per bond ("" names)
  SourceLoc where;
};

struct BondEnd {
  int node = -1;
  int port = -1;           // index into Node::ports
  bool power_in = false;   // the half-arrow points into this node (positive e*f enters it)
};

struct Bond {
  BondEnd a, b;            // normally a.power_in == false and b.power_in == true
  int dim = 1;
  std::string name;        // the name of its variables, e.g. "link2.m" for link2.m.e, link2.m.f
  std::vector<std::uint32_t> e, f;  // indices into System::vars (dim each)
  SourceLoc where;    // the bond statement (the outermost part, if merged)
};

struct BondGraph {
  std::vector<Cluster> clusters;
  std::vector<Node> nodes;
  std::vector<Bond> bonds;
};

}  // namespace bondsim::graph

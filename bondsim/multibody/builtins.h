#pragma once
// The multibody library's compile-time builtins for model files: mass properties of the
// project's part meshes (models/parts/*.stl), so a model computes its bodies' masses,
// centres of mass and inertias from the same geometry the visualizer draws.
//
//   mesh_volume(part [, unit_m])        volume of the closed mesh, m^3
//   mesh_com(part [, unit_m])           centre of mass (homogeneous solid), m, mesh axes
//   mesh_inertia(part, mass [, unit_m]) inertia tensor about the centre of mass of the
//                                       homogeneous solid of total mass `mass` (kg),
//                                       kg m^2, mesh axes (3x3)
//
// `part` is a part name, found as the scene scripts find it (builtins_part_search.h);
// `unit_m` is the length of one mesh unit in metres, default 0.001 (the project's parts
// are in millimetres, like the scene scripts).  The mesh must be closed and outward
// oriented (geometry/topology/mesh_topology.h); anything else is a model error at the
// call, naming the file.
//
// Call register_multibody_builtins(bondsim::graph::builtin_registry()) once before
// loading models (the `bondsim` program does it in main).

#include "bondsim/graph/builtins.h"

namespace bondsim::multibody {

void register_multibody_builtins(graph::BuiltinRegistry& registry);

}  // namespace bondsim::multibody

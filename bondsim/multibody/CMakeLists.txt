# multibody/: rigid-body support for the engine.  For now: mass properties (volume,
# centre of mass, inertia) of the closed triangle meshes of a body's parts.
add_library(bondsim_multibody
  mesh_topology.cpp
  mesh_mass_properties.cpp
)
target_include_directories(bondsim_multibody PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_multibody PUBLIC bondsim_meshfile Eigen3::Eigen)
bondsim_defaults(bondsim_multibody)

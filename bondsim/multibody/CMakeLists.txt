# multibody/: rigid-body support for the engine.  For now: mass properties (volume,
# centre of mass, inertia) of the closed triangle meshes of a body's parts.
add_library(bondsim_multibody
  mesh_topology.cpp
  mesh_mass_properties.cpp
)
target_include_directories(bondsim_multibody PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_multibody PUBLIC bondsim_meshfile Eigen3::Eigen)
bondsim_defaults(bondsim_multibody)

# The model language's builtins over part meshes (mesh_volume, mesh_com, mesh_inertia),
# registered in the front end's builtin registry (builtins.h).  A library of its own so
# that bondsim_multibody (mass properties) does not depend on the language.
# body_info: the rigid_body annotations read back (bondsim info, tests).
add_library(bondsim_multibody_builtins
  builtins.cpp
  builtins_part_search.cpp
  body_info.cpp
)
target_include_directories(bondsim_multibody_builtins PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_multibody_builtins PUBLIC bondsim_graph bondsim_multibody bondsim_meshfile
  nlohmann_json::nlohmann_json PRIVATE bondsim_layout)
bondsim_defaults(bondsim_multibody_builtins)

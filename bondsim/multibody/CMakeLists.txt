# multibody/: rigid-body support for the engine.  The model language's builtins over
# part meshes (mesh_volume, mesh_com, mesh_inertia), registered in the front end's
# builtin registry (builtins.h), on the mass properties of geometry/; body_info and
# joint_info: the rigid_body and joint annotations read back (bondsim info, tests).
add_library(bondsim_multibody_builtins
  builtins.cpp
  builtins_part_search.cpp
  body_info.cpp
  joint_info.cpp
)
target_include_directories(bondsim_multibody_builtins PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_multibody_builtins PUBLIC bondsim_graph bondsim_geometry
  nlohmann_json::nlohmann_json PRIVATE bondsim_layout)
bondsim_defaults(bondsim_multibody_builtins)

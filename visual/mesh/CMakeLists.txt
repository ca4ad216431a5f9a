# mesh/: the geometry the script's shapes and parts become: primitives, polygon
# triangulation, shading normals, the part search path and part loading (reading the
# file is geometry/meshfile's, on assimp).
add_library(bondsim_visual_mesh
  mesh_ops.cpp
  polygon.cpp
  primitives.cpp
  normals.cpp
  part_search.cpp
  part_loader.cpp
)
target_include_directories(bondsim_visual_mesh PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_visual_mesh PUBLIC Eigen3::Eigen bondsim_geometry PRIVATE assimp::assimp)
bondsim_defaults(bondsim_visual_mesh)

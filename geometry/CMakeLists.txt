# geometry/: the shapes both programs work on, below both of them (neither bondsim/ nor
# visual/ is included from here).
#   meshfile/  triangle meshes on disk: reading (assimp: STL, OBJ, PLY, ...), binary STL
#   topology/  is a triangle soup the closed, oriented boundary of a solid; its shells
#   mass/      volume, centre of mass and inertia of a closed mesh
add_library(bondsim_geometry
  meshfile/read_mesh.cpp
  meshfile/write_stl.cpp
  topology/mesh_topology.cpp
  mass/mesh_mass_properties.cpp
)
target_include_directories(bondsim_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_geometry PUBLIC Eigen3::Eigen PRIVATE assimp::assimp)
bondsim_defaults(bondsim_geometry)

# collision/: the contact queries on FCL (exact primitives, BVH meshes built once),
# a library of its own so that only the programs that query contacts link FCL.
add_library(bondsim_geometry_collision
  collision/manifold.cpp
  collision/fcl_shape.cpp
  collision/pair_query.cpp
  collision/support.cpp
  collision/convex_penetration.cpp
  collision/point_depth.cpp
  collision/mesh_box_contact.cpp
)
target_include_directories(bondsim_geometry_collision PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_geometry_collision PUBLIC bondsim_geometry fcl Eigen3::Eigen)
bondsim_defaults(bondsim_geometry_collision)

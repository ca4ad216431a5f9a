# meshfile/: triangle meshes on disk. Reading goes through assimp (STL first, and any
# other format it reads: OBJ, PLY, ...); writing is binary STL only, which is what the
# project ships under models/parts/.
add_library(bondsim_meshfile
  read_mesh.cpp
  write_stl.cpp
)
target_include_directories(bondsim_meshfile PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_meshfile PUBLIC Eigen3::Eigen PRIVATE assimp::assimp)
bondsim_defaults(bondsim_meshfile)

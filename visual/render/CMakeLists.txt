# The off-screen renderer: OSMesa (llvmpipe) with an OpenGL 4.5 core context, the
# camera, the floor grid, and the trajectory CSV reader for frame sequences.
# bondsim_visual_render carries the PNG side too (bondsim_visual_image).
# Joint trajectories and their CSV reader: no rendering; what its fuzz harness links.
add_library(bondsim_visual_trajectory STATIC
  sequence/trajectory.cpp
  sequence/trajectory_csv.cpp)
target_include_directories(bondsim_visual_trajectory PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_visual_trajectory PUBLIC Eigen3::Eigen)
bondsim_defaults(bondsim_visual_trajectory)

add_library(bondsim_visual_render STATIC
  allocator_tuning.cpp
  osmesa_context.cpp
  shader_program.cpp
  scene_bounds.cpp
  camera.cpp
  floor_grid.cpp
  edge_smoothing.cpp
  renderer.cpp
  sequence/frame_sequence.cpp)
target_include_directories(bondsim_visual_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_visual_render PUBLIC bondsim_visual_trajectory bondsim_visual_image Eigen3::Eigen PkgConfig::OSMESA)
bondsim_defaults(bondsim_visual_render)

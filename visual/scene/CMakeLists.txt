# scene/: the scene tree (scene.h, shared with render/) and its kinematics.
# bondsim_visual_scene is the visualizer's front half in one target: script + scene +
# mesh; the renderer and the CLI link it.
add_library(bondsim_visual_scene
  kinematics.cpp
)
target_include_directories(bondsim_visual_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_visual_scene PUBLIC bondsim_visual_script bondsim_visual_mesh Eigen3::Eigen)
bondsim_defaults(bondsim_visual_scene)

# The contact queries of the scene's Contact pairs, on FCL; a target of its own so that
# the renderer does not link FCL.
add_library(bondsim_visual_contacts
  scene_contacts.cpp
)
target_include_directories(bondsim_visual_contacts PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_visual_contacts PUBLIC bondsim_visual_scene bondsim_geometry_collision)
bondsim_defaults(bondsim_visual_contacts)

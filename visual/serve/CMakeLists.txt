# serve/: the visualizer's side of a co-simulation (`bondsim-visual serve`): the handshake
# offer and probe answers from the scene's kinematics, contact points from its contact
# queries, frames every 1/fps of simulated time rendered on a thread of their own, a
# camera for the reachable workspace.
add_library(bondsim_visual_serve
  frame_schedule.cpp
  workspace_bounds.cpp
  frame_pipeline.cpp
  contact_answer.cpp
  scene_service.cpp
)
target_include_directories(bondsim_visual_serve PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_visual_serve PUBLIC bondsim_visual_scene bondsim_visual_contacts bondsim_visual_render
  bondsim_ipc)
bondsim_defaults(bondsim_visual_serve)

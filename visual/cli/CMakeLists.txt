# cli/: the `bondsim-visual` program, one file per subcommand (commands.h).
add_executable(bondsim-visual
  main.cpp
  scene_options.cpp
  view_options.cpp
  number_format.cpp
  cmd_check.cpp
  cmd_probe.cpp
  cmd_contacts.cpp
  cmd_render.cpp
  cmd_serve.cpp
  stop_signals.cpp
)
target_link_libraries(bondsim-visual PRIVATE bondsim_visual_scene bondsim_visual_contacts bondsim_visual_render bondsim_visual_serve CLI11::CLI11)
bondsim_defaults(bondsim-visual)

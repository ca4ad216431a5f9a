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
  cmd_view.cpp
  viewer_setup.cpp
)
target_link_libraries(bondsim-visual PRIVATE bondsim_visual_scene bondsim_visual_contacts bondsim_visual_render bondsim_visual_serve bondsim_visual_view CLI11::CLI11)
add_dependencies(bondsim-visual bondsim_viewer_assets)  # the page, served from viewer/ beside it
bondsim_defaults(bondsim-visual)

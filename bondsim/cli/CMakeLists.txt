# cli/: the `bondsim` program, one file per subcommand (commands.h registers them).
add_executable(bondsim
  main.cpp
  model_args.cpp
  run_settings.cpp
  interrupt.cpp
  progress.cpp
  visual_process.cpp
  cosim_options.cpp
  cosim_session.cpp
  cmd_run.cpp
  cmd_check.cpp
  cmd_plot.cpp
  cmd_graph.cpp
  cmd_info.cpp
  cmd_sweep.cpp
  sweep_plan.cpp
  part_recorder.cpp
  zip_archive.cpp
  cmd_export.cpp
  cmd_import.cpp
)
target_link_libraries(bondsim PRIVATE bondsim_graph bondsim_dae bondsim_solve bondsim_sinks bondsim_ipc_exchange
  bondsim_plot bondsim_multibody_builtins bondsim_fmi_model bondsim_layout bondsim_urdf_import PkgConfig::LIBZIP
  CLI11::CLI11)
# `bondsim export fmu` copies the FMU library beside the program into each FMU.
if(TARGET bondsim_fmu)
  add_dependencies(bondsim bondsim_fmu)
endif()
bondsim_defaults(bondsim)

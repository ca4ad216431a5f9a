# sinks/: where a run's results go (CSV streaming; the IPC sink comes with issue 5).
add_library(bondsim_sinks
  csv_sink.cpp
)
target_include_directories(bondsim_sinks PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_sinks PUBLIC bondsim_solve Threads::Threads)
bondsim_defaults(bondsim_sinks)

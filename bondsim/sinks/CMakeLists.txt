# sinks/: where a run's results go: CSV streaming, and the IPC component's exchange.
add_library(bondsim_sinks
  csv_sink.cpp
  event_log.cpp
)
target_include_directories(bondsim_sinks PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_sinks PUBLIC bondsim_solve Threads::Threads)
bondsim_defaults(bondsim_sinks)

# The IPC component's runtime: the model's ipc block exchanged with the
# visualizer over bondsim_ipc, and the received columns of the result rows.
add_library(bondsim_ipc_exchange
  ipc_layout.cpp
  ipc_exchange.cpp
  received_columns.cpp
)
target_include_directories(bondsim_ipc_exchange PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_ipc_exchange PUBLIC bondsim_solve bondsim_ipc)
bondsim_defaults(bondsim_ipc_exchange)

# bench/ipc: round-trip latency of the lock-step exchange against a bare baseline.
# Run with bench/ipc/run.sh.
add_executable(ipc_latency ipc_latency.cpp bare_pingpong.cpp latency_stats.cpp)
target_link_libraries(ipc_latency PRIVATE bondsim_ipc CLI11::CLI11)
bondsim_defaults(ipc_latency)

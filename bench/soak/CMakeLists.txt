# bench/soak: `serve --persist` through thousands of sessions, killed clients and garbage
# clients, its memory and descriptors compared (bench/soak/run.sh; docs/cosimulation.md).
add_executable(serve_soak soak.cpp)
target_link_libraries(serve_soak PRIVATE bondsim_ipc CLI11::CLI11)
bondsim_defaults(serve_soak)

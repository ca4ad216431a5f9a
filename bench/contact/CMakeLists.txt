# bench/contact: contact query time per pair against bare FCL distance in the same run.
# Run with bench/contact/run.sh.
add_executable(contact_bench contact_bench.cpp)
target_link_libraries(contact_bench PRIVATE bondsim_geometry_collision CLI11::CLI11)
target_compile_definitions(contact_bench PRIVATE BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bondsim_defaults(contact_bench)

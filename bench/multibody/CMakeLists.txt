# bench/multibody: the paper's two models at their own defaults (bench/multibody/run.sh).
add_executable(bondsim-multibody-bench multibody_bench.cpp)
target_link_libraries(bondsim-multibody-bench PRIVATE bondsim_multibody_builtins bondsim_solve CLI11::CLI11)
target_compile_definitions(bondsim-multibody-bench PRIVATE BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bondsim_defaults(bondsim-multibody-bench)

# bench/engine: the engine's cost on the test models and on chains of growing size.
add_executable(bondsim-engine-bench engine_bench.cpp)
target_link_libraries(bondsim-engine-bench PRIVATE bondsim_graph bondsim_solve
  bondsim_multibody_builtins CLI11::CLI11)
target_compile_definitions(bondsim-engine-bench PRIVATE
  BONDSIM_BENCH_MODELS="${PROJECT_SOURCE_DIR}/tests/engine/models")
bondsim_defaults(bondsim-engine-bench)

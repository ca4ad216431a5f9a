# The renderer's benchmark (run.sh runs it with the VTK baseline; see docs/rendering.md).
add_executable(bench_render bench_render.cpp vtk_export.cpp)
target_link_libraries(bench_render PRIVATE bondsim_visual_render bondsim_visual_scene bondsim_geometry
  CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_render PRIVATE BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bondsim_defaults(bench_render)

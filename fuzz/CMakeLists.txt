# fuzz/: libFuzzer harnesses (clang only, -DBONDSIM_FUZZ=ON), one per reader of
# untrusted input, each built with ASan+UBSan and linked with only the libraries it
# needs.  docs/fuzzing.md has the commands; .ci/fuzz-smoke runs each briefly.
function(bondsim_fuzz_harness name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  bondsim_defaults(${name})
endfunction()

bondsim_fuzz_harness(fuzz_protocol bondsim_ipc_protocol)
bondsim_fuzz_harness(fuzz_model_language bondsim_graph)
bondsim_fuzz_harness(fuzz_scene_script bondsim_visual_script)
bondsim_fuzz_harness(fuzz_trajectory_csv bondsim_visual_trajectory)
bondsim_fuzz_harness(fuzz_mesh_soup bondsim_geometry)
add_custom_target(fuzz_harnesses DEPENDS fuzz_protocol fuzz_model_language fuzz_scene_script fuzz_trajectory_csv
                                         fuzz_mesh_soup)

# Tests of the renderer (visual/render/) and the PNG side (visual/image/); one file per
# stage.  Each is a few seconds at most (small images).
function(bondsim_render_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE bondsim_visual_render GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  bondsim_defaults(${name})
  # Only matters in the sanitizer build: see lsan.supp.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endfunction()

bondsim_render_test(test_png_codec)
bondsim_render_test(test_atomic_file)
bondsim_render_test(test_frame_writer)
bondsim_render_test(test_renderer_projection)
bondsim_render_test(test_post_process_aa)
bondsim_render_test(test_trajectory_csv)
bondsim_render_test(test_frame_schedule)

# Tests on the paper's scripts: they load scenes through the script front end.
function(bondsim_render_script_test name)
  bondsim_render_test(${name})
  target_link_libraries(${name} PRIVATE bondsim_visual_scene)
  target_compile_definitions(${name} PRIVATE BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BONDSIM_SHARED_DIR="${BONDSIM_SHARED_DIR}")
endfunction()
bondsim_render_script_test(test_render_pendulum_v1)

# Tests that run the program itself.
function(bondsim_render_cli_test name)
  bondsim_render_script_test(${name})
  add_dependencies(${name} bondsim-visual)
  target_compile_definitions(${name} PRIVATE BONDSIM_VISUAL_EXE="$<TARGET_FILE:bondsim-visual>")
endfunction()
bondsim_render_cli_test(test_render_determinism)
bondsim_render_cli_test(test_render_cli)
bondsim_render_script_test(test_render_irb1600_ros)
bondsim_render_script_test(test_camera_framing)

# tests/cosim/: the co-simulation.  Unit tests of its pieces in process, then
# the two real programs as processes: end to end (the IRB 1600 and both pendulums),
# streaming and TCP, and the faults (kill -9 either side, a silent peer, no server, a
# handshake mismatch).
add_executable(test_cosim_units
  test_frame_schedule.cpp
  test_workspace_bounds.cpp
  test_ipc_layout.cpp
  test_ipc_contacts.cpp
  test_scene_service_contacts.cpp
  test_scene_service_mimic.cpp
)
target_link_libraries(test_cosim_units PRIVATE bondsim_visual_serve bondsim_visual_scene bondsim_ipc_exchange
  bondsim_graph bondsim_multibody_builtins GTest::gtest_main)
target_compile_definitions(test_cosim_units PRIVATE BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bondsim_defaults(test_cosim_units)
gtest_discover_tests(test_cosim_units DISCOVERY_TIMEOUT 60)

function(cosim_process_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE bondsim_plot bondsim_visual_image bondsim_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BONDSIM_EXE="$<TARGET_FILE:bondsim>" BONDSIM_VISUAL_EXE="$<TARGET_FILE:bondsim-visual>")
  add_dependencies(${name} bondsim bondsim-visual)
  bondsim_defaults(${name})
  # The programs render with llvmpipe: its caches are reported as leaks (see tests/render/lsan.supp).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp")
endfunction()
cosim_process_test(test_cosim_end_to_end)
cosim_process_test(test_cosim_streaming)
cosim_process_test(test_cosim_faults)
cosim_process_test(test_cosim_contacts)
cosim_process_test(test_cosim_contact_dynamics)
cosim_process_test(test_cosim_serve_stop)
target_link_libraries(test_cosim_serve_stop PRIVATE bondsim_ipc)
# Two network namespaces joined by a veth pair (root only; skipped with the reason
# elsewhere).
cosim_process_test(test_cosim_netns)

# serve with frames against an in-process client: no bondsim needed, so a
# ThreadSanitizer tree can build it with bondsim-visual alone.
add_executable(test_serve_frames test_serve_frames.cpp)
target_link_libraries(test_serve_frames PRIVATE bondsim_ipc bondsim_plot bondsim_test_support GTest::gtest_main)
target_compile_definitions(test_serve_frames PRIVATE BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BONDSIM_EXE="" BONDSIM_VISUAL_EXE="$<TARGET_FILE:bondsim-visual>")
add_dependencies(test_serve_frames bondsim-visual)
bondsim_defaults(test_serve_frames)
gtest_discover_tests(test_serve_frames DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp")
cosim_process_test(test_cosim_falling_box)
cosim_process_test(test_cosim_tilting_deck)
# The IRB 1600 pushing a box (models/abb_irb1600_push.bgm), its first 0.5 s.
cosim_process_test(test_cosim_showcase)

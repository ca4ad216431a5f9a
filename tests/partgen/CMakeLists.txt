# tests/partgen/: the part generator's geometry and the shipped parts (models/parts/).
add_executable(test_partgen_polygon2d test_polygon2d.cpp)
target_link_libraries(test_partgen_polygon2d PRIVATE bondsim_partgen GTest::gtest_main)
bondsim_defaults(test_partgen_polygon2d)
gtest_discover_tests(test_partgen_polygon2d DISCOVERY_TIMEOUT 60)

add_executable(test_partgen_solids test_solid_builder.cpp)
target_link_libraries(test_partgen_solids PRIVATE bondsim_partgen GTest::gtest_main)
bondsim_defaults(test_partgen_solids)
gtest_discover_tests(test_partgen_solids DISCOVERY_TIMEOUT 60)

add_executable(test_partgen_ray_winding test_ray_winding.cpp ray_winding.cpp)
target_include_directories(test_partgen_ray_winding PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_partgen_ray_winding PRIVATE bondsim_partgen GTest::gtest_main)
bondsim_defaults(test_partgen_ray_winding)
gtest_discover_tests(test_partgen_ray_winding DISCOVERY_TIMEOUT 60)

# Runs the real bondsim-partgen into a temporary folder and checks its output against
# the committed models/parts/*.stl, then checks each shipped part's geometry.
add_executable(test_shipped_parts test_shipped_parts.cpp ray_winding.cpp)
target_include_directories(test_shipped_parts PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_shipped_parts PRIVATE bondsim_geometry GTest::gtest_main)
target_compile_definitions(test_shipped_parts PRIVATE
  BONDSIM_PARTGEN_EXE="$<TARGET_FILE:bondsim-partgen>"
  BONDSIM_PARTS_DIR="${PROJECT_SOURCE_DIR}/models/parts")
add_dependencies(test_shipped_parts bondsim-partgen)
bondsim_defaults(test_shipped_parts)
gtest_discover_tests(test_shipped_parts DISCOVERY_TIMEOUT 60)

# The generator's command line: its list, and its errors (exit status and message).
add_test(NAME partgen_cli_list COMMAND bondsim-partgen --list)
set_tests_properties(partgen_cli_list PROPERTIES
  PASS_REGULAR_EXPRESSION "IRB1600_X-120_m2004_rev0_01-6_Body6  IRB 1600 body 6: flange")
add_test(NAME partgen_cli_unknown_part COMMAND bondsim-partgen --only Nope ${CMAKE_CURRENT_BINARY_DIR}/unused)
set_tests_properties(partgen_cli_unknown_part PROPERTIES WILL_FAIL TRUE)
add_test(NAME partgen_cli_unknown_part_message COMMAND bondsim-partgen --only Nope ${CMAKE_CURRENT_BINARY_DIR}/unused)
set_tests_properties(partgen_cli_unknown_part_message PROPERTIES
  PASS_REGULAR_EXPRESSION "error: unknown part 'Nope', expected one of --list")
add_test(NAME partgen_cli_outdir_is_a_file COMMAND bondsim-partgen ${CMAKE_CURRENT_LIST_FILE})
set_tests_properties(partgen_cli_outdir_is_a_file PROPERTIES
  PASS_REGULAR_EXPRESSION "CMakeLists.txt: error: not a folder, expected a folder")
add_test(NAME partgen_cli_outdir_is_a_file_fails COMMAND bondsim-partgen ${CMAKE_CURRENT_LIST_FILE})
set_tests_properties(partgen_cli_outdir_is_a_file_fails PROPERTIES WILL_FAIL TRUE)

# tests/partgen/: the part generator's geometry and the shipped parts (models/parts/).
add_executable(test_partgen_polygon2d test_polygon2d.cpp)
target_link_libraries(test_partgen_polygon2d PRIVATE bondsim_partgen GTest::gtest_main)
bondsim_defaults(test_partgen_polygon2d)
gtest_discover_tests(test_partgen_polygon2d DISCOVERY_TIMEOUT 60)

add_executable(test_partgen_solids test_solid_builder.cpp)
target_link_libraries(test_partgen_solids PRIVATE bondsim_partgen bondsim_multibody GTest::gtest_main)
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
target_link_libraries(test_shipped_parts PRIVATE bondsim_meshfile bondsim_multibody GTest::gtest_main)
target_compile_definitions(test_shipped_parts PRIVATE
  BONDSIM_PARTGEN_EXE="$<TARGET_FILE:bondsim-partgen>"
  BONDSIM_PARTS_DIR="${PROJECT_SOURCE_DIR}/models/parts")
add_dependencies(test_shipped_parts bondsim-partgen)
bondsim_defaults(test_shipped_parts)
gtest_discover_tests(test_shipped_parts DISCOVERY_TIMEOUT 60)

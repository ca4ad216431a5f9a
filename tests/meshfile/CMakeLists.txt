# tests/meshfile/: reading (assimp) and writing (binary STL) triangle meshes.
add_executable(test_meshfile test_read_write.cpp)
target_include_directories(test_meshfile PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_meshfile PRIVATE bondsim_meshfile GTest::gtest_main)
bondsim_defaults(test_meshfile)
gtest_discover_tests(test_meshfile DISCOVERY_TIMEOUT 60)

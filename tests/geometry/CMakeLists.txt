# tests/geometry/: the geometry library (bondsim_geometry): mesh files (assimp reading,
# binary STL writing), the closedness check and the divergence-theorem mass properties
# against closed-form solids.
add_executable(test_meshfile test_meshfile_read_write.cpp)
target_include_directories(test_meshfile PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_meshfile PRIVATE bondsim_geometry GTest::gtest_main)
bondsim_defaults(test_meshfile)
gtest_discover_tests(test_meshfile DISCOVERY_TIMEOUT 60)

add_executable(test_mesh_mass_properties test_mesh_topology.cpp test_mesh_mass_properties.cpp)
target_include_directories(test_mesh_mass_properties PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_mesh_mass_properties PRIVATE bondsim_geometry GTest::gtest_main)
bondsim_defaults(test_mesh_mass_properties)
gtest_discover_tests(test_mesh_mass_properties DISCOVERY_TIMEOUT 60)

# The contact queries on FCL (bondsim_geometry_collision) against hand geometry, and
# the manifold reduction.
add_executable(test_contact_geometry test_contact_pairs.cpp test_contact_manifold.cpp test_contact_bounds.cpp
  test_convex_penetration.cpp)
target_include_directories(test_contact_geometry PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_contact_geometry PRIVATE bondsim_geometry_collision GTest::gtest_main)
bondsim_defaults(test_contact_geometry)
gtest_discover_tests(test_contact_geometry DISCOVERY_TIMEOUT 60)

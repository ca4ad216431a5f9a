# tests/multibody/: the multibody library and the paper's models (issue 4).

# Independent reference solutions (header-only, tests/support/) proved by their own tests:
# recursive Newton-Euler vs Lagrange, the Eq. 3 trajectory, the exact pinned rod, the
# double pendulum, the torque-free rigid body.  No engine code is linked on purpose.
add_executable(test_multibody_reference
  test_ref_rigid_chain.cpp
  test_ref_irb1600_eq3.cpp
  test_ref_pinned_rod.cpp
  test_ref_double_pendulum.cpp
  test_ref_free_rigid_body.cpp
)
target_include_directories(test_multibody_reference PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_multibody_reference PRIVATE Eigen3::Eigen Boost::headers GTest::gtest_main)
bondsim_defaults(test_multibody_reference)
gtest_discover_tests(test_multibody_reference DISCOVERY_TIMEOUT 60)

# Mesh mass properties (bondsim_multibody): the closedness check and the divergence-
# theorem integrals against closed-form solids.
add_executable(test_mesh_mass_properties test_mesh_topology.cpp test_mesh_mass_properties.cpp)
target_include_directories(test_mesh_mass_properties PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_mesh_mass_properties PRIVATE bondsim_multibody GTest::gtest_main)
bondsim_defaults(test_mesh_mass_properties)
gtest_discover_tests(test_mesh_mass_properties DISCOVERY_TIMEOUT 60)

# The model builtins over part meshes (bondsim_multibody_builtins).
add_executable(test_multibody_builtins test_multibody_builtins.cpp)
target_link_libraries(test_multibody_builtins PRIVATE bondsim_multibody_builtins GTest::gtest_main)
bondsim_defaults(test_multibody_builtins)
gtest_discover_tests(test_multibody_builtins DISCOVERY_TIMEOUT 60)

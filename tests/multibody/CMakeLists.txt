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

# The model builtins over part meshes (bondsim_multibody_builtins).
add_executable(test_multibody_builtins test_multibody_builtins.cpp)
target_link_libraries(test_multibody_builtins PRIVATE bondsim_multibody_builtins GTest::gtest_main)
bondsim_defaults(test_multibody_builtins)
gtest_discover_tests(test_multibody_builtins DISCOVERY_TIMEOUT 60)

# The paper's models and the example models, run through the whole engine in process
# against the references of tests/support/.
function(multibody_model_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE bondsim_multibody_builtins bondsim_solve bondsim_test_support
    Boost::headers GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  bondsim_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
multibody_model_test(test_irb1600_model test_irb1600_model.cpp)
multibody_model_test(test_impact_pendulum_model test_impact_pendulum_model.cpp)
multibody_model_test(test_free_body_model test_free_body_model.cpp)
multibody_model_test(test_double_pendulum_model test_double_pendulum_model.cpp)
multibody_model_test(test_prismatic_joint_model test_prismatic_joint_model.cpp)

# `bondsim info` through the real executable.
add_executable(test_multibody_info_cli test_info_cli.cpp)
target_link_libraries(test_multibody_info_cli PRIVATE bondsim_geometry nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(test_multibody_info_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_multibody_info_cli PRIVATE BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BONDSIM_EXE="$<TARGET_FILE:bondsim>")
add_dependencies(test_multibody_info_cli bondsim)
bondsim_defaults(test_multibody_info_cli)
gtest_discover_tests(test_multibody_info_cli DISCOVERY_TIMEOUT 60)

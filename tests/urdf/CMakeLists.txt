# tests/urdf/: `bondsim import urdf`.  The errors in process (gtest); the generated
# models and scenes through the real programs against Pinocchio (check_import.py, run
# with ${BONDSIM_PYTHON}: .ci/install-python makes it, with pin and example-robot-data).
add_executable(test_urdf_errors test_urdf_errors.cpp test_urdf_mesh_uri.cpp)
target_link_libraries(test_urdf_errors PRIVATE bondsim_urdf_import GTest::gtest_main)
target_compile_definitions(test_urdf_errors PRIVATE BONDSIM_URDF_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
bondsim_defaults(test_urdf_errors)
gtest_discover_tests(test_urdf_errors DISCOVERY_TIMEOUT 60)

# One ctest per robot: NAME, the checks, then the URDF (--urdf FILE or --example-robot-data REL).
function(urdf_pinocchio_test name)
  add_test(NAME urdf_pinocchio_${name}
    COMMAND ${BONDSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_import.py
            --bondsim $<TARGET_FILE:bondsim> --visual $<TARGET_FILE:bondsim-visual>
            --work ${CMAKE_CURRENT_BINARY_DIR}/work_${name} ${ARGN})
  set_tests_properties(urdf_pinocchio_${name} PROPERTIES LABELS no_sanitize TIMEOUT 300)
endfunction()
set(fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
# Every check on the fixtures (the free base: no CSV inputs); the CSV inputs once more on the UR5 (drive) and not again
# on the double pendulum, to keep the suite's time down.
urdf_pinocchio_test(tilted_chain --urdf ${fixtures}/tilted_chain.urdf)
urdf_pinocchio_test(prismatic --urdf ${fixtures}/prismatic.urdf)
urdf_pinocchio_test(mimic --urdf ${fixtures}/mimic.urdf)
urdf_pinocchio_test(floating --urdf ${fixtures}/floating.urdf --checks fk,passive,effort,mass)
# A branching tree with mimic joints (a mirrored finger, a half-rate turn on another
# branch, a slide following a turn) and the Franka Panda (two fingers on its hand, the
# second a mimic): the scene's `on m` and `follows`.
urdf_pinocchio_test(gripper --urdf ${fixtures}/gripper.urdf --checks fk,passive,effort,mass)
urdf_pinocchio_test(panda --example-robot-data robots/panda_description/urdf/panda.urdf
  --checks fk,passive,mass)
urdf_pinocchio_test(ur5 --example-robot-data robots/ur_description/urdf/ur5_robot.urdf
  --checks fk,passive,effort,drive,meshes,mass)
urdf_pinocchio_test(double_pendulum --example-robot-data robots/double_pendulum_description/urdf/double_pendulum.urdf
  --checks fk,passive,effort,mass)

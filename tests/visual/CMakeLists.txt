# tests/visual/: the visualizer's front half: the scene-script language
# (lexer, parser, scene building, transforms), the meshes (primitives, polygons,
# normals, part search and loading), kinematics and probes against the paper's DH
# solution, and the `bondsim-visual` check/probe command line.  One file per stage.

set(visual_test_defs
  BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BONDSIM_SHARED_DIR="${BONDSIM_SHARED_DIR}")

add_executable(test_visual_script
  test_lexer.cpp
  test_parser.cpp
  test_parser_errors.cpp
  test_transform.cpp
  test_build_scene.cpp
)
target_link_libraries(test_visual_script PRIVATE bondsim_visual_scene bondsim_geometry GTest::gtest_main)
target_compile_definitions(test_visual_script PRIVATE ${visual_test_defs})
bondsim_defaults(test_visual_script)
gtest_discover_tests(test_visual_script DISCOVERY_TIMEOUT 60)

add_executable(test_visual_mesh
  test_polygon.cpp
  test_primitives.cpp
  test_normals.cpp
  test_part_search.cpp
)
target_link_libraries(test_visual_mesh PRIVATE bondsim_visual_scene bondsim_geometry GTest::gtest_main)
target_compile_definitions(test_visual_mesh PRIVATE ${visual_test_defs})
bondsim_defaults(test_visual_mesh)
gtest_discover_tests(test_visual_mesh DISCOVERY_TIMEOUT 60)

add_executable(test_visual_kinematics
  test_irb1600_dh_reference.cpp
  test_kinematics_irb1600.cpp
  test_kinematics_pendulum.cpp
  test_kinematics_tree.cpp
  test_kinematics_mimic.cpp
)
target_link_libraries(test_visual_kinematics PRIVATE bondsim_visual_scene bondsim_test_support GTest::gtest_main)
target_compile_definitions(test_visual_kinematics PRIVATE ${visual_test_defs})
bondsim_defaults(test_visual_kinematics)
gtest_discover_tests(test_visual_kinematics DISCOVERY_TIMEOUT 60)

# Runs the real program; the path comes in as a definition so the test needs no PATH.
add_executable(test_visual_cli test_cli.cpp test_cli_contacts.cpp)
target_include_directories(test_visual_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_visual_cli PRIVATE bondsim_geometry bondsim_test_support GTest::gtest_main)
target_compile_definitions(test_visual_cli PRIVATE ${visual_test_defs}
  BONDSIM_VISUAL_EXE="$<TARGET_FILE:bondsim-visual>")
add_dependencies(test_visual_cli bondsim-visual)
bondsim_defaults(test_visual_cli)
gtest_discover_tests(test_visual_cli DISCOVERY_TIMEOUT 60)

# The Contact statement and the contact queries of a scene (SceneContacts, on FCL): the
# paper's V1 pendulum against the closed form, and the statement's errors.
add_executable(test_visual_contacts
  test_contact_statement.cpp
  test_contacts_pendulum.cpp
)
target_include_directories(test_visual_contacts PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_visual_contacts PRIVATE bondsim_visual_contacts bondsim_test_support GTest::gtest_main)
target_compile_definitions(test_visual_contacts PRIVATE ${visual_test_defs})
bondsim_defaults(test_visual_contacts)
gtest_discover_tests(test_visual_contacts DISCOVERY_TIMEOUT 60)

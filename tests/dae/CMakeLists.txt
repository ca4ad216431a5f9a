# dae/: analysis of the equation system (differentiation, aliases, matching, structure,
# index reduction, tape, Jacobian).  Systems are built by hand (system_builder.h).
add_executable(test_dae
  test_derivative.cpp
  test_tape.cpp
  test_table.cpp
  test_jacobian.cpp
  test_alias.cpp
  test_explicit.cpp
  test_matching.cpp
  test_structure.cpp
  test_pantelides.cpp
  test_analysis.cpp
  test_expr_text.cpp
)
target_link_libraries(test_dae PRIVATE bondsim_dae GTest::gtest_main)
bondsim_defaults(test_dae)
gtest_discover_tests(test_dae DISCOVERY_TIMEOUT 60)

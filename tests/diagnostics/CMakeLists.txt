# The located error text shared by both programs.
add_executable(test_diagnostics test_source_error.cpp)
target_link_libraries(test_diagnostics PRIVATE bondsim_diagnostics GTest::gtest_main)
bondsim_defaults(test_diagnostics)
gtest_discover_tests(test_diagnostics DISCOVERY_TIMEOUT 60)

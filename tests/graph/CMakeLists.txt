# Elaboration tests: syntax tree -> bond graph -> System.
foreach(name scalar_elements components vectors errors functions time_derivative annotations ipc)
  add_executable(test_graph_${name} test_${name}.cpp)
  target_link_libraries(test_graph_${name} PRIVATE bondsim_graph GTest::gtest_main)
  target_include_directories(test_graph_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  bondsim_defaults(test_graph_${name})
  gtest_discover_tests(test_graph_${name} DISCOVERY_TIMEOUT 60)
endforeach()
target_link_libraries(test_graph_functions PRIVATE Eigen3::Eigen)

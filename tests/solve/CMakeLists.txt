# solve/: IDA runs of hand-built systems against analytic solutions.
add_executable(test_solve
  test_integration.cpp
  test_index_reduction.cpp
  test_events.cpp
  test_exchange.cpp
  test_holds.cpp
  test_serial_kernels.cpp
  test_klu_pivoting.cpp
  test_output_clock.cpp
  test_stepping.cpp
)
target_link_libraries(test_solve PRIVATE bondsim_solve GTest::gtest_main)
bondsim_defaults(test_solve)
gtest_discover_tests(test_solve DISCOVERY_TIMEOUT 60)

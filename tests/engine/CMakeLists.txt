# engine/: the engine's end-to-end model tests (model files in models/ through the front
# end and the solver, against analytic solutions), and the bondsim program itself.
add_executable(test_engine_models
  test_mass_spring_damper.cpp
  test_tf_gy_chain.cpp
  test_junction_network.cpp
  test_dc_motor_gear.cpp
  test_scotch_yoke.cpp
  test_flow_driven_inertia.cpp
  test_bouncing_mass.cpp
  test_switching_events.cpp
)
target_link_libraries(test_engine_models PRIVATE bondsim_graph bondsim_solve GTest::gtest_main)
target_compile_definitions(test_engine_models PRIVATE
  BONDSIM_ENGINE_MODELS="${CMAKE_CURRENT_SOURCE_DIR}/models")
bondsim_defaults(test_engine_models)
gtest_discover_tests(test_engine_models DISCOVERY_TIMEOUT 60)

# The bondsim program itself, run as a child process.
add_executable(test_engine_cli
  test_cli.cpp
  test_cli_run_errors.cpp
  test_cli_set_events.cpp
  test_csv_streaming.cpp
)
# The plot test reads the run's CSV (bondsim_plot) and decodes the PNG (bondsim_visual_image).
target_link_libraries(test_engine_cli PRIVATE bondsim_plot bondsim_visual_image GTest::gtest_main)
target_include_directories(test_engine_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_engine_cli PRIVATE
  BONDSIM_ENGINE_MODELS="${CMAKE_CURRENT_SOURCE_DIR}/models"
  BONDSIM_EXE="$<TARGET_FILE:bondsim>")
add_dependencies(test_engine_cli bondsim)
bondsim_defaults(test_engine_cli)
# `bondsim plot` loads PLplot's cairo driver: same suppressions as test_engine_io.
gtest_discover_tests(test_engine_cli DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")

# Result sinks and plots.
add_executable(test_engine_io
  test_csv_sink.cpp
  test_plot.cpp
)
# The plot tests decode the PNG (bondsim_visual_image) to check its pixels.
target_link_libraries(test_engine_io PRIVATE bondsim_sinks bondsim_plot bondsim_visual_image GTest::gtest_main)
target_include_directories(test_engine_io PRIVATE ${PROJECT_SOURCE_DIR})
bondsim_defaults(test_engine_io)
gtest_discover_tests(test_engine_io DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")

# Plot layout: panels, labels, legend placement, read back from the PNG.
add_executable(test_engine_plot_layout test_plot_layout.cpp)
target_link_libraries(test_engine_plot_layout PRIVATE bondsim_plot PNG::PNG GTest::gtest_main)
target_include_directories(test_engine_plot_layout PRIVATE ${PROJECT_SOURCE_DIR})
bondsim_defaults(test_engine_plot_layout)
gtest_discover_tests(test_engine_plot_layout DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")

# The language's tables, event actions, initial equations, arrays and named bonds in
# whole runs, against closed forms.
add_executable(test_engine_language
  test_language_tables.cpp
  test_language_events.cpp
  test_language_initial.cpp
  test_language_bonds.cpp
  test_language_arrays.cpp
  test_language_invariants.cpp
)
target_link_libraries(test_engine_language PRIVATE bondsim_graph bondsim_solve GTest::gtest_main)
target_compile_definitions(test_engine_language PRIVATE
  BONDSIM_ENGINE_MODELS="${CMAKE_CURRENT_SOURCE_DIR}/models")
bondsim_defaults(test_engine_language)
gtest_discover_tests(test_engine_language DISCOVERY_TIMEOUT 60)

# `bondsim sweep`, run as a child process.
add_executable(test_engine_sweep test_sweep_cli.cpp)
target_link_libraries(test_engine_sweep PRIVATE GTest::gtest_main)
target_include_directories(test_engine_sweep PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_engine_sweep PRIVATE
  BONDSIM_ENGINE_MODELS="${CMAKE_CURRENT_SOURCE_DIR}/models"
  BONDSIM_EXE="$<TARGET_FILE:bondsim>")
add_dependencies(test_engine_sweep bondsim)
bondsim_defaults(test_engine_sweep)
gtest_discover_tests(test_engine_sweep DISCOVERY_TIMEOUT 60)

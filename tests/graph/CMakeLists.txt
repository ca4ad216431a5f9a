# Elaboration tests: syntax tree -> bond graph -> System.
foreach(name scalar_elements components vectors errors functions time_derivative annotations ipc graphviz domains tables)
  add_executable(test_graph_${name} test_${name}.cpp)
  target_link_libraries(test_graph_${name} PRIVATE bondsim_graph GTest::gtest_main)
  target_include_directories(test_graph_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  bondsim_defaults(test_graph_${name})
  gtest_discover_tests(test_graph_${name} DISCOVERY_TIMEOUT 60)
endforeach()
target_link_libraries(test_graph_functions PRIVATE Eigen3::Eigen)
target_compile_definitions(test_graph_graphviz PRIVATE BONDSIM_TEST_MODELS="${CMAKE_CURRENT_SOURCE_DIR}/models")

# `bondsim graph` from the command line (the program is built by bondsim/cli).
if(TARGET bondsim)
  set(models ${CMAKE_CURRENT_SOURCE_DIR}/models)
  set(out ${CMAKE_CURRENT_BINARY_DIR})
  function(bondsim_graph_cli name rc regex)
    list(JOIN ARGN "|" cmd)
    add_test(NAME graph_cli_${name}
      COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:bondsim>|graph|${cmd}" -DEXPECT_RC=${rc}
              "-DEXPECT_REGEX=${regex}" ${BONDSIM_CLI_EXTRA} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  endfunction()
  # MODEL resolution: models/drive names models/drive.bgm.
  bondsim_graph_cli(stdout 0 "digraph \"drive\" {.*GY:emf" ${models}/drive)
  set(BONDSIM_CLI_EXTRA -DEXPECT_FILE=${out}/drive.dot)
  bondsim_graph_cli(dot_file 0 "^$" ${models}/drive.bgm --out ${out}/drive.dot)
  set(BONDSIM_CLI_EXTRA "")
  bondsim_graph_cli(bad_extension 2 "found output '.*drive.pdf', expected a .dot, .png or .svg file"
    ${models}/drive.bgm --out ${out}/drive.pdf)
  bondsim_graph_cli(model_error 1 "bad_name.bgm:3:12: error: found unknown name 'vel'" ${models}/bad_name.bgm)
  bondsim_graph_cli(bad_set 1 "found --set nothing, which names no parameter"
    ${models}/drive.bgm --set nothing=1)
  set(BONDSIM_CLI_EXTRA -DENV_PATH=/nonexistent)
  bondsim_graph_cli(without_dot 1 "Graphviz 'dot' is not on PATH" ${models}/drive.bgm --out ${out}/drive_nodot.svg)
  find_program(BONDSIM_DOT dot)
  if(BONDSIM_DOT)
    set(BONDSIM_CLI_EXTRA -DEXPECT_FILE=${out}/drive.svg)
    bondsim_graph_cli(svg 0 "^$" ${models}/drive.bgm --out ${out}/drive.svg)
    set(BONDSIM_CLI_EXTRA -DEXPECT_FILE=${out}/drive.png)
    bondsim_graph_cli(png 0 "^$" ${models}/drive --out ${out}/drive.png)
  endif()
  set(BONDSIM_CLI_EXTRA "")
endif()

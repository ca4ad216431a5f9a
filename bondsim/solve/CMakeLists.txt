# solve/: IDA integration of a compiled model (initialisation, events, outputs).
add_library(bondsim_solve
  stats.cpp
  projection.cpp
  step_projection.cpp
  step_polynomial.cpp
  serial_kernels.cpp
  klu_pivoting.cpp
  ida_integrator.cpp
  output_clock.cpp
  event_actions.cpp
  initial_conditions.cpp
  simulator.cpp
)
target_include_directories(bondsim_solve PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_solve PUBLIC bondsim_dae Eigen3::Eigen
  SUNDIALS::ida_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
  SUNDIALS::sunlinsolklu_shared SUNDIALS::sunmatrixsparse_shared SUNDIALS::sunmatrixdense_shared
  SUNDIALS::sunnonlinsolnewton_shared)
bondsim_defaults(bondsim_solve)

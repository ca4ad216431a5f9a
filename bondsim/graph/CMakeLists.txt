# graph/: elaboration of a parsed model into its bond graph and dae::System.
add_library(bondsim_graph
  arrays.cpp
  builtins.cpp
  connect.cpp
  csv_data.cpp
  domains.cpp
  element_args.cpp
  equations.cpp
  evaluate.cpp
  functions.cpp
  graphviz.cpp
  instantiate.cpp
  load_model.cpp
  named_bonds.cpp
  ports.cpp
  tables.cpp
  value.cpp
  when.cpp
)
target_include_directories(bondsim_graph PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_graph PUBLIC bondsim_lang bondsim_dae)
bondsim_defaults(bondsim_graph)

# dae/: the symbolic equation system and its analysis (expressions, differentiation,
# structure, index reduction, compiled residual and Jacobian).
add_library(bondsim_dae
  expr.cpp
  table.cpp
  derivative.cpp
  substitute.cpp
  alias.cpp
  explicit.cpp
  matching.cpp
  structure.cpp
  pantelides.cpp
  analysis_aliases.cpp
  analysis_structure.cpp
  analysis_explicit.cpp
  analysis_index.cpp
  analysis_slots.cpp
  analysis.cpp
  tape.cpp
  compiled.cpp
)
target_include_directories(bondsim_dae PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_dae PUBLIC bondsim_diagnostics)
bondsim_defaults(bondsim_dae)

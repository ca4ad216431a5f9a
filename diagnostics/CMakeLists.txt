# diagnostics/: source locations and the located error of every stage of both programs
# (model language, bond graph, analysis, solver, scene script).  At the bottom of the
# tree: it depends on nothing of the project.
add_library(bondsim_diagnostics
  source_error.cpp
)
target_include_directories(bondsim_diagnostics PUBLIC ${PROJECT_SOURCE_DIR})
bondsim_defaults(bondsim_diagnostics)

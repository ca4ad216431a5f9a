# dae/: the symbolic equation system and its analysis (expressions, differentiation,
# structure, index reduction, compiled residual and Jacobian).
add_library(bondsim_dae
  expr.cpp
)
target_include_directories(bondsim_dae PUBLIC ${PROJECT_SOURCE_DIR})
bondsim_defaults(bondsim_dae)

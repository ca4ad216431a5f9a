# partgen/: the generator of the project's part meshes (models/parts/*.stl).
# Regenerate the shipped parts with:  bondsim-partgen models/parts
# (or `cmake --build BUILD --target regenerate-parts`).
add_library(bondsim_partgen
  polygon2d.cpp
  solid_builder.cpp
  pendulum_parts.cpp
  irb1600_parts.cpp
  part_catalog.cpp
)
target_include_directories(bondsim_partgen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_partgen PUBLIC bondsim_geometry Eigen3::Eigen)
bondsim_defaults(bondsim_partgen)

add_executable(bondsim-partgen main.cpp)
target_link_libraries(bondsim-partgen PRIVATE bondsim_partgen CLI11::CLI11)
bondsim_defaults(bondsim-partgen)

add_custom_target(regenerate-parts
  COMMAND bondsim-partgen ${PROJECT_SOURCE_DIR}/models/parts
  DEPENDS bondsim-partgen
  COMMENT "Regenerating models/parts/*.stl"
  VERBATIM)

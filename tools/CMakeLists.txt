# tools/: programs that generate the project's data, not part of either program.
#   partgen/  the generator of the shipped part meshes (models/parts/*.stl)
add_subdirectory(partgen)

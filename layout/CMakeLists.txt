# layout/: where an installed bondsim finds its data (the model library, the parts, the
# other program), from the running executable.  Below both programs; no dependencies.
# The data folder relative to the programs' folder (../share/bondsim with the default
# GNUInstallDirs); relative, so an installation works wherever its prefix is unpacked.
file(RELATIVE_PATH bondsim_data_from_bindir "${CMAKE_INSTALL_FULL_BINDIR}"
  "${CMAKE_INSTALL_FULL_DATADIR}/bondsim")
add_library(bondsim_layout install_layout.cpp)
target_include_directories(bondsim_layout PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(bondsim_layout PRIVATE BONDSIM_DATA_FROM_BINDIR="${bondsim_data_from_bindir}")
bondsim_defaults(bondsim_layout)

# Installation and the Debian package.
#   cmake --install build/release --prefix DIR     the programs, their data and the docs
#   cd build/release && cpack -G DEB               bondsim_<version>_<arch>.deb (prefix /usr)
# The layout is GNUInstallDirs':
#   bin/bondsim, bin/bondsim-visual, bin/bondsim_fmu.so (the FMU library)
#   share/bondsim/models/       the paper's models, examples/, the model library lib/, parts/
#   share/bondsim/scripts/      the paper's scene scripts
#   share/doc/bondsim/          README.md and docs/
# The installed programs find share/bondsim from their own executable (layout/), and
# bondsim finds bondsim-visual beside itself, so the prefix can be moved as a whole.
set(bondsim_install_data "${CMAKE_INSTALL_DATADIR}/bondsim")
install(TARGETS bondsim bondsim-visual RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The FMU library of `bondsim export fmu`, beside the program that copies it into FMUs.
if(TARGET bondsim_fmu)
  install(TARGETS bondsim_fmu LIBRARY DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY models/ DESTINATION ${bondsim_install_data}/models)
install(DIRECTORY scripts/ DESTINATION ${bondsim_install_data}/scripts)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

set(BONDSIM_PACKAGE_CONTACT "bondsim maintainers <bondsim@localhost>" CACHE STRING
  "The Maintainer field of the .deb")
set(CPACK_PACKAGE_NAME bondsim)
set(CPACK_PACKAGE_VENDOR bondsim)
set(CPACK_PACKAGE_CONTACT "${BONDSIM_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "bond-graph multibody dynamics (SUNDIALS IDA) co-simulated with an off-screen 3D visualizer")
set(CPACK_PACKAGE_DESCRIPTION
  "bondsim integrates multibody models written as bond graphs; bondsim-visual poses and renders their scene scripts to PNG frames and returns probe coordinates over named pipes or TCP.")
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Depends: the packages of the shared libraries the two programs link, found by
# dpkg-shlibdeps (dpkg-dev), and PLplot's cairo driver, which `bondsim plot` loads at run
# time rather than linking.  Graphviz (`bondsim graph` pictures) and ffmpeg (the main
# job's video) are optional.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS plplot-driver-cairo)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "graphviz, ffmpeg")
include(CPack)

# tests/install/: the installed programs, run from a fresh prefix outside both trees:
# the IRB 1600 co-simulation and a model and script of the user's own
# (install_and_run.sh says what it checks), once after `cmake --install` and once from
# the unpacked .deb (one at a time: both write the build tree's install_manifest.txt).
foreach(how install deb)
  add_test(NAME install_${how}_irb1600_cosim_from_prefix
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_and_run.sh ${CMAKE_COMMAND} ${CMAKE_CPACK_COMMAND} ${CMAKE_BINARY_DIR}
            ${PROJECT_SOURCE_DIR} $<BOOL:${BONDSIM_SANITIZE}> ${how})
  set_tests_properties(install_${how}_irb1600_cosim_from_prefix PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
    RESOURCE_LOCK bondsim_install_manifest
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp")
endforeach()

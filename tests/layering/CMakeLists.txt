# tests/layering/: no include crosses the layers (bondsim/ and visual/ apart, geometry/
# and ipc/ below both); see check_includes.cmake.  The bad_*/ trees hold one crossing
# include each, so the check is shown to fail on what it must reject.
add_test(NAME layering_includes
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)

foreach(folder bondsim visual geometry ipc)
  add_test(NAME layering_rejects_${folder}
    COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/bad_${folder}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
  # The message must name the file; a failure for another reason does not count.
  set_tests_properties(layering_rejects_${folder} PROPERTIES
    PASS_REGULAR_EXPRESSION "${folder}/uses_[a-z]+\\.(h|cpp): error: found '#include")
endforeach()

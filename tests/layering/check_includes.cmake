# Fails (cmake -P exits non-zero) when a source file includes across the layers:
#   bondsim/ (the dynamics)  must not include visual/
#   visual/  (the visualizer) must not include bondsim/
#   geometry/ and ipc/ (below both programs) include neither.
# Usage: cmake -DROOT=<tree> -P check_includes.cmake
if(NOT DEFINED ROOT)
  message(FATAL_ERROR "check_includes.cmake: error: found no ROOT, expected -DROOT=<source tree>")
endif()

get_filename_component(ROOT "${ROOT}" ABSOLUTE)
set(violations "")
function(check_folder folder)
  set(forbidden ${ARGN})
  file(GLOB_RECURSE sources LIST_DIRECTORIES false
    "${ROOT}/${folder}/*.h" "${ROOT}/${folder}/*.hpp" "${ROOT}/${folder}/*.cpp" "${ROOT}/${folder}/*.cc")
  foreach(source IN LISTS sources)
    file(STRINGS "${source}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]")
    foreach(line IN LISTS lines)
      foreach(bad IN LISTS forbidden)
        if(line MATCHES "#[ \t]*include[ \t]*[\"<]${bad}/")
          file(RELATIVE_PATH rel "${ROOT}" "${source}")
          string(STRIP "${line}" line)
          list(APPEND violations "${rel}: error: found '${line}', expected no include of ${bad}/ from ${folder}/")
        endif()
      endforeach()
    endforeach()
  endforeach()
  set(violations "${violations}" PARENT_SCOPE)
endfunction()

check_folder(bondsim visual)
check_folder(visual bondsim)
check_folder(geometry bondsim visual)
check_folder(ipc bondsim visual)

if(violations)
  list(JOIN violations "\n" text)
  message(FATAL_ERROR "${text}")
endif()
message(STATUS "layering: no include crosses the layers")

# view/: the browser viewer (`serve --view`, `view --trajectory`): an HTTP and WebSocket
# server on Boost.Beast that serves the page and pushes the scene and its poses, and the
# page itself (page/: plain ES modules on three.js).
add_library(bondsim_visual_view
  view_frame.cpp
  view_messages.cpp
  view_assets.cpp
  view_server.cpp
)
target_include_directories(bondsim_visual_view PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_visual_view PUBLIC bondsim_visual_scene bondsim_visual_contacts bondsim_visual_render
  PRIVATE bondsim_ipc bondsim_layout Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
bondsim_defaults(bondsim_visual_view)

# The page's assets, in viewer/ beside the bondsim-visual executable (where
# find_view_assets() looks first): the page's own files from page/, and the three.js
# files it imports, installed by `npm ci` from the pinned page/package-lock.json into
# npm/ here in the build tree (never into the source tree).
find_program(BONDSIM_NPM npm)
if(NOT BONDSIM_NPM)
  message(FATAL_ERROR "npm not found: the browser viewer's page needs three.js from the npm registry (Node.js)")
endif()
set(bondsim_npm_dir "${CMAKE_CURRENT_BINARY_DIR}/npm")
set(bondsim_three "${bondsim_npm_dir}/node_modules/three")
add_custom_command(
  OUTPUT "${bondsim_three}/build/three.module.js"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${bondsim_npm_dir}"
  COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/page/package.json"
          "${CMAKE_CURRENT_SOURCE_DIR}/page/package-lock.json" "${bondsim_npm_dir}"
  COMMAND ${BONDSIM_NPM} ci --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch "${bondsim_three}/build/three.module.js"
  WORKING_DIRECTORY "${bondsim_npm_dir}"
  DEPENDS page/package.json page/package-lock.json
  COMMENT "npm ci: three.js for the browser viewer"
  VERBATIM)

set(bondsim_page_files index.html viewer.css viewer.js messages.js framing.js shading.js overlays.js)
set(bondsim_viewer_dir "${PROJECT_BINARY_DIR}/visual/cli/viewer")
set(bondsim_viewer_outputs)
foreach(f IN LISTS bondsim_page_files)
  add_custom_command(OUTPUT "${bondsim_viewer_dir}/${f}"
    COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/page/${f}" "${bondsim_viewer_dir}/${f}"
    DEPENDS "page/${f}" VERBATIM)
  list(APPEND bondsim_viewer_outputs "${bondsim_viewer_dir}/${f}")
endforeach()
# three.module.js imports ./three.core.js; OrbitControls imports "three" (the page's
# import map).  The licence goes along with the code.
foreach(pair IN ITEMS "build/three.module.js|three.module.js" "build/three.core.js|three.core.js"
                      "examples/jsm/controls/OrbitControls.js|addons/controls/OrbitControls.js" "LICENSE|LICENSE")
  string(REPLACE "|" ";" pair "${pair}")
  list(GET pair 0 from)
  list(GET pair 1 to)
  add_custom_command(OUTPUT "${bondsim_viewer_dir}/three/${to}"
    COMMAND ${CMAKE_COMMAND} -E copy "${bondsim_three}/${from}" "${bondsim_viewer_dir}/three/${to}"
    DEPENDS "${bondsim_three}/build/three.module.js" VERBATIM)
  list(APPEND bondsim_viewer_outputs "${bondsim_viewer_dir}/three/${to}")
endforeach()
add_custom_target(bondsim_viewer_assets ALL DEPENDS ${bondsim_viewer_outputs})
install(DIRECTORY "${bondsim_viewer_dir}/" DESTINATION "${CMAKE_INSTALL_DATADIR}/bondsim/viewer")

# tests/view/: the browser viewer.  C++: its messages against the scene's kinematics,
# and its server over real sockets with a Beast client.  In a browser (headless
# Chromium, driven by playwright-core from the npm registry, with the system's
# chromium): the page, the picture against `bondsim-visual render`, live runs, a
# browser closed mid-run, and the refusals (browser/*.mjs).
set(view_test_defs BONDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(test_view
  test_view_messages.cpp
  test_view_server.cpp
)
target_link_libraries(test_view PRIVATE bondsim_visual_view bondsim_visual_scene Boost::headers
  nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_view PRIVATE ${view_test_defs})
bondsim_defaults(test_view)
gtest_discover_tests(test_view DISCOVERY_TIMEOUT 60)

# The browser tests drive the programs from a browser and need no sanitizer build of
# their own (label no_sanitize).  playwright-core comes from the npm registry at the
# version pinned in package-lock.json, installed by `npm ci` into the build tree; it
# drives the system's chromium (the `chromium` Debian package), never a browser of its own.
find_program(BONDSIM_CHROMIUM chromium)
if(NOT BONDSIM_CHROMIUM)
  message(FATAL_ERROR "chromium not found: the browser viewer's tests need it (Debian package chromium)")
endif()
set(view_npm_dir "${CMAKE_CURRENT_BINARY_DIR}/npm")
add_custom_command(
  OUTPUT "${view_npm_dir}/node_modules/playwright-core/package.json"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${view_npm_dir}"
  COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/package.json"
          "${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json" "${view_npm_dir}"
  COMMAND ${CMAKE_COMMAND} -E env PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 ${BONDSIM_NPM} ci --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch "${view_npm_dir}/node_modules/playwright-core/package.json"
  WORKING_DIRECTORY "${view_npm_dir}"
  DEPENDS package.json package-lock.json
  COMMENT "npm ci: playwright-core for the browser viewer's tests"
  VERBATIM)
add_custom_target(view_test_npm ALL DEPENDS "${view_npm_dir}/node_modules/playwright-core/package.json")
find_program(BONDSIM_NODE node REQUIRED)
foreach(t IN ITEMS page_replay live_run close_mid_run)
  add_test(NAME view_browser_${t} COMMAND ${BONDSIM_NODE} "${CMAKE_CURRENT_SOURCE_DIR}/browser/${t}.mjs")
  set_tests_properties(view_browser_${t} PROPERTIES LABELS no_sanitize TIMEOUT 180
    ENVIRONMENT "BONDSIM_VISUAL_EXE=$<TARGET_FILE:bondsim-visual>;BONDSIM_EXE=$<TARGET_FILE:bondsim>;BONDSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};BONDSIM_CHROMIUM=${BONDSIM_CHROMIUM};BONDSIM_PLAYWRIGHT_CORE=${view_npm_dir}/node_modules/playwright-core")
endforeach()

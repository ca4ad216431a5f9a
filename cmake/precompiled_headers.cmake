# Precompiled headers for the heavy third-party headers.
#
# Most of the build's time went into parsing, not code generation: a 49-line test file
# that includes GoogleTest, Eigen and the C++20 library is ~210k preprocessed lines, and
# `-fsyntax-only` on it took as long as `-O3`.  Every test executable therefore reuses
# one precompiled header (GoogleTest, Eigen, the common standard headers), and the two
# programs' command-line files reuse one with CLI11.  A header that cannot be used
# (different flags) is a -Winvalid-pch warning, an error under -Werror, so a silently
# slow build cannot happen.
#
# Applied after the directories are added, to every executable that links GoogleTest,
# so the test folders' CMakeLists need not know about it.
option(BONDSIM_PCH "Precompile GoogleTest, Eigen, CLI11 and the standard headers" ON)

set(BONDSIM_PCH_STD <algorithm> <array> <cmath> <cstdint> <cstdio> <cstdlib> <filesystem>
  <fstream> <functional> <map> <memory> <numbers> <optional> <random> <sstream> <stdexcept>
  <string> <thread> <utility> <vector>)

# Every buildsystem target defined in `dir` and below it.
function(bondsim_targets_below dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    bondsim_targets_below(${sub} below)
    list(APPEND targets ${below})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# Targets below `dir` that are executables linking `library` reuse the header of `pch`.
function(bondsim_reuse_pch dir library pch)
  bondsim_targets_below(${dir} targets)
  foreach(t IN LISTS targets)
    if(t STREQUAL pch)
      continue()
    endif()
    get_target_property(type ${t} TYPE)
    get_target_property(libs ${t} LINK_LIBRARIES)
    if(type STREQUAL "EXECUTABLE" AND libs AND "${library}" IN_LIST libs)
      target_precompile_headers(${t} REUSE_FROM ${pch})
      # The header's own include paths, should the compiler ever fall back to the text.
      target_link_libraries(${t} PRIVATE Eigen3::Eigen)
    endif()
  endforeach()
endfunction()

if(BONDSIM_PCH)
  if(BONDSIM_BUILD_TESTS)
    add_library(bondsim_test_pch OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch_anchor.cpp)
    target_link_libraries(bondsim_test_pch PRIVATE GTest::gtest Eigen3::Eigen)
    target_precompile_headers(bondsim_test_pch PRIVATE <gtest/gtest.h> <Eigen/Dense> ${BONDSIM_PCH_STD})
    bondsim_defaults(bondsim_test_pch)
    foreach(gtest_target GTest::gtest_main GTest::gtest)
      bondsim_reuse_pch(${PROJECT_SOURCE_DIR}/tests ${gtest_target} bondsim_test_pch)
    endforeach()
    # With the header in front, GCC 12 at -O3 inlines std::string's operator+ in test
    # bodies differently and reports overflows inside libstdc++ that cannot happen
    # (GCC bugs 105651, 106199: `"q" + std::to_string(i) + "_rad"`; under -fsanitize=thread
    # at -O1 the same inlining reports an overread in `std::string(DIR) + "/" + name`).  Off
    # for the test executables only; the libraries and programs keep these warnings.
    bondsim_targets_below(${PROJECT_SOURCE_DIR}/tests test_targets)
    foreach(t IN LISTS test_targets)
      get_target_property(pch_from ${t} PRECOMPILE_HEADERS_REUSE_FROM)
      if(pch_from STREQUAL "bondsim_test_pch")
        target_compile_options(${t} PRIVATE -Wno-stringop-overflow -Wno-stringop-overread -Wno-array-bounds)
      endif()
    endforeach()
  endif()
  add_library(bondsim_cli_pch OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch_anchor.cpp)
  target_link_libraries(bondsim_cli_pch PRIVATE CLI11::CLI11 Eigen3::Eigen)
  target_precompile_headers(bondsim_cli_pch PRIVATE <CLI/CLI.hpp> <Eigen/Dense> ${BONDSIM_PCH_STD})
  bondsim_defaults(bondsim_cli_pch)
  foreach(dir bondsim/cli visual/cli)
    bondsim_reuse_pch(${PROJECT_SOURCE_DIR}/${dir} CLI11::CLI11 bondsim_cli_pch)
  endforeach()
endif()

cmake_minimum_required(VERSION 3.25)
project(bondsim VERSION 0.1.0 LANGUAGES C CXX)

# bondsim: a bond-graph DAE engine (bondsim/) and a 3D visualizer (visual/) that
# run as two processes and talk through ipc/; both build on geometry/ (meshes, mass
# properties), and tools/ holds the part generator. See README.md for the layout.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BONDSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BONDSIM_WERROR "Treat compiler warnings as errors" ON)
option(BONDSIM_BUILD_TESTS "Build the test suite" ON)
option(BONDSIM_BUILD_BENCH "Build the benchmarks" ON)
option(BONDSIM_BUILD_FMU "Build the FMU library of `bondsim export fmu` (needs the FMI headers of build/python)" ON)
# The Python with the tests' independent references (Pinocchio, scipy, FMPy), made by
# .ci/install-python.
set(BONDSIM_PYTHON "${CMAKE_SOURCE_DIR}/build/python/bin/python" CACHE FILEPATH
  "Python interpreter with the packages of .ci/python-requirements.txt")

# Every target of the project gets the same warning set through this function,
# so a new library or program is warning-clean by construction.
function(bondsim_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
    -Wconversion -Wsign-conversion -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
    # GCC 12 reports impossible overlaps inside libstdc++'s std::string at -O2/-O3
    # (GCC bug 105329): a false positive in the standard library, not in our code.
    # (clang, for the fuzz harnesses, has no such warning.)
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  if(BONDSIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# libFuzzer harnesses (fuzz/, docs/fuzzing.md): clang only, everything instrumented for
# coverage and checked by ASan+UBSan; build only their targets (fuzz_harnesses).
option(BONDSIM_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang)" OFF)
if(BONDSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BONDSIM_FUZZ needs clang (libFuzzer), e.g. CXX=clang++ CC=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ThreadSanitizer, for the threaded parts and their tests (.ci/tsan); not with the above.
option(BONDSIM_TSAN "Build with ThreadSanitizer" OFF)
if(BONDSIM_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  # ThreadSanitizer does not model Asio's standalone fences (GCC: -Wtsan); without them
  # Asio orders its handlers by the scheduler's mutex alone, which TSan does follow.
  add_compile_definitions(BOOST_ASIO_DISABLE_FENCED_BLOCK)
endif()

if(BONDSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Third-party libraries, all from Debian's packages (see README "Dependencies").
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(assimp REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(PNG REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# FCL 0.7 (Debian libfcl-dev) exports its library as the imported target `fcl`.
find_package(fcl 0.7 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# PLplot's own CMake package file names every language binding (Tcl, Qt, ...), most of
# which Debian ships separately, so it fails to load; its pkg-config file is sound.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
# libzip: `bondsim export fmu` writes the FMU archive.
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)

include(GNUInstallDirs)
enable_testing()

add_subdirectory(diagnostics)
add_subdirectory(geometry)
add_subdirectory(layout)
add_subdirectory(ipc)
add_subdirectory(visual)
add_subdirectory(bondsim)
add_subdirectory(tools)
if(BONDSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(BONDSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(BONDSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
include(cmake/install.cmake)
include(cmake/precompiled_headers.cmake)

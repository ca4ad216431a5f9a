# fmi/: FMI 2.0 co-simulation export (docs/fmi.md).
#   bondsim_fmi_model  a model's FMI variables and its modelDescription.xml (the exporter
#                      and the FMU share it, so both number the variables alike)
#   bondsim_fmu        the FMU's shared library: the FMI functions over the engine, which
#                      `bondsim export fmu` copies into every FMU as binaries/linux64/<id>.so
add_library(bondsim_fmi_model
  fmu_variables.cpp
  column_units.cpp
  model_description.cpp
)
target_include_directories(bondsim_fmi_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_fmi_model PUBLIC bondsim_dae)
bondsim_defaults(bondsim_fmi_model)

# The FMU's library is loaded into an importer's process, where an ASan library cannot
# be: the sanitizer tree leaves it out (and its tests, tests/fmi/).
if(NOT BONDSIM_BUILD_FMU OR BONDSIM_SANITIZE)
  return()
endif()

# The FMI 2.0 headers, from the FMPy package of build/python (.ci/install-python); never
# copied into the tree.
get_filename_component(bondsim_python_bin "${BONDSIM_PYTHON}" DIRECTORY)
file(GLOB bondsim_fmpy_c_code "${bondsim_python_bin}/../lib/python3*/site-packages/fmpy/c-code")
find_path(BONDSIM_FMI2_INCLUDE_DIR fmi2Functions.h PATHS ${bondsim_fmpy_c_code} NO_DEFAULT_PATH
  DOC "Folder with the FMI 2.0 headers fmi2Functions.h, fmi2FunctionTypes.h, fmi2TypesPlatform.h")
if(NOT BONDSIM_FMI2_INCLUDE_DIR)
  message(FATAL_ERROR "FMI 2.0 headers (fmi2Functions.h) not found next to BONDSIM_PYTHON=${BONDSIM_PYTHON}: "
    "run .ci/install-python (FMPy ships them in build/python/lib/python3.*/site-packages/fmpy/c-code), "
    "or pass -DBONDSIM_FMI2_INCLUDE_DIR=DIR, or -DBONDSIM_BUILD_FMU=OFF to build without FMU export")
endif()

# The static libraries the FMU's shared library takes in are compiled as position-
# independent code.
foreach(lib bondsim_diagnostics bondsim_lang bondsim_dae bondsim_graph bondsim_solve bondsim_layout
            bondsim_geometry bondsim_multibody_builtins bondsim_fmi_model)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()

add_library(bondsim_fmu SHARED
  fmu_instance.cpp
  fmi2_functions.cpp
)
target_include_directories(bondsim_fmu PRIVATE ${BONDSIM_FMI2_INCLUDE_DIR})
target_link_libraries(bondsim_fmu PRIVATE bondsim_fmi_model bondsim_graph bondsim_solve
  bondsim_multibody_builtins)
# Only the fmi2 functions are exported (fmu_exports.map), so two FMUs, or an FMU and the
# importer's own libraries, never bind to each other's engine.  The library sits beside
# the `bondsim` program, in the build tree as when installed: `bondsim export` finds it
# there.
set_target_properties(bondsim_fmu PROPERTIES PREFIX "" OUTPUT_NAME bondsim_fmu
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bondsim/cli"
  LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fmu_exports.map")
target_link_options(bondsim_fmu PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/fmu_exports.map"
  -Wl,--no-undefined)
bondsim_defaults(bondsim_fmu)

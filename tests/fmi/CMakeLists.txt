# FMI 2.0 export checked with FMPy (a third-party importer, build/python): `bondsim
# export fmu` of the engine's test models and the paper's, validated and simulated by
# FMPy against `bondsim run`.  Python loads the FMU's library, so these run in the
# optimised tree only (an ASan library cannot be loaded into a plain interpreter).
if(NOT TARGET bondsim_fmu OR BONDSIM_SANITIZE)
  return()
endif()
set(fmi_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(engine_models ${PROJECT_SOURCE_DIR}/tests/engine/models)
function(bondsim_fmi_test name script)
  add_test(NAME fmi_${name}
    COMMAND ${BONDSIM_PYTHON} ${fmi_dir}/${script} $<TARGET_FILE:bondsim> ${ARGN})
  set_tests_properties(fmi_${name} PROPERTIES LABELS no_sanitize TIMEOUT 300)
endfunction()
set(work ${CMAKE_CURRENT_BINARY_DIR})
bondsim_fmi_test(msd_free check_against_run.py ${engine_models}/msd_free.bgm ${work}/msd_free)
bondsim_fmi_test(tf_gy_chain check_against_run.py ${engine_models}/tf_gy_chain.bgm ${work}/tf_gy_chain)
bondsim_fmi_test(bouncing_mass check_against_run.py ${engine_models}/bouncing_mass.bgm ${work}/bouncing_mass)
bondsim_fmi_test(impact_pendulum check_against_run.py ${PROJECT_SOURCE_DIR}/models/impact_pendulum ${work}/impact_pendulum)
bondsim_fmi_test(abb_irb1600 check_against_run.py ${PROJECT_SOURCE_DIR}/models/abb_irb1600 ${work}/abb_irb1600)
bondsim_fmi_test(input_table check_input_table.py ${fmi_dir}/models ${work}/input_table)
bondsim_fmi_test(instances check_instances.py ${engine_models}/msd_free.bgm ${work}/instances)
# A robot of no mass: the model's own error (mesh_inertia's, FILE:LINE:COL); a damper of
# 1e308 N s/m: IDA's consistent initialisation fails.
bondsim_fmi_test(error_located check_errors.py ${PROJECT_SOURCE_DIR}/models/abb_irb1600 ${work}/error_located
  total_mass 0)
bondsim_fmi_test(error_initialisation check_errors.py ${engine_models}/msd_free.bgm ${work}/error_initialisation c 1e308)

# `bondsim export fmu` refusing what it cannot export, with the model's message.
function(bondsim_export_cli name rc regex)
  list(JOIN ARGN "|" cmd)
  add_test(NAME fmi_export_${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:bondsim>|export|fmu|${cmd}" -DEXPECT_RC=${rc}
            "-DEXPECT_REGEX=${regex}" -P ${PROJECT_SOURCE_DIR}/tests/graph/run_cli.cmake)
endfunction()
bondsim_export_cli(bad_name 1 "--out: '.*bad-name.fmu', expected NAME.fmu with NAME a C identifier"
  ${engine_models}/msd_free.bgm --out ${work}/bad-name.fmu)
bondsim_export_cli(model_error 1 "bad_name.bgm:3:12: error: found unknown name 'vel'"
  ${PROJECT_SOURCE_DIR}/tests/graph/models/bad_name.bgm --out ${work}/bad_name.fmu)

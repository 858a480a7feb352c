# A bad scene exits with 2, prints file:line:col, and writes nothing into the output folder.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/bad.yaml "dimension: 2\ndomain: {lo: [0, 0], hi: [1, 1]}\nkernel: {type: quintik, support_radius: 0.3}\nmaterials: {w: {density: 1}}\nbodies: []\ntime: {dt: 0.1, steps: 1}\n")
execute_process(COMMAND ${RHEO} run ${WORK}/bad.yaml -o ${WORK}/out RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit code 2, got ${rc}: ${err}")
endif()
if(NOT err MATCHES "bad.yaml:3:16: error: kernel.type: expected one of quintic, wendland_c4, rk0, rk1, rk2, got 'quintik' \\(did you mean 'quintic'\\?\\)")
  message(FATAL_ERROR "unexpected message: ${err}")
endif()
if(EXISTS ${WORK}/out)
  message(FATAL_ERROR "a refused scene created its output folder")
endif()
execute_process(COMMAND ${RHEO} run ${WORK}/missing.yaml RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "missing file: expected exit code 2, got ${rc}")
endif()
execute_process(COMMAND ${RHEO} run RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "no scene argument: expected exit code 2, got ${rc}")
endif()
# Command-line errors come in the documented form, the program standing for the file.
foreach(args "run;RHEO_CONFIGS/taylor_green.yaml;--threads;x" "run;RHEO_CONFIGS/taylor_green.yaml;--bogus"
             "sweep;RHEO_CONFIGS/taylor_green.yaml;--sweep;time.dt=1;-j;x" "run" "sweep;RHEO_CONFIGS/taylor_green.yaml;--sweep;=1")
  string(REPLACE "RHEO_CONFIGS" "${CMAKE_CURRENT_LIST_DIR}/../../configs" args "${args}")
  execute_process(COMMAND ${RHEO} ${args} -o ${WORK}/cli_out RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "^rheo: error: ")
    message(FATAL_ERROR "rheo ${args}: expected exit code 2 and 'rheo: error: ...', got ${rc}: ${err}")
  endif()
endforeach()
# A scene that fails before its first step is bad input for `rheo check`.
execute_process(COMMAND ${RHEO} check ${CMAKE_CURRENT_LIST_DIR}/../../configs/dam_break.yaml
                        --set effects.gravity.acceleration=[0,-1e308]
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "dam_break.yaml: error: the scene fails before its first step: step 0 ")
  message(FATAL_ERROR "check of a scene that cannot start: expected exit code 2, got ${rc}: ${err}")
endif()
# A sweep input that cannot be opened has no line and column.
execute_process(COMMAND ${RHEO} sweep ${WORK}/missing_sweep.yaml --sweep time.dt=1 -o ${WORK}/sweep_out
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "^[^\n]*missing_sweep.yaml: error: bad file")
  message(FATAL_ERROR "missing sweep input: expected exit code 2 and 'FILE: error: bad file', got ${rc}: ${err}")
endif()

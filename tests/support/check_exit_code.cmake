# Runs COMMAND with the ;-list ARGS and checks its exit code is EXPECTED_CODE and that its stderr
# contains EXPECTED_STDERR (a plain substring).
#   cmake -DCOMMAND=prog "-DARGS=a;b" -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=text" -P check_exit_code.cmake
execute_process(COMMAND ${COMMAND} ${ARGS} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code STREQUAL EXPECTED_CODE)
  message(FATAL_ERROR "${COMMAND} exited with '${code}', expected ${EXPECTED_CODE}\nstdout: ${out}\nstderr: ${err}")
endif()
string(FIND "${err}" "${EXPECTED_STDERR}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "stderr of ${COMMAND} lacks '${EXPECTED_STDERR}':\n${err}")
endif()

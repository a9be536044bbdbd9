# Runs COMMAND with the ;-list ARGS and checks its exit code is EXPECTED_CODE and that its stderr
# contains EXPECTED_STDERR and its stdout EXPECTED_STDOUT (plain substrings; each check only when
# the variable is given).
#   cmake -DCOMMAND=prog "-DARGS=a;b" -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=text" -P check_exit_code.cmake
execute_process(COMMAND ${COMMAND} ${ARGS} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code STREQUAL EXPECTED_CODE)
  message(FATAL_ERROR "${COMMAND} exited with '${code}', expected ${EXPECTED_CODE}\nstdout: ${out}\nstderr: ${err}")
endif()
if(DEFINED EXPECTED_STDERR)
  string(FIND "${err}" "${EXPECTED_STDERR}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "stderr of ${COMMAND} lacks '${EXPECTED_STDERR}':\n${err}")
  endif()
endif()
if(DEFINED EXPECTED_STDOUT)
  string(FIND "${out}" "${EXPECTED_STDOUT}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "stdout of ${COMMAND} lacks '${EXPECTED_STDOUT}':\n${out}")
  endif()
endif()

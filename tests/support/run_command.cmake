# run(EXPECTED_CODE COMMAND...) for the check scripts: runs the command, fails naming it, its exit
# code and its output unless the exit code is EXPECTED_CODE; leaves last_stdout and last_stderr in
# the caller's scope.
function(run expected_code)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code STREQUAL expected_code)
    message(FATAL_ERROR "${ARGN}: exit '${code}', expected ${expected_code}\nstdout: ${out}\nstderr: ${err}")
  endif()
  set(last_stdout "${out}" PARENT_SCOPE)
  set(last_stderr "${err}" PARENT_SCOPE)
endfunction()

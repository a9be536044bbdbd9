# Plans with COMMAND ("-DARGS=…" its ;-list arguments, --out DIR among them) into DIR after putting
# a picture of an earlier plan there (plan_right_all.svg) and a file of the user's (notes.txt);
# checks that the old picture is gone and the user's file is not.
#   cmake -DCOMMAND=toorad_plan -DDIR=out "-DARGS=--profile;p.json;--out;out" -P check_no_stale_pictures.cmake
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
file(WRITE "${DIR}/plan_right_all.svg" "<svg/>")
file(WRITE "${DIR}/notes.txt" "mine")
execute_process(COMMAND ${COMMAND} ${ARGS} RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "${COMMAND} exited with '${code}':\n${err}")
endif()
if(EXISTS "${DIR}/plan_right_all.svg")
  message(FATAL_ERROR "the picture of the earlier plan is still in ${DIR}")
endif()
if(NOT EXISTS "${DIR}/notes.txt" OR NOT EXISTS "${DIR}/plan.json")
  message(FATAL_ERROR "${DIR} lacks notes.txt or plan.json")
endif()

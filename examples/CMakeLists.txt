# Thin programs composed from the library. Each is also a ctest smoke test (--quick).
function(toorad_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE toorad::toorad toorad_warnings)
endfunction()

toorad_add_example(cmaes_rosenbrock)
add_test(NAME "examples: cmaes_rosenbrock --quick" COMMAND cmaes_rosenbrock --quick)
set_tests_properties("examples: cmaes_rosenbrock --quick" PROPERTIES PASS_REGULAR_EXPRESSION "status: ftarget")
add_test(NAME "examples: cmaes_rosenbrock rejects a bad argument" COMMAND cmaes_rosenbrock --dimension=0)
set_tests_properties("examples: cmaes_rosenbrock rejects a bad argument" PROPERTIES WILL_FAIL TRUE)

toorad_add_example(show_profile)
file(GLOB _toorad_profiles CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/profiles/*.json)
foreach(_profile IN LISTS _toorad_profiles)
  get_filename_component(_name ${_profile} NAME_WE)
  add_test(NAME "examples: show_profile draws ${_name}"
           COMMAND show_profile --profile ${_profile} --pose 60,20,30,90 --out ${CMAKE_CURRENT_BINARY_DIR}/${_name}.svg)
  set_tests_properties("examples: show_profile draws ${_name}" PROPERTIES PASS_REGULAR_EXPRESSION "wrote ")
endforeach()
add_test(NAME "examples: show_profile exits 2 on a bad profile"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:show_profile>
                 "-DARGS=--profile;${PROJECT_SOURCE_DIR}/tests/data/bad-rom-profile.json;--out;${CMAKE_CURRENT_BINARY_DIR}/bad.svg"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=arms.left.rom.a3_deg.max: -5 is below min 0"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
add_test(NAME "examples: show_profile exits 2 on a bad pose"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:show_profile> "-DARGS=--pose;10,20,x,4"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=--pose '10,20,x,4'" -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)

toorad_add_example(sleeve_sweep)
add_test(NAME "examples: sleeve_sweep runs one trial"
         COMMAND sleeve_sweep --angles=0 --y=0:0:0.1 --z=-0:0.1:0.1 --threads 1 --out ${CMAKE_CURRENT_BINARY_DIR}/sweep)
set_tests_properties("examples: sleeve_sweep runs one trial" PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*sweep.csv")
add_test(NAME "examples: sleeve_sweep exits 2 on a bad range"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:sleeve_sweep> "-DARGS=--y=0.2:-0.2:0.1;--out;x"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=--y '0.2:-0.2:0.1'" -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)

toorad_add_example(label_configurations)
add_test(NAME "examples: label_configurations shards and resumes to the same file"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:label_configurations> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/labels
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_label_pipeline.cmake)
add_test(NAME "examples: label_configurations exits 2 on a bad shard"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:label_configurations>
                 "-DARGS=--shard;3;--num-shards;2;--out;x.csv" -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=--shard 3: must be below"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)

toorad_add_example(toorad_plan)
target_compile_definitions(toorad_plan PRIVATE TOORAD_FEASIBILITY_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/feasibility")
# A fast plan takes ~5 s optimized but over ten minutes unoptimized: whole plans run in optimized
# builds only (release, and asan-ubsan at RelWithDebInfo); the planner's library tests run in all.
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
foreach(_profile IN LISTS _toorad_profiles)
  get_filename_component(_name ${_profile} NAME_WE)
  add_test(NAME "examples: toorad_plan plans ${_name} with the fast budget"
           COMMAND toorad_plan --profile ${_profile} --budget fast --out ${CMAKE_CURRENT_BINARY_DIR}/plan_${_name})
  set_tests_properties("examples: toorad_plan plans ${_name} with the fast budget" PROPERTIES
                       PASS_REGULAR_EXPRESSION "planned in " FIXTURES_SETUP "plan_${_name}")
endforeach()
# plan.json against its JSON Schema (python3-jsonschema, a test-only dependency).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import jsonschema" RESULT_VARIABLE _toorad_no_jsonschema
                  OUTPUT_QUIET ERROR_QUIET)
endif()
if(Python3_FOUND AND NOT _toorad_no_jsonschema)
  add_test(NAME "examples: toorad_plan writes plan.json valid against its schema"
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/support/check_plan_schema.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/schema/plan.schema.json
                   ${CMAKE_CURRENT_BINARY_DIR}/plan_50th-percentile/plan.json)
  set_tests_properties("examples: toorad_plan writes plan.json valid against its schema" PROPERTIES
                       FIXTURES_REQUIRED "plan_50th-percentile")
else()
  message(STATUS "toorad: python3-jsonschema not found, plan.json is not checked against its schema")
endif()
add_test(NAME "examples: toorad_plan exits 3 when no plan is feasible"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan>
                 "-DARGS=--profile;${PROJECT_SOURCE_DIR}/tests/data/limited-shoulder-heading-windows.json;--out;${CMAKE_CURRENT_BINARY_DIR}/plan_infeasible"
                 -DEXPECTED_CODE=3 "-DEXPECTED_STDERR=no feasible plan"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
endif()
add_test(NAME "examples: toorad_plan exits 2 on a bad profile"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan>
                 "-DARGS=--profile;${PROJECT_SOURCE_DIR}/tests/data/bad-rom-profile.json"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=arms.left.rom.a3_deg.max: -5 is below min 0"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
add_test(NAME "examples: toorad_plan exits 2 on a bad budget"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan> "-DARGS=--budget;slow"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=--budget 'slow': must be paper or fast"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)

toorad_add_example(toorad_execute)

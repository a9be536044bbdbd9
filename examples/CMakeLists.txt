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
# One built-in person everywhere: without --profile, show_profile judges with the planner's
# default (the authors' forearm window included).
add_test(NAME "examples: show_profile's built-in person is the planner's"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:show_profile>
                 "-DARGS=--pose;0,0,0,30;--out;${CMAKE_CURRENT_BINARY_DIR}/built-in-person.svg" -DEXPECTED_CODE=0
                 "-DEXPECTED_STDERR=left arm: outside its range of motion (forearm_elevation"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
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

add_test(NAME "examples: sleeve_sweep refuses an angle given twice"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:sleeve_sweep> "-DARGS=--angles=0,10,0;--out;x"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=--angles: 0,10,0: an angle is given twice"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
add_test(NAME "examples: sleeve_sweep refuses an offset beyond a metre"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:sleeve_sweep> "-DARGS=--z=0:3:0.5;--out;x"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=--z: 1.500000 m is beyond +-1 m"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
add_test(NAME "examples: sleeve_sweep refuses a sweep of more than 100000 trials"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:sleeve_sweep> "-DARGS=--y=-1:1:0.004;--z=-1:1:0.004;--out;x"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=the sweep has 2259009 trials, more than 100000"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)

add_test(NAME "examples: sleeve_sweep pulls the sleeve of a garment file"
         COMMAND sleeve_sweep --angles=0 --y=0:0:0.1 --z=0.05:0.05:0.1 --threads 1
                 --garment ${CMAKE_CURRENT_SOURCE_DIR}/data/garments/jacket.json --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_jacket)
set_tests_properties("examples: sleeve_sweep pulls the sleeve of a garment file" PROPERTIES
                     PASS_REGULAR_EXPRESSION "1 trials .* of the jacket's sleeve")
add_test(NAME "examples: sleeve_sweep exits 2 on a bad garment file"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:sleeve_sweep>
                 "-DARGS=--garment;${PROJECT_SOURCE_DIR}/tests/data/bad-garment.json;--out;x" -DEXPECTED_CODE=2
                 "-DEXPECTED_STDERR=bad-garment.json: Garment.sleeve.cloth.kinetic_friction = 0.4: must not exceed"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)

toorad_add_example(sleeve_map_agreement)
set(_toorad_maps ${CMAKE_CURRENT_SOURCE_DIR}/data/feasibility/50th-percentile-left)
add_test(NAME "examples: sleeve_map_agreement compares a map with trials"
         COMMAND sleeve_map_agreement --held-out ${_toorad_maps}-all.csv --rows 0 ${_toorad_maps}-all.csv)
set_tests_properties("examples: sleeve_map_agreement compares a map with trials" PROPERTIES
                     PASS_REGULAR_EXPRESSION "\\(3605 trials\\): agreement 0\\.[0-9]+ on 3605 held-out trials")
add_test(NAME "examples: sleeve_map_agreement refuses a map of another subtask"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:sleeve_map_agreement>
                 "-DARGS=--held-out;${_toorad_maps}-all.csv;${_toorad_maps}-forearm.csv" -DEXPECTED_CODE=2
                 "-DEXPECTED_STDERR=holds the forearm subtask, the held-out set all"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
toorad_add_example(label_configurations)
add_test(NAME "examples: label_configurations shards and resumes to the same file"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:label_configurations> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/labels
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_label_pipeline.cmake)
add_test(NAME "examples: label_configurations exits 2 on a bad shard"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:label_configurations>
                 "-DARGS=--shard;3;--num-shards;2;--out;x.csv" -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=--shard 3: must be below"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
add_test(NAME "examples: label_configurations refuses a flag that --merge would ignore"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:label_configurations>
                 "-DARGS=--merge;a.csv;--samples;5;--out;m.csv" -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=--samples: not with --merge"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
add_test(NAME "examples: label_configurations refuses a sample too large to build"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:label_configurations>
                 "-DARGS=--samples;100000000;--out;x.csv" -DEXPECTED_CODE=2
                 "-DEXPECTED_STDERR=--samples '100000000': must be an integer in [1, 1000000]"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
add_test(NAME "examples: label_configurations refuses --stride without --near-failures"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:label_configurations>
                 "-DARGS=--stride;4;--out;x.csv" -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=--stride: only with --near-failures"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
add_test(NAME "examples: label_configurations refuses --shard with --near-failures"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:label_configurations>
                 "-DARGS=--near-failures;--shard;0;--num-shards;2;--out;x.csv" -DEXPECTED_CODE=2
                 "-DEXPECTED_STDERR=--shard: not with --near-failures"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
# Under mpirun (a build with toorad::mpi): the same bytes for 1, 2, 3 and 7 ranks, resumed across
# rank counts. label_configurations and toorad_plan link MPI except in a sanitized build: there
# the examples' tests keep LeakSanitizer on, which Open MPI's own allocations would fail (test_mpi
# runs the mpi module under the sanitizers).
set(_toorad_examples_mpi OFF)
if(TARGET toorad::mpi AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  set(_toorad_examples_mpi ON)
  target_link_libraries(label_configurations PRIVATE toorad::mpi)
  target_compile_definitions(label_configurations PRIVATE TOORAD_LABEL_WITH_MPI)
  add_test(NAME "examples: label_configurations under mpirun -np 2 3 and 7 writes the single run's bytes"
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:label_configurations> "-DMPIEXEC=${TOORAD_MPIEXEC}"
                   -DDIR=${CMAKE_CURRENT_BINARY_DIR}/labels-mpi -P ${PROJECT_SOURCE_DIR}/tests/support/check_label_mpi.cmake)
endif()
# The check scripts' mpirun ("" without MPI: they then run the single-process cases only).
set(_toorad_check_mpiexec "")
if(_toorad_examples_mpi)
  set(_toorad_check_mpiexec ${TOORAD_MPIEXEC})
endif()
add_test(NAME "examples: label_configurations near the failures writes the same bytes on any thread and rank count"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:label_configurations> "-DMPIEXEC=${_toorad_check_mpiexec}"
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/labels-near -P ${PROJECT_SOURCE_DIR}/tests/support/check_label_near_failures.cmake)
# The Slurm scripts (examples/cluster), with the variables Slurm would set.
add_test(NAME "examples: the Slurm array and MPI scripts write the single run's bytes"
         COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE_DIR:label_configurations> -DSCRIPTS=${CMAKE_CURRENT_SOURCE_DIR}/cluster
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/cluster "-DMPIEXEC=${_toorad_check_mpiexec}"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_cluster_scripts.cmake)
# A second run on one output while the first holds it (flock(1) holds the lock around the run).
find_program(TOORAD_FLOCK flock)
if(TOORAD_FLOCK)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/locked)
  add_test(NAME "examples: label_configurations refuses an output another run is writing"
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=${TOORAD_FLOCK}
                   "-DARGS=${CMAKE_CURRENT_BINARY_DIR}/locked/d.csv.lock;$<TARGET_FILE:label_configurations>;--samples;2;--out;${CMAKE_CURRENT_BINARY_DIR}/locked/d.csv"
                   -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=another run is writing it"
                   -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
endif()

toorad_add_example(toorad_plan)
target_compile_definitions(toorad_plan PRIVATE TOORAD_FEASIBILITY_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/feasibility")
if(TARGET toorad::urdf)  # --robot FILE reads robot files and their URDFs
  target_link_libraries(toorad_plan PRIVATE toorad::urdf)
  target_compile_definitions(toorad_plan PRIVATE TOORAD_PLAN_WITH_URDF)
endif()
if(_toorad_examples_mpi)  # under mpirun: the mid level over the ranks
  target_link_libraries(toorad_plan PRIVATE toorad::mpi)
  target_compile_definitions(toorad_plan PRIVATE TOORAD_PLAN_WITH_MPI)
endif()
# Whole plans, then their execution: every shipped profile in optimized builds; in Debug builds (the
# sanitize preset: asserts, sanitizers, -O1, about 20 times slower) the default profile only, the
# same checks at a reduced size.
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(_toorad_planned_profiles ${CMAKE_CURRENT_SOURCE_DIR}/data/profiles/50th-percentile.json)
else()
  set(_toorad_planned_profiles ${_toorad_profiles})
endif()
list(GET _toorad_planned_profiles 0 _toorad_first_profile)
get_filename_component(_toorad_first_name ${_toorad_first_profile} NAME_WE)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# The plan under mpirun equals the single process's: every value but the wall times, and the
# pictures byte for byte.
if(_toorad_examples_mpi)
  add_test(NAME "examples: toorad_plan under mpirun -np 2 and 3 makes the single run's plan"
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan> "-DMPIEXEC=${TOORAD_MPIEXEC}"
                   -DPYTHON=${Python3_EXECUTABLE} -DSAME_PLAN=${PROJECT_SOURCE_DIR}/tests/support/check_same_plan.py
                   -DDIR=${CMAKE_CURRENT_BINARY_DIR}/plan-mpi -P ${PROJECT_SOURCE_DIR}/tests/support/check_plan_mpi.cmake)
endif()
foreach(_profile IN LISTS _toorad_planned_profiles)
  get_filename_component(_name ${_profile} NAME_WE)
  add_test(NAME "examples: toorad_plan plans ${_name} with the fast budget"
           COMMAND toorad_plan --profile ${_profile} --budget fast --out ${CMAKE_CURRENT_BINARY_DIR}/plan_${_name})
  set_tests_properties("examples: toorad_plan plans ${_name} with the fast budget" PROPERTIES
                       PASS_REGULAR_EXPRESSION "planned in " FIXTURES_SETUP "plan_${_name}")
  # Plans are deterministic for a seed whatever the compiler and thread count: where a committed
  # plan exists (tests/data/golden/), the new one must equal it in every value but the wall times.
  set(_golden ${PROJECT_SOURCE_DIR}/tests/data/golden/plan-${_name}-fast.json)
  if(EXISTS ${_golden})
    add_test(NAME "examples: toorad_plan's plan of ${_name} equals the committed one"
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/support/check_same_plan.py
                     ${_golden} ${CMAKE_CURRENT_BINARY_DIR}/plan_${_name}/plan.json)
    set_tests_properties("examples: toorad_plan's plan of ${_name} equals the committed one" PROPERTIES
                         FIXTURES_REQUIRED "plan_${_name}")
  endif()
endforeach()
# plan.json against its JSON Schema (python3-jsonschema, a test-only dependency).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import jsonschema" RESULT_VARIABLE _toorad_no_jsonschema
                OUTPUT_QUIET ERROR_QUIET)
if(NOT _toorad_no_jsonschema)
  add_test(NAME "examples: toorad_plan writes plan.json valid against its schema"
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/support/check_plan_schema.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/schema/plan.schema.json
                   ${CMAKE_CURRENT_BINARY_DIR}/plan_${_toorad_first_name}/plan.json)
  set_tests_properties("examples: toorad_plan writes plan.json valid against its schema" PROPERTIES
                       FIXTURES_REQUIRED "plan_${_toorad_first_name}")
else()
  message(STATUS "toorad: python3-jsonschema not found, plan.json is not checked against its schema")
endif()
add_test(NAME "examples: toorad_plan exits 3 when no plan is feasible"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan>
                 "-DARGS=--profile;${PROJECT_SOURCE_DIR}/tests/data/limited-shoulder-heading-windows.json;--out;${CMAKE_CURRENT_BINARY_DIR}/plan_infeasible"
                 -DEXPECTED_CODE=3 "-DEXPECTED_STDERR=no feasible plan"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
add_test(NAME "examples: toorad_plan exits 2 on a bad profile"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan>
                 "-DARGS=--profile;${PROJECT_SOURCE_DIR}/tests/data/bad-rom-profile.json"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=arms.left.rom.a3_deg.max: -5 is below min 0"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
add_test(NAME "examples: toorad_plan exits 2 on a bad budget"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan> "-DARGS=--budget;slow"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=--budget 'slow': must be paper or fast"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
add_test(NAME "examples: toorad_plan exits 2 on a bad view list"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan> "-DARGS=--views;front,front"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=--views 'front,front': must name front, side or top"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)

toorad_add_example(toorad_execute)
if(TARGET toorad::urdf)  # --robot FILE: a plan made for a robot file's robot
  target_link_libraries(toorad_execute PRIVATE toorad::urdf)
  target_compile_definitions(toorad_execute PRIVATE TOORAD_EXECUTE_WITH_URDF)
endif()
set(_toorad_fixture_plan ${PROJECT_SOURCE_DIR}/tests/data/plan-50th-percentile-fast.json)
set(_toorad_check_exit ${PROJECT_SOURCE_DIR}/tests/support/check_exit_code.cmake)
# Plan, then execute: each planned profile's fast plan runs on the mock with a trembling person.
# holds-sleeve-out's runs below, for its left arm: its right upper arm (a pull, the same plan as in
# the pull-only split sequence) stops at its eighth goal with an IK failure (docs/dressing.md).
foreach(_profile IN LISTS _toorad_planned_profiles)
  get_filename_component(_name ${_profile} NAME_WE)
  if(_name STREQUAL "holds-sleeve-out")
    continue()
  endif()
  add_test(NAME "examples: toorad_execute runs the fast plan of ${_name}"
           COMMAND toorad_execute --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_${_name}/plan.json --profile ${_profile}
                   --motion tremor --report ${CMAKE_CURRENT_BINARY_DIR}/plan_${_name}/report.json
                   --trace ${CMAKE_CURRENT_BINARY_DIR}/plan_${_name}/trace.csv)
  set_tests_properties("examples: toorad_execute runs the fast plan of ${_name}" PROPERTIES
                       PASS_REGULAR_EXPRESSION "all subtasks succeeded" FIXTURES_REQUIRED "plan_${_name}")
endforeach()
add_test(NAME "examples: toorad_execute exits 1 when the executor stops safely"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_execute>
                 "-DARGS=--plan;${_toorad_fixture_plan};--faults;${CMAKE_CURRENT_SOURCE_DIR}/data/faults/ft-spike.json"
                 -DEXPECTED_CODE=1 "-DEXPECTED_STDOUT=stopped: force_limit" -P ${_toorad_check_exit})
add_test(NAME "examples: toorad_execute holds through flaky sensors"
         COMMAND toorad_execute --plan ${_toorad_fixture_plan} --motion drift
                 --faults ${CMAKE_CURRENT_SOURCE_DIR}/data/faults/flaky-sensors.json
                 --plot ${CMAKE_CURRENT_BINARY_DIR}/flaky-sensors.svg)
set_tests_properties("examples: toorad_execute holds through flaky sensors" PROPERTIES
                     PASS_REGULAR_EXPRESSION "all subtasks succeeded")
add_test(NAME "examples: toorad_execute exits 2 without a plan"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_execute> -DEXPECTED_CODE=2
                 "-DEXPECTED_STDERR=--plan: missing" -P ${_toorad_check_exit})
add_test(NAME "examples: toorad_execute exits 2 on a bad motion"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_execute> "-DARGS=--plan;${_toorad_fixture_plan};--motion;dance"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=person motion 'dance'" -P ${_toorad_check_exit})
add_test(NAME "examples: toorad_execute exits 2 on a bad fault file"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_execute>
                 "-DARGS=--plan;${_toorad_fixture_plan};--faults;${PROJECT_SOURCE_DIR}/tests/data/bad-faults.json"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=faults[0]: fault ft_spike.end_s = 1: must be > start_s = 2"
                 -P ${_toorad_check_exit})
# Outputs never destroy inputs or leave stale files, and are checked before the work.
add_test(NAME "examples: toorad_plan exits 2 before planning when --out is a file"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan> "-DARGS=--out;${CMAKE_CURRENT_SOURCE_DIR}/cli.hpp"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=cli.hpp': is a file, not a folder" -P ${_toorad_check_exit})
add_test(NAME "examples: toorad_plan exits 2 before planning a grid too large"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan>
                 "-DARGS=--profile;${PROJECT_SOURCE_DIR}/tests/data/profile-wide-ranges.json;--no-maps;--out;${CMAKE_CURRENT_BINARY_DIR}/wide"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=is a grid of 442050625 points, more than PlannerOptions.max_grid_points"
                 -P ${_toorad_check_exit})
add_test(NAME "examples: toorad_plan refuses maps it was told not to use"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan> "-DARGS=--maps;m;--no-maps"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=--maps: not with --no-maps" -P ${_toorad_check_exit})
add_test(NAME "examples: toorad_plan refuses --personalize with --no-maps"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan> "-DARGS=--personalize;--no-maps"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=--no-maps: not with --personalize" -P ${_toorad_check_exit})
# A second garment: the jacket is planned with its shipped maps and stretch limits, and executed
# with its own sleeve in the loop; the gown's maps are refused for it, and its plan without the
# garment file. The plans of this block run in optimized builds only (45 and 100 s under the
# sanitizers; the pieces they join are tested there in test_io, test_dressing and test_body).
set(_toorad_jacket ${CMAKE_CURRENT_SOURCE_DIR}/data/garments/jacket.json)
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  add_test(NAME "examples: toorad_plan plans for the jacket with its own maps"
           COMMAND toorad_plan --garment ${_toorad_jacket} --out ${CMAKE_CURRENT_BINARY_DIR}/plan_jacket)
  set_tests_properties("examples: toorad_plan plans for the jacket with its own maps" PROPERTIES
                       PASS_REGULAR_EXPRESSION "garment jacket.*planned in " FIXTURES_SETUP plan_jacket)
  add_test(NAME "examples: toorad_execute runs the jacket's plan with its sleeve in the loop"
           COMMAND toorad_execute --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_jacket/plan.json --garment ${_toorad_jacket}
                   --cloth)
  set_tests_properties("examples: toorad_execute runs the jacket's plan with its sleeve in the loop" PROPERTIES
                       PASS_REGULAR_EXPRESSION "all subtasks succeeded" FIXTURES_REQUIRED plan_jacket)
  add_test(NAME "examples: toorad_execute refuses the jacket's plan without its garment file"
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_execute>
                   "-DARGS=--plan;${CMAKE_CURRENT_BINARY_DIR}/plan_jacket/plan.json" -DEXPECTED_CODE=2
                   "-DEXPECTED_STDERR=the plan was made for garment 'jacket' (hash" -P ${_toorad_check_exit})
  set_tests_properties("examples: toorad_execute refuses the jacket's plan without its garment file" PROPERTIES
                       FIXTURES_REQUIRED plan_jacket)
  # Hold the sleeve out: the person puts the left forearm through the sleeve the robot holds, the
  # robot pulls it over the upper arm; on the mock with the sleeve in the loop.
  set(_toorad_holds ${CMAKE_CURRENT_SOURCE_DIR}/data/profiles/holds-sleeve-out.json)
  add_test(NAME "examples: toorad_plan holds the sleeve out for a person who asks for it"
           COMMAND toorad_plan --profile ${_toorad_holds} --dress left --out ${CMAKE_CURRENT_BINARY_DIR}/plan_held)
  set_tests_properties("examples: toorad_plan holds the sleeve out for a person who asks for it" PROPERTIES
                       PASS_REGULAR_EXPRESSION "plan: left_forearm_held left_upper_arm" FIXTURES_SETUP plan_held)
  add_test(NAME "examples: toorad_execute runs the held sleeve's plan with the sleeve in the loop"
           COMMAND toorad_execute --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_held/plan.json --profile ${_toorad_holds}
                   --cloth --motion tremor)
  set_tests_properties("examples: toorad_execute runs the held sleeve's plan with the sleeve in the loop" PROPERTIES
                       PASS_REGULAR_EXPRESSION "left_forearm_held success  completed.*sleeve success.*all subtasks succeeded"
                       FIXTURES_REQUIRED plan_held)
  # Alternating arms: the three alternating sequences join the profile's.
  add_test(NAME "examples: toorad_plan --alternate plans the sequences that alternate the arms"
           COMMAND toorad_plan --profile ${CMAKE_CURRENT_SOURCE_DIR}/data/profiles/short-arms.json --alternate
                   --out ${CMAKE_CURRENT_BINARY_DIR}/plan_alternate)
  set_tests_properties("examples: toorad_plan --alternate plans the sequences that alternate the arms" PROPERTIES
                       PASS_REGULAR_EXPRESSION "candidate left_forearm right_forearm left_upper_arm right_upper_arm: score")
  # A constructed case that needs alternation: long arms in a jacket with a 0.40 m back have no plan
  # with the profile's sequences and one with the arms alternating, which then runs on the mock.
  set(_toorad_tight ${PROJECT_SOURCE_DIR}/tests/data/tight-jacket.json)
  set(_toorad_long ${CMAKE_CURRENT_SOURCE_DIR}/data/profiles/long-arms.json)
  add_test(NAME "examples: toorad_plan finds no plan for long arms in a tight jacket without alternating"
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan>
                   "-DARGS=--profile;${_toorad_long};--garment;${_toorad_tight};--out;${CMAKE_CURRENT_BINARY_DIR}/plan_tight_no"
                   -DEXPECTED_CODE=3 "-DEXPECTED_STDERR=no feasible plan" -P ${_toorad_check_exit})
  add_test(NAME "examples: toorad_plan plans long arms in a tight jacket by alternating the arms"
           COMMAND toorad_plan --profile ${_toorad_long} --garment ${_toorad_tight} --alternate
                   --out ${CMAKE_CURRENT_BINARY_DIR}/plan_tight)
  set_tests_properties("examples: toorad_plan plans long arms in a tight jacket by alternating the arms" PROPERTIES
                       PASS_REGULAR_EXPRESSION "plan: left_forearm right_forearm left_upper_arm right_upper_arm"
                       FIXTURES_SETUP plan_tight)
  add_test(NAME "examples: toorad_execute runs the alternating plan with the jacket's sleeve in the loop"
           COMMAND toorad_execute --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_tight/plan.json --profile ${_toorad_long}
                   --garment ${_toorad_tight} --cloth --motion tremor)
  set_tests_properties("examples: toorad_execute runs the alternating plan with the jacket's sleeve in the loop"
                       PROPERTIES PASS_REGULAR_EXPRESSION "all subtasks succeeded" FIXTURES_REQUIRED plan_tight)
endif()
add_test(NAME "examples: toorad_plan refuses the gown's maps for the jacket"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan>
                 "-DARGS=--garment;${_toorad_jacket};--maps;${CMAKE_CURRENT_SOURCE_DIR}/data/feasibility;--out;${CMAKE_CURRENT_BINARY_DIR}/x"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=was labelled with the sleeve of garment 'hospital-gown'"
                 -P ${_toorad_check_exit})
add_test(NAME "examples: toorad_plan exits 2 on a bad garment file"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan>
                 "-DARGS=--garment;${PROJECT_SOURCE_DIR}/tests/data/bad-garment.json;--out;${CMAKE_CURRENT_BINARY_DIR}/x"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=must not exceed static_friction" -P ${_toorad_check_exit})
# Alternating arms: refused for one arm (the alternating plans are tested above, in optimized builds).
add_test(NAME "examples: toorad_plan refuses --alternate for one arm"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan> "-DARGS=--dress;left;--alternate"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=--alternate: alternates two arms" -P ${_toorad_check_exit})
add_test(NAME "examples: toorad_plan leaves no picture of an earlier plan"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/replan
                 "-DARGS=--profile;${CMAKE_CURRENT_SOURCE_DIR}/data/profiles/one-arm-assist.json;--out;${CMAKE_CURRENT_BINARY_DIR}/replan"
                 -P ${PROJECT_SOURCE_DIR}/tests/support/check_no_stale_pictures.cmake)
add_test(NAME "examples: toorad_execute exits 2 before running when --trace has no folder"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_execute>
                 "-DARGS=--plan;${_toorad_fixture_plan};--trace;${CMAKE_CURRENT_BINARY_DIR}/no-such-folder/t.csv"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=t.csv': its folder does not exist" -P ${_toorad_check_exit})
add_test(NAME "examples: toorad_execute refuses a sleeve picture without the cloth"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_execute>
                 "-DARGS=--plan;${_toorad_fixture_plan};--sleeve-svg;${CMAKE_CURRENT_BINARY_DIR}/sleeves" -DEXPECTED_CODE=2
                 "-DEXPECTED_STDERR=--sleeve-svg: draws the cloth; add --cloth" -P ${_toorad_check_exit})
add_test(NAME "examples: toorad_execute refuses a repeated flag"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_execute>
                 "-DARGS=--plan;${_toorad_fixture_plan};--seed;1;--seed;2" -DEXPECTED_CODE=2
                 "-DEXPECTED_STDERR=--seed: given twice" -P ${_toorad_check_exit})
# A plan edited by hand is refused before the robot moves (control/plan_validation.hpp).
add_test(NAME "examples: write a plan with a joint far outside its limits"
         COMMAND ${CMAKE_COMMAND} -DIN=${_toorad_fixture_plan} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/plan-edited.json
                 "-DMEMBER=subtasks;1;joint_path;5;0" -DVALUE=1e300 -P ${PROJECT_SOURCE_DIR}/tests/support/edit_json.cmake)
set_tests_properties("examples: write a plan with a joint far outside its limits" PROPERTIES
                     FIXTURES_SETUP edited_plan)
add_test(NAME "examples: toorad_execute exits 2 on a plan edited outside the robot's limits"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_execute>
                 "-DARGS=--plan;${CMAKE_CURRENT_BINARY_DIR}/plan-edited.json" -DEXPECTED_CODE=2
                 "-DEXPECTED_STDERR=plan-edited.json: subtasks[1].joint_path[5][0]: 1e+300 is outside r_shoulder_pan_joint's limits"
                 -P ${_toorad_check_exit})
set_tests_properties("examples: toorad_execute exits 2 on a plan edited outside the robot's limits" PROPERTIES
                     FIXTURES_REQUIRED edited_plan)
add_test(NAME "examples: toorad_execute refuses to write its report over its plan"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_execute>
                 "-DARGS=--plan;${CMAKE_CURRENT_BINARY_DIR}/plan-edited.json;--report;${CMAKE_CURRENT_BINARY_DIR}/plan-edited.json"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=is an input of this run; it would be overwritten"
                 -P ${_toorad_check_exit})
set_tests_properties("examples: toorad_execute refuses to write its report over its plan" PROPERTIES
                     FIXTURES_REQUIRED edited_plan)
add_test(NAME "examples: toorad_execute exits 2 when the profile is not the plan's"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_execute>
                 "-DARGS=--plan;${_toorad_fixture_plan};--profile;${CMAKE_CURRENT_SOURCE_DIR}/data/profiles/long-arms.json"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=the plan was made for profile '50th-percentile'" -P ${_toorad_check_exit})

# robot_info reads URDF files: it needs toorad::urdf (liburdfdom).
if(TARGET toorad::urdf)
  toorad_add_example(robot_info)
  target_link_libraries(robot_info PRIVATE toorad::urdf)
  set(_toorad_robots ${CMAKE_CURRENT_SOURCE_DIR}/data/robots)
  add_test(NAME "examples: robot_info prints the Panda's pose at a configuration"
           COMMAND robot_info --urdf ${_toorad_robots}/panda/panda.urdf --base panda_link0 --tip panda_grasptarget
                   --q 0,0,0,-1.5,0,1.5,0)
  set_tests_properties("examples: robot_info prints the Panda's pose at a configuration" PROPERTIES
                       PASS_REGULAR_EXPRESSION "joint panda_joint4 revolute -3.1415999999999999 0.*pose( [-0-9.e]+)+")
  foreach(_arm "gen3/GEN3_URDF_V12.urdf|base_link|EndEffector_Link" "pr2/pr2.urdf|base_footprint|r_gripper_tool_frame")
    string(REPLACE "|" ";" _fields "${_arm}")
    list(GET _fields 0 _file)
    list(GET _fields 1 _base)
    list(GET _fields 2 _tip)
    add_test(NAME "examples: robot_info round-trips ${_file} through FK and IK"
             COMMAND robot_info --urdf ${_toorad_robots}/${_file} --base ${_base} --tip ${_tip} --ik-check 100 --seed 3)
    set_tests_properties("examples: robot_info round-trips ${_file} through FK and IK" PROPERTIES
                         PASS_REGULAR_EXPRESSION "ik_check solved 100 of 100 max_position_error_m")
  endforeach()
  # Each shipped robot file: its chain, and its collision geometry drawn beside the person.
  file(GLOB _toorad_robot_files CONFIGURE_DEPENDS ${_toorad_robots}/*.json)
  foreach(_robot IN LISTS _toorad_robot_files)
    get_filename_component(_name ${_robot} NAME_WE)
    add_test(NAME "examples: robot_info draws the robot file ${_name}"
             COMMAND robot_info --robot ${_robot} --ik-check 20 --svg ${CMAKE_CURRENT_BINARY_DIR}/robot-${_name}.svg)
    set_tests_properties("examples: robot_info draws the robot file ${_name}" PROPERTIES
                         PASS_REGULAR_EXPRESSION "ik_check solved 20 of 20.*wrote ")
  endforeach()
  # Every malformed file and chain request of the loader's case list: exit 2 with its message.
  file(STRINGS ${PROJECT_SOURCE_DIR}/tests/data/urdf/cases.txt _toorad_urdf_cases REGEX "^[^#]")
  foreach(_case IN LISTS _toorad_urdf_cases)
    string(REPLACE "|" ";" _fields "${_case}")
    list(GET _fields 0 _file)
    list(GET _fields 1 _base)
    list(GET _fields 2 _tip)
    list(GET _fields 3 _message)
    add_test(NAME "examples: robot_info exits 2 on ${_file} from ${_base} to ${_tip}"
             COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:robot_info>
                     "-DARGS=--urdf;${PROJECT_SOURCE_DIR}/tests/data/urdf/${_file};--base;${_base};--tip;${_tip}"
                     -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=${_message}" -P ${_toorad_check_exit})
  endforeach()
  # Bad arguments on the Panda's chain: what, the arguments after the chain (~ between them), the message.
  set(_toorad_panda_chain "--urdf;${_toorad_robots}/panda/panda.urdf;--base;panda_link0;--tip;panda_grasptarget")
  foreach(_case "a configuration outside the limits|--q~0,0,0,1,0,1,0|--q: value 4 (panda_joint4) = 1.000000 is outside its limits"
                "a configuration of the wrong size|--q~0,0|--q: 2 values for 7 movable joints"
                "a picture without a robot file|--svg~x.svg|--svg: draws a robot file's geometry; give --robot")
    string(REPLACE "|" ";" _fields "${_case}")
    list(GET _fields 0 _what)
    list(GET _fields 1 _args)
    list(GET _fields 2 _message)
    string(REPLACE "~" ";" _args "${_args}")
    add_test(NAME "examples: robot_info exits 2 on ${_what}"
             COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:robot_info> "-DARGS=${_toorad_panda_chain};${_args}"
                     -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=${_message}" -P ${_toorad_check_exit})
  endforeach()
  # Plans for a robot file: the Gen3 on the wheelchair's right side dresses the near (right) arm;
  # with both arms asked for it exits 3 naming the far arm's subtask. Optimized builds only (a plan
  # with the generic IK takes ~10 s there; the planner's levels with a generic robot are tested in
  # test_dressing under the sanitizers).
  set(_toorad_gen3 ${_toorad_robots}/gen3-wheelchair.json)
  if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
    add_test(NAME "examples: toorad_plan plans the near arm for the Gen3 on the wheelchair"
             COMMAND toorad_plan --robot ${_toorad_gen3} --dress right --out ${CMAKE_CURRENT_BINARY_DIR}/plan_gen3)
    set_tests_properties("examples: toorad_plan plans the near arm for the Gen3 on the wheelchair" PROPERTIES
                         PASS_REGULAR_EXPRESSION "plan: right_.*gen3-wheelchair on its mount; R_reach 1.00"
                         FIXTURES_SETUP plan_gen3)
    # Plan, then execute with that robot on the mock (a trembling person); without its robot file,
    # or with another one, the plan is refused.
    add_test(NAME "examples: toorad_execute runs the Gen3's plan on the mock"
             COMMAND toorad_execute --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_gen3/plan.json --robot ${_toorad_gen3}
                     --motion tremor)
    set_tests_properties("examples: toorad_execute runs the Gen3's plan on the mock" PROPERTIES
                         PASS_REGULAR_EXPRESSION "all subtasks succeeded: completed" FIXTURES_REQUIRED plan_gen3)
    add_test(NAME "examples: toorad_execute refuses a robot file's plan without its robot file"
             COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_execute>
                     "-DARGS=--plan;${CMAKE_CURRENT_BINARY_DIR}/plan_gen3/plan.json" -DEXPECTED_CODE=2
                     "-DEXPECTED_STDERR=robot 'gen3-wheelchair' (hash" -P ${_toorad_check_exit})
    add_test(NAME "examples: toorad_execute refuses a plan made for another robot"
             COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_execute>
                     "-DARGS=--plan;${CMAKE_CURRENT_BINARY_DIR}/plan_gen3/plan.json;--robot;${_toorad_robots}/panda-mobile.json"
                     -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=the plan was made for robot 'gen3-wheelchair'"
                     -P ${_toorad_check_exit})
    set_tests_properties("examples: toorad_execute refuses a robot file's plan without its robot file"
                         "examples: toorad_execute refuses a plan made for another robot" PROPERTIES
                         FIXTURES_REQUIRED plan_gen3)
    add_test(NAME "examples: toorad_plan exits 3 when the Gen3 on the wheelchair cannot reach the far arm"
             COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan>
                     "-DARGS=--robot;${_toorad_gen3};--out;${CMAKE_CURRENT_BINARY_DIR}/plan_gen3_both" -DEXPECTED_CODE=3
                     "-DEXPECTED_STDERR=no feasible plan: [left_all: the refined robot configuration reaches"
                     -P ${_toorad_check_exit})
  endif()
  add_test(NAME "examples: toorad_plan exits 2 on a bad robot file"
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan>
                   "-DARGS=--robot;${PROJECT_SOURCE_DIR}/tests/data/urdf/robot-missing.json;--out;${CMAKE_CURRENT_BINARY_DIR}/x"
                   -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=robot file: cannot open" -P ${_toorad_check_exit})
endif()
add_test(NAME "examples: toorad_plan exits 2 on --dress of an arm the profile leaves to the person"
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:toorad_plan>
                 "-DARGS=--profile;${CMAKE_CURRENT_SOURCE_DIR}/data/profiles/one-arm-assist.json;--dress;right"
                 -DEXPECTED_CODE=2 "-DEXPECTED_STDERR=--dress right: the profile does not have the robot dress that arm"
                 -P ${_toorad_check_exit})

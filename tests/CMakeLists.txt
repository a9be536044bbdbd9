find_package(Catch2 2 REQUIRED)
include(Catch)

# Shared by every test executable: the Catch2 main (FP traps in debug) and the allocation guard.
# An OBJECT library, so that the replacement operator new/malloc are always linked in.
add_library(toorad_test_support OBJECT support/test_main.cpp support/alloc_guard.cpp)
target_link_libraries(toorad_test_support PUBLIC toorad::toorad Catch2::Catch2)
target_include_directories(toorad_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Catch2 without a try/catch block per CHECK/REQUIRE: an exception thrown inside an assertion's
# expression still fails its test case, reported at the case instead of the line. Assertions
# compile faster (docs/development.md, "Build time").
target_compile_definitions(toorad_test_support PUBLIC CATCH_CONFIG_FAST_COMPILE)
# The test main is Catch2's runner, not toorad's code: optimizing it at -O3 or instrumenting it for
# the sanitizers only costs build time.
set_source_files_properties(support/test_main.cpp PROPERTIES COMPILE_OPTIONS "-O1;-fno-sanitize=all")

# One executable per module: tests/<module>/test_*.cpp mirrors include/toorad/<module>/.
# Catch2 reads ',' and '[' in a test name as spec syntax (OR, tag), so catch_discover_tests would
# register a wrong ctest entry: refuse such names.
function(toorad_check_test_names sources)
  foreach(source IN LISTS sources)
    file(STRINGS ${source} lines REGEX "TEST_CASE\\(\"[^\"]*[,[][^\"]*\"")
    if(lines)
      message(FATAL_ERROR "${source}: test names must not contain ',' or '[': ${lines}")
    endif()
  endforeach()
endfunction()

# A module's test files compile as one unity translation unit (TOORAD_UNITY_TESTS, on by default):
# they instantiate the same heavy templates, and one TU does that once (about a third less CPU time
# for all tests; README, "Build presets"). So helpers in a test file's anonymous namespace must have
# names unique within its module. SEPARATE_FILES keeps a module's files apart where one TU measured
# slower (optim: its CMA-ES instantiations for many dimensions build faster on two cores in parallel).
option(TOORAD_UNITY_TESTS "Compile each test module's files as one translation unit" ON)
function(toorad_add_test_module module)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SEPARATE_FILES" "ENVIRONMENT" "")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/test_*.cpp)
  toorad_check_test_names("${sources}")
  add_executable(test_${module} ${sources})
  target_link_libraries(test_${module} PRIVATE toorad_test_support toorad_warnings)
  if(TOORAD_UNITY_TESTS AND NOT arg_SEPARATE_FILES)
    set_target_properties(test_${module} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  if(arg_ENVIRONMENT)
    catch_discover_tests(test_${module} EXTRA_ARGS --rng-seed 20261213 PROPERTIES ENVIRONMENT "${arg_ENVIRONMENT}")
  else()
    catch_discover_tests(test_${module} EXTRA_ARGS --rng-seed 20261213)
  endif()
endfunction()

toorad_add_test_module(core)
target_compile_definitions(test_core PRIVATE TOORAD_CMAKE_PROJECT_VERSION="${PROJECT_VERSION}")
toorad_add_test_module(optim SEPARATE_FILES)
toorad_add_test_module(geometry)
toorad_add_test_module(body)
toorad_add_test_module(io)
toorad_add_test_module(viz)
toorad_add_test_module(robot)
toorad_add_test_module(dexterity)
toorad_add_test_module(ik_graph)
toorad_add_test_module(dressing)
target_compile_definitions(test_dressing PRIVATE TOORAD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                TOORAD_EXAMPLES_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data")
toorad_add_test_module(neighbors)
toorad_add_test_module(cloth)
toorad_add_test_module(control)
target_compile_definitions(test_control PRIVATE TOORAD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                TOORAD_EXAMPLES_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data")
# Hidden slow cases ([.slow]: sleeve trials on a grid) run in optimized builds only.
if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$" AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME "cloth: slow sleeve grid cases" COMMAND test_cloth "[slow]")
endif()
target_compile_definitions(test_io PRIVATE TOORAD_EXAMPLES_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data")
# The URDF loader (toorad::urdf), checked against KDL's forward kinematics (liborocos-kdl-dev, a
# test-only dependency) built from the same files.
if(TARGET toorad::urdf)
  find_package(orocos_kdl CONFIG QUIET)
  if(NOT orocos_kdl_FOUND)
    message(FATAL_ERROR "toorad: the urdf tests need KDL (Debian: apt-get install liborocos-kdl-dev)")
  endif()
  toorad_add_test_module(urdf)
  target_link_libraries(test_urdf PRIVATE toorad::urdf ${orocos_kdl_LIBRARIES})
  target_compile_definitions(test_urdf PRIVATE TOORAD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               TOORAD_EXAMPLES_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data"
                                               TOORAD_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
endif()

# Work over MPI ranks (toorad::mpi): each case alone as one rank, and the whole module under
# mpirun with 3 ranks, where the collectives meet. Under the sanitizers without leak detection:
# Open MPI's components, unloaded at MPI_Finalize, leave ~3,300 allocations that LeakSanitizer
# reports and cannot name (docs/development.md); every other check stays on.
if(TARGET toorad::mpi)
  set(mpi_test_environment "")
  if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
    set(mpi_test_environment "ASAN_OPTIONS=detect_leaks=0")
  endif()
  toorad_add_test_module(mpi ENVIRONMENT "${mpi_test_environment}")
  target_link_libraries(test_mpi PRIVATE toorad::mpi)
  add_test(NAME "mpi: every case under mpirun -np 3" COMMAND ${TOORAD_MPIEXEC} -np 3 $<TARGET_FILE:test_mpi>)
  set_tests_properties("mpi: every case under mpirun -np 3" PROPERTIES ENVIRONMENT "${mpi_test_environment}")
endif()

# Every public header compiles on its own (and twice in one TU: include guards work). The check does
# not depend on the build type: CI runs it once, in the sanitize preset (clang++, whose front end
# takes about two thirds of g++'s time on these headers; g++ compiles every header too, through
# the package consumer's umbrella include in the release preset).
option(TOORAD_HEADER_CHECK "Compile every public header on its own" ON)
if(TOORAD_HEADER_CHECK)
  # The module umbrellas (toorad/<module>.hpp) only list headers that are checked here one by one,
  # and the umbrella of them all, toorad/toorad.hpp, is checked too.
  file(GLOB_RECURSE public_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
    ${PROJECT_SOURCE_DIR}/include/toorad/*/*.hpp)
  list(APPEND public_headers toorad/toorad.hpp)
  if(NOT TARGET toorad::urdf)
    list(FILTER public_headers EXCLUDE REGEX "^toorad/urdf/")
  endif()
  if(NOT TARGET toorad::mpi)
    list(FILTER public_headers EXCLUDE REGEX "^toorad/mpi/")
  endif()
  set(header_check_sources)
  foreach(header IN LISTS public_headers)
    string(MAKE_C_IDENTIFIER ${header} id)
    set(source ${CMAKE_CURRENT_BINARY_DIR}/header_check/${id}.cpp)
    file(CONFIGURE OUTPUT ${source} CONTENT "#include <${header}>\n#include <${header}>\n")
    list(APPEND header_check_sources ${source})
  endforeach()
  add_library(toorad_header_check OBJECT ${header_check_sources})
  target_link_libraries(toorad_header_check PRIVATE toorad::toorad toorad_warnings)
  if(TARGET toorad::urdf)
    target_link_libraries(toorad_header_check PRIVATE toorad::urdf)
  endif()
  if(TARGET toorad::mpi)
    target_link_libraries(toorad_header_check PRIVATE toorad::mpi)
  endif()
endif()

# Checks of the source tree and the package, which do not depend on the build type; CI runs them in
# the release preset only (TOORAD_TREE_CHECKS).
option(TOORAD_TREE_CHECKS "Check the formatting, the references, the README's CI command and the package" ON)

# The installed package works for a separate project: install into the build tree, then configure,
# build and run tests/consumer against it with find_package(toorad CONFIG REQUIRED).
if(TOORAD_TREE_CHECKS AND TOORAD_INSTALL)
  set(install_prefix ${CMAKE_CURRENT_BINARY_DIR}/package-install)
  add_test(NAME "package: clean the install prefix"
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${install_prefix} ${CMAKE_CURRENT_BINARY_DIR}/package-consumer)
  add_test(NAME "package: install tree"
    COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${install_prefix})
  add_test(NAME "package: find_package consumer builds and runs"
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
      ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/package-consumer
      --build-generator ${CMAKE_GENERATOR}
      --build-options -DCMAKE_PREFIX_PATH=${install_prefix} -DCMAKE_BUILD_TYPE=
        -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DTOORAD_EXPECTED_VERSION=${PROJECT_VERSION}
        -DTOORAD_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      --test-command toorad_consumer)
  set_tests_properties("package: clean the install prefix" PROPERTIES FIXTURES_SETUP toorad_clean)
  set_tests_properties("package: install tree" PROPERTIES FIXTURES_REQUIRED toorad_clean FIXTURES_SETUP toorad_installed)
  set_tests_properties("package: find_package consumer builds and runs" PROPERTIES
    FIXTURES_REQUIRED toorad_installed RUN_SERIAL TRUE)
endif()

if(TOORAD_TREE_CHECKS)
  # The README's test command is what CI runs (.ci/run), verbatim.
  add_test(NAME "docs: .ci/run runs the README test command verbatim"
    COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md -DCI_RUN=${PROJECT_SOURCE_DIR}/.ci/run
      -P ${CMAKE_CURRENT_SOURCE_DIR}/support/check_ci_command.cmake)

  # Every citation can be followed from a clone: no document outside the repository is named, and
  # every Markdown link and *.md name resolves. The second test feeds the check a file that breaks
  # both rules and expects it to fail.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME "docs: every reference resolves inside the repository"
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/support/check_references.py ${PROJECT_SOURCE_DIR})
  add_test(NAME "docs: the reference check rejects an outside reference"
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/support/check_references.py ${PROJECT_SOURCE_DIR}
      ${CMAKE_CURRENT_SOURCE_DIR}/support/references_fixture/bad_references.md)
  set_tests_properties("docs: the reference check rejects an outside reference" PROPERTIES
    PASS_REGULAR_EXPRESSION "3 reference\\(s\\) that a clone cannot follow")

  # Every public header includes only its own module and lower layers (docs/architecture.md); the
  # second test feeds the check a header that breaks the rule and expects it to fail.
  add_test(NAME "architecture: includes follow the layers"
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/support/check_layers.py ${PROJECT_SOURCE_DIR}/include)
  add_test(NAME "architecture: the layer check rejects an upward include"
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/support/check_layers.py
      ${CMAKE_CURRENT_SOURCE_DIR}/support/layers_fixture/include)
  set_tests_properties("architecture: the layer check rejects an upward include" PROPERTIES
    PASS_REGULAR_EXPRESSION "2 include\\(s\\) that cross a layer the wrong way")

  # Every C++ file is formatted by .clang-format (clang-format 14, Debian 12's).
  find_program(TOORAD_CLANG_FORMAT NAMES clang-format-14 clang-format REQUIRED)
  file(GLOB_RECURSE toorad_cxx_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/include/*.hpp ${PROJECT_SOURCE_DIR}/tests/*.hpp ${PROJECT_SOURCE_DIR}/tests/*.cpp
    ${PROJECT_SOURCE_DIR}/examples/*.hpp ${PROJECT_SOURCE_DIR}/examples/*.cpp ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  add_test(NAME "format: every C++ file is clang-formatted"
    COMMAND ${TOORAD_CLANG_FORMAT} --dry-run --Werror ${toorad_cxx_sources})
endif()

# libFuzzer on every file reader (TOORAD_BUILD_FUZZERS, on in the sanitize preset): the profile,
# plan, fault-file and feasibility-dataset parsers, each built with clang++ directly, whatever
# compiler builds the rest, and run for a fixed number of inputs from a fixed seed, so each test is
# bounded and repeatable. New inputs go to the build tree; the committed seed corpora
# (tests/fuzz/corpus-<reader>) are only read. docs/validation.md has the long runs.
option(TOORAD_BUILD_FUZZERS "Build and run the libFuzzer targets (needs clang++)" OFF)
if(TOORAD_BUILD_FUZZERS)
  find_program(TOORAD_CLANGXX NAMES clang++ clang++-14 REQUIRED)
  file(GLOB_RECURSE toorad_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/toorad/*.hpp)
  # reader, what its test calls it, the largest input [bytes]
  set(toorad_fuzzers
    "profile|profile parser|4096"
    "plan|plan reader|8192"
    "faults|fault-file reader|4096"
    "dataset|feasibility-dataset reader|8192")
  foreach(entry IN LISTS toorad_fuzzers)
    string(REPLACE "|" ";" fields "${entry}")
    list(GET fields 0 reader)
    list(GET fields 1 what)
    list(GET fields 2 max_len)
    set(fuzz_binary ${CMAKE_CURRENT_BINARY_DIR}/fuzz/fuzz_${reader})
    add_custom_command(OUTPUT ${fuzz_binary}
      COMMAND ${TOORAD_CLANGXX} -std=c++17 -g1 -O1 -fsanitize=fuzzer,address,undefined
        -I${PROJECT_SOURCE_DIR}/include
        "-isystem$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-isystem>"
        ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_${reader}.cpp -o ${fuzz_binary}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_${reader}.cpp ${toorad_headers}
      COMMAND_EXPAND_LISTS
      COMMENT "Building the libFuzzer target fuzz_${reader} with ${TOORAD_CLANGXX}")
    add_custom_target(toorad_fuzz_${reader} ALL DEPENDS ${fuzz_binary})
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus-${reader})
    add_test(NAME "io: ${what} survives 20000 fuzzed inputs"
      COMMAND ${fuzz_binary} -seed=1 -runs=20000 -max_len=${max_len} -timeout=10
        ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus-${reader} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus-${reader})
  endforeach()
endif()

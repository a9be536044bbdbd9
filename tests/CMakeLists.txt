find_package(Catch2 2 REQUIRED)
include(Catch)

# Shared by every test executable: the Catch2 main (FP traps in debug) and the allocation guard.
# An OBJECT library, so that the replacement operator new/malloc are always linked in.
add_library(toorad_test_support OBJECT support/test_main.cpp support/alloc_guard.cpp)
target_link_libraries(toorad_test_support PUBLIC toorad::toorad Catch2::Catch2)
target_include_directories(toorad_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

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
  cmake_parse_arguments(PARSE_ARGV 1 arg "SEPARATE_FILES" "" "")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/test_*.cpp)
  toorad_check_test_names("${sources}")
  add_executable(test_${module} ${sources})
  target_link_libraries(test_${module} PRIVATE toorad_test_support toorad_warnings)
  if(TOORAD_UNITY_TESTS AND NOT arg_SEPARATE_FILES)
    set_target_properties(test_${module} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  catch_discover_tests(test_${module} EXTRA_ARGS --rng-seed 20261213)
endfunction()

toorad_add_test_module(core)
target_compile_definitions(test_core PRIVATE TOORAD_CMAKE_PROJECT_VERSION="${PROJECT_VERSION}")
toorad_add_test_module(optim SEPARATE_FILES)
toorad_add_test_module(geometry)
toorad_add_test_module(body)
toorad_add_test_module(io)
toorad_add_test_module(robot)
toorad_add_test_module(dexterity)
toorad_add_test_module(ik_graph)
toorad_add_test_module(dressing)
toorad_add_test_module(neighbors)
toorad_add_test_module(cloth)
toorad_add_test_module(control)
target_compile_definitions(test_control PRIVATE TOORAD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Hidden slow cases ([.slow]: sleeve trials on a grid) run in optimized builds only.
if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$" AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME "cloth: slow sleeve grid cases" COMMAND test_cloth "[slow]")
endif()
target_compile_definitions(test_io PRIVATE TOORAD_EXAMPLES_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data")

# Every public header compiles on its own (and twice in one TU: include guards work). The check does
# not depend on the build type, so the debug and sanitizer presets, which CI builds after release,
# turn it off (TOORAD_HEADER_CHECK) to save their build time.
option(TOORAD_HEADER_CHECK "Compile every public header on its own" ON)
if(TOORAD_HEADER_CHECK)
  file(GLOB_RECURSE public_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
    ${PROJECT_SOURCE_DIR}/include/toorad/*.hpp)
  set(header_check_sources)
  foreach(header IN LISTS public_headers)
    string(MAKE_C_IDENTIFIER ${header} id)
    set(source ${CMAKE_CURRENT_BINARY_DIR}/header_check/${id}.cpp)
    file(CONFIGURE OUTPUT ${source} CONTENT "#include <${header}>\n#include <${header}>\n")
    list(APPEND header_check_sources ${source})
  endforeach()
  add_library(toorad_header_check OBJECT ${header_check_sources})
  target_link_libraries(toorad_header_check PRIVATE toorad::toorad toorad_warnings)
endif()

# The installed package works for a separate project: install into the build tree, then configure,
# build and run tests/consumer against it with find_package(toorad CONFIG REQUIRED).
if(TOORAD_INSTALL)
  set(install_prefix ${CMAKE_CURRENT_BINARY_DIR}/package-install)
  add_test(NAME "package: clean the install prefix"
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${install_prefix} ${CMAKE_CURRENT_BINARY_DIR}/package-consumer)
  add_test(NAME "package: install tree"
    COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${install_prefix})
  add_test(NAME "package: find_package consumer builds and runs"
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
      ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/package-consumer
      --build-generator ${CMAKE_GENERATOR}
      --build-options -DCMAKE_PREFIX_PATH=${install_prefix} -DCMAKE_BUILD_TYPE=Release
        -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DTOORAD_EXPECTED_VERSION=${PROJECT_VERSION}
        -DTOORAD_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      --test-command toorad_consumer)
  set_tests_properties("package: clean the install prefix" PROPERTIES FIXTURES_SETUP toorad_clean)
  set_tests_properties("package: install tree" PROPERTIES FIXTURES_REQUIRED toorad_clean FIXTURES_SETUP toorad_installed)
  set_tests_properties("package: find_package consumer builds and runs" PROPERTIES
    FIXTURES_REQUIRED toorad_installed RUN_SERIAL TRUE)
endif()

# The README's test command is what CI runs (.ci/run), verbatim.
add_test(NAME "docs: .ci/run runs the README test command verbatim"
  COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md -DCI_RUN=${PROJECT_SOURCE_DIR}/.ci/run
    -P ${CMAKE_CURRENT_SOURCE_DIR}/support/check_ci_command.cmake)

# libFuzzer on the profile parser, when clang++ is available (libFuzzer is clang's): built with
# clang directly, whatever compiler builds the rest, and run for a fixed number of inputs from a
# fixed seed, so the test is bounded and repeatable. New inputs go to the build tree; the committed
# seed corpus (tests/fuzz/corpus) is only read.
find_program(TOORAD_CLANGXX NAMES clang++ clang++-14)
option(TOORAD_BUILD_FUZZERS "Build and run the libFuzzer targets (needs clang++)" ON)
if(TOORAD_BUILD_FUZZERS AND TOORAD_CLANGXX)
  set(fuzz_binary ${CMAKE_CURRENT_BINARY_DIR}/fuzz/fuzz_profile)
  file(GLOB_RECURSE toorad_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/toorad/*.hpp)
  add_custom_command(OUTPUT ${fuzz_binary}
    COMMAND ${TOORAD_CLANGXX} -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined
      -I${PROJECT_SOURCE_DIR}/include
      "-isystem$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-isystem>"
      ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_profile.cpp -o ${fuzz_binary}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_profile.cpp ${toorad_headers}
    COMMAND_EXPAND_LISTS
    COMMENT "Building the libFuzzer target fuzz_profile with ${TOORAD_CLANGXX}")
  add_custom_target(toorad_fuzz_profile ALL DEPENDS ${fuzz_binary})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus)
  add_test(NAME "io: profile parser survives 20000 fuzzed inputs"
    COMMAND ${fuzz_binary} -seed=1 -runs=20000 -max_len=4096 -timeout=10
      ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
else()
  message(STATUS "toorad: clang++ not found (or TOORAD_BUILD_FUZZERS=OFF): the profile fuzzer is not built")
endif()

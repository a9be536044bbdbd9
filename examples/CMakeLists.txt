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

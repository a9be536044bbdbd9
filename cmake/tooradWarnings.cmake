# Warning flags for toorad's own targets (tests, examples, benchmarks); never on the interface.
option(TOORAD_WARNINGS_AS_ERRORS "Treat warnings in toorad's own targets as errors" OFF)
add_library(toorad_warnings INTERFACE)
target_compile_options(toorad_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wnull-dereference -Wdouble-promotion
    $<$<BOOL:${TOORAD_WARNINGS_AS_ERRORS}>:-Werror>>)

// Catch2 v2 main shared by every test executable. In debug builds on glibc it traps invalid
// operations, division by zero and overflow, so a NaN or inf born in library code fails the test
// where it is born.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#if !defined(NDEBUG) && defined(__GLIBC__)
#include <cfenv>
#endif

int main(int argc, char* argv[]) {
#if !defined(NDEBUG) && defined(__GLIBC__)
  feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
#endif
  return Catch::Session().run(argc, argv);
}

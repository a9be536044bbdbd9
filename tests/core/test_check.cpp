#include <catch2/catch.hpp>

#include <string>

#include <toorad/core/check.hpp>

namespace {
void require_positive(double value) { TOORAD_CHECK(value > 0, "Thing.length_m = ", value, ": must be > 0"); }
}  // namespace

TEST_CASE("core: TOORAD_CHECK throws InvalidArgument naming the field and value", "[core]") {
  REQUIRE_NOTHROW(require_positive(1.0));
  REQUIRE_THROWS_AS(require_positive(-0.5), toorad::InvalidArgument);
  REQUIRE_THROWS_WITH(require_positive(-0.5), "Thing.length_m = -0.5: must be > 0");
  // InvalidArgument is a std::invalid_argument, so generic handlers catch it.
  REQUIRE_THROWS_AS(require_positive(0.0), std::invalid_argument);
}

TEST_CASE("core: error messages print floating-point values exactly and briefly", "[core]") {
  REQUIRE_THROWS_WITH(require_positive(-0.1), "Thing.length_m = -0.1: must be > 0");
  REQUIRE_THROWS_WITH(require_positive(-1e-300), "Thing.length_m = -1e-300: must be > 0");
  // The shortest form that round-trips: a value just below 0.1 is not shown as 0.1.
  REQUIRE_THROWS_WITH(require_positive(-0.09999999999999999), "Thing.length_m = -0.09999999999999999: must be > 0");
}

TEST_CASE("core: TOORAD_ASSERT accepts true conditions", "[core]") {
  int evaluated = 0;
  TOORAD_ASSERT((++evaluated, true));
#ifdef NDEBUG
  REQUIRE(evaluated == 0);  // not evaluated in release builds
#else
  REQUIRE(evaluated == 1);
#endif
}

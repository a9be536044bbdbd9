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

TEST_CASE("core: error messages never carry raw control characters or broken UTF-8", "[core]") {
  auto message = [](const std::string& value) {
    try {
      TOORAD_CHECK(false, "Profile.name = '", value, "': bad");
    } catch (const toorad::InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  // A terminal escape, a newline, NUL and DEL are spelt out; so is every byte of broken UTF-8
  // (a lone continuation byte, an overlong form, a UTF-16 surrogate, a sequence cut short).
  CHECK(message("\x1b[31mred") == "Profile.name = '\\x1b[31mred': bad");
  CHECK(message(std::string("a\nb\0c\x7f", 6)) == "Profile.name = 'a\\x0ab\\x00c\\x7f': bad");
  CHECK(message("\x80") == "Profile.name = '\\x80': bad");
  CHECK(message("\xc0\xaf") == "Profile.name = '\\xc0\\xaf': bad");
  CHECK(message("\xed\xa0\x80") == "Profile.name = '\\xed\\xa0\\x80': bad");
  CHECK(message("\xe2\x82") == "Profile.name = '\\xe2\\x82': bad");
  // Well-formed UTF-8 stays as it is, and escaping twice changes nothing.
  CHECK(message("Zoë \xf0\x9d\x84\x9e") == "Profile.name = 'Zoë \xf0\x9d\x84\x9e': bad");
  CHECK(toorad::InvalidArgument(message("\x1b")).what() == message("\x1b"));
}

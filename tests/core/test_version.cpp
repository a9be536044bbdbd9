#include <catch2/catch.hpp>

#include <string>

#include <toorad/core/version.hpp>

TEST_CASE("core: header version equals the CMake project version", "[core]") {
  REQUIRE(std::string(toorad::kVersion) == TOORAD_CMAKE_PROJECT_VERSION);
  REQUIRE(std::string(toorad::kVersion) == std::to_string(TOORAD_VERSION_MAJOR) + "." +
                                               std::to_string(TOORAD_VERSION_MINOR) + "." +
                                               std::to_string(TOORAD_VERSION_PATCH));
}

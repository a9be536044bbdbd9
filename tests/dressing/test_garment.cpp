#include <catch2/catch.hpp>

#include <toorad/dressing/arm_feasibility.hpp>
#include <toorad/dressing/garment.hpp>
#include <toorad/dressing/trajectory_policy.hpp>

#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::invalid_argument_message;

TEST_CASE("dressing: garment_checks carries the tool height and stretch limits", "[dressing]") {
  Garment g;
  g.tool_height = 0.06;
  g.stretch.allowable = 0.42;
  ArmFeasibilityOptions<double> base;
  base.tool_clearance = 0.02;
  const ArmFeasibilityOptions<double> checks = garment_checks(g, base);
  CHECK(checks.policy.height == 0.06);
  CHECK(checks.stretch.allowable == 0.42);
  CHECK(checks.tool_clearance == 0.02);  // the rest is the caller's
  CHECK(garment_checks(Garment{}).policy.height == TrajectoryPolicy<double>{}.height);
  Garment bad;
  bad.tool_height = 0;
  CHECK_THAT(invalid_argument_message([&] { validate_garment(bad); }), Catch::Contains("Garment.tool_height = 0"));
  bad = Garment{};
  bad.sleeve.around = 7;
  CHECK_THAT(invalid_argument_message([&] { validate_garment(bad); }), Catch::Contains("SleeveOptions.around = 7"));
}

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <toorad/body/measurements.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/dressing/sleeve_sweep.hpp>

#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::invalid_argument_message;

TEST_CASE("dressing: a sweep range symmetric about zero has exactly opposite values", "[dressing]") {
  const std::vector<double> y = symmetric_range(-0.2, 0.2, 0.025);
  REQUIRE(y.size() == 17);
  for (std::size_t i = 0; i < y.size(); ++i) CHECK(y[i] == -y[y.size() - 1 - i]);
  CHECK(y.front() == -0.2);
  CHECK(y.back() == 0.2);
  CHECK(y[8] == 0.0);
  // A step that does not end on max stops below it.
  const std::vector<double> z = symmetric_range(0, 0.3, 0.07);
  REQUIRE(z.size() == 5);
  CHECK(z.back() == Approx(0.28));
  CHECK(symmetric_range(0.1, 0.1, 1).size() == 1);
  CHECK(invalid_argument_message([] { symmetric_range(0, 1, 0); }).find("step > 0") != std::string::npos);
  CHECK(invalid_argument_message([] { symmetric_range(0, 1, 1e-4); }).find("at most 1001 values") != std::string::npos);
}

TEST_CASE("dressing: the sweep's forearm is the 50th-percentile one raised by the angle", "[dressing]") {
  const ArmMeasurements<double> m;
  const SleeveArm<double> level = raised_forearm(0);
  const SleeveArm<double> raised = raised_forearm(30 * kPi / 180);
  REQUIRE(level.capsules.size() == 2);
  CHECK((level.capsules[1].p1 - level.capsules[0].p0).norm() == Approx(m.forearm_length_m + m.hand_length_m));
  CHECK(level.capsules[1].p1.z() == 0);
  CHECK(std::atan2(raised.capsules[1].p1.z(), raised.capsules[1].p1.x()) == Approx(30 * kPi / 180));
  CHECK(invalid_argument_message([] { run_sleeve_sweep({95}, {0}, {0}); }).find("must be in (-90, 90)") !=
        std::string::npos);
}

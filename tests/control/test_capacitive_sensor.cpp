#include <catch2/catch.hpp>

#include <toorad/control/capacitive_sensor.hpp>

#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::invalid_argument_message;

TEST_CASE("control: the capacitive model is the authors' formula", "[control]") {
  const CapacitiveModel m;
  // At the baseline (no arm near): d = 1.101 / 6.187.
  CHECK(capacitive_distance(m, 0) == Approx(1.101 / 6.187));
  // The clamp caps the distance at 1.101 / (6.187 - 3.5).
  CHECK(capacitive_distance(m, 100) == Approx(1.101 / 2.687));
  // A reading below the baseline means closer.
  CHECK(capacitive_distance(m, -10) == Approx(1.101 / 16.187));
  for (double d : {0.01, 0.03, 0.05, 0.08, 0.1, 0.3})
    CHECK(capacitive_distance(m, capacitive_raw(m, d)) == Approx(d).epsilon(1e-12));
  // Nearer arm, lower raw reading.
  CHECK(capacitive_raw(m, 0.02) < capacitive_raw(m, 0.05));
}

TEST_CASE("control: a bad capacitive model names its field", "[control]") {
  CapacitiveModel m;
  m.offset = 3.0;  // offset + clamp = -0.5: infinite distances
  CHECK(invalid_argument_message([&] { validate_capacitive_model(m); }).find("CapacitiveModel.offset + clamp = -0.5") !=
        std::string::npos);
  m = CapacitiveModel{};
  m.range_m = 0;
  CHECK(invalid_argument_message([&] { validate_capacitive_model(m); }).find("CapacitiveModel.range_m = 0") !=
        std::string::npos);
  m = CapacitiveModel{};
  m.noise_counts = -1;
  CHECK(invalid_argument_message([&] { validate_capacitive_model(m); }).find("noise_counts = -1") != std::string::npos);
}

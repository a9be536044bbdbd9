#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <toorad/core/random.hpp>
#include <toorad/core/types.hpp>
#include <toorad/geometry/axis_frame.hpp>

using namespace toorad;

TEST_CASE("rotation_z_to: a proper rotation that turns z onto the axis for every direction", "[geometry]") {
  Rng rng(7);
  std::normal_distribution<double> normal(0, 1);
  for (int i = 0; i < 2000; ++i) {
    Vec<double, 3> axis(normal(rng), normal(rng), normal(rng));
    if (i % 4 == 0) axis.z() = 0;   // on the z = 0 boundary between the two branches
    axis *= std::exp(normal(rng));  // any length
    const Mat<double, 3, 3> R = rotation_z_to(axis);
    CHECK((R.transpose() * R - Mat<double, 3, 3>::Identity()).norm() < 1e-14);
    CHECK(R.determinant() == Approx(1).margin(1e-14));
    CHECK((R.col(2) - axis.normalized()).norm() < 1e-14);
  }
}

TEST_CASE("rotation_z_to: z itself gives the identity and -z a half-turn about x", "[geometry]") {
  CHECK(rotation_z_to(Vec<double, 3>(0, 0, 2)) == Mat<double, 3, 3>::Identity());
  const Mat<double, 3, 3> R = rotation_z_to(Vec<double, 3>(0, 0, -0.5));
  CHECK(R == Vec<double, 3>(1, -1, -1).asDiagonal().toDenseMatrix());
  // Nearly antiparallel: no cancellation in 1 + z.
  const Vec<double, 3> axis(1e-9, -2e-9, -1);
  CHECK((rotation_z_to(axis).col(2) - axis.normalized()).norm() < 1e-15);
}

TEST_CASE("rotation_z_to: a zero or non-finite axis gives the identity", "[geometry]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(rotation_z_to(Vec<double, 3>::Zero().eval()) == Mat<double, 3, 3>::Identity());
  CHECK(rotation_z_to(Vec<double, 3>(nan, 0, 1)) == Mat<double, 3, 3>::Identity());
  CHECK(rotation_z_to(Vec<double, 3>(std::numeric_limits<double>::infinity(), 0, 0)) == Mat<double, 3, 3>::Identity());
}

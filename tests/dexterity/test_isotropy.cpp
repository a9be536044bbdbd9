#include <catch2/catch.hpp>

#include <cmath>

#include <toorad/core/random.hpp>
#include <toorad/core/types.hpp>
#include <toorad/dexterity/isotropy.hpp>
#include <toorad/robot/pr2_model.hpp>

#include "support/alloc_guard.hpp"

using namespace toorad;

namespace {
Mat<double, 6, 7> random_jacobian(Rng& rng) {
  Mat<double, 6, 7> J;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 7; ++c) J(r, c) = rng.normal();
  return J;
}
const std::array<bool, 7> kPr2Continuous = {false, false, false, false, true, false, true};
}  // namespace

TEST_CASE("dexterity: isotropy is 1 for an isotropic Jacobian and 0 for a singular one", "[dexterity]") {
  Mat<double, 6, 7> J = Mat<double, 6, 7>::Zero();
  J.leftCols<6>() = 2.5 * Mat<double, 6, 6>::Identity();
  CHECK(kinematic_isotropy(J) == Approx(1).epsilon(1e-14));
  // Any orthonormal rows, scaled: J Jᵀ ∝ I.
  Rng rng(1);
  const Mat<double, 7, 7> Q = Eigen::HouseholderQR<Mat<double, 7, 7>>(Mat<double, 7, 7>::Random()).householderQ();
  CHECK(kinematic_isotropy(Mat<double, 6, 7>(0.3 * Q.topRows<6>())) == Approx(1).epsilon(1e-12));
  // Singular: a zero row, a repeated row, a rank-5 product.
  Mat<double, 6, 7> S = random_jacobian(rng);
  S.row(4).setZero();
  CHECK(kinematic_isotropy(S) == 0);
  S = random_jacobian(rng);
  S.row(5) = S.row(1);
  CHECK(kinematic_isotropy(S) == 0);
  const Mat<double, 6, 7> rank5 = random_jacobian(rng).leftCols<5>() * Mat<double, 5, 7>::Random();
  CHECK(kinematic_isotropy(rank5) == 0);
  CHECK(kinematic_isotropy(Mat<double, 6, 7>::Zero().eval()) == 0);
  S = random_jacobian(rng);
  S(0, 0) = std::nan("");
  CHECK(kinematic_isotropy(S) == 0);
  // Known value: diag(1, 2, 3) J for a 3×3 case: eigenvalues of JJᵀ are 1, 4, 9.
  const Mat<double, 3, 3> D = Vec<double, 3>(1, 2, 3).asDiagonal();
  CHECK(kinematic_isotropy(D) == Approx(std::cbrt(36.0) / (14.0 / 3)).epsilon(1e-14));
}

TEST_CASE("dexterity: isotropy lies between 0 and 1 and is invariant to rotating the base frame", "[dexterity]") {
  Rng rng(2);
  for (int trial = 0; trial < 500; ++trial) {
    const Mat<double, 6, 7> J = random_jacobian(rng);
    const double iso = kinematic_isotropy(J);
    CHECK(iso > 0);
    CHECK(iso <= 1);
    const Mat<double, 3, 3> R =
        Eigen::AngleAxisd{rng.uniform(-3, 3), Vec<double, 3>{rng.normal(), rng.normal(), rng.normal()}.normalized()}
            .toRotationMatrix();
    Mat<double, 6, 6> B = Mat<double, 6, 6>::Zero();
    B.topLeftCorner<3, 3>() = R;
    B.bottomRightCorner<3, 3>() = R;
    const Mat<double, 6, 7> JR = B * J;
    CHECK(kinematic_isotropy(JR) == Approx(iso).epsilon(1e-10));
    Vec<double, 7> q, lo, hi;
    for (int i = 0; i < 7; ++i) {
      lo[i] = rng.uniform(-3, 0);
      hi[i] = lo[i] + rng.uniform(0.5, 4);
      q[i] = rng.uniform(lo[i], hi[i]);
    }
    const double w = jlwki(J, q, lo, hi, kPr2Continuous);
    CHECK(w >= 0);
    CHECK(w <= 1);
    CHECK(jlwki(JR, q, lo, hi, kPr2Continuous) == Approx(w).epsilon(1e-10));
  }
}

TEST_CASE("dexterity: JLWKI joint weights at and around the limits", "[dexterity]") {
  const double lo = -1, hi = 3;  // half range 2
  CHECK(jlwki_joint_weight(lo, lo, hi, false) == 0.5);
  CHECK(jlwki_joint_weight(hi, lo, hi, false) == 0.5);
  CHECK(jlwki_joint_weight(lo + 0.05 * 2, lo, hi, false) == Approx(0.75).epsilon(1e-14));  // δ = 0.05
  CHECK(jlwki_joint_weight(hi - 0.1 * 2, lo, hi, false) == Approx(0.875).epsilon(1e-14));  // δ = 0.1
  CHECK(jlwki_joint_weight(lo + 0.025 * 2, lo, hi, false) == Approx(1 - std::pow(0.5, 1.5)).epsilon(1e-14));
  CHECK(jlwki_joint_weight(1.0, lo, hi, false) == Approx(1 - std::pow(0.5, 21)).epsilon(1e-14));  // centre
  CHECK(jlwki_joint_weight(lo - 0.02 * 2, lo, hi, false) < 0.5);                                  // outside: below 0.5
  CHECK(jlwki_joint_weight(lo - 0.02 * 2, lo, hi, false) > 0);
  CHECK(jlwki_joint_weight(lo - 0.05 * 2, lo, hi, false) == Approx(0).margin(1e-15));  // δ = −λ: 0
  CHECK(jlwki_joint_weight(hi + 10, lo, hi, false) == 0);                              // clamped
  CHECK(jlwki_joint_weight(hi + 10, lo, hi, true) == 1);                               // continuous
  CHECK(jlwki_joint_weight(lo, lo, hi, false, 0.25, 0.1) == 0.75);                     // 1 − φ at a limit
}

TEST_CASE("dexterity: JLWKI equals isotropy with every joint centred and drops near limits", "[dexterity]") {
  Rng rng(3);
  const Pr2Model<double> model;
  const Vec<double, 7> lo = model.lower().tail<7>(), hi = model.upper().tail<7>();
  const Vec<double, 7> centre = (lo + hi) / 2;
  for (int trial = 0; trial < 100; ++trial) {
    const Mat<double, 6, 7> J = random_jacobian(rng);
    // Equal weights scale J·T·Jᵀ uniformly, which isotropy ignores (no continuous joint here: those
    // weigh exactly 1, the centred others 1 − 2⁻²¹).
    const std::array<bool, 7> none{};
    CHECK(jlwki(J, centre, lo, hi, none) == Approx(kinematic_isotropy(J)).epsilon(1e-12));
    Vec<double, 7> q = centre;
    q[3] = hi[3];  // elbow at its limit: its column counts half
    Mat<double, 6, 7> scaled = J;
    scaled.col(3) *= std::sqrt(0.5 / (1 - std::pow(0.5, 21)));
    CHECK(jlwki(J, q, lo, hi, none) == Approx(kinematic_isotropy(scaled)).epsilon(1e-12));
  }
  // A joint far outside its limits removes its column: with 6 joints left the 6×7 J can still be full rank,
  // but with two removed it cannot.
  const Mat<double, 6, 7> J = random_jacobian(rng);
  Vec<double, 7> q = centre;
  q[0] = hi[0] + 5;
  q[1] = hi[1] + 5;
  CHECK(jlwki(J, q, lo, hi, kPr2Continuous) == 0);
  // On the PR2: arm columns of its Jacobian at random in-limit configurations.
  for (int trial = 0; trial < 100; ++trial) {
    Vec<double, 8> q8;
    for (int i = 0; i < 8; ++i) q8[i] = rng.uniform(model.lower()[i], model.upper()[i]);
    const Mat<double, 6, 7> Ja = pr2_jacobian(model, q8).rightCols<7>();
    const double v = jlwki(Ja, Vec<double, 7>(q8.tail<7>()), lo, hi, kPr2Continuous);
    CHECK(v > 0);  // the in-limit PR2 arm is never exactly singular at random configurations
    CHECK(v <= 1);
  }
}

TEST_CASE("dexterity: bad JLWKI parameters are rejected with their value", "[dexterity]") {
  const Mat<double, 6, 7> J = Mat<double, 6, 7>::Identity();
  const Vec<double, 7> q = Vec<double, 7>::Zero(), lo = -Vec<double, 7>::Ones(), hi = Vec<double, 7>::Ones();
  CHECK_THROWS_WITH(jlwki(J, q, lo, hi, kPr2Continuous, 1.0), Catch::Contains("phi = 1"));
  CHECK_THROWS_WITH(jlwki(J, q, lo, hi, kPr2Continuous, 0.5, -1.0), Catch::Contains("lambda = -1"));
  Vec<double, 7> bad_hi = hi;
  bad_hi[2] = -2;
  CHECK_THROWS_WITH(jlwki(J, q, lo, bad_hi, kPr2Continuous), Catch::Contains("joint 2 limits [-1, -2]"));
  bad_hi = hi;
  bad_hi[4] = std::nan("");  // continuous joint: its limits are not used
  CHECK_NOTHROW(jlwki(J, q, lo, bad_hi, kPr2Continuous));
  Vec<double, 7> nan_q = q;
  nan_q[1] = std::nan("");
  CHECK(jlwki(J, nan_q, lo, hi, kPr2Continuous) == 0);
}

TEST_CASE("dexterity: isotropy and JLWKI allocate nothing", "[dexterity][alloc]") {
  Rng rng(4);
  const Mat<double, 6, 7> J = random_jacobian(rng);
  const Vec<double, 7> q = Vec<double, 7>::Zero(), lo = -Vec<double, 7>::Ones(), hi = Vec<double, 7>::Ones();
  double sink = 0;
  long count = 0;
  {
    test::AllocScope scope;
    for (int i = 0; i < 100; ++i) sink += kinematic_isotropy(J) + jlwki(J, q, lo, hi, kPr2Continuous);
    count = scope.count();
  }
  REQUIRE(count == 0);
  REQUIRE(sink > 0);
}

TEST_CASE("dexterity: isotropy of a run-time-sized Jacobian equals the fixed-size one", "[dexterity]") {
  Rng rng(6);
  for (int trial = 0; trial < 50; ++trial) {
    const Mat<double, 6, 7> J = random_jacobian(rng);
    const Eigen::MatrixXd Jd = J;
    CHECK(kinematic_isotropy(Jd) == Approx(kinematic_isotropy(J)).epsilon(1e-12));
  }
  Eigen::MatrixXd singular = Eigen::MatrixXd::Zero(3, 4);
  singular(0, 0) = 1;
  CHECK(kinematic_isotropy(singular) == 0);
}

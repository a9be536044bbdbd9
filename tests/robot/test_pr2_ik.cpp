#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/core/types.hpp>
#include <toorad/robot/pr2_ik.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/serial_chain.hpp>

#include "robot/robot_test_support.hpp"
#include "support/alloc_guard.hpp"

using namespace toorad;
using toorad::test::random_pr2_config;
using toorad::test::rotation_distance;
using Solutions = Pr2IkSolutions<double>;

namespace {

// Largest joint difference, continuous joints compared modulo 2π.
double arm_distance(const Vec<double, 7>& a, const Vec<double, 7>& b) {
  double d = 0;
  for (int i = 0; i < 7; ++i) {
    const double diff = (i == 4 || i == 6) ? std::remainder(a[i] - b[i], 2 * toorad::kPi) : a[i] - b[i];
    d = std::max(d, std::abs(diff));
  }
  return d;
}

bool contains(const Solutions& s, const Vec<double, 7>& arm, double tol = 1e-7) {
  for (int i = 0; i < s.size(); ++i)
    if (arm_distance(s[i], arm) < tol) return true;
  return false;
}

// Every solution reaches the target to 1e-9 and respects the model's limits.
void check_solutions(const Pr2Model<double>& model, const Solutions& s, const Iso3<double>& X, double torso) {
  for (int i = 0; i < s.size(); ++i) {
    const Vec<double, 8> q = pr2_full_config(torso, s[i]);
    const Iso3<double> Y = pr2_tool_pose(model, q);
    INFO("solution " << i);
    CHECK((Y.translation() - X.translation()).norm() <= 1e-9);
    CHECK(rotation_distance(Y.linear(), X.linear()) <= 1e-9);
    CHECK(model.within_limits(q));
    CHECK(std::abs(s[i][4]) <= toorad::kPi);
    CHECK(std::abs(s[i][6]) <= toorad::kPi);
  }
}

}  // namespace

TEST_CASE("robot: IK at the true upper-arm roll finds the true configuration", "[robot][ik]") {
  for (Pr2LimitSet set : {Pr2LimitSet::Hard, Pr2LimitSet::Soft}) {
    const Pr2Model<double> model(set);
    auto out = std::make_unique<Solutions>();
    Rng rng(set == Pr2LimitSet::Hard ? 11 : 12);
    int two_or_more = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      const Vec<double, 8> q = random_pr2_config(model, rng);
      const Iso3<double> X = pr2_tool_pose(model, q);
      const int n = pr2_arm_ik_at(model, X, q[0], q[3], *out);
      INFO("trial " << trial);
      REQUIRE(out->status == Pr2IkStatus::Ok);
      REQUIRE(n == out->size());
      CHECK(n <= 8);
      CHECK(contains(*out, q.tail<7>()));
      CHECK(out->rejected == 0);
      check_solutions(model, *out, X, q[0]);
      two_or_more += n >= 2;
    }
    // As IKFast's PR2 solver: with the hard limits about 97 % of poses have 1 solution per free value.
    if (set == Pr2LimitSet::Hard) CHECK(two_or_more < 3000 * 0.06);
  }
}

TEST_CASE("robot: IK at the true shoulder pan (free-pan variant) finds the true configuration", "[robot][ik]") {
  const Pr2Model<double> model;
  auto out = std::make_unique<Solutions>();
  Rng rng(13);
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec<double, 8> q = random_pr2_config(model, rng);
    const Iso3<double> X = pr2_tool_pose(model, q);
    pr2_arm_ik_at(model, X, q[0], q[1], *out, Pr2FreeJoint::ShoulderPan);
    INFO("trial " << trial);
    CHECK(contains(*out, q.tail<7>()));
    check_solutions(model, *out, X, q[0]);
  }
}

TEST_CASE("robot: the 0.1 rad sweep finds the true configuration when it passes through its roll", "[robot][ik]") {
  const Pr2Model<double> model;
  auto out = std::make_unique<Solutions>();
  Rng rng(17);
  const double step = 0.1;
  double solutions = 0;
  const int poses = 400;
  for (int trial = 0; trial < poses; ++trial) {
    Vec<double, 8> q = random_pr2_config(model, rng);
    q[3] = model.lower()[3] + step * static_cast<double>(rng.uniform_int(47));  // a roll on the sweep's grid
    const Iso3<double> X = pr2_tool_pose(model, q);
    const int n = pr2_arm_ik(model, X, q[0], step, *out);
    INFO("trial " << trial);
    CHECK(out->status == Pr2IkStatus::Ok);
    CHECK(contains(*out, q.tail<7>()));
    check_solutions(model, *out, X, q[0]);
    solutions += n;
  }
  // As IKFast's PR2 solver: about 30 in-limit solutions per pose over the sweep.
  CHECK(solutions / poses > 20);
  CHECK(solutions / poses < 40);
  // Sweeping the pan instead also finds it when the grid passes through the true pan.
  for (int trial = 0; trial < 100; ++trial) {
    Vec<double, 8> q = random_pr2_config(model, rng);
    q[1] = model.lower()[1] + step * static_cast<double>(rng.uniform_int(30));
    const Iso3<double> X = pr2_tool_pose(model, q);
    pr2_arm_ik(model, X, q[0], step, *out, Pr2FreeJoint::ShoulderPan);
    CHECK(contains(*out, q.tail<7>()));
    check_solutions(model, *out, X, q[0]);
  }
}

TEST_CASE("robot: the IK visitor sees every solution once with its verified link frames", "[robot][ik]") {
  const Pr2Model<double> model;
  auto out = std::make_unique<Solutions>();
  auto plain = std::make_unique<Solutions>();
  Rng rng(19);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec<double, 8> q = random_pr2_config(model, rng);
    const Iso3<double> X = pr2_tool_pose(model, q);
    const Pr2FreeJoint free = trial % 2 == 0 ? Pr2FreeJoint::UpperArmRoll : Pr2FreeJoint::ShoulderPan;
    int visits = 0;
    bool in_order = true;
    double worst = 0;
    const int n = pr2_arm_ik(
        model, X, q[0], 0.1, *out,
        [&](int i, const SerialChainData<double, 8>& frames) {
          in_order = in_order && i == visits++;
          // The frames are those of solution i (stored before the call).
          SerialChainData<double, 8> fk;
          pr2_forward_kinematics(model, fk, pr2_full_config(q[0], (*out)[i]));
          for (std::size_t l = 0; l < 8; ++l) {
            worst = std::max(worst, (frames.R_BL[l] - fk.R_BL[l]).cwiseAbs().maxCoeff());
            worst = std::max(worst, (frames.p_BL[l] - fk.p_BL[l]).cwiseAbs().maxCoeff());
          }
        },
        free);
    INFO("trial " << trial);
    CHECK(visits == n);
    CHECK(in_order);
    CHECK(worst < 1e-12);
    // Same solutions as without a visitor.
    REQUIRE(pr2_arm_ik(model, X, q[0], 0.1, *plain, free) == n);
    for (int i = 0; i < n; ++i) CHECK((*plain)[i] == (*out)[i]);
  }
}

TEST_CASE("robot: IK at singular poses", "[robot][ik]") {
  const Pr2Model<double> model;
  auto out = std::make_unique<Solutions>();
  SECTION("wrist straight: only forearm roll + wrist roll is determined") {
    Vec<double, 8> q;
    q << 0.1, -0.5, 0.3, -1.2, -1.0, 0.7, 0.0, -0.4;
    const Iso3<double> X = pr2_tool_pose(model, q);
    pr2_arm_ik_at(model, X, q[0], q[3], *out);
    REQUIRE(out->size() >= 1);
    check_solutions(model, *out, X, q[0]);
    bool found = false;
    for (int i = 0; i < out->size(); ++i) {
      const auto& s = (*out)[i];
      found |= std::abs(s[5]) < 1e-9 && std::abs(std::remainder(s[4] + s[6] - (q[5] + q[7]), 2 * toorad::kPi)) < 1e-9 &&
               (s.head<4>() - q.segment<4>(1)).cwiseAbs().maxCoeff() < 1e-9;
    }
    CHECK(found);
  }
  SECTION("elbow stretched") {
    Vec<double, 8> q;
    q << 0.2, -0.4, 0.5, -0.7, 0.0, 1.1, -0.6, 0.3;
    const Iso3<double> X = pr2_tool_pose(model, q);
    pr2_arm_ik_at(model, X, q[0], q[3], *out);
    check_solutions(model, *out, X, q[0]);
    CHECK(contains(*out, q.tail<7>(), 1e-6));
    // In the free-pan form the roll is free when the elbow is straight: some solution still reaches the pose.
    pr2_arm_ik_at(model, X, q[0], q[1], *out, Pr2FreeJoint::ShoulderPan);
    CHECK(out->size() >= 1);
    check_solutions(model, *out, X, q[0]);
  }
  SECTION("wrist centre on the pan axis: the pan is free (limits widened so that the pose is reachable)") {
    Vec<double, 8> lo, hi;
    lo << 0, -toorad::kPi, -toorad::kPi, -toorad::kPi, -toorad::kPi, -toorad::kPi, -toorad::kPi, -toorad::kPi;
    hi << 0.33, toorad::kPi, toorad::kPi, toorad::kPi, toorad::kPi, toorad::kPi, toorad::kPi, toorad::kPi;
    const Pr2Model<double> wide(lo, hi);
    // q3 = 0 keeps the wrist in the x–z plane of the lift frame; choose q2 so that it lands on the pan axis.
    const double L1 = 0.4, L2 = 0.321, a = 0.1, q4 = -2.0;
    const double ux = L1 + L2 * std::cos(q4), uz = -L2 * std::sin(q4);
    const double phi = std::atan2(uz, ux), q2 = phi - std::acos(-a / std::hypot(ux, uz));
    Vec<double, 8> q;
    q << 0.1, 0.3, q2, 0.0, q4, 0.2, -0.8, 0.1;
    const Iso3<double> X = pr2_tool_pose(wide, q);
    const Vec<double, 3> w = X.translation() - 0.18 * X.linear().col(0) - Pr2Model<double>::pan_origin(q[0]);
    REQUIRE(std::hypot(w.x(), w.y()) < 1e-12);
    pr2_arm_ik_at(wide, X, q[0], q[3], *out);
    REQUIRE(out->size() >= 1);
    check_solutions(wide, *out, X, q[0]);
  }
}

TEST_CASE("robot: IK of unreachable poses and bad input", "[robot][ik]") {
  const Pr2Model<double> model;
  auto out = std::make_unique<Solutions>();
  Iso3<double> far = Iso3<double>::Identity();
  far.translation() = Vec<double, 3>(2.0, -0.188, 0.8);  // beyond the 0.901 m reach
  CHECK(pr2_arm_ik(model, far, 0.1, 0.1, *out) == 0);
  CHECK(out->status == Pr2IkStatus::Ok);
  Iso3<double> bad = far;
  bad.translation().x() = std::nan("");
  CHECK(pr2_arm_ik(model, bad, 0.1, 0.1, *out) == 0);
  CHECK(out->status == Pr2IkStatus::InvalidInput);
  Iso3<double> sheared = Iso3<double>::Identity();
  sheared.linear()(0, 1) = 0.3;
  CHECK(pr2_arm_ik(model, sheared, 0.1, 0.1, *out) == 0);
  CHECK(out->status == Pr2IkStatus::InvalidInput);
  CHECK(pr2_arm_ik(model, far, 0.5, 0.1, *out) == 0);  // torso above its 0.33 m limit
  CHECK(out->status == Pr2IkStatus::InvalidInput);
  CHECK(pr2_arm_ik(model, far, 0.1, 0.0, *out) == 0);
  CHECK(out->status == Pr2IkStatus::InvalidInput);
  CHECK(pr2_arm_ik(model, far, 0.1, std::nan(""), *out) == 0);
  CHECK(out->status == Pr2IkStatus::InvalidInput);
  CHECK(pr2_arm_ik_at(model, far, 0.1, 2.0, *out) == 0);  // roll beyond its 0.8 limit
  CHECK(out->status == Pr2IkStatus::InvalidInput);
  CHECK(std::string(to_string(Pr2IkStatus::Truncated)) == "truncated");
}

TEST_CASE("robot: a fine sweep that overflows the solution capacity says so", "[robot][ik]") {
  const Pr2Model<double> model;
  auto out = std::make_unique<Solutions>();
  Rng rng(19);
  bool truncated = false;
  for (int trial = 0; trial < 20 && !truncated; ++trial) {
    const Vec<double, 8> q = random_pr2_config(model, rng);
    const int n = pr2_arm_ik(model, pr2_tool_pose(model, q), q[0], 1e-3, *out);
    truncated = out->status == Pr2IkStatus::Truncated;
    if (truncated) CHECK(n == Solutions::kCapacity);
  }
  CHECK(truncated);
}

TEST_CASE("robot: the IK sweep allocates nothing", "[robot][ik][alloc]") {
  const Pr2Model<double> model;
  auto out = std::make_unique<Solutions>();
  Rng rng(23);
  const Vec<double, 8> q = random_pr2_config(model, rng);
  const Iso3<double> X = pr2_tool_pose(model, q);
  int n = 0;
  long count = 0;
  {
    test::AllocScope scope;
    for (int i = 0; i < 20; ++i) n += pr2_arm_ik(model, X, q[0], 0.1, *out);
    count = scope.count();
  }
  REQUIRE(count == 0);
  CHECK(n > 0);
}

// ChainIk: the generic IK of a 6- or 7-joint arm, checked on the PR2 against its closed form.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/robot/chain_ik.hpp>
#include <toorad/robot/pr2_ik.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/robot_chain.hpp>

#include "robot/robot_test_support.hpp"
#include "support/alloc_guard.hpp"

using namespace toorad;

namespace {

double chain_ik_pose_error(const RobotChain<double>& chain, const ChainConfig<double>& q, const Iso3<double>& X) {
  const Iso3<double> Y = tip_pose(chain, q);
  return std::max((Y.translation() - X.translation()).norm(), test::rotation_distance(Y.linear(), X.linear()));
}

/// Largest joint difference, continuous joints modulo 2π.
double chain_ik_joint_distance(const RobotChain<double>& chain, const ChainConfig<double>& a, const Vec<double, 8>& b) {
  double largest = 0;
  for (int i = 0; i < chain.size(); ++i) {
    double d = a[i] - b[i];
    if (chain.description(i).continuous) d = std::remainder(d, 2 * kPi);
    largest = std::max(largest, std::fabs(d));
  }
  return largest;
}

/// How many of the closed form's solutions (arm joints, the torso at `torso`) ChainIk's data holds.
int chain_ik_found(const RobotChain<double>& chain, const ChainIkData& data, const Pr2IkSolutions<double>& closed,
                   double torso) {
  int found = 0;
  for (int c = 0; c < closed.size(); ++c) {
    const Vec<double, 8> qc = pr2_full_config(torso, closed[c]);
    for (int s = 0; s < data.size(); ++s)
      if (chain_ik_joint_distance(chain, data[s], qc) < 1e-6) {
        ++found;
        break;
      }
  }
  return found;
}

}  // namespace

TEST_CASE("robot: ChainIk finds the closed-form solutions of the PR2 and each is verified and within limits",
          "[robot][chain_ik]") {
  const Pr2Model<double> model(Pr2LimitSet::Soft);
  const RobotChain<double> chain = test::pr2_robot_chain(model);
  const ChainLimits<double> limits = chain.limits(JointLimitSet::Hard);
  const ChainIk ik(chain, limits);
  CHECK(ik.held_joints() == 1);  // the torso
  CHECK(ik.free_joint() == 3);   // the upper-arm roll, as the closed form sweeps
  // The same sweep values as the closed form's (lower, lower + step, ...).
  CHECK(ik.sweep().front() == model.lower()[3]);
  auto data = std::make_unique<ChainIkData>(ik);
  auto closed = std::make_unique<Pr2IkSolutions<double>>();
  Rng rng(11);
  int closed_total = 0, found_total = 0, generic_total = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Vec<double, 8> q = test::random_pr2_config(model, rng);
    const Iso3<double> X = pr2_tool_pose(model, q);
    ChainConfig<double> q_ref = q;
    q_ref.tail<7>().setZero();
    const int n = solve_chain_ik(ik, *data, X, q_ref);
    REQUIRE(data->status == ChainIkStatus::Ok);
    REQUIRE(n > 0);
    generic_total += n;
    for (int s = 0; s < n; ++s) {
      REQUIRE(limits.contains((*data)[s]));
      REQUIRE(chain_ik_pose_error(chain, (*data)[s], X) < 1e-9);
      REQUIRE((*data)[s][0] == q[0]);  // the torso is held
      for (int t = 0; t < s; ++t)
        REQUIRE(chain_ik_joint_distance(chain, (*data)[s], Vec<double, 8>((*data)[t])) >= ik.options().distinct);
    }
    closed_total += pr2_arm_ik(model, X, q[0], ik.options().free_step_rad, *closed);
    found_total += chain_ik_found(chain, *data, *closed, q[0]);
  }
  INFO("closed form " << closed_total << ", found by ChainIk " << found_total << ", ChainIk in all " << generic_total);
  // Random starts and continuation are not exhaustive by construction; on these poses they find
  // the closed form's solutions, every one, and no other.
  CHECK(found_total == closed_total);
  CHECK(generic_total == closed_total);
}

TEST_CASE("robot: ChainIk of a 6-joint arm finds the closed-form solutions at a fixed shoulder pan",
          "[robot][chain_ik]") {
  // The PR2 with its torso and shoulder pan held is a 6-joint arm; the closed form with the pan as
  // its free joint, held at the same value, is the exhaustive answer.
  const Pr2Model<double> model(Pr2LimitSet::Soft);
  const RobotChain<double> chain = test::pr2_robot_chain(model);
  ChainIkOptions options;
  options.held_joints = 2;
  const ChainIk ik(chain, chain.limits(JointLimitSet::Hard), options);
  CHECK(ik.free_joint() == -1);
  CHECK(ik.arm_size() == 6);
  auto data = std::make_unique<ChainIkData>(ik);
  auto closed = std::make_unique<Pr2IkSolutions<double>>();
  Rng rng(13);
  int closed_total = 0, found_total = 0, generic_total = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Vec<double, 8> q = test::random_pr2_config(model, rng);
    const Iso3<double> X = pr2_tool_pose(model, q);
    ChainConfig<double> q_ref = q;
    q_ref.tail<6>().setZero();
    const int n = solve_chain_ik(ik, *data, X, q_ref);
    generic_total += n;
    for (int s = 0; s < n; ++s) {
      REQUIRE(chain_ik_pose_error(chain, (*data)[s], X) < 1e-9);
      REQUIRE((*data)[s][1] == q[1]);  // the pan is held
    }
    closed_total += pr2_arm_ik_at(model, X, q[0], q[1], *closed, Pr2FreeJoint::ShoulderPan);
    found_total += chain_ik_found(chain, *data, *closed, q[0]);
  }
  INFO("closed form " << closed_total << ", found by ChainIk " << found_total << ", ChainIk in all " << generic_total);
  CHECK(closed_total >= 100);
  CHECK(found_total == closed_total);
  CHECK(generic_total == closed_total);
}

TEST_CASE("robot: ChainIk near a start answers with one solution close to it", "[robot][chain_ik]") {
  const Pr2Model<double> model(Pr2LimitSet::Soft);
  const RobotChain<double> chain = test::pr2_robot_chain(model);
  const ChainIk ik(chain, chain.limits(JointLimitSet::Soft));
  ChainIkData data(ik);
  Rng rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec<double, 8> q = test::random_pr2_config(model, rng);
    const Iso3<double> X = pr2_tool_pose(model, q);
    // From a start 0.05 rad away in every arm joint, the answer is the nearby solution.
    ChainConfig<double> start = q;
    for (int i = 1; i < 8; ++i)
      start[i] = std::clamp(q[i] + (i % 2 ? 0.05 : -0.05), model.lower()[i], model.upper()[i]);
    REQUIRE(solve_chain_ik_near(ik, data, X, start) == 1);
    CHECK(chain_ik_pose_error(chain, data[0], X) < 1e-9);
    CHECK(chain_ik_joint_distance(chain, data[0], q) < 0.2);
  }
}

TEST_CASE("robot: ChainIk is deterministic and refuses bad input", "[robot][chain_ik]") {
  const Pr2Model<double> model(Pr2LimitSet::Soft);
  const RobotChain<double> chain = test::pr2_robot_chain(model);
  const ChainLimits<double> limits = chain.limits(JointLimitSet::Soft);
  const ChainIk ik(chain, limits);
  ChainIkData a(ik), b(ik);
  Rng rng(9);
  const Vec<double, 8> q = test::random_pr2_config(model, rng);
  const Iso3<double> X = pr2_tool_pose(model, q);
  const ChainConfig<double> q_ref = q;
  REQUIRE(solve_chain_ik(ik, a, X, q_ref) == solve_chain_ik(ik, b, X, q_ref));
  for (int s = 0; s < a.size(); ++s) REQUIRE(a[s] == b[s]);
  // Only the first solutions, when asked.
  CHECK(solve_chain_ik(ik, b, X, q_ref, 3) == 3);
  CHECK(b.status == ChainIkStatus::Truncated);
  // A pose that is not rigid, and a torso outside its limits.
  Iso3<double> bad = X;
  bad.linear() *= 1.5;
  CHECK(solve_chain_ik(ik, a, bad, q_ref) == 0);
  CHECK(a.status == ChainIkStatus::InvalidInput);
  ChainConfig<double> q_bad = q_ref;
  q_bad[0] = 1;
  CHECK(solve_chain_ik_near(ik, a, X, q_bad) == 0);
  CHECK(a.status == ChainIkStatus::InvalidInput);
  // A pose out of reach has no solution.
  Iso3<double> far = X;
  far.translation().x() += 3;
  CHECK(solve_chain_ik(ik, a, far, q_ref) == 0);
  CHECK(a.status == ChainIkStatus::Ok);

  ChainIkOptions options;
  options.held_joints = 0;  // 8 joints to solve
  CHECK_THROWS_WITH(ChainIk(chain, limits, options), Catch::Contains("leaves 8 joints to solve"));
  options = {};
  options.free_joint = 0;
  CHECK_THROWS_WITH(ChainIk(chain, limits, options),
                    Catch::Contains("free_joint = 0: must be one of the arm's joints 1..7"));
  options = {};
  options.free_step_rad = 0;
  CHECK_THROWS_WITH(ChainIk(chain, limits, options), Catch::Contains("free_step_rad = 0: must be in [1e-4, pi]"));
  options = {};
  options.sweep_starts = 40;
  CHECK_THROWS_WITH(ChainIk(chain, limits, options),
                    Catch::Contains("sweep_starts = 40: must be in [0, random_starts = 32]"));
}

TEST_CASE("robot: ChainIk allocates nothing", "[robot][chain_ik][alloc]") {
  const Pr2Model<double> model(Pr2LimitSet::Soft);
  const RobotChain<double> chain = test::pr2_robot_chain(model);
  const ChainIk ik(chain, chain.limits(JointLimitSet::Soft));
  ChainIkData data(ik);
  Rng rng(2);
  const Vec<double, 8> q = test::random_pr2_config(model, rng);
  const Iso3<double> X = pr2_tool_pose(model, q);
  const ChainConfig<double> q_ref = q;
  int n = 0;
  long count = 0;
  {
    test::AllocScope scope;
    n += solve_chain_ik(ik, data, X, q_ref);
    n += solve_chain_ik_near(ik, data, X, q_ref);
    count = scope.count();
  }
  REQUIRE(count == 0);
  CHECK(n > 1);
}

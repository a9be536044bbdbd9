#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <toorad/body/arm_kinematics.hpp>
#include <toorad/body/human_model.hpp>
#include <toorad/body/subtask.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/types.hpp>
#include <toorad/dressing/robot_reach_score.hpp>
#include <toorad/dressing/stretch.hpp>
#include <toorad/dressing/trajectory_policy.hpp>

#include "body/body_test_support.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::deg;
using toorad::test::pose_of;
using V3 = Vec<double, 3>;

namespace {

// The left arm held straight out in front (a2 = 90° flexion): the upper arm and forearm along +x.
ArmPose<double> straight_forward(Side side = Side::Left) { return pose_of(side, ArmAngles<double>(0, 0, deg(90), 0)); }

bool same_pose(const Iso3<double>& a, const Iso3<double>& b, double tol = 1e-12) {
  return (a.translation() - b.translation()).norm() < tol && (a.linear() - b.linear()).norm() < tol;
}

}  // namespace

TEST_CASE("dressing: waypoints of a straight arm held forward", "[dressing]") {
  const ArmPose<double> pose = straight_forward();
  REQUIRE((pose.forearm_direction - V3::UnitX()).norm() < 1e-12);
  const SubtaskPath<double> path = subtask_path(pose, SubtaskKind::WholeArm);
  REQUIRE(path.count == 4);
  const V3 up = 0.1 * V3::UnitZ();
  CHECK((path.waypoints[0].translation() - (pose.fist + pose.hand.r1 * V3::UnitX() + up)).norm() < 1e-12);
  CHECK((path.waypoints[1].translation() - (pose.elbow - 0.03 * V3::UnitX() + up)).norm() < 1e-12);
  CHECK((path.waypoints[2].translation() - (pose.shoulder - 0.05 * V3::UnitX() + up)).norm() < 1e-12);
  CHECK((path.waypoints[3].translation() - (pose.shoulder + up)).norm() < 1e-12);
  for (int w = 0; w < 4; ++w) {
    INFO("waypoint " << w);
    const auto R = path.waypoints[static_cast<std::size_t>(w)].linear();
    CHECK((R.col(0) - (-V3::UnitX())).norm() < 1e-12);  // travel: back towards the shoulder
    CHECK((R.col(1) - (-V3::UnitY())).norm() < 1e-12);  // horizontal: z_W × x
    CHECK((R.col(2) - V3::UnitZ()).norm() < 1e-12);
  }
}

TEST_CASE("dressing: subtask paths share the whole arm's waypoints", "[dressing]") {
  const ArmPose<double> pose = pose_of(Side::Right, ArmAngles<double>(deg(20), deg(30), deg(60), deg(50)));
  const SubtaskPath<double> whole = subtask_path(pose, SubtaskKind::WholeArm);
  const SubtaskPath<double> fore = subtask_path(pose, SubtaskKind::Forearm);
  const SubtaskPath<double> upper = subtask_path(pose, SubtaskKind::UpperArm);
  REQUIRE(fore.count == 2);
  REQUIRE(upper.count == 3);
  CHECK(same_pose(fore.waypoints[0], whole.waypoints[0]));
  CHECK(same_pose(fore.waypoints[1], whole.waypoints[1]));
  for (int w = 0; w < 3; ++w)
    CHECK(same_pose(upper.waypoints[static_cast<std::size_t>(w)], whole.waypoints[static_cast<std::size_t>(w) + 1]));
  // Every waypoint is a proper rotation with a horizontal y, and `height` above its limb axis.
  for (int w = 0; w < 4; ++w) {
    const Iso3<double>& X = whole.waypoints[static_cast<std::size_t>(w)];
    CHECK(std::abs(X.linear().determinant() - 1) < 1e-12);
    CHECK((X.linear().transpose() * X.linear() - Mat<double, 3, 3>::Identity()).norm() < 1e-12);
    CHECK(std::abs(X.linear()(2, 1)) < 1e-12);
  }
  const V3 p_elbow_side = whole.waypoints[1].translation() - pose.elbow;
  CHECK(std::abs(p_elbow_side.dot(pose.X_WF.linear().col(2)) - 0.1) < 1e-12);
  CHECK(std::abs(p_elbow_side.dot(pose.forearm_direction) + 0.03) < 1e-12);
}

TEST_CASE("dressing: the two arms' paths are mirror images", "[dressing]") {
  const ArmAngles<double> a(deg(35), deg(15), deg(70), deg(40));
  const SubtaskPath<double> left = subtask_path(pose_of(Side::Left, a), SubtaskKind::WholeArm);
  const SubtaskPath<double> right = subtask_path(pose_of(Side::Right, a), SubtaskKind::WholeArm);
  const Mat<double, 3, 3> M = V3(1, -1, 1).asDiagonal();
  for (int w = 0; w < 4; ++w) {
    INFO("waypoint " << w);
    const Iso3<double>& L = left.waypoints[static_cast<std::size_t>(w)];
    const Iso3<double>& R = right.waypoints[static_cast<std::size_t>(w)];
    CHECK((M * L.translation() - R.translation()).norm() < 1e-12);
    // Mirrored frame: x and z reflect, y (= z × x) reflects and flips.
    CHECK((M * L.linear().col(0) - R.linear().col(0)).norm() < 1e-12);
    CHECK((M * L.linear().col(1) + R.linear().col(1)).norm() < 1e-12);
    CHECK((M * L.linear().col(2) - R.linear().col(2)).norm() < 1e-12);
  }
}

TEST_CASE("dressing: goals sample the straight segments evenly", "[dressing]") {
  const ArmPose<double> pose = pose_of(Side::Left, ArmAngles<double>(deg(10), deg(20), deg(80), deg(60)));
  std::vector<Iso3<double>> goals;
  const struct {
    SubtaskKind kind;
    int optimizing, refinement;
  } cases[] = {{SubtaskKind::WholeArm, 8, 20}, {SubtaskKind::Forearm, 4, 10}, {SubtaskKind::UpperArm, 5, 11}};
  for (const auto& c : cases) {
    const SubtaskPath<double> path = subtask_path(pose, c.kind);
    CHECK(goal_count(path, GoalSampling::optimizing()) == c.optimizing);
    CHECK(goal_count(path, GoalSampling::refinement()) == c.refinement);
    sample_goals(path, GoalSampling::refinement(), goals);
    REQUIRE(static_cast<int>(goals.size()) == c.refinement);
  }
  const SubtaskPath<double> path = subtask_path(pose, SubtaskKind::WholeArm);
  sample_goals(path, GoalSampling::optimizing(), goals);
  REQUIRE(goals.size() == 8);
  CHECK(same_pose(goals[0], path.waypoints[0]));
  CHECK(same_pose(goals[3], path.waypoints[1]));
  CHECK(same_pose(goals[6], path.waypoints[2]));
  CHECK(same_pose(goals[7], path.waypoints[3]));
  // Forearm segment: thirds of the way, orientation of both ends (they agree: the wrist is at 0).
  for (int j = 1; j <= 3; ++j) {
    const V3 expected = path.waypoints[0].translation() +
                        (j / 3.0) * (path.waypoints[1].translation() - path.waypoints[0].translation());
    CHECK((goals[static_cast<std::size_t>(j)].translation() - expected).norm() < 1e-12);
  }
  // Upper-arm segment: orientation turns monotonically from the forearm's to the upper arm's.
  const Eigen::Quaterniond q1(path.waypoints[1].linear()), q2(path.waypoints[2].linear());
  double previous = 0;
  for (int j = 4; j <= 6; ++j) {
    const double turned = Eigen::Quaterniond(goals[static_cast<std::size_t>(j)].linear()).angularDistance(q1);
    CHECK(turned > previous);
    previous = turned;
  }
  CHECK(std::abs(previous - q1.angularDistance(q2)) < 1e-9);
  CHECK(toorad::test::invalid_argument_message([] {
          validate_goal_sampling(GoalSampling{0, 1});
        }).find("GoalSampling.per_limb_segment = 0") != std::string::npos);
}

TEST_CASE("dressing: gripper goals hold the tool frame and flag the gown box on the forearm", "[dressing]") {
  for (Side side : {Side::Left, Side::Right}) {
    const ArmPose<double> pose = straight_forward(side);
    for (SubtaskKind kind : {SubtaskKind::WholeArm, SubtaskKind::Forearm, SubtaskKind::UpperArm}) {
      const SubtaskPath<double> path = subtask_path(pose, kind);
      std::vector<Iso3<double>> tool;
      std::vector<RobotGoal<double>> robot;
      sample_goals(path, GoalSampling::optimizing(), tool);
      gripper_goals(path, GoalSampling::optimizing(), tool, robot);
      REQUIRE(robot.size() == tool.size());
      const Iso3<double> X_GT = gripper_in_tool<double>(side).inverse();
      for (std::size_t g = 0; g < tool.size(); ++g) {
        CHECK(same_pose(robot[g].X_WG * X_GT, tool[g]));
        CHECK(robot[g].check_gown_box == (kind != SubtaskKind::UpperArm && g < 4));
      }
      // The tool frame's x is the gripper's ±y, its origin 3 cm ahead of and 3.9 cm below G's.
      const V3 travel = tool[0].linear().col(0);
      const V3 gripper_y = robot[0].X_WG.linear().col(1);
      CHECK((travel - (side == Side::Right ? 1.0 : -1.0) * gripper_y).norm() < 1e-12);
      CHECK((X_GT.translation() - V3(0.0303, 0, -0.03875)).norm() < 1e-15);
    }
  }
}

TEST_CASE("dressing: tool path clearance from the arm", "[dressing]") {
  const ArmPose<double> pose = straight_forward();
  const SubtaskPath<double> path = subtask_path(pose, SubtaskKind::WholeArm);
  // 0.1 m above the axis of a horizontal arm; the thickest part under it is the shoulder's ball.
  const double thickest = std::max({pose.upper_arm.r0, pose.upper_arm.r1, pose.forearm.r0, pose.hand.r1});
  CHECK(std::abs(tool_path_clearance(path, pose) - (0.1 - thickest)) < 1e-9);
  TrajectoryPolicy<double> through;
  through.height = 0;  // along the axis: inside the arm
  CHECK(tool_path_clearance(subtask_path(pose, SubtaskKind::WholeArm, through), pose) < -0.03);
  TrajectoryPolicy<double> bad;
  bad.forearm_end_offset = std::nan("");
  CHECK(toorad::test::invalid_argument_message([&] {
          validate_trajectory_policy(bad);
        }).find("TrajectoryPolicy.forearm_end_offset = nan") != std::string::npos);
}

TEST_CASE("dressing: stretch is graded over the soft band and infeasible beyond it", "[dressing]") {
  const V3 anchor(0, 0, 1);
  std::vector<Iso3<double>> goals(3, Iso3<double>::Identity());
  goals[0].translation() = anchor + V3(0.30, 0, 0);
  goals[1].translation() = anchor + V3(0, 0.48, 0);
  goals[2].translation() = anchor + V3(0, 0, -0.2);
  Stretch<double> s = stretch(anchor, goals);
  CHECK(s.farthest_goal == 1);
  CHECK(s.excess == Approx(0.02).margin(1e-12));
  CHECK(s.feasible);
  goals[2].translation() = anchor + V3(0.3, 0.4, 0.0001);  // 0.5000001 m
  s = stretch(anchor, goals);
  CHECK(s.farthest_goal == 2);
  CHECK_FALSE(s.feasible);
  goals.resize(1);
  s = stretch(anchor, goals);
  CHECK(s.excess == 0);
  CHECK(s.feasible);
  // The shoulder top of the dressed arm: 0.1 m above the shoulder joint.
  const HumanModel<double> human;
  CHECK((shoulder_top(human, Side::Right) - (human.shoulder(Side::Right) + V3(0, 0, 0.1))).norm() < 1e-15);
  StretchLimits<double> bad;
  bad.soft_band = -0.01;
  CHECK(toorad::test::invalid_argument_message([&] {
          validate_stretch_limits(bad);
        }).find("StretchLimits.soft_band = -0.01") != std::string::npos);
}

TEST_CASE("dressing: a robot's grasp gives the PR2's gripper goals for the PR2's grasp", "[dressing]") {
  // The PR2's grasp as a robot file states it: the tool frame 3.03 cm along G's x, −3.875 cm along
  // its z, turned +90° about z for the right arm (and half a turn more for the left).
  Iso3<double> X_GT_right = Iso3<double>::Identity();
  X_GT_right.translation() = Vec<double, 3>(0.0303, 0, -0.03875);
  X_GT_right.linear() = Eigen::AngleAxisd(0.5 * kPi, Vec<double, 3>::UnitZ()).toRotationMatrix();
  for (Side side : {Side::Left, Side::Right}) {
    INFO(to_string(side));
    CHECK(tool_link_in_tool(side, X_GT_right).isApprox(gripper_in_tool<double>(side), 1e-15));
  }
}

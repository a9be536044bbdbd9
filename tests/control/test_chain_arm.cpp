#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include <toorad/body/profile.hpp>
#include <toorad/control/chain_arm.hpp>
#include <toorad/control/dressing_run.hpp>
#include <toorad/control/executor.hpp>
#include <toorad/control/hardware_component.hpp>
#include <toorad/control/mock_robot.hpp>
#include <toorad/control/person_motion.hpp>
#include <toorad/control/plan_execution.hpp>
#include <toorad/control/plan_validation.hpp>
#include <toorad/control/pr2_arm.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/dressing/trajectory_policy.hpp>
#include <toorad/robot/chain_robot.hpp>
#include <toorad/robot/pr2_model.hpp>

#include "control/control_test_support.hpp"
#include "robot/robot_test_support.hpp"
#include "support/alloc_guard.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::control_plan;
using toorad::test::control_problem;

namespace {

double pose_gap(const Iso3<double>& a, const Iso3<double>& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("control: the PR2 through ChainArm is the PR2 of Pr2Arm", "[control]") {
  const Pr2Arm pr2(control_problem().robot);
  const ChainArm chain(toorad::test::pr2_chain_with_grasp());
  CHECK(chain.name() == "pr2");
  CHECK(chain.has_lift());
  CHECK(chain.free_joint() == pr2.free_joint());
  CHECK(chain.R_GC().isIdentity(1e-15));  // the PR2's gripper z is already the tool's
  for (int i = 0; i < RobotArm::kJoints; ++i) {
    CAPTURE(i);
    CHECK(chain.joint_name(i) == pr2.joint_name(i));
    CHECK(chain.continuous()[static_cast<std::size_t>(i)] == pr2.continuous()[static_cast<std::size_t>(i)]);
    if (pr2.continuous()[static_cast<std::size_t>(i)]) continue;  // ±π there, ±∞ in a chain: unlimited both
    CHECK(chain.hard_lower()[i] == pr2.hard_lower()[i]);
    CHECK(chain.hard_upper()[i] == pr2.hard_upper()[i]);
  }
  for (Side side : {Side::Left, Side::Right}) CHECK(pose_gap(chain.X_GT(side), pr2.X_GT(side)) < 1e-15);
  const RobotBasePose<double> c(0.4, -0.3, 1.2, 0.1);
  CHECK(pose_gap(chain.base_pose(c), pr2.base_pose(c)) == 0);
  Rng rng(5);
  for (int k = 0; k < 200; ++k) {
    RobotArm::Joints q;
    for (int i = 0; i < RobotArm::kJoints; ++i)
      q[i] = pr2.continuous()[static_cast<std::size_t>(i)] ? rng.uniform(-kPi, kPi)
                                                           : rng.uniform(pr2.lower()[i], pr2.upper()[i]);
    CHECK(pose_gap(chain.tool_pose(q), pr2.tool_pose(q)) < 1e-12);
  }
}

TEST_CASE("control: ChainArm executes within the hard limits of a robot planned with narrower ones", "[control]") {
  const ChainRobot hard = toorad::test::pr2_chain_with_grasp();
  const ChainLimits<double> limits = hard.chain().limits(JointLimitSet::Hard);
  ChainLimits<double> planning = limits;  // as a robot file's soft limits would be: inside the hard ones
  for (int i = 0; i < planning.lower.size(); ++i) {
    if (!std::isfinite(planning.lower[i])) continue;
    const double margin = 0.05 * (planning.upper[i] - planning.lower[i]);
    planning.lower[i] += margin;
    planning.upper[i] -= margin;
  }
  const ChainRobot robot(hard.chain(), planning, hard.collision(), hard.X_GT_right(), hard.lift_joint(), hard.mount());
  const ChainArm arm(robot);
  for (int i = 0; i < RobotArm::kJoints; ++i) {
    CAPTURE(i);
    CHECK(arm.lower()[i] == limits.lower[i]);
    CHECK(arm.upper()[i] == limits.upper[i]);
    CHECK(arm.hard_lower()[i] == limits.lower[i]);
    CHECK(arm.hard_upper()[i] == limits.upper[i]);
  }
}

TEST_CASE("control: ChainArm's IK at a free value stays on its branch and meets the pose", "[control]") {
  ChainArm arm(toorad::test::pr2_chain_with_grasp());
  Rng rng(9);
  ArmSolutions solutions;
  int solved = 0;
  for (int k = 0; k < 100; ++k) {
    RobotArm::Joints q;
    for (int i = 0; i < RobotArm::kJoints; ++i)
      q[i] = arm.continuous()[static_cast<std::size_t>(i)] ? rng.uniform(-kPi, kPi)
                                                           : rng.uniform(arm.lower()[i], arm.upper()[i]);
    const Iso3<double> X_BG = arm.tool_pose(q);
    // From joints 0.05 rad off, at the pose's own free value: back to q.
    RobotArm::Joints start = q;
    for (int i = 1; i < RobotArm::kJoints; ++i) start[i] += i == arm.free_joint() ? 0 : 0.05;
    arm.ik_at(X_BG, start, q[arm.free_joint()], solutions);
    if (solutions.size() == 0) continue;  // a start past a limit may not converge: counted below
    ++solved;
    REQUIRE(solutions.size() == 1);
    RobotArm::Joints found;
    found << q[0], solutions[0];
    CHECK(pose_gap(arm.tool_pose(found), X_BG) < 1e-9);
    CHECK(std::abs(found[arm.free_joint()] - q[arm.free_joint()]) < 1e-12);
    // Every solution over the sweep meets the pose too.
    arm.ik_all(X_BG, q, solutions);
    REQUIRE(solutions.size() >= 1);
    for (int s = 0; s < solutions.size(); ++s) {
      found << q[0], solutions[s];
      CHECK(pose_gap(arm.tool_pose(found), X_BG) < 1e-9);
    }
  }
  CHECK(solved >= 95);
  // A free value outside its limits: no solution.
  const RobotArm::Joints q = RobotArm::Joints::Zero();
  arm.ik_at(arm.tool_pose(q), q, arm.upper()[arm.free_joint()] + 0.1, solutions);
  CHECK(solutions.size() == 0);
}

TEST_CASE("control: a ChainArm without a lift holds joint 0 at 0 and maps the arm's 7 joints", "[control]") {
  // The PR2's arm with the torso fixed at 0.2 m: a 7-joint chain on a fixed mount, its base the
  // PR2's base_footprint at the mount's pose.
  const Pr2Model<double>& model = control_problem().robot;
  const RobotChain<double> bare = toorad::test::pr2_robot_chain(model);
  const double torso = 0.2;
  std::vector<ChainJoint<double>> joints;
  std::vector<RobotJointDescription<double>> descriptions;
  for (int i = 1; i < 8; ++i) {
    joints.push_back(bare.joint(i));
    descriptions.push_back(bare.description(i));
  }
  Iso3<double> X_torso = bare.joint(0).origin;
  X_torso.translate(torso * bare.joint(0).axis.normalized());
  joints.front().origin = X_torso * joints.front().origin;
  const char* const names[8] = {"base_footprint",        "r_shoulder_pan_link", "r_shoulder_lift_link",
                                "r_upper_arm_roll_link", "r_elbow_flex_link",   "r_forearm_roll_link",
                                "r_wrist_flex_link",     "r_wrist_roll_link"};
  std::vector<ChainLink<double>> links;
  for (int f = -1; f < 7; ++f) links.push_back({names[f + 1], f < 0 ? "" : names[f], f, Iso3<double>::Identity()});
  const RobotChain<double> chain("pr2-arm", "base_footprint", "r_gripper_tool_frame", joints, descriptions, bare.tip(),
                                 links);
  RobotMounting mount;
  mount.type = RobotMount::Fixed;
  mount.X_WB.translation() = Vec<double, 3>(0.7, -0.2, 0);
  Iso3<double> grasp = Iso3<double>::Identity();
  grasp.linear() = Eigen::AngleAxisd(0.5 * kPi, Vec<double, 3>::UnitZ()).toRotationMatrix();
  grasp.translation() = TrajectoryPolicy<double>().p_GT;
  ChainArm arm(
      ChainRobot(chain, chain.limits(JointLimitSet::Hard), RobotCollisionModel(chain, {}, {}), grasp, -1, mount));
  const Pr2Arm pr2(model);
  CHECK_FALSE(arm.has_lift());
  CHECK(arm.joint_name(0).empty());
  CHECK(arm.hard_lower()[0] == 0);
  CHECK(arm.hard_upper()[0] == 0);
  CHECK(arm.free_joint() == 3);
  const RobotBasePose<double> c(0.1, 0.2, 0.3, 0.25);  // a fixed mount: the pose is the mount's, the lift 0
  CHECK(pose_gap(arm.base_pose(c), mount.X_WB) == 0);
  CHECK(arm.full_config(c, Vec<double, 7>::Constant(0.1))[0] == 0);
  Rng rng(3);
  ArmSolutions solutions;
  for (int k = 0; k < 50; ++k) {
    RobotArm::Joints q;
    q[0] = 0;
    for (int i = 1; i < RobotArm::kJoints; ++i)
      q[i] = pr2.continuous()[static_cast<std::size_t>(i)] ? rng.uniform(-kPi, kPi)
                                                           : rng.uniform(pr2.lower()[i], pr2.upper()[i]);
    RobotArm::Joints q_pr2 = q;
    q_pr2[0] = torso;
    CHECK(pose_gap(arm.tool_pose(q), pr2.tool_pose(q_pr2)) < 1e-12);
    arm.ik_at(arm.tool_pose(q), q, q[3], solutions);
    REQUIRE(solutions.size() == 1);  // from the configuration itself
    CHECK((solutions[0] - q.tail<7>()).cwiseAbs().maxCoeff() < 1e-9);
  }
}

TEST_CASE("control: ChainArm refuses an arm with held joints besides the lift", "[control]") {
  const ChainRobot pr2 = toorad::test::pr2_chain_with_grasp();
  ChainIkOptions six;
  six.held_joints = 2;  // torso and shoulder pan held: a 6-joint arm after a held joint the State has no slot for
  const ChainRobot robot(pr2.chain(), pr2.limits(), pr2.collision(), pr2.X_GT_right(), 0, {}, six);
  CHECK(toorad::test::invalid_argument_message([&] { ChainArm arm(robot); }) ==
        "ChainArm of robot 'pr2': its 6-joint arm comes after 2 held joints; the executor drives a lift (or none) and "
        "the arm");
}

TEST_CASE("control: a 6-joint arm executes a plan on the mock", "[control][alloc]") {
  // The PR2 with its shoulder lift locked at the right arm's first planned value: a lift and a
  // 6-joint arm, which reaches that subtask's goals without the redundancy the plan used (the
  // left arm's goals swing the shoulder lift through 0.66 rad: that subtask is left out).
  const ExecutablePlan& seven = control_plan();
  REQUIRE(to_string(seven.subtasks[1].subtask) == std::string("right_all"));
  const double lift = seven.subtasks[1].joint_path[0][1];
  const ChainRobot pr2 = toorad::test::pr2_chain_with_grasp();
  const ChainArm pr2_arm(pr2);
  const ChainArm arm(toorad::test::robot_with_joint_locked(pr2, 2, lift, toorad::test::pr2_excluded_pairs()));
  CHECK(arm.arm_size() == 6);
  CHECK(arm.free_joint() == -1);
  CHECK(arm.has_lift());
  REQUIRE(arm.arm_joint_names().size() == 6);
  CHECK(arm.arm_joint_names()[1] == "r_upper_arm_roll_joint");
  CHECK(arm.joint_name(7).empty());
  CHECK(arm.lower()[7] == 0);
  CHECK(arm.upper()[7] == 0);
  // Its tool pose is the 7-joint arm's with the shoulder lift at the locked value.
  Rng rng(3);
  for (int t = 0; t < 50; ++t) {
    RobotArm::Joints q7 = RobotArm::Joints::Zero();
    for (int i = 0; i < 8; ++i)
      q7[i] = pr2_arm.continuous()[static_cast<std::size_t>(i)] ? rng.uniform(-kPi, kPi)
                                                                : rng.uniform(pr2_arm.lower()[i], pr2_arm.upper()[i]);
    q7[2] = lift;
    RobotArm::Joints q6 = RobotArm::Joints::Zero();
    q6 << q7.head<2>(), q7.tail<5>(), 0;
    CHECK(pose_gap(arm.tool_pose(q6), pr2_arm.tool_pose(q7)) < 1e-12);
  }
  // A 7-joint plan is not this robot's.
  CHECK(toorad::test::invalid_argument_message([&] {
          validate_executable_plan(seven, default_profile(), arm, "plan");
        }).find("robot.joints") != std::string::npos);
  // The right arm's subtask re-solved for the 6-joint arm, as a plan made with `--dress right`:
  // goal to goal back from the plan's last joints (the 6-joint arm's branch through the first
  // goal ends at the roll's limit), each goal's solution nearest the next one's.
  ExecutablePlan plan = seven;
  plan.robot.joints = arm.arm_joint_names();
  plan.dress = {Side::Right};
  plan.sequence = {seven.sequence[1]};
  plan.subtasks = {seven.subtasks[1]};
  ExecutableSubtask& s = plan.subtasks[0];
  const Iso3<double> X_BW = arm.base_pose(s.robot).inverse();
  VecX<double> next(6);
  next << s.joint_path.back()[0], s.joint_path.back().tail<5>();
  std::unique_ptr<RobotArm> ik = arm.clone();
  ArmSolutions solutions;
  auto step = [&](const Vec<double, 7>& q) {  // largest joint change from `next`, continuous joints wrapped
    double largest = 0;
    for (int j = 0; j < 6; ++j) {
      const double d = q[j] - next[j];
      largest = std::max(largest,
                         std::abs(arm.continuous()[static_cast<std::size_t>(j + 1)] ? std::remainder(d, 2 * kPi) : d));
    }
    return largest;
  };
  for (std::size_t k = s.gripper_W.size(); k-- > 0;) {
    CAPTURE(k);
    ik->ik_all(X_BW * s.gripper_W[k], arm.full_config(s.robot, next), solutions);
    REQUIRE(solutions.size() > 0);
    int best = 0;
    for (int i = 1; i < solutions.size(); ++i)
      if (step(solutions[i]) < step(solutions[best])) best = i;
    CHECK(solutions[best][6] == 0);
    if (k + 1 < s.gripper_W.size()) CHECK(step(solutions[best]) < 0.5);
    next = solutions[best].head<6>();
    s.joint_path[k] = next;
  }
  validate_executable_plan(plan, default_profile(), arm, "plan");
  MockRobot mock(arm, control_problem().human, control_problem().wheelchair);
  auto executor = std::make_unique<DressingExecutor>(arm);
  ExecutionOptions settings;
  settings.motion.kind = PersonMotionKind::Tremor;
  const ExecutionResult report = execute_plan(plan, mock, *executor, settings);
  REQUIRE(report.subtasks.size() == 1);
  CAPTURE(to_string(report.subtasks[0].report.status), report.subtasks[0].report.recoveries.size(),
          report.subtasks[0].report.peak_force_n, report.subtasks[0].report.min_distance_m);
  CHECK(report.success);
  CHECK(report.subtasks[0].report.goals_reached == report.subtasks[0].report.goal_count);
  CHECK(mock.truth().q[7] == 0);  // the unused slot never moved
  // Tracking with the 6-joint arm allocates nothing in the loop.
  const ExecutableSubtask& right = plan.subtasks[0];
  mock.set_scenario(mock_scenario(right, 0, settings));
  executor->start(gripper_goals_in_base(right, executor->arm()), right.joint_path);
  long allocations = -1;
  const SubtaskResult r = toorad::test::run_counting_allocations(mock, *executor, settings.run, allocations);
  CHECK(r.success);
  CHECK(r.recoveries.empty());
  CHECK(allocations == 0);
}

TEST_CASE("control: a plan runs on the mock with the robot as a ChainArm", "[control]") {
  const ChainArm arm(toorad::test::pr2_chain_with_grasp());
  MockRobot mock(arm, control_problem().human, control_problem().wheelchair);
  auto executor = std::make_unique<DressingExecutor>(arm);
  ExecutablePlan plan = control_plan();
  // The same robot and joints, as a robot file's.
  validate_executable_plan(plan, default_profile(), arm, "plan");
  ExecutionOptions settings;
  settings.motion.kind = PersonMotionKind::Tremor;
  const ExecutionResult report = execute_plan(plan, mock, *executor, settings);
  CHECK(report.success);
  for (const ExecutedSubtask& run : report.subtasks) {
    CAPTURE(to_string(run.subtask));
    CHECK(run.report.goals_reached == run.report.goal_count);
  }
  // Another robot's plan is refused, naming both.
  plan.robot.name = "gen3-wheelchair";
  CHECK(toorad::test::invalid_argument_message([&] {
          execute_plan(plan, mock, *executor, settings);
        }).find("was made for robot 'gen3-wheelchair', the mock's robot is 'pr2'") != std::string::npos);
  plan.robot.name = "pr2";
  plan.robot.joints.back() = "r_gripper_joint";
  CHECK(toorad::test::invalid_argument_message([&] {
          execute_plan(plan, mock, *executor, settings);
        }).find("lists other arm joints than the mock's robot 'pr2'") != std::string::npos);
}

TEST_CASE("control: tracking with a ChainArm allocates nothing in the loop", "[control][alloc]") {
  const ChainArm arm(toorad::test::pr2_chain_with_grasp());
  MockRobot mock(arm, control_problem().human, control_problem().wheelchair);
  auto executor = std::make_unique<DressingExecutor>(arm);
  const ExecutableSubtask& p = control_plan().subtasks.front();
  ExecutionOptions settings;
  settings.motion.kind = PersonMotionKind::Tremor;
  mock.set_scenario(mock_scenario(p, 0, settings));
  executor->start(gripper_goals_in_base(p, executor->arm()), p.joint_path);
  RunOptions run = settings.run;
  long allocations = -1;
  const SubtaskResult r = toorad::test::run_counting_allocations(mock, *executor, run, allocations);
  CHECK(r.success);
  CHECK(r.recoveries.empty());
  CHECK(allocations == 0);
}

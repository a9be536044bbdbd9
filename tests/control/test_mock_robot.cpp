#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <toorad/body/human_model.hpp>
#include <toorad/body/wheelchair.hpp>
#include <toorad/control/fault_plan.hpp>
#include <toorad/control/hardware_component.hpp>
#include <toorad/control/hardware_interface.hpp>
#include <toorad/control/mock_robot.hpp>
#include <toorad/control/person_motion.hpp>
#include <toorad/control/plan_execution.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/types.hpp>
#include <toorad/geometry/capsule.hpp>
#include <toorad/geometry/collision_world.hpp>
#include <toorad/robot/pr2_ik.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/robot_base_pose.hpp>

#include "control/control_test_support.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::control_plan;
using toorad::test::control_problem;
using toorad::test::invalid_argument_message;
using toorad::test::kTick;

namespace {

// The first subtask of the fixture plan, with the person still.
MockScenario plan_scenario() {
  ExecutionOptions settings;
  return mock_scenario(control_plan().subtasks[0], 0, settings);
}

struct Rig {
  MockRobot mock{control_problem().robot, control_problem().human, control_problem().wheelchair};
  HardwareComponent hardware{mock};
  State state;
  std::int64_t t = 0;
  explicit Rig(const MockScenario& s) {
    mock.set_scenario(s);
    REQUIRE(hardware.configure() == CallbackReturn::Success);
    REQUIRE(hardware.activate() == CallbackReturn::Success);
  }
  ReturnType tick(const Command& c = Command{}) {
    const ReturnType r = hardware.read(Time{t}, Duration{t == 0 ? 0 : kTick}, state);
    if (r == ReturnType::Ok) hardware.write(Time{t}, Duration{kTick}, c);
    t += kTick;
    return r;
  }
  // Ticks until time s [s].
  void run_to(double s, const Command& c = Command{}) {
    while (static_cast<double>(t) * 1e-9 <= s + 1e-9) tick(c);
  }
};

}  // namespace

TEST_CASE("control: the mock follows the ros2_control lifecycle of its hardware component", "[control]") {
  MockRobot mock(control_problem().robot, control_problem().human, control_problem().wheelchair);
  HardwareComponent hardware(mock);
  State s;
  CHECK(hardware.state() == LifecycleState::Unconfigured);
  CHECK(hardware.read(Time{0}, Duration{0}, s) == ReturnType::Error);  // not configured
  mock.set_scenario(plan_scenario());
  CHECK(hardware.activate() == CallbackReturn::Failure);  // configure first
  CHECK(hardware.error() == CallbackReturn::Failure);     // nothing to recover from
  REQUIRE(hardware.configure() == CallbackReturn::Success);
  CHECK(hardware.state() == LifecycleState::Inactive);
  CHECK(hardware.read(Time{0}, Duration{0}, s) == ReturnType::Ok);              // states can be read when inactive
  CHECK(hardware.write(Time{0}, Duration{0}, Command{}) == ReturnType::Error);  // but commands are refused
  CHECK(mock.write(Time{0}, Duration{0}, Command{}) == ReturnType::Error);      // by the mock too: not powered
  REQUIRE(hardware.activate() == CallbackReturn::Success);
  CHECK(hardware.write(Time{0}, Duration{0}, Command{}) == ReturnType::Ok);
  CHECK(invalid_argument_message([&] { mock.set_scenario(plan_scenario()); }).find("deactivate first") !=
        std::string::npos);
  CHECK(hardware.read(Time{-1}, Duration{0}, s) == ReturnType::Error);  // time runs backwards
  Command bad;
  bad.arm_velocity[2] = std::nan("");
  CHECK(hardware.write(Time{0}, Duration{0}, bad) == ReturnType::Error);
  REQUIRE(hardware.deactivate() == CallbackReturn::Success);
  CHECK(hardware.state() == LifecycleState::Inactive);
  CHECK(hardware.configure() == CallbackReturn::Failure);  // clean up first
  REQUIRE(hardware.cleanup() == CallbackReturn::Success);
  CHECK(hardware.state() == LifecycleState::Unconfigured);
}

TEST_CASE("control: a failed callback keeps the state and a failed error handler finalizes", "[control]") {
  struct Flaky final : SystemInterface {
    CallbackReturn configure_result = CallbackReturn::Failure;
    CallbackReturn error_result = CallbackReturn::Error;
    int calls = 0;
    CallbackReturn on_configure() override {
      ++calls;
      return configure_result;
    }
    CallbackReturn on_error() override { return error_result; }
    ReturnType read(Time, Duration, State&) noexcept override { return ReturnType::Error; }
    ReturnType write(Time, Duration, const Command&) noexcept override { return ReturnType::Ok; }
  } flaky;
  HardwareComponent hardware(flaky);
  CHECK(hardware.configure() == CallbackReturn::Failure);
  CHECK(hardware.state() == LifecycleState::Unconfigured);
  CHECK(hardware.deactivate() == CallbackReturn::Failure);  // not a transition of this state:
  CHECK(flaky.calls == 1);                                  // the implementation is not called
  flaky.configure_result = CallbackReturn::Success;
  REQUIRE(hardware.configure() == CallbackReturn::Success);
  CHECK(hardware.write(Time{0}, Duration{0}, Command{}) == ReturnType::Error);  // inactive: refused
  CHECK(hardware.error() == CallbackReturn::Error);
  CHECK(hardware.state() == LifecycleState::Finalized);
  CHECK(hardware.configure() == CallbackReturn::Failure);  // finalized is final
}

TEST_CASE("control: a bad scenario names its field", "[control]") {
  MockRobot mock(control_problem().robot, control_problem().human, control_problem().wheelchair);
  MockScenario s = plan_scenario();
  s.arm[3] = 0.5;  // elbow flex above its upper limit 0
  CHECK(invalid_argument_message([&] {
          mock.set_scenario(s);
        }).find("r_elbow_flex_joint) = 0.5 is outside [-2.3213, 0]") != std::string::npos);
  s = plan_scenario();
  s.robot[3] = 0.4;
  CHECK(invalid_argument_message([&] { mock.set_scenario(s); }).find("torso_lift_joint) = 0.4") != std::string::npos);
  s = plan_scenario();
  s.present_duration_s = -1;
  CHECK(invalid_argument_message([&] { mock.set_scenario(s); }).find("present_duration_s = -1") != std::string::npos);
  MockRobotOptions c;
  c.contact_stiffness = 0;
  CHECK(invalid_argument_message([&] {
          MockRobot(control_problem().robot, control_problem().human, control_problem().wheelchair, c);
        }).find("MockRobotOptions.contact_stiffness = 0") != std::string::npos);
}

TEST_CASE("control: the mock arm integrates joint velocities under the URDF limits", "[control]") {
  Rig rig(plan_scenario());
  rig.tick();
  const Vec<double, 8> q0 = rig.state.position;
  Command c;
  c.arm_velocity[3] = -0.2;  // elbow flex at 0.2 rad/s for 1 s
  c.arm_velocity[4] = 10;    // forearm roll beyond its 3.6 rad/s limit
  for (int k = 0; k < 20; ++k) rig.tick(c);
  rig.tick();
  const Vec<double, 8> q = rig.state.position;
  CHECK(q[4] - q0[4] == Approx(-0.2).margin(1e-12));
  CHECK(std::remainder(q[5] - q0[5] - 3.6, 2 * toorad::kPi) == Approx(0).margin(1e-9));
  CHECK(q[0] == q0[0]);  // the spine holds
  // The velocity state is what the joints did: the forearm roll at its 3.6 rad/s limit.
  CHECK(rig.state.velocity[4] == Approx(-0.2));
  CHECK(rig.state.velocity[5] == 3.6);
  rig.tick();
  CHECK(rig.state.velocity.isZero());  // the last command was zero
  // A joint stops at its limit.
  c.arm_velocity.setZero();
  c.arm_velocity[3] = 3;
  for (int k = 0; k < 40; ++k) rig.tick(c);
  CHECK(rig.state.position[4] == control_problem().robot.upper(Pr2LimitSet::Hard)[4]);
  CHECK(rig.state.velocity[4] == 0);
}

TEST_CASE("control: the capacitive reading is the distance to the arm within range only", "[control]") {
  Rig rig(plan_scenario());
  for (int k = 0; k < 100; ++k) {
    rig.tick();
    const MockTruth& truth = rig.mock.truth();
    if (truth.distance_m <= 0.095) {
      REQUIRE(rig.state.capacitive.valid);
      CHECK(rig.state.capacitive.distance_m == Approx(truth.distance_m).margin(0.002));
    } else if (truth.distance_m > 0.105) {
      CHECK_FALSE(rig.state.capacitive.valid);
      CHECK(std::isnan(rig.state.capacitive.distance_m));
    }
  }
  // The person presented the arm: its surface is 3.5 cm from the electrode.
  CHECK(rig.mock.truth().distance_m == Approx(0.035).margin(0.002));
  // Far from the person: out of range.
  MockScenario far = plan_scenario();
  far.robot[0] += 1.0;
  Rig away(far);
  away.run_to(3);
  CHECK_FALSE(away.state.capacitive.valid);
  CHECK(away.mock.truth().distance_m > 0.5);
}

TEST_CASE("control: the tool pressed into the arm feels the contact spring", "[control]") {
  MockScenario s = plan_scenario();
  s.present_distance_m = 0.01;  // the person pushes the arm 1 cm into the 2 cm tool
  Rig rig(s);
  rig.run_to(3);
  const MockTruth& truth = rig.mock.truth();
  CHECK(truth.distance_m == Approx(0.01).margin(0.002));
  CHECK(truth.contact_force_n == Approx(800 * (0.02 - truth.distance_m)).margin(1e-9));
  REQUIRE(rig.state.ft.valid);
  CHECK(rig.state.ft.force.norm() == Approx(truth.force_n).margin(0.3));
  // The torque is the lever of the electrode about the gripper frame.
  CHECK((rig.state.ft.torque - rig.mock.p_GS().cross(rig.state.ft.force)).norm() < 1e-12);
}

namespace {

// The plan's second scenario (the higher start) with the base moved (x, y and the spine, then the
// arm by IK — the gripper turned about W's y if need be — for what the spine cannot lift) so that
// the electrode starts at p_W, and the person not presenting the arm.
MockScenario electrode_at(const Vec<double, 3>& p_W) {
  const Pr2Model<double>& robot = control_problem().robot;
  ExecutionOptions settings;
  MockScenario s = mock_scenario(control_plan().subtasks[1], 1, settings);
  s.present_duration_s = 0;
  s.present_distance_m = 1;
  const Vec<double, 3> p_GS = Pr2Arm(robot).X_GT_right().translation();  // the electrode
  const Iso3<double> X_WB = base_footprint_pose(s.robot);
  const Iso3<double> X_WG = X_WB * pr2_tool_pose(robot, pr2_full_config(s.robot[3], Vec<double, 7>(s.arm)));
  const Vec<double, 3> shift = p_W - X_WG * p_GS;
  s.robot[0] += shift.x();
  s.robot[1] += shift.y();
  const double spine =
      std::clamp(s.robot[3] + shift.z(), robot.lower(Pr2LimitSet::Hard)[0], robot.upper(Pr2LimitSet::Hard)[0]);
  const double rest = shift.z() - (spine - s.robot[3]);
  s.robot[3] = spine;
  if (std::abs(rest) < 1e-12) return s;
  const Iso3<double> X_BW = base_footprint_pose(s.robot).inverse();
  for (const double tilt : {0.0, -0.5, 0.5, -1.0, 1.0, -1.5}) {
    Iso3<double> X_WG_new = X_WG;
    X_WG_new.linear() = Eigen::AngleAxisd(tilt, Vec<double, 3>::UnitY()).toRotationMatrix() * X_WG.linear();
    X_WG_new.translation() = p_W - X_WG_new.linear() * p_GS;
    Pr2IkSolutions<double> solutions;
    pr2_arm_ik(robot, X_BW * X_WG_new, spine, 0.05, solutions);
    if (solutions.size() > 0) {
      s.arm = solutions[0];
      return s;
    }
  }
  FAIL("no arm configuration puts the electrode there");
  return s;
}

}  // namespace

TEST_CASE("control: the sensors see the whole person and the wheelchair", "[control]") {
  const HumanModel<double>& human = control_problem().human;
  REQUIRE(control_problem().wheelchair.has_value());
  const Wheelchair<double>& chair = *control_problem().wheelchair;
  struct Target {
    const char* name;
    CollisionShape<double> shape;
    Vec<double, 3> point;  // on the surface, with the outward normal below
    Vec<double, 3> normal;
  };
  // A surface point of a vertical capsule at height z, facing u, and its normal.
  auto capsule_side = [&](BodyPart part, double z, const Vec<double, 3>& u) {
    const TaperedCapsule<double>& c = human.rest_capsule(part);
    const double t = (z - c.p0.z()) / (c.p1.z() - c.p0.z());
    const Vec<double, 3> p = c.p0 + t * (c.p1 - c.p0) + u * (c.r0 + t * (c.r1 - c.r0));
    Vec<double, 3> n;
    const double d = capsule_signed_distance(c, p, &n);
    return Target{to_string(part), CollisionShape<double>::of(c), Vec<double, 3>(p - d * n), n};
  };
  const HumanModel<double>::Capsule& chest = human.rest_capsule(BodyPart::Chest);
  const HumanModel<double>::Capsule& head = human.rest_capsule(BodyPart::Head);
  const Side other = control_plan().subtasks[1].subtask.side == Side::Left ? Side::Right : Side::Left;
  const HumanModel<double>::Capsule& other_arm = human.rest_capsule(arm_parts(other)[0]);
  const WheelchairPart armrest_part = other == Side::Left ? WheelchairPart::LeftArmrest : WheelchairPart::RightArmrest;
  const OrientedBox<double>& armrest = chair.box(static_cast<int>(armrest_part));
  const Vec<double, 3> top =
      armrest.X_WB.translation() + Vec<double, 3>(0.75 * armrest.half_size.x(), 0, armrest.half_size.z());
  const Target targets[] = {
      capsule_side(BodyPart::Chest, 0.75 * chest.p0.z() + 0.25 * chest.p1.z(), Vec<double, 3>::UnitX()),
      capsule_side(BodyPart::Head, (head.p0.z() + head.p1.z()) / 2, Vec<double, 3>::UnitX()),
      capsule_side(arm_parts(other)[0], (other_arm.p0.z() + other_arm.p1.z()) / 2,
                   Vec<double, 3>(0, side_sign(other), 0)),
      {to_string(armrest_part), CollisionShape<double>::of(armrest), top, Vec<double, 3>::UnitZ()},
  };
  for (const Target& target : targets) {
    for (const double gap : {0.03, 0.012}) {
      INFO(target.name << " at " << gap << " m");
      Rig rig(electrode_at(target.point + gap * target.normal));
      rig.run_to(0.5);
      const MockTruth& truth = rig.mock.truth();
      CHECK(std::string(truth.nearest) == target.name);
      CHECK(truth.distance_m == Approx(shape_signed_distance(target.shape, truth.p_WS)).margin(1e-12));
      CHECK(truth.distance_m == Approx(gap).margin(1e-6));
      REQUIRE(rig.state.capacitive.valid);
      CHECK(rig.state.capacitive.distance_m == Approx(gap).margin(0.003));
      // The contact spring pushes the tool out along the surface's normal once within its radius.
      const double expected = 800 * std::max(0.0, MockRobotOptions{}.tool_radius_m - gap);
      CHECK(truth.contact_force_n == Approx(expected).margin(1e-6));
      if (expected > 0) CHECK((truth.force_W - expected * target.normal).norm() < 1e-6);
    }
  }
  // Without a wheelchair the armrest is not there.
  MockRobot no_chair(control_problem().robot, human, std::nullopt);
  no_chair.set_scenario(electrode_at(targets[3].point + 0.012 * targets[3].normal));
  HardwareComponent hardware(no_chair);
  REQUIRE(hardware.configure() == CallbackReturn::Success);
  CHECK(std::string(no_chair.truth().nearest) != targets[3].name);
  CHECK(no_chair.truth().contact_force_n == 0);
}

TEST_CASE("control: the sleeve drags against the tool's motion", "[control]") {
  Rig rig(plan_scenario());
  rig.run_to(3);
  Command c;
  c.arm_velocity[0] = 0.2;  // shoulder pan
  rig.tick(c);
  rig.tick(c);
  rig.tick(c);
  const MockTruth& truth = rig.mock.truth();
  const Vec<double, 3> before = truth.p_WS;
  rig.tick(c);
  const Vec<double, 3> step = rig.mock.truth().p_WS - before;
  REQUIRE(step.norm() > 1e-4);
  const Vec<double, 3> f = rig.mock.truth().force_W;
  CHECK(f.dot(step) < 0);
  CHECK(f.normalized().dot(-step.normalized()) == Approx(1).margin(1e-9));
  const MockRobotOptions config;
  CHECK(f.norm() <= config.drag_base_n + config.drag_per_metre_n * rig.mock.truth().path_travelled_m + 1e-12);
}

TEST_CASE("control: every sensor fault shows in read() only in its window", "[control]") {
  struct Case {
    FaultKind kind;
    double magnitude;
  };
  const Case cases[] = {{FaultKind::CapacitiveDropout, 0}, {FaultKind::CapacitiveNoise, 0.01},
                        {FaultKind::CapacitiveBias, 0.02}, {FaultKind::CapacitiveStuck, 0},
                        {FaultKind::FtSpike, 30},          {FaultKind::FtDropout, 0},
                        {FaultKind::FtSaturation, 0.01},   {FaultKind::MissedTicks, 0},
                        {FaultKind::EmergencyStop, 0},     {FaultKind::CommunicationFailure, 0}};
  for (const Case& c : cases) {
    INFO(to_string(c.kind));
    MockScenario s = plan_scenario();
    s.faults.add({c.kind, 3.0, 4.0, c.magnitude});
    Rig rig(s);
    rig.run_to(2.5);
    const State before = rig.state;
    Rig clean(plan_scenario());
    clean.run_to(3.5);
    rig.run_to(3.5);
    const State& during = rig.state;
    const State& reference = clean.state;
    switch (c.kind) {
      case FaultKind::CapacitiveDropout:
        CHECK_FALSE(during.capacitive.valid);
        break;
      case FaultKind::CapacitiveNoise:
        CHECK(during.capacitive.distance_m != reference.capacitive.distance_m);
        break;
      case FaultKind::CapacitiveBias:
        CHECK(during.capacitive.distance_m - reference.capacitive.distance_m == Approx(0.02).margin(1e-12));
        break;
      case FaultKind::CapacitiveStuck:
        CHECK(during.capacitive.stamp.ns < 3000000000);  // the reading taken just before the fault
        CHECK(during.capacitive.valid);
        CHECK(during.stamp.ns == 3500000000);  // the rest keeps going
        break;
      case FaultKind::FtSpike:
        CHECK(during.ft.force.norm() > 29);
        break;
      case FaultKind::FtDropout:
        CHECK_FALSE(during.ft.valid);
        CHECK(std::isnan(during.ft.force.x()));
        break;
      case FaultKind::FtSaturation:
        CHECK(during.ft.saturated);
        CHECK(during.ft.force.cwiseAbs().maxCoeff() <= 0.01);
        break;
      case FaultKind::MissedTicks:
        CHECK(during.sequence == before.sequence + 9);  // the last sample before 3 s (2.55 … 2.95 s)
        CHECK(during.stamp.ns == 2950000000);
        break;
      case FaultKind::EmergencyStop:
        CHECK(during.emergency_stop);
        CHECK_FALSE(reference.emergency_stop);
        break;
      case FaultKind::CommunicationFailure:
        CHECK(rig.tick() == ReturnType::Error);
        break;
      default:
        FAIL("unexpected kind");
    }
    rig.run_to(4.5);
    clean.run_to(4.5);
    if (c.kind == FaultKind::CommunicationFailure) {
      CHECK(rig.tick() == ReturnType::Error);  // it lasts until the component is reconfigured
      CHECK(rig.hardware.error() == CallbackReturn::Success);
      CHECK(rig.hardware.state() == LifecycleState::Unconfigured);
    } else {
      // After the window everything reads as without the fault (the noise streams are not shifted).
      CHECK(rig.state.capacitive.distance_m == clean.state.capacitive.distance_m);
      CHECK(rig.state.ft.force == clean.state.ft.force);
      CHECK(rig.state.stamp == clean.state.stamp);
      CHECK_FALSE(rig.state.emergency_stop);
    }
  }
}

TEST_CASE("control: the person's motion moves the arm about the shoulder", "[control]") {
  MockScenario s = plan_scenario();
  s.motion.kind = PersonMotionKind::Step;
  Rig rig(s);
  MockScenario still = plan_scenario();
  Rig reference(still);
  rig.run_to(3);
  reference.run_to(3);
  CHECK(rig.mock.truth().arm[1].p1 == reference.mock.truth().arm[1].p1);
  rig.run_to(8);
  reference.run_to(8);
  const TaperedCapsule<double>& a = rig.mock.truth().arm[1];
  const TaperedCapsule<double>& b = reference.mock.truth().arm[1];
  const Vec<double, 3> shoulder = rig.mock.truth().arm[0].p0;
  CHECK(shoulder == reference.mock.truth().arm[0].p0);
  // Rigid: same distance from the shoulder; turned by the step's 5 degrees.
  CHECK((a.p1 - shoulder).norm() == Approx((b.p1 - shoulder).norm()).epsilon(1e-12));
  const double angle =
      std::acos(std::clamp((a.p1 - shoulder).normalized().dot((b.p1 - shoulder).normalized()), -1.0, 1.0));
  CHECK(angle > 0.5 * toorad::kPi / 180);
  CHECK(angle <= 5 * toorad::kPi / 180 + 1e-9);
}

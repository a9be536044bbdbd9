#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

#include <toorad/body/arm_kinematics.hpp>
#include <toorad/body/arm_reach.hpp>
#include <toorad/body/gravity_torque.hpp>
#include <toorad/body/human_model.hpp>
#include <toorad/body/range_of_motion.hpp>
#include <toorad/body/wheelchair.hpp>
#include <toorad/cloth/sleeve.hpp>
#include <toorad/cloth/xpbd_cloth.hpp>
#include <toorad/dressing/held_sleeve.hpp>
#include <toorad/dressing/sleeve_labeller.hpp>

#include "body/body_test_support.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::deg;
using A = ArmAngles<double>;
using V3 = Vec<double, 3>;

namespace held_sleeve_test {

RangeOfMotion<double> forearm_window() {
  RangeOfMotion<double> rom;
  rom.forearm_elevation_tolerance_rad = deg(30);
  return rom;
}

/// A target the reach makes (upper arm raised forward, elbow bent ~100°) and one that needs the
/// upper arm swung back behind the body to start (upper arm low: the fist cannot get behind the
/// elbow's target place otherwise).
const A kReachable(deg(77), deg(20), deg(86), deg(102));
const A kSwingsBack(deg(53), deg(-8), deg(16), deg(94));

struct HeldScene {
  HumanModel<double> human;
  RangeOfMotion<double> rom = forearm_window();
  Wheelchair<double> chair{WheelchairDimensions<double>{}};
  ArmFeasibilityContext<double> context() const {
    ArmFeasibilityContext<double> ctx;
    ctx.human = &human;
    ctx.rom = &rom;
    ctx.wheelchair = &chair;
    return ctx;
  }
};

}  // namespace held_sleeve_test

using held_sleeve_test::kReachable;
using held_sleeve_test::kSwingsBack;

TEST_CASE("dressing: the sleeve is held past the elbow and the fist starts short of its opening", "[dressing][held]") {
  const held_sleeve_test::HeldScene scene;
  const HoldOutOptions<double> options;
  const ArmPose<double> target = toorad::test::pose_of(Side::Left, kReachable, scene.human);
  const TrajectoryPolicy<double> policy;
  const Iso3<double> X_WT = held_sleeve_pose(target, policy, options);
  // held_offset along the forearm from the elbow, the policy's height above it; x against the forearm.
  const V3 on_axis = target.elbow + options.held_offset * target.forearm_direction;
  CHECK((X_WT.translation() - on_axis).dot(target.forearm_direction) == Approx(0).margin(1e-12));
  CHECK((X_WT.translation() - on_axis).norm() == Approx(policy.height).epsilon(1e-12));
  CHECK((X_WT.linear().col(0) + target.forearm_direction).norm() < 1e-12);

  const ArmReach<double> reach = held_sleeve_reach(scene.human, Side::Left, kReachable, X_WT, options);
  const double fist_radius = scene.human.arm(Side::Left).fist_radius_m;
  const V3 tip_at_start = reach.fist_at(0) + fist_radius * reach.direction;
  CHECK((tip_at_start - X_WT.translation()).dot(reach.direction) == Approx(-options.lead).epsilon(1e-12));
  CHECK((reach.fist_at(reach.duration) - target.fist).norm() < 1e-12);
  CHECK(reach.duration == Approx(reach.travel / options.mean_speed).epsilon(1e-12));
}

TEST_CASE("dressing: a reach is checked all along its way", "[dressing][held]") {
  const held_sleeve_test::HeldScene scene;
  const HoldOutOptions<double> options;
  const TrajectoryPolicy<double> policy;
  auto check = [&](const A& a, const RangeOfMotion<double>& rom) {
    ArmFeasibilityContext<double> ctx = scene.context();
    ctx.rom = &rom;
    const Iso3<double> X_WT = held_sleeve_pose(toorad::test::pose_of(Side::Left, a, scene.human), policy, options);
    ArmFeasibilityOptions<double> checks;
    checks.hold_out = options;
    return check_held_reach(ctx, held_sleeve_reach(scene.human, Side::Left, a, X_WT, options), X_WT, checks);
  };
  const HeldReachCheck<double> good = check(kReachable, scene.rom);
  REQUIRE(good.feasible);
  // The effort is the time-mean of C_t along the reach: between its smallest and largest value,
  // and here below the end's (the folded arm has shorter lever arms).
  const Iso3<double> X_WT = held_sleeve_pose(toorad::test::pose_of(Side::Left, kReachable, scene.human), policy);
  const ArmReach<double> reach = held_sleeve_reach(scene.human, Side::Left, kReachable, X_WT, options);
  double lowest = 1, highest = 0;
  for (int k = 0; k <= 100; ++k) {
    ArmPose<double> pose;
    A angles;
    REQUIRE(arm_reach_pose(scene.human, reach, reach.duration * k / 100, pose, angles));
    lowest = std::min(lowest, torque_cost(scene.human, pose));
    highest = std::max(highest, torque_cost(scene.human, pose));
  }
  CHECK(good.effort > lowest);
  CHECK(good.effort < highest);
  CHECK(good.final_torque_cost == Approx(torque_cost(scene.human, toorad::test::pose_of(Side::Left, kReachable))));
  CHECK(good.effort < good.final_torque_cost);

  // The forearm window (±30°) is the dressing pose's: along the way the forearm may be steeper.
  const A steepening(deg(34), deg(-5), deg(88), deg(21));
  const Iso3<double> X_steep = held_sleeve_pose(toorad::test::pose_of(Side::Left, steepening, scene.human), policy);
  const ArmReach<double> steep_reach = held_sleeve_reach(scene.human, Side::Left, steepening, X_steep, options);
  double steepest = 0;
  for (int k = 0; k <= 100; ++k) {
    ArmPose<double> pose;
    A angles;
    REQUIRE(arm_reach_pose(scene.human, steep_reach, steep_reach.duration * k / 100, pose, angles));
    steepest = std::max(steepest, std::abs(elevation(pose.forearm_direction)));
  }
  INFO("steepest forearm along the reach " << steepest * 180 / kPi << "°");
  CHECK(steepest > deg(35));
  CHECK(check(steepening, scene.rom).feasible);
  RangeOfMotion<double> tight = scene.rom;  // the target itself outside the window: refused
  tight.forearm_elevation_tolerance_rad = deg(10);
  CHECK(check(steepening, tight).failed == ArmCheck::RangeOfMotion);

  // The joint box is the person's: a start behind the body (a2 < −10°) fails there, at t = 0.
  const HeldReachCheck<double> back = check(kSwingsBack, scene.rom);
  CHECK_FALSE(back.feasible);
  CHECK(back.failed == ArmCheck::RangeOfMotion);
  CHECK(back.failed_at == 0);
  CHECK(back.violation > deg(10));
  // With more shoulder extension allowed, that reach is possible.
  RangeOfMotion<double> loose = scene.rom;
  loose.lower[2] = deg(-90);
  loose.upper[3] = deg(150);
  CHECK(check(kSwingsBack, loose).failed != ArmCheck::RangeOfMotion);

  CHECK(toorad::test::invalid_argument_message([&] {
          HoldOutOptions<double> bad;
          bad.samples = 1;
          (void)held_sleeve_reach(scene.human, Side::Left, kReachable, X_WT, bad);
        }).find("HoldOutOptions.samples = 1") != std::string::npos);
}

TEST_CASE("dressing: a held sleeve's configuration is checked with its reach and costs its effort",
          "[dressing][held]") {
  const held_sleeve_test::HeldScene scene;
  ArmFeasibilityContext<double> ctx = scene.context();
  const ArmFeasibilityOptions<double> options;
  ArmPose<double> pose;
  SubtaskPath<double> path;
  const ArmFeasibility<double> pulled =
      check_arm_configuration(ctx, Side::Left, SubtaskKind::Forearm, kSwingsBack, options, &pose, &path);
  CHECK(pulled.feasible);  // a pull of that forearm is fine
  CHECK(path.count == 2);
  ctx.assistance = Assistance::HoldOut;
  const ArmFeasibility<double> held_back =
      check_arm_configuration(ctx, Side::Left, SubtaskKind::Forearm, kSwingsBack, options, &pose, &path);
  CHECK(held_back.failed == ArmCheck::RangeOfMotion);  // the reach into a held one is not
  const ArmFeasibility<double> held =
      check_arm_configuration(ctx, Side::Left, SubtaskKind::Forearm, kReachable, options, &pose, &path);
  REQUIRE(held.feasible);
  REQUIRE(path.count == 1);  // the held pose alone
  CHECK((path.waypoints[0].matrix() - held_sleeve_pose(pose, options.policy, options.hold_out).matrix()).norm() == 0);
  const Iso3<double> X_WT = path.waypoints[0];
  const HeldReachCheck<double> reach = check_held_reach(
      ctx, held_sleeve_reach(scene.human, Side::Left, kReachable, X_WT, options.hold_out), X_WT, options);
  CHECK(held.torque_cost == reach.effort);
  CHECK(held.torque_cost < torque_cost(scene.human, pose));
  // The stretch is measured at the held pose: an anchor far from it is refused.
  ctx.stretch_anchor = X_WT.translation() + Vec<double, 3>(0, 0.6, 0);
  CHECK(check_arm_configuration(ctx, Side::Left, SubtaskKind::Forearm, kReachable, options).failed ==
        ArmCheck::Stretch);
  ctx.stretch_anchor = X_WT.translation() + Vec<double, 3>(0, 0.3, 0);
  CHECK(check_arm_configuration(ctx, Side::Left, SubtaskKind::Forearm, kReachable, options).stretch_excess == 0);
}

TEST_CASE("dressing: the held sleeve goes on a bent arm reaching in and catches on a straight one",
          "[dressing][held]") {
  const held_sleeve_test::HeldScene scene;
  const SleeveLabeller<double> labeller(scene.human, scene.rom, scene.chair, Side::Left, SubtaskKind::Forearm, {}, {},
                                        {}, Assistance::HoldOut);
  ClothData<double> data(labeller.cloth_model());
  CHECK_FALSE(labeller.check(kReachable).has_value());
  const LabelledConfiguration<double> good = labeller.label(kReachable, data);
  CHECK(good.label == ConfigurationLabel::Success);
  CHECK(good.peak_force > 0);
  CHECK(good.peak_force < 5);
  const LabelledConfiguration<double> again = labeller.label(kReachable, data);  // deterministic
  CHECK(again.peak_force == good.peak_force);
  CHECK(again.force_cost == good.force_cost);
  // Arms that end nearly straight: the fist starts by the shoulder, the opening stalls on the arm
  // (each with its neighbours 2° up and down: a region, not a point).
  for (const A& straight : {A(deg(55), deg(12), deg(96), deg(4)), A(deg(-1), deg(-6), deg(84), deg(4))}) {
    for (double d : {-2.0, 0.0, 2.0}) {
      A a = straight;
      a[2] += deg(d);
      CAPTURE(a.coeffs().transpose() * 180 / kPi);
      CHECK(labeller.label(a, data).label == ConfigurationLabel::Caught);
    }
  }
  for (double d : {-2.0, 2.0}) {  // and the bent arm's neighbours succeed too
    A a = kReachable;
    a[2] += deg(d);
    CHECK(labeller.label(a, data).label == ConfigurationLabel::Success);
  }
  // A reach that must start behind the body is ruled out by the range of motion, without a trial.
  CHECK(labeller.check(kSwingsBack) == ConfigurationLabel::RangeOfMotion);
  CHECK(labeller.label(kSwingsBack, data).label == ConfigurationLabel::RangeOfMotion);
  // The pull's labeller trials the same target (the held one's reach checks do not apply to it).
  const SleeveLabeller<double> pull(scene.human, scene.rom, scene.chair, Side::Left, SubtaskKind::Forearm);
  CHECK_FALSE(pull.check(kSwingsBack).has_value());

  CHECK(toorad::test::invalid_argument_message([&] {
          SleeveLabeller<double>(scene.human, scene.rom, scene.chair, Side::Left, SubtaskKind::WholeArm, {}, {}, {},
                                 Assistance::HoldOut);
        }).find("hold_out is for the forearm subtask, not all") != std::string::npos);
  CHECK(parse_assistance("hold_out") == Assistance::HoldOut);
  CHECK(parse_assistance("pull") == Assistance::Pull);
  CHECK_FALSE(parse_assistance("hold").has_value());
}

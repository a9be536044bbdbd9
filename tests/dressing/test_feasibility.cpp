#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <toorad/body/arm_kinematics.hpp>
#include <toorad/body/gravity_torque.hpp>
#include <toorad/body/human_model.hpp>
#include <toorad/body/range_of_motion.hpp>
#include <toorad/body/self_collision.hpp>
#include <toorad/body/subtask.hpp>
#include <toorad/body/wheelchair.hpp>
#include <toorad/cloth/sleeve_outcome.hpp>
#include <toorad/core/parallel.hpp>
#include <toorad/core/progress.hpp>
#include <toorad/core/random.hpp>
#include <toorad/core/types.hpp>
#include <toorad/dressing/arm_feasibility.hpp>
#include <toorad/dressing/arm_grid.hpp>
#include <toorad/dressing/arm_seeds.hpp>
#include <toorad/dressing/stretch.hpp>
#include <toorad/dressing/trajectory_policy.hpp>
#include <toorad/neighbors/radius_classifier.hpp>

#include "body/body_test_support.hpp"
#include "support/alloc_guard.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::deg;
using toorad::test::kArmForward;
using V3 = Vec<double, 3>;
using A = ArmAngles<double>;
using V4 = Vec<double, 4>;

namespace {

struct Scene {
  HumanModel<double> human;
  RangeOfMotion<double> rom;
  Wheelchair<double> chair;
  ArmFeasibilityContext<double> ctx;
  Scene() {
    rom.forearm_elevation_tolerance_rad = deg(30);
    ctx.human = &human;
    ctx.rom = &rom;
    ctx.wheelchair = &chair;
  }
};

}  // namespace

TEST_CASE("dressing: a straight arm held forward is feasible at full torque cost", "[dressing]") {
  Scene s;
  const ArmFeasibility<double> f = check_arm_configuration(s.ctx, Side::Left, SubtaskKind::WholeArm, kArmForward);
  CHECK(f.feasible);
  CHECK(f.failed == ArmCheck::None);
  CHECK(f.torque_cost == Approx(1.0).epsilon(1e-12));  // the normalizer is this very pose's torque
  CHECK(f.stretch_excess == 0);
  CHECK(f.coarse_cost() == f.torque_cost);
}

TEST_CASE("dressing: each check fails with a graded violation", "[dressing]") {
  Scene s;
  SECTION("range of motion: outside the box by 10 degrees") {
    const ArmFeasibility<double> f =
        check_arm_configuration(s.ctx, Side::Left, SubtaskKind::WholeArm, A(0, 0, deg(110), 0));
    CHECK(f.failed == ArmCheck::RangeOfMotion);
    CHECK(f.violation == Approx(deg(10)));
  }
  SECTION("self-collision: the forearm folded into the chest, deeper when folded further") {
    const ArmFeasibility<double> f1 =
        check_arm_configuration(s.ctx, Side::Left, SubtaskKind::WholeArm, A(0, deg(70), 0, deg(90)));
    const ArmFeasibility<double> f2 =
        check_arm_configuration(s.ctx, Side::Left, SubtaskKind::WholeArm, A(0, deg(100), 0, deg(90)));
    INFO(to_string(f1.failed) << " " << f1.violation << " / " << to_string(f2.failed) << " " << f2.violation);
    CHECK(f1.failed == ArmCheck::SelfCollision);
    CHECK(f2.failed == ArmCheck::SelfCollision);
    CHECK(f2.violation > f1.violation);
    CHECK(f1.violation > 0);
  }
  SECTION("tool path: a policy that runs through the arm") {
    ArmFeasibilityOptions<double> o;
    o.policy.height = 0.02;
    const ArmFeasibility<double> f = check_arm_configuration(s.ctx, Side::Left, SubtaskKind::WholeArm, kArmForward, o);
    CHECK(f.failed == ArmCheck::ToolPath);
    CHECK(f.violation > 0.015);
  }
  SECTION("stretch: anchored at the right shoulder's top, the left arm forward is within the soft band") {
    s.ctx.stretch_anchor = shoulder_top(s.human, Side::Right);
    const ArmFeasibility<double> f = check_arm_configuration(s.ctx, Side::Left, SubtaskKind::WholeArm, kArmForward);
    ArmPose<double> pose;
    arm_forward_kinematics(s.human, pose, Side::Left, kArmForward);
    const SubtaskPath<double> path = subtask_path(pose, SubtaskKind::WholeArm);
    const double far = (path.waypoints[0].translation() - *s.ctx.stretch_anchor).norm();
    REQUIRE(far > 0.50);  // the start past the fist is beyond the hard limit
    CHECK(f.failed == ArmCheck::Stretch);
    CHECK(f.violation == Approx(far - 0.50).margin(1e-12));
    // The upper-arm subtask starts at the elbow: closer.
    const ArmFeasibility<double> g = check_arm_configuration(s.ctx, Side::Left, SubtaskKind::UpperArm, kArmForward);
    const double upper_far = (path.waypoints[1].translation() - *s.ctx.stretch_anchor).norm();
    CHECK(g.feasible == (upper_far <= 0.50));
    CHECK(g.stretch_excess == Approx(std::max(0.0, upper_far - 0.46)).margin(1e-12));
  }
  SECTION("sleeve map: the fraction of non-success neighbors") {
    RadiusNeighborsClassifier<double, 4> map(deg(7.5), Weights::Uniform, std::nullopt);
    Eigen::Matrix<double, 4, Eigen::Dynamic> points(4, 3);
    points.col(0) = kArmForward.coeffs() + V4(deg(1), 0, 0, 0);
    points.col(1) = kArmForward.coeffs() - V4(deg(1), 0, 0, 0);
    points.col(2) = kArmForward.coeffs() + V4(0, deg(30), 0, 0);  // far away
    map.fit(points, {int(SleeveOutcome::Success), int(SleeveOutcome::Caught), int(SleeveOutcome::Caught)});
    s.ctx.sleeve_map = &map;
    const ArmFeasibility<double> f = check_arm_configuration(s.ctx, Side::Left, SubtaskKind::WholeArm, kArmForward);
    CHECK(f.failed == ArmCheck::SleeveMap);
    CHECK(f.violation == Approx(0.5));
    // No neighbor: passes by default (the authors' rule), fails on request.
    const A elsewhere(deg(40), deg(20), deg(70), deg(10));
    CHECK(check_arm_configuration(s.ctx, Side::Left, SubtaskKind::WholeArm, elsewhere).failed != ArmCheck::SleeveMap);
    ArmFeasibilityOptions<double> strict;
    strict.empty_ball = EmptyBall::Reject;
    const ArmFeasibility<double> g =
        check_arm_configuration(s.ctx, Side::Left, SubtaskKind::WholeArm, elsewhere, strict);
    if (g.failed == ArmCheck::SleeveMap) CHECK(g.violation == 1.0);
    CHECK_FALSE(g.feasible);
  }
}

TEST_CASE("dressing: feasibility context validation names the field", "[dressing]") {
  Scene s;
  ArmFeasibilityContext<double> ctx = s.ctx;
  ctx.human = nullptr;
  CHECK(toorad::test::invalid_argument_message([&] {
          validate_arm_feasibility(ctx, {});
        }).find("ArmFeasibilityContext.human is null") != std::string::npos);
  ctx = s.ctx;
  ctx.stretch_anchor = V3(0, std::nan(""), 0);
  CHECK(toorad::test::invalid_argument_message([&] {
          validate_arm_feasibility(ctx, {});
        }).find("ArmFeasibilityContext.stretch_anchor = (0, nan, 0)") != std::string::npos);
  RadiusNeighborsClassifier<double, 4> unfitted(0.1, Weights::Uniform, std::nullopt);
  ctx = s.ctx;
  ctx.sleeve_map = &unfitted;
  CHECK(toorad::test::invalid_argument_message([&] {
          validate_arm_feasibility(ctx, {});
        }).find("sleeve_map is not fitted") != std::string::npos);
  CHECK(toorad::test::invalid_argument_message([&] {
          make_arm_grid<double>(A(), A(1, 1, 1, 1), 0);
        }).find("ArmGrid.step = 0") != std::string::npos);
  CHECK(toorad::test::invalid_argument_message([&] {
          make_arm_grid<double>(A(1, 1, 1, 1), A(), 0.1);
        }).find("ArmGrid box axis 0 = [1, 0]") != std::string::npos);
  FeasibleSet<double> empty;
  CHECK(toorad::test::invalid_argument_message([&] { feasible_seeds(empty); }).find("feasible set is empty") !=
        std::string::npos);
}

TEST_CASE("dressing: the paper's 2.5 degree grid over the default box", "[dressing]") {
  const RangeOfMotion<double> rom;
  const ArmGrid<double> grid = make_arm_grid(rom.lower, rom.upper, deg(2.5));
  CHECK(grid.counts == std::array<int, 4>{43, 45, 45, 55});
  CHECK(grid.size() == 4789125);
  CHECK(grid.point(0) == rom.lower);
  CHECK((grid.point(grid.size() - 1).coeffs() - rom.upper.coeffs()).norm() < 1e-12);
  CHECK((grid.point(1).coeffs() - rom.lower.coeffs() - V4(0, 0, 0, deg(2.5))).norm() < 1e-15);
}

TEST_CASE("dressing: grid search is exact and identical for any thread count", "[dressing]") {
  Scene s;
  const ArmGrid<double> grid = make_arm_grid(s.rom.lower, s.rom.upper, deg(10));
  const FeasibleSet<double> serial = feasible_grid(s.ctx, Side::Left, SubtaskKind::WholeArm, grid);
  ThreadPool pool(2);
  int reports = 0;
  const FeasibleSet<double> parallel =
      feasible_grid(s.ctx, Side::Left, SubtaskKind::WholeArm, grid, {}, &pool, [&](const ProgressEvent& e) {
        ++reports;
        CHECK(e.done <= e.total);
      });
  CHECK(reports >= 1);
  REQUIRE(serial.size() == parallel.size());
  CHECK((serial.configs - parallel.configs).norm() == 0);
  CHECK(serial.coarse_cost == parallel.coarse_cost);
  // Against a plain loop: the same points in grid order, and every point accounted for.
  std::vector<A> expected;
  std::int64_t rejected = 0;
  for (std::int64_t i = 0; i < grid.size(); ++i) {
    const ArmFeasibility<double> f = check_arm_configuration(s.ctx, Side::Left, SubtaskKind::WholeArm, grid.point(i));
    if (f.feasible) expected.push_back(grid.point(i));
    else ++rejected;
  }
  REQUIRE(serial.size() == static_cast<int>(expected.size()));
  for (int i = 0; i < serial.size(); ++i) CHECK(A(serial.configs.col(i)) == expected[static_cast<std::size_t>(i)]);
  std::int64_t sum = 0;
  for (std::int64_t r : serial.rejected) sum += r;
  CHECK(sum == rejected);
  CHECK(serial.evaluated == grid.size());
  CHECK(serial.size() > 0);
  CHECK(serial.rejected[static_cast<int>(ArmCheck::RangeOfMotion)] > 0);  // the forearm window
  CHECK(serial.rejected[static_cast<int>(ArmCheck::SelfCollision)] > 0);

  // Seeds: K-means centres snapped to feasible members, deterministic.
  const std::vector<A> seeds = feasible_seeds(serial);
  REQUIRE(seeds.size() == 3);
  for (const A& a : seeds) CHECK(check_arm_configuration(s.ctx, Side::Left, SubtaskKind::WholeArm, a).feasible);
  const std::vector<A> again = feasible_seeds(serial);
  CHECK(seeds == again);
  SeedOptions thin;
  thin.max_points = 10;  // thinned: still three distinct feasible seeds
  const std::vector<A> few = feasible_seeds(serial, thin);
  CHECK(few.size() == 3);
  CHECK(few[0] != few[1]);
}

TEST_CASE("dressing: checking a configuration allocates nothing", "[dressing][alloc]") {
  Scene s;
  RadiusNeighborsClassifier<double, 4> map(deg(7.5), Weights::Uniform, std::nullopt);
  Eigen::Matrix<double, 4, Eigen::Dynamic> points(4, 2);
  points.col(0) = kArmForward.coeffs();
  points.col(1) = kArmForward.coeffs() + V4(0, deg(20), 0, 0);
  map.fit(points, {0, 1});
  s.ctx.sleeve_map = &map;
  s.ctx.stretch_anchor = shoulder_top(s.human, Side::Right);
  Rng rng(7);
  std::vector<A> configs;
  for (int i = 0; i < 200; ++i) configs.push_back(toorad::test::random_arm_config(rng));
  long n = 0;
  int feasible = 0;
  {
    toorad::test::AllocScope scope;
    for (const A& a : configs)
      feasible += check_arm_configuration(s.ctx, Side::Left, SubtaskKind::UpperArm, a).feasible;
    n = scope.count();
  }
  CHECK(n == 0);
  CHECK(feasible >= 0);
}

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <toorad/cloth/xpbd_cloth.hpp>
#include <toorad/control/executor.hpp>
#include <toorad/control/hardware_interface.hpp>
#include <toorad/control/plan_execution.hpp>
#include <toorad/core/types.hpp>
#include <toorad/dressing/executable_plan.hpp>

#include "control/control_test_support.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::control_plan;
using toorad::test::control_problem;
using toorad::test::invalid_argument_message;
using toorad::test::kTick;

namespace {

// Hand-made hardware states at the plan's first goal: the controller sees only these.
struct Feed {
  State s;
  std::int64_t t = 0;
  // At the plan's goal `at`.
  explicit Feed(std::size_t at = 0) {
    const ExecutableSubtask& p = control_plan().subtasks[0];
    s.position[0] = p.robot[3];
    s.position.tail<7>() = p.joint_path[at];
    s.velocity.setZero();
    s.capacitive.distance_m = 0.045;
    s.capacitive.valid = true;
    s.ft.force = Vec<double, 3>(0, 0, 1);
    s.ft.torque.setZero();
    s.ft.valid = true;
  }
  // A fresh sample.
  const State& next() {
    t += kTick;
    s.stamp = s.capacitive.stamp = s.ft.stamp = Time{t};
    ++s.sequence;
    return s;
  }
};

struct Controller {
  std::unique_ptr<DressingExecutor> executor;
  Command command;
  explicit Controller(const ExecutorOptions& o = {})
      : executor(std::make_unique<DressingExecutor>(control_problem().robot, o)) {
    const ExecutableSubtask& p = control_plan().subtasks[0];
    executor->start(gripper_goals_in_base(p, executor->arm()), p.joint_path);
  }
  ExecutorTick tick(const State& s) { return executor->update(s.stamp, Duration{kTick}, s, command); }
  bool moving() const { return !command.arm_velocity.isZero(0); }
};

}  // namespace

TEST_CASE("control: no motion before the hand is within the trigger distance", "[control]") {
  Controller c;
  Feed f;
  f.s.capacitive.distance_m = 0.08;
  for (int k = 0; k < 10; ++k) {
    CHECK(c.tick(f.next()).phase == ExecutorPhase::WaitingForTrigger);
    CHECK_FALSE(c.moving());
  }
  f.s.capacitive.valid = false;
  f.s.capacitive.distance_m = kNaN;
  c.tick(f.next());
  CHECK(c.executor->phase() == ExecutorPhase::WaitingForTrigger);
  CHECK_FALSE(c.moving());
  f.s.capacitive = {0.049, true, Time{}};
  const ExecutorTick t = c.tick(f.next());
  CHECK(t.phase == ExecutorPhase::Tracking);
  CHECK(c.moving());
  CHECK(t.goal == 1);  // the robot starts at goal 0
}

TEST_CASE("control: the force stop latches in the first tick over the limit", "[control]") {
  Controller c;
  Feed f;
  c.tick(f.next());
  REQUIRE(c.moving());
  f.s.ft.force = Vec<double, 3>(0, 0, -15);  // exactly at the limit: not above it
  CHECK_FALSE(c.tick(f.next()).stopped_this_tick);
  f.s.ft.force = Vec<double, 3>(0, 9, -12.01);  // |F| = 15.008
  const ExecutorTick t = c.tick(f.next());
  CHECK(t.stopped_this_tick);
  CHECK(t.status == ExecutorStatus::ForceLimit);
  CHECK_FALSE(c.moving());
  // Zero command until reset, even when everything looks fine again.
  f.s.ft.force = Vec<double, 3>(0, 0, 1);
  for (int k = 0; k < 20; ++k) {
    CHECK(c.tick(f.next()).phase == ExecutorPhase::Stopped);
    CHECK_FALSE(c.moving());
  }
  c.executor->reset();
  CHECK(c.executor->phase() == ExecutorPhase::WaitingForTrigger);
  CHECK(c.executor->status() == ExecutorStatus::None);
  c.tick(f.next());
  CHECK(c.executor->phase() == ExecutorPhase::Tracking);
  CHECK(c.moving());
}

TEST_CASE("control: an invalid or saturated F/T reading and the run-stop stop at once", "[control]") {
  struct Case {
    const char* name;
    void (*corrupt)(State&);
    ExecutorStatus reason;
  };
  const Case cases[] = {
      {"dropout", [](State& s) { s.ft.valid = false; }, ExecutorStatus::ForceSensorInvalid},
      {"nan", [](State& s) { s.ft.force.x() = kNaN; }, ExecutorStatus::ForceSensorInvalid},
      {"saturated", [](State& s) { s.ft.saturated = true; }, ExecutorStatus::ForceSensorInvalid},
      {"estop", [](State& s) { s.emergency_stop = true; }, ExecutorStatus::EmergencyStop},
  };
  for (const Case& k : cases) {
    INFO(k.name);
    for (bool tracking : {false, true}) {
      Controller c;
      Feed f;
      if (!tracking) f.s.capacitive.distance_m = 0.09;
      c.tick(f.next());
      CHECK(c.executor->phase() == (tracking ? ExecutorPhase::Tracking : ExecutorPhase::WaitingForTrigger));
      k.corrupt(f.s);
      const ExecutorTick t = c.tick(f.next());
      CHECK(t.stopped_this_tick);
      CHECK(t.status == k.reason);
      CHECK_FALSE(c.moving());
    }
  }
}

TEST_CASE("control: stale data holds the arm and stops on the third stale tick", "[control]") {
  for (const char* which : {"joints", "ft", "capacitive"}) {
    INFO(which);
    Controller c;
    Feed f;
    c.tick(f.next());
    REQUIRE(c.moving());
    const std::string w = which;
    for (int k = 1; k <= 3; ++k) {
      // Time goes on; only one source freezes.
      State s = f.next();
      if (w == "joints") --f.s.sequence, s.sequence = f.s.sequence;
      if (w == "ft") s.ft.stamp = Time{f.t - k * kTick};
      if (w == "capacitive") s.capacitive.stamp = Time{f.t - k * kTick};
      const ExecutorTick t = c.tick(s);
      CHECK(t.stale);
      CHECK_FALSE(c.moving());
      CHECK(t.stopped_this_tick == (k == 3));
    }
    CHECK(c.executor->status() == ExecutorStatus::StaleData);
  }
  // Two stale ticks and fresh data again: tracking goes on.
  Controller c;
  Feed f;
  c.tick(f.next());
  c.tick(f.s);
  c.tick(f.s);
  CHECK(c.executor->phase() == ExecutorPhase::Tracking);
  c.tick(f.next());
  CHECK(c.moving());
}

TEST_CASE("control: without a capacitive reading the arm holds and then stops", "[control]") {
  ExecutorOptions o;
  o.capacitive_timeout_ticks = 5;
  Controller c(o);
  Feed f;
  c.tick(f.next());
  REQUIRE(c.moving());
  f.s.capacitive.valid = false;
  f.s.capacitive.distance_m = kNaN;
  for (int k = 1; k <= 5; ++k) {
    const ExecutorTick t = c.tick(f.next());
    CHECK_FALSE(c.moving());
    CHECK(t.stopped_this_tick == (k == 5));
  }
  CHECK(c.executor->status() == ExecutorStatus::CapacitiveLost);
}

TEST_CASE("control: the distance servo approaches when far and backs off twice as fast when close", "[control]") {
  const ExecutorOptions o;
  auto step_z = [&](double d) {
    Controller c(o);
    Feed f(10);  // mid-path, away from the arm's reach limits
    c.tick(f.next());
    f.s.capacitive.distance_m = d;
    const ExecutorTick t = c.tick(f.next());
    CHECK_FALSE(t.ik_failed);
    return t.step_G.z();
  };
  CHECK(step_z(0.052) == 0);  // in the dead band
  CHECK(step_z(0.047) == 0);
  CHECK(step_z(0.09) < 0);  // toward the arm (−z)
  CHECK(step_z(0.02) > 0);  // away
}

TEST_CASE("control: the distance step is the gain times the error and doubled when too close", "[control]") {
  ExecutorOptions o;
  o.joint_speed_limit = 100;  // no scaling by the executor's limit (the URDF's still applies)
  o.distance_gain = 0.2;
  auto step_z = [&](double d) {
    Controller c(o);
    Feed f(10);
    c.tick(f.next());
    f.s.capacitive.distance_m = d;
    const ExecutorTick t = c.tick(f.next());
    CHECK_FALSE(t.ik_failed);
    return t.step_G.z();
  };
  CHECK(step_z(0.07) == Approx(-0.2 * 0.02).margin(1e-12));
  CHECK(step_z(0.03) == Approx(2 * 0.2 * 0.02).margin(1e-12));
  CHECK(step_z(-1.0) == Approx(2 * 0.2 * 0.05).margin(1e-12));  // the error is clamped at -0.05 m
}

TEST_CASE("control: a sleeve held out is held still for its time and then completes", "[control][held]") {
  const ExecutableSubtask& p = control_plan().subtasks[0];
  DressingExecutor executor(control_problem().robot, ExecutorOptions{});
  const std::vector<Iso3<double>> goals = gripper_goals_in_base(p, executor.arm());
  const std::vector<Iso3<double>> held(goals.begin(), goals.begin() + 1);
  const std::vector<ChainConfig<double>> joints(p.joint_path.begin(), p.joint_path.begin() + 1);
  executor.start(held, joints, 1.0);  // 20 ticks at 20 Hz
  CHECK(executor.phase() == ExecutorPhase::Holding);
  Feed f;
  f.s.capacitive = {0.20, true, Time{}};  // no trigger needed: the person is not there yet
  Command command;
  for (int k = 1; k < 20; ++k) {
    const State& s = f.next();
    CHECK(executor.update(s.stamp, Duration{kTick}, s, command).phase == ExecutorPhase::Holding);
    CHECK(command.arm_velocity.isZero(0));
  }
  const State& last = f.next();
  CHECK(executor.update(last.stamp, Duration{kTick}, last, command).phase == ExecutorPhase::Done);
  CHECK(executor.status() == ExecutorStatus::Completed);
  CHECK(executor.goal() == 0);

  // Still supervised: the force limit stops the hold, and so does an arm closer than
  // hold_min_distance_m (with the retreat, straight up).
  executor.start(held, joints, 1.0);
  f.s.ft.force = Vec<double, 3>(0, 0, 16);
  CHECK(executor.update(f.next().stamp, Duration{kTick}, f.s, command).status == ExecutorStatus::ForceLimit);
  f.s.ft.force = Vec<double, 3>(0, 0, 1);
  executor.start(held, joints, 1.0);
  f.s.capacitive.distance_m = 0.015;
  const ExecutorTick close = executor.update(f.next().stamp, Duration{kTick}, f.s, command);
  CHECK(close.status == ExecutorStatus::TooClose);
  CHECK(close.stopped_this_tick);
  CHECK(executor.retreating());
  CHECK(std::string(to_string(ExecutorStatus::TooClose)) == "too_close");
  CHECK(std::string(to_string(ExecutorPhase::Holding)) == "holding");

  CHECK_THROWS_WITH(executor.start(goals, p.joint_path, 1.0), Catch::Contains("a held sleeve has one goal"));
  CHECK_THROWS_WITH(executor.start(held, joints, -1.0), Catch::Contains("hold_s = -1"));
}

TEST_CASE("control: a timeout from the runner latches like any stop", "[control]") {
  Controller c;
  Feed f;
  c.tick(f.next());
  c.executor->stop(ExecutorStatus::Timeout);
  c.tick(f.next());
  CHECK_FALSE(c.moving());
  CHECK(c.executor->status() == ExecutorStatus::Timeout);
}

TEST_CASE("control: bad executor options and goals name their field", "[control]") {
  ExecutorOptions o;
  o.kp = -1;
  CHECK(invalid_argument_message([&] {
          DressingExecutor(control_problem().robot, o);
        }).find("ExecutorOptions.kp = -1") != std::string::npos);
  o = ExecutorOptions{};
  o.rate_hz = 0;
  CHECK(invalid_argument_message([&] { validate_executor_options(o); }).find("rate_hz = 0") != std::string::npos);
  o = ExecutorOptions{};
  o.max_stale_ticks = -1;
  CHECK(invalid_argument_message([&] { validate_executor_options(o); }).find("max_stale_ticks = -1") !=
        std::string::npos);
  o = ExecutorOptions{};
  o.ik_failures_before_recovery = o.max_ik_failures;
  CHECK(invalid_argument_message([&] {
          validate_executor_options(o);
        }).find("ik_failures_before_recovery = 40: must be >= 1 and < max_ik_failures (40)") != std::string::npos);
  o = ExecutorOptions{};
  o.max_recovery_joint_step = 4;
  CHECK(invalid_argument_message([&] { validate_executor_options(o); }).find("max_recovery_joint_step = 4") !=
        std::string::npos);
  o = ExecutorOptions{};
  o.replan_joint_step = kNaN;
  CHECK(invalid_argument_message([&] { validate_executor_options(o); }).find("replan_joint_step = nan") !=
        std::string::npos);
  auto executor = std::make_unique<DressingExecutor>(control_problem().robot);
  const std::vector<Iso3<double>> none;
  CHECK(invalid_argument_message([&] { executor->start(none); }).find("0 goals") != std::string::npos);
  std::vector<Iso3<double>> goals(2, Iso3<double>::Identity());
  goals[1].linear() *= 2;
  CHECK(invalid_argument_message([&] { executor->start(goals); }).find("goal 1 has no rotation matrix") !=
        std::string::npos);
  goals[1] = Iso3<double>::Identity();
  goals[0].translation().x() = kNaN;
  CHECK(invalid_argument_message([&] { executor->start(goals); }).find("goal 0 is not finite") != std::string::npos);
  goals[0] = Iso3<double>::Identity();
  const std::vector<Vec<double, 7>> joints(3, Vec<double, 7>::Zero());
  CHECK(invalid_argument_message([&] { executor->start(goals, joints); }).find("3 planned joint vectors for 2 goals") !=
        std::string::npos);
  const std::vector<Iso3<double>> too_many(DressingExecutor::kMaxGoals + 1, Iso3<double>::Identity());
  const std::vector<Vec<double, 7>> joints_for_all(too_many.size(), Vec<double, 7>::Zero());
  CHECK(invalid_argument_message([&] {
          executor->start(too_many, joints_for_all);
        }).find("129 goals, expected 1 to 128") != std::string::npos);
  CHECK(executor->phase() == ExecutorPhase::Idle);
}

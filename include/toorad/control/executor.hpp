#pragma once
/// @file
/// The dressing executor: the authors' 20 Hz Cartesian PD controller (their public code,
/// hrl-assistive's hrl_dressing package) with a safety supervisor, written as a controller that
/// sees only the hardware interface's State and writes a Command, tick by tick, on the caller's
/// clock.
///
/// Each tick, in this order:
///  1. Supervisor (latches a stop in the same tick): run-stop pressed; F/T reading invalid or
///     saturated; |F| above the force limit (15 N); more than `max_stale_ticks` consecutive ticks of
///     stale data (joint-state sequence, F/T stamp or capacitive stamp not advancing). While data is
///     stale (up to that limit) the arm holds.
///  2. Start trigger: no motion until a valid capacitive reading is within trigger_distance_m.
///  3. Tracking: the gripper goal's position error in the current gripper frame G (the tool link
///     turned so that its z is the sleeve tool frame's: control_pose) with its z zeroed,
///     capped at max_step_m, drives Δp = Kp e + Kd (e − e_prev) in G's x/y; the capacitive reading
///     holds distance_target_m along G's z (the arm lies along −z) outside a dead band (an error
///     below −0.05 m is clamped; moving away is doubled, as the authors did); the orientation turns
///     by Kp · orientation_gain × the error angle. The step's pose goes through the robot's IK
///     (RobotArm: the PR2's closed form, a robot file's generic IK) at values of a 7-joint arm's free
///     joint (the PR2's upper-arm roll) near the current one (the arm's redundancy; a 6-joint arm
///     has none: the solution from the current joints): of the solutions that move no joint far,
///     the one farthest from the joint limits wins (see choose_ik); a step out of reach is
///     retried as its planar part alone, then its distance part alone. The joint velocities reach
///     the solution in one nominal period, scaled down together to the joint speed limit. A goal is reached at a planar
///     error below 2 cm and 5°; the last goal ends the subtask with success.
///  Never blind: with the capacitive reading invalid the arm holds (no planar motion, no approach)
///  and, after capacitive_timeout_ticks, stops.
///
/// Recovery from an IK failure: when the person's motion takes the current goal out of the arm's
/// reach from its configuration (a joint at its limit: no step of the tracking has an IK solution
/// near the current joints), after ik_failures_before_recovery failed ticks the executor looks for
/// another way to the goal — the goal at the servo's height (its planar position in G, the tool's
/// current distance along G's z, its orientation):
///  1. the goal's other IK solutions (the whole free-joint sweep) within
///     max_recovery_joint_step of the current joints: the nearest one;
///  2. else (or when that goal fails again) a local re-plan: the layered IK graph of the remaining
///     goals (up to kReplanLayers) at the servo's height from where the arm is — layer 0's nodes
///     within max_recovery_joint_step of the current joints, consecutive nodes within
///     replan_joint_step of each other (TOORAD's path rule), each node valued by its margin to the
///     joint limits — whose best path gives the first goal's solution and the free-joint values
///     (upper-arm rolls) the tracking then steers to.
/// Either way the arm moves to the chosen solution in joint space at the joint speed limit
/// ("reconfiguring"), supervised as tracking is (force, stale data, run-stop; holding while the
/// capacitive reading is invalid), and aborted if the reading falls below half the distance target
/// or the move outlasts twice its time at the speed limit; then tracking resumes. Each goal gets
/// each kind of recovery at most once; every attempt is recorded (recoveries(): when, which goal,
/// by what, how far the joints moved), including one that found nothing, after which the failure
/// count goes on to max_ik_failures and the IkFailure stop. No goal is ever skipped.
///
/// Retreat: after a force stop or a lost capacitive reading the gripper backs away, as a careful
/// caregiver would, before it holds: along the reverse of its last commanded step, with any
/// component toward the arm (G's −z) removed (straight along +z if it had not moved), orientation
/// held, by retreat_distance_m at most at retreat_speed_m_s at most, through the same IK and joint
/// speed limit as tracking. The retreat ends early, and the arm holds, as soon as backing away
/// raises the force (a valid |F| more than retreat_force_rise_n above the smallest read since the
/// stop), a reading turns invalid or stale, the run-stop is pressed or the step is out of reach.
/// Any other stop (run-stop, invalid or stale data, IK failure, hardware error, timeout) holds at
/// once. After a latched stop and its retreat the command is zero until reset(), which re-anchors
/// to the measured pose (no old reference is replayed) and waits for a valid reading within the
/// servo's band before moving again.

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "toorad/control/hardware_interface.hpp"
#include "toorad/control/pr2_arm.hpp"
#include "toorad/control/robot_arm.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/ik_graph/layered_graph.hpp"
#include "toorad/robot/pr2_model.hpp"

namespace toorad {

/// Why the executor stopped.
enum class ExecutorStatus {
  None,                ///< still running (or waiting)
  Completed,           ///< the final goal was reached
  ForceLimit,          ///< |F| above the force limit
  ForceSensorInvalid,  ///< the F/T reading was invalid (dropout, NaN) or saturated
  EmergencyStop,       ///< the run-stop was pressed
  StaleData,           ///< feedback did not advance for more than max_stale_ticks
  CapacitiveLost,      ///< no valid capacitive reading for capacitive_timeout_ticks while tracking
  IkFailure,           ///< no IK solution for max_ik_failures consecutive ticks
  HardwareError,       ///< read() or write() returned Error (communication failure)
  Timeout,             ///< the subtask's time budget ran out (the runner's)
  TooClose,            ///< holding a sleeve out, the capacitive reading fell below hold_min_distance_m
};

constexpr const char* to_string(ExecutorStatus r) noexcept {
  switch (r) {
    case ExecutorStatus::None:
      return "none";
    case ExecutorStatus::Completed:
      return "completed";
    case ExecutorStatus::ForceLimit:
      return "force_limit";
    case ExecutorStatus::ForceSensorInvalid:
      return "force_sensor_invalid";
    case ExecutorStatus::EmergencyStop:
      return "emergency_stop";
    case ExecutorStatus::StaleData:
      return "stale_data";
    case ExecutorStatus::CapacitiveLost:
      return "capacitive_lost";
    case ExecutorStatus::IkFailure:
      return "ik_failure";
    case ExecutorStatus::HardwareError:
      return "hardware_error";
    case ExecutorStatus::Timeout:
      return "timeout";
    case ExecutorStatus::TooClose:
      return "too_close";
  }
  return "?";
}

/// Where the executor is.
enum class ExecutorPhase { Idle, WaitingForTrigger, Tracking, Reconfiguring, Holding, Stopped, Done };

constexpr const char* to_string(ExecutorPhase p) noexcept {
  switch (p) {
    case ExecutorPhase::Idle:
      return "idle";
    case ExecutorPhase::WaitingForTrigger:
      return "waiting";
    case ExecutorPhase::Tracking:
      return "tracking";
    case ExecutorPhase::Reconfiguring:
      return "reconfiguring";
    case ExecutorPhase::Holding:
      return "holding";
    case ExecutorPhase::Stopped:
      return "stopped";
    case ExecutorPhase::Done:
      return "done";
  }
  return "?";
}

/// How the executor got past an IK failure (see the file comment).
enum class RecoveryKind {
  IkSolution,  ///< another IK solution of the goal near the current joints
  Replan,      ///< a local re-plan of the remaining goals from the current joints
  None,        ///< neither found a way: the failure count goes on
};

/// "ik_solution", "replan" or "none".
constexpr const char* to_string(RecoveryKind k) noexcept {
  switch (k) {
    case RecoveryKind::IkSolution:
      return "ik_solution";
    case RecoveryKind::Replan:
      return "replan";
    case RecoveryKind::None:
      return "none";
  }
  return "?";
}

/// One attempt to get past an IK failure.
struct ExecutorRecovery {
  double t_s = 0;                        ///< when (the tick's time) [s]
  int goal = 0;                          ///< the goal the arm could not reach
  RecoveryKind by = RecoveryKind::None;  ///< what got past it
  double joint_change_rad = 0;           ///< the largest joint change of the reconfiguration [rad]
  int replanned_goals = 0;               ///< goals the re-plan's path reaches (Replan only)
};

/// The controller's parameters (defaults: the authors' executor and toorad's safety limits, docs/control.md).
struct ExecutorOptions {
  double rate_hz = 20;              ///< nominal control rate
  double kp = 0.14, kd = 0.1;       ///< PD gains on the planar error
  double max_step_m = 0.04;         ///< the planar error's norm is capped here [m]
  double orientation_gain = 0.5;    ///< orientation step = kp × this × error angle
  double distance_target_m = 0.05;  ///< capacitive distance held along G's z [m]
  double distance_dead_band_m = 0.005;
  double distance_gain = 0.5;           ///< fraction of the distance error corrected per tick
  double min_distance_error_m = -0.05;  ///< closer-than-target errors are clamped here [m]
  double trigger_distance_m = 0.05;     ///< motion starts when the reading is this close [m]
  double force_limit_n = 15;            ///< stop when |F| exceeds this [N]
  int max_stale_ticks = 2;              ///< stop when data is stale for more ticks than this
  int capacitive_timeout_ticks = 40;    ///< stop after this many ticks without a valid reading
  int max_ik_failures = 40;             ///< stop after this many consecutive IK failures
  /// Recover (file comment) after this many consecutive IK failures: a quarter second, longer
  /// than the one-tick failures of a step that the next tick's smaller error resolves.
  int ik_failures_before_recovery = 5;
  bool recover_with_ik_solutions = true;  ///< recovery 1: the goal's other IK solutions
  bool recover_with_replan = true;        ///< recovery 2: a local re-plan of the remaining goals
  /// The largest joint change a recovery's reconfiguration may make: 60°, three seconds at the
  /// joint speed limit [rad].
  double max_recovery_joint_step = 60 * kPi / 180;
  /// The re-plan's rule between the solutions of consecutive goals: TOORAD's 40° on every joint
  /// but the continuous ones, as the plan's paths were built [rad].
  double replan_joint_step = 40 * kPi / 180;
  double goal_tolerance_m = 0.02;  ///< planar error to count a goal as reached [m]
  double goal_tolerance_rad = 5 * kPi / 180;
  double joint_speed_limit = 20 * kPi / 180;  ///< per joint [rad/s] (the authors' ≤ 20°/s)
  double max_joint_step = 0.5;  ///< IK solutions farther than this from the current joints are refused [rad]
  /// Retreat after a force or capacitive stop (file comment); 0 disables it. 2 cm: beyond the
  /// capacitive servo's ±5 mm band and the gripper jaw's reach into the sleeve, small against the
  /// 5 cm stand-off so the sleeve stays on the arm [m].
  double retreat_distance_m = 0.02;
  /// 2 cm/s: a third of the tracking's usual speed, so the 2 cm take a second [m/s].
  double retreat_speed_m_s = 0.02;
  /// A rise of |F| above its smallest value since the stop that ends the retreat [N]: ten times
  /// the mock's F/T noise (~0.1 N), so a rise this large is the force's, not the noise's.
  double retreat_force_rise_n = 1;
  /// Holding a sleeve out (start with hold_s > 0), a valid capacitive reading below this stops
  /// the hold (TooClose) and retreats: the person's arm is about to touch the gripper [m].
  double hold_min_distance_m = 0.02;
};

/// @throws InvalidArgument naming the field unless every value is finite and in range.
inline void validate_executor_options(const ExecutorOptions& o) {
  const char* owner = "ExecutorOptions";
  check_positive(owner, "rate_hz", o.rate_hz);
  check_positive(owner, "max_step_m", o.max_step_m);
  check_positive(owner, "distance_target_m", o.distance_target_m);
  check_positive(owner, "trigger_distance_m", o.trigger_distance_m);
  check_positive(owner, "force_limit_n", o.force_limit_n);
  check_positive(owner, "goal_tolerance_m", o.goal_tolerance_m);
  check_positive(owner, "goal_tolerance_rad", o.goal_tolerance_rad);
  check_positive(owner, "joint_speed_limit", o.joint_speed_limit);
  check_positive(owner, "max_joint_step", o.max_joint_step);
  check_nonnegative(owner, "kp", o.kp);
  check_nonnegative(owner, "kd", o.kd);
  check_nonnegative(owner, "orientation_gain", o.orientation_gain);
  check_nonnegative(owner, "distance_dead_band_m", o.distance_dead_band_m);
  check_nonnegative(owner, "distance_gain", o.distance_gain);
  check_nonnegative(owner, "retreat_distance_m", o.retreat_distance_m);
  check_positive(owner, "retreat_speed_m_s", o.retreat_speed_m_s);
  check_positive(owner, "retreat_force_rise_n", o.retreat_force_rise_n);
  check_nonnegative(owner, "hold_min_distance_m", o.hold_min_distance_m);
  TOORAD_CHECK(o.retreat_distance_m <= 0.2, "ExecutorOptions.retreat_distance_m = ", o.retreat_distance_m,
               ": must be <= 0.2");
  TOORAD_CHECK(std::isfinite(o.min_distance_error_m) && o.min_distance_error_m < 0,
               "ExecutorOptions.min_distance_error_m = ", o.min_distance_error_m, ": must be finite and < 0");
  TOORAD_CHECK(o.max_stale_ticks >= 0, "ExecutorOptions.max_stale_ticks = ", o.max_stale_ticks, ": must be >= 0");
  TOORAD_CHECK(o.capacitive_timeout_ticks >= 1,
               "ExecutorOptions.capacitive_timeout_ticks = ", o.capacitive_timeout_ticks, ": must be >= 1");
  TOORAD_CHECK(o.max_ik_failures >= 1, "ExecutorOptions.max_ik_failures = ", o.max_ik_failures, ": must be >= 1");
  TOORAD_CHECK(o.ik_failures_before_recovery >= 1 && o.ik_failures_before_recovery < o.max_ik_failures,
               "ExecutorOptions.ik_failures_before_recovery = ", o.ik_failures_before_recovery,
               ": must be >= 1 and < max_ik_failures (", o.max_ik_failures, ")");
  check_positive(owner, "max_recovery_joint_step", o.max_recovery_joint_step);
  check_positive(owner, "replan_joint_step", o.replan_joint_step);
  TOORAD_CHECK(o.max_recovery_joint_step <= kPi,
               "ExecutorOptions.max_recovery_joint_step = ", o.max_recovery_joint_step, ": must be <= pi");
}

/// What one tick did (for traces and tests).
struct ExecutorTick {
  ExecutorPhase phase = ExecutorPhase::Idle;     ///< after the tick
  ExecutorStatus status = ExecutorStatus::None;  ///< the latched reason (None while running)
  bool stopped_this_tick = false;
  bool stale = false;  ///< the data of this tick was stale
  bool ik_failed = false;
  bool retreating = false;                         ///< the tick commanded a retreat step
  int goal = 0;                                    ///< the goal being tracked after the tick
  double planar_error_m = kNaN;                    ///< to the goal, before the step
  double force_n = kNaN;                           ///< |F| read (NaN if invalid)
  Vec<double, 3> step_G = Vec<double, 3>::Zero();  ///< commanded Cartesian step in G [m]
};

/// The executor (see the file comment). Holds the goals of one subtask in a fixed-size array.
class DressingExecutor {
 public:
  static constexpr int kMaxGoals = 128;
  /// The local re-plan's horizon (goals) and nodes kept per goal (evenly over the roll sweep).
  static constexpr int kReplanLayers = 32;
  static constexpr int kReplanNodes = 256;

  /// The executor of `arm` (its own copy: clone()).
  /// @throws InvalidArgument from validate_executor_options.
  /// Allocation: the arm's copy and the re-plan's workspace (kReplanLayers × kReplanNodes joint
  /// vectors, ~460 KB).
  explicit DressingExecutor(const RobotArm& arm, const ExecutorOptions& options = {})
      : arm_(arm.clone()), options_(options) {
    validate_executor_options(options);
    replan_nodes_.resize(static_cast<std::size_t>(kReplanLayers * kReplanNodes));
    replan_ws_.reserve(kReplanLayers, static_cast<std::size_t>(kReplanLayers * kReplanNodes));
    for (int i = 0; i < 7; ++i)
      arm_continuous_[static_cast<std::size_t>(i)] = arm_->continuous()[static_cast<std::size_t>(i + 1)];
    X_GC_.linear() = arm_->R_GC();
    X_CG_ = X_GC_.inverse();
  }
  /// The executor of the built-in PR2 (Pr2Arm).
  explicit DressingExecutor(const Pr2Model<double>& robot, const ExecutorOptions& options = {})
      : DressingExecutor(Pr2Arm(robot), options) {}

  const RobotArm& arm() const noexcept { return *arm_; }
  const ExecutorOptions& options() const noexcept { return options_; }

  /// Loads a subtask: its tool-link goals X_BG (the PR2's r_gripper_tool_frame in base_footprint),
  /// in order, and optionally the planned arm joints per goal (their free joint, the PR2's
  /// upper-arm roll, breaks ties when the executor resolves a 7-joint arm's redundancy), and waits
  /// for the trigger.
  /// `planned_joints`: a vector of arm joint vectors of the arm's RobotArm::arm_size() entries
  /// (Vec<double, 7>, VecX or ChainConfig).
  /// With hold_s > 0 the subtask is a sleeve held out (dressing/held_sleeve.hpp): the arm is at
  /// its one goal already (as every subtask starts at its first goal's joints) and holds still
  /// for hold_s while the person reaches in — no trigger, no tracking; the supervisor watches as
  /// in tracking (run-stop, F/T validity and the force limit, stale data), and a valid capacitive
  /// reading below hold_min_distance_m stops it (TooClose) with the retreat; then Completed.
  /// @throws InvalidArgument unless 1 ≤ count ≤ kMaxGoals, every pose is finite and rigid, and
  ///         the planned joints (if any) are finite, arm_size() long, one vector per goal; and
  ///         unless 0 ≤ hold_s ≤ 600 (finite) with one goal when > 0.
  template <class Goals, class Joints = std::vector<Vec<double, 7>>>
  void start(const Goals& goals_B, const Joints& planned_joints = {}, double hold_s = 0) {
    const std::size_t n = goals_B.size();
    TOORAD_CHECK(std::isfinite(hold_s) && hold_s >= 0 && hold_s <= 600, "DressingExecutor::start: hold_s = ", hold_s,
                 ": must be in [0, 600] s");
    TOORAD_CHECK(hold_s == 0 || n == 1, "DressingExecutor::start: a held sleeve has one goal, not ", n);
    TOORAD_CHECK(n >= 1 && n <= static_cast<std::size_t>(kMaxGoals), "DressingExecutor::start: ", n,
                 " goals, expected 1 to ", kMaxGoals);
    TOORAD_CHECK(planned_joints.empty() || planned_joints.size() == n,
                 "DressingExecutor::start: ", planned_joints.size(), " planned joint vectors for ", n, " goals");
    for (std::size_t i = 0; i < planned_joints.size(); ++i) {
      TOORAD_CHECK(planned_joints[i].size() == arm_->arm_size(), "DressingExecutor::start: planned joints of goal ", i,
                   ": ", planned_joints[i].size(), " joints, the arm has ", arm_->arm_size());
      TOORAD_CHECK(planned_joints[i].allFinite(), "DressingExecutor::start: planned joints of goal ", i,
                   " are not finite");
      if (arm_->free_joint() >= 0) planned_roll_[i] = planned_joints[i][arm_->free_joint() - 1];
    }
    has_plan_ = !planned_joints.empty();
    for (std::size_t i = 0; i < n; ++i) {
      const Iso3<double>& X = goals_B[i];
      TOORAD_CHECK(X.matrix().allFinite(), "DressingExecutor::start: goal ", i, " is not finite");
      TOORAD_CHECK((X.linear().transpose() * X.linear() - Mat<double, 3, 3>::Identity()).norm() < 1e-6,
                   "DressingExecutor::start: goal ", i, " has no rotation matrix");
      goals_[i] = X * X_GC_;  // the servo's frame (see control_pose)
    }
    goal_count_ = static_cast<int>(n);
    goal_ = 0;
    status_ = ExecutorStatus::None;
    phase_ = hold_s > 0 ? ExecutorPhase::Holding : ExecutorPhase::WaitingForTrigger;
    hold_ticks_left_ = hold_s > 0 ? static_cast<int>(std::ceil(hold_s * options_.rate_hz - 1e-9)) : 0;
    clear_counters();
    have_sample_ = false;
    resuming_ = false;
    retreat_left_m_ = retreat_done_m_ = 0;
    recovery_count_ = 0;
    ik_solution_goal_ = replan_goal_ = -1;
    last_ft_stamp_ = last_capacitive_stamp_ = Time{std::numeric_limits<std::int64_t>::min()};
  }

  ExecutorPhase phase() const noexcept { return phase_; }
  ExecutorStatus status() const noexcept { return status_; }
  int goal() const noexcept { return goal_; }
  int goal_count() const noexcept { return goal_count_; }

  /// Latches a stop from outside (the runner's hardware error or timeout): no retreat, and a
  /// retreat under way ends. Allocation: none.
  void stop(ExecutorStatus reason) noexcept {
    retreat_left_m_ = 0;
    if (phase_ == ExecutorPhase::Stopped || phase_ == ExecutorPhase::Done) return;
    status_ = reason;
    phase_ = ExecutorPhase::Stopped;
  }

  /// Whether a retreat is under way (stopped, still backing away: keep ticking).
  bool retreating() const noexcept { return phase_ == ExecutorPhase::Stopped && retreat_left_m_ > 0; }
  /// How far the retreat of this subtask has commanded the gripper [m].
  double retreat_m() const noexcept { return retreat_done_m_; }
  /// The recovery attempts of this subtask, in order (see the file comment).
  int recovery_count() const noexcept { return recovery_count_; }
  const ExecutorRecovery& recovery(int i) const noexcept { return recoveries_[static_cast<std::size_t>(i)]; }
  /// The most ticks a retreat lasts: twice those at the speed limit (the joint speed limit may
  /// slow it), plus one.
  int max_retreat_ticks() const noexcept {
    if (!(options_.retreat_distance_m > 0)) return 0;
    return static_cast<int>(
               std::ceil(2 * options_.retreat_distance_m / options_.retreat_speed_m_s * options_.rate_hz)) +
           1;
  }

  /// Clears a latched stop (the operator's explicit decision): the next ticks wait for a valid
  /// capacitive reading within the servo's band (distance target + dead band, or the trigger
  /// distance if larger — the arm held where the servo left it) and then track the current goal
  /// from the measured pose; nothing of the old reference is replayed. No effect unless stopped.
  void reset() noexcept {
    if (phase_ != ExecutorPhase::Stopped) return;
    status_ = ExecutorStatus::None;
    phase_ = ExecutorPhase::WaitingForTrigger;
    clear_counters();
    have_sample_ = false;
    resuming_ = true;
    retreat_left_m_ = 0;
  }

  /// One control tick: reads `state`, writes `command` (zero unless tracking, reconfiguring or
  /// retreating).
  /// Allocation: none. Complexity: one FK and the closed-form IK at up to six upper-arm rolls
  /// (≤ 8 solutions each); the ±0.2 rad roll scan and the full sweep (~47 rolls) only when those
  /// find no solution close to the current joints; a recovery adds at most one sweep (recovery 1)
  /// or kReplanLayers sweeps and the layered graph's search (recovery 2, ~kReplanLayers ×
  /// kReplanNodes² joint comparisons at most), each at most once per goal.
  ExecutorTick update(Time now, Duration, const State& state, Command& command) noexcept {
    ExecutorTick tick;
    command.arm_velocity.setZero();
    tick.force_n = state.ft.valid ? state.ft.force.norm() : kNaN;
    if (retreating()) return retreat(state, command, tick);
    if (phase_ == ExecutorPhase::Idle || phase_ == ExecutorPhase::Stopped || phase_ == ExecutorPhase::Done)
      return finish(tick);

    // 1. Supervisor.
    const Staleness stale = observe(state);
    tick.stale = stale.joints || stale.ft || stale.capacitive;
    stale_ticks_ = tick.stale ? stale_ticks_ + 1 : 0;
    ExecutorStatus reason = ExecutorStatus::None;
    if (state.emergency_stop) {
      reason = ExecutorStatus::EmergencyStop;
    } else if (!ft_usable(state.ft)) {
      reason = ExecutorStatus::ForceSensorInvalid;
    } else if (state.ft.force.norm() > options_.force_limit_n) {
      reason = ExecutorStatus::ForceLimit;
    } else if (stale_ticks_ > options_.max_stale_ticks) {
      reason = ExecutorStatus::StaleData;
    } else if (!state.position.allFinite()) {
      reason = ExecutorStatus::StaleData;
    }
    if (reason != ExecutorStatus::None) {
      stop(reason);
      if (reason == ExecutorStatus::ForceLimit) begin_retreat(state);
      tick.stopped_this_tick = true;
      return finish(tick);
    }
    if (tick.stale) return finish(tick);
    const CapacitiveReading& cap = state.capacitive;
    const bool cap_ok = cap.valid && std::isfinite(cap.distance_m);

    // A sleeve held out: still, watched (see start()).
    if (phase_ == ExecutorPhase::Holding) {
      if (cap_ok && cap.distance_m < options_.hold_min_distance_m) {
        stop(ExecutorStatus::TooClose);
        begin_retreat(state);
        tick.stopped_this_tick = true;
      } else if (--hold_ticks_left_ <= 0) {
        status_ = ExecutorStatus::Completed;
        phase_ = ExecutorPhase::Done;
      }
      return finish(tick);
    }

    // 2. Trigger.
    if (phase_ == ExecutorPhase::WaitingForTrigger) {
      const double trigger =
          resuming_ ? std::max(options_.trigger_distance_m, options_.distance_target_m + options_.distance_dead_band_m)
                    : options_.trigger_distance_m;
      if (!(cap_ok && cap.distance_m <= trigger)) return finish(tick);
      phase_ = ExecutorPhase::Tracking;
      resuming_ = false;
      e_prev_.setZero();
    }

    // 3. Tracking.
    if (!cap_ok) {
      if (++capacitive_lost_ticks_ >= options_.capacitive_timeout_ticks) {
        stop(ExecutorStatus::CapacitiveLost);
        begin_retreat(state);
        tick.stopped_this_tick = true;
      }
      return finish(tick);
    }
    capacitive_lost_ticks_ = 0;
    const Vec<double, 8>& q = state.position;
    const Iso3<double> X_BG = control_pose(q);
    const Mat<double, 3, 3> R_BG = X_BG.linear();
    if (phase_ == ExecutorPhase::Reconfiguring) return reconfigure(state, X_BG, command, tick);
    Vec<double, 3> e;
    double angle = 0;
    Eigen::AngleAxisd rotation_error;
    for (;;) {
      const Iso3<double>& goal = goals_[static_cast<std::size_t>(goal_)];
      e = R_BG.transpose() * (goal.translation() - X_BG.translation());
      e.z() = 0;
      rotation_error = Eigen::AngleAxisd(R_BG.transpose() * goal.linear());
      angle = std::abs(rotation_error.angle());
      tick.planar_error_m = e.norm();
      if (tick.planar_error_m >= options_.goal_tolerance_m || angle > options_.goal_tolerance_rad) break;
      if (++goal_ == goal_count_) {
        goal_ = goal_count_ - 1;
        status_ = ExecutorStatus::Completed;
        phase_ = ExecutorPhase::Done;
        return finish(tick);
      }
      e_prev_.setZero();
    }
    const Vec<double, 3> e_goal = e;  // the whole planar error (a recovery aims at the goal itself)
    const double norm = e.norm();
    if (norm > options_.max_step_m) e *= options_.max_step_m / norm;
    Vec<double, 3> step = options_.kp * e + options_.kd * (e - e_prev_);
    e_prev_ = e;
    double distance_error = cap.distance_m - options_.distance_target_m;
    if (std::abs(distance_error) <= options_.distance_dead_band_m) distance_error = 0;
    distance_error = std::max(distance_error, options_.min_distance_error_m);
    // Too far: approach along −z (toward the arm); too close: back off twice as fast.
    step.z() =
        distance_error > 0 ? -options_.distance_gain * distance_error : -2 * options_.distance_gain * distance_error;
    const double turn = options_.kp * options_.orientation_gain * angle;
    Iso3<double> X_target = X_BG;
    if (angle > 1e-12) X_target.linear() = R_BG * Eigen::AngleAxisd(turn, rotation_error.axis()).toRotationMatrix();
    // The whole step; if the arm cannot make it (a joint at its limit), the planar part alone,
    // then the distance part alone (the planar part never moves toward the arm; the distance part
    // exactly as the whole step would). A tick that can make only the distance part makes no
    // progress toward the goal: it counts as an IK failure (a stall ends in a recovery or a stop,
    // never in the time budget), though the servo's step is still taken.
    const Vec<double, 3> attempts[3] = {step, Vec<double, 3>(step.x(), step.y(), 0), Vec<double, 3>(0, 0, step.z())};
    Vec<double, 7> q_next;
    int made = -1;  // the attempt made (−1: none)
    for (int k = 0; k < 3 && made < 0; ++k) {
      X_target.translation() = X_BG.translation() + R_BG * attempts[k];
      if (choose_ik(X_target, q, q_next)) made = k;
    }
    if (made == 0 || made == 1) {
      ik_failures_ = 0;
    } else {
      tick.ik_failed = true;
      ++ik_failures_;
      if (ik_failures_ >= options_.ik_failures_before_recovery && recover(now, X_BG, e_goal, q)) return finish(tick);
      if (ik_failures_ >= options_.max_ik_failures) {
        stop(ExecutorStatus::IkFailure);
        tick.stopped_this_tick = true;
        return finish(tick);
      }
      if (made < 0) return finish(tick);
    }
    tick.step_G = attempts[made] / command_joints(q_next, q, command);
    last_step_G_ = tick.step_G;
    return finish(tick);
  }

 private:
  /// The recoveries of the file comment for the current goal, in order, each at most once per
  /// goal; records the attempt. True when the arm is to reconfigure (phase Reconfiguring).
  bool recover(Time now, const Iso3<double>& X_BG, const Vec<double, 3>& e_goal, const Vec<double, 8>& q) noexcept {
    const bool try_solutions = options_.recover_with_ik_solutions && ik_solution_goal_ != goal_;
    const bool try_replan = options_.recover_with_replan && replan_goal_ != goal_;
    if (!try_solutions && !try_replan) return false;
    ExecutorRecovery attempt;
    attempt.t_s = now.seconds();
    attempt.goal = goal_;
    // The goals at the servo's height: shifted along the tool's z as far as the tool now is from
    // the current goal's plane.
    const Iso3<double>& goal = goals_[static_cast<std::size_t>(goal_)];
    const Vec<double, 3> shift_B =
        X_BG.translation() + X_BG.linear() * e_goal - goal.translation();  // along G's z only
    Vec<double, 7> target = q.tail<7>();
    if (try_solutions) {
      ik_solution_goal_ = goal_;
      Iso3<double> X = goal;
      X.translation() += shift_B;
      arm_->ik_all(X * X_CG_, q, solutions_);
      double best_step = std::numeric_limits<double>::infinity();
      Vec<double, 7> nearest;
      nearest_solution(q, best_step, nearest);
      if (best_step <= options_.max_recovery_joint_step) {
        target = nearest;
        attempt.by = RecoveryKind::IkSolution;
      }
    }
    if (attempt.by == RecoveryKind::None && try_replan) {
      replan_goal_ = goal_;
      attempt.replanned_goals = replan(shift_B, q, target);
      if (attempt.replanned_goals > 0) attempt.by = RecoveryKind::Replan;
    }
    if (attempt.by != RecoveryKind::None) {
      attempt.joint_change_rad = joint_step(target, q);
      reconfiguration_target_ = target;
      reconfiguration_ticks_left_ = static_cast<int>(std::ceil(2 * options_.max_recovery_joint_step /
                                                               options_.joint_speed_limit * options_.rate_hz)) +
                                    1;
      phase_ = ExecutorPhase::Reconfiguring;
    }
    if (recovery_count_ < static_cast<int>(recoveries_.size()))
      recoveries_[static_cast<std::size_t>(recovery_count_++)] = attempt;
    return attempt.by != RecoveryKind::None;
  }

  /// Recovery 2: the best path of the layered IK graph over the remaining goals (up to
  /// kReplanLayers) shifted by shift_B, from the current joints (see the file comment). Writes the
  /// first goal's solution to `first` and steers the tracking to the path's free-joint values (a
  /// 7-joint arm's); returns the goals the path reaches (0: none within reach of the current joints).
  int replan(const Vec<double, 3>& shift_B, const Vec<double, 8>& q, Vec<double, 7>& first) noexcept {
    const int layers = std::min(kReplanLayers, goal_count_ - goal_);
    for (int l = 0; l < layers; ++l) {
      Iso3<double> X = goals_[static_cast<std::size_t>(goal_ + l)];
      X.translation() += shift_B;
      arm_->ik_all(X * X_CG_, q, solutions_);
      const int n = solutions_.size();
      const int stride = (n + kReplanNodes - 1) / kReplanNodes;  // ≥ 1 when n > 0
      int kept = 0;
      for (int k = 0; k < n && kept < kReplanNodes; k += stride)
        replan_nodes_[static_cast<std::size_t>(l * kReplanNodes + kept++)] = solutions_[k];
      replan_count_[static_cast<std::size_t>(l)] = kept;
    }
    auto node = [&](int l, int i) -> const Vec<double, 7>& {
      return replan_nodes_[static_cast<std::size_t>(l * kReplanNodes + i)];
    };
    const double bound = options_.max_recovery_joint_step;
    const LayeredPathSummary path = best_layered_path(
        layers, [&](int l) { return replan_count_[static_cast<std::size_t>(l)]; },
        [&](int l, int i) {
          if (l == 0 && !(joint_step(node(0, i), q) <= bound)) return kNaN;
          return std::min(limit_margin(node(l, i)), kComfortMargin);
        },
        [&](int l, int i, int j) {
          return joint_step_within(node(l, i), node(l + 1, j), arm_continuous_, options_.replan_joint_step);
        },
        replan_ws_);
    if (path.depth == 0) return 0;
    first = node(0, replan_ws_.path()[0]);
    const int free = arm_->free_joint() - 1;
    if (free < 0) return path.depth;  // a 6-joint arm: nothing to steer
    double roll = first[free];
    for (int l = 0; l < path.depth; ++l) {
      roll = node(l, replan_ws_.path()[static_cast<std::size_t>(l)])[free];
      planned_roll_[static_cast<std::size_t>(goal_ + l)] = roll;
    }
    // Started without planned joints: the goals past the path keep its last roll, not stale ones.
    if (!has_plan_)
      for (int g = goal_ + path.depth; g < goal_count_; ++g) planned_roll_[static_cast<std::size_t>(g)] = roll;
    has_plan_ = true;
    return path.depth;
  }

  /// One reconfiguring tick: a joint-space step toward the recovery's solution at the joint speed
  /// limit, or back to tracking once there (or when the move must end: the reading below half the
  /// distance target, or out of time).
  ExecutorTick& reconfigure(const State& state, const Iso3<double>& X_BG, Command& command,
                            ExecutorTick& tick) noexcept {
    const Vec<double, 8>& q = state.position;
    const Vec<double, 7> dq = arm_change(reconfiguration_target_, q);
    if (dq.cwiseAbs().maxCoeff() < kReconfiguredRad || state.capacitive.distance_m < 0.5 * options_.distance_target_m ||
        --reconfiguration_ticks_left_ < 0) {
      phase_ = ExecutorPhase::Tracking;
      e_prev_.setZero();
      return finish(tick);
    }
    const Vec<double, 7> q_next = q.tail<7>() + dq;
    const double scale = command_joints(q_next, q, command);
    Vec<double, 8> q_step;
    q_step << q[0], Vec<double, 7>(q.tail<7>() + dq / scale);
    tick.step_G = X_BG.linear().transpose() * (control_pose(q_step).translation() - X_BG.translation());
    last_step_G_ = tick.step_G;
    return finish(tick);
  }

  /// Arms the retreat after the stop just latched (see the file comment); the force read now is
  /// the first reference. Nothing happens if retreat is disabled.
  void begin_retreat(const State& state) noexcept {
    if (!(options_.retreat_distance_m > 0)) return;
    Vec<double, 3> d = -last_step_G_;
    d.z() = std::max(d.z(), 0.0);  // never toward the arm
    const double n = d.norm();
    retreat_dir_G_ = n > 1e-9 ? Vec<double, 3>(d / n) : Vec<double, 3>::UnitZ();
    retreat_left_m_ = options_.retreat_distance_m;
    retreat_force_min_ = state.ft.valid ? state.ft.force.norm() : std::numeric_limits<double>::infinity();
    retreat_ticks_left_ = max_retreat_ticks();
  }

  /// One retreat tick: a step of at most retreat_speed_m_s / rate along the retreat direction, or
  /// the end of the retreat (the command stays zero) if anything is amiss.
  ExecutorTick& retreat(const State& state, Command& command, ExecutorTick& tick) noexcept {
    const Staleness stale = observe(state);  // the capacitive reading may be the one lost: not needed
    const bool ft_ok = ft_usable(state.ft);
    const double force = ft_ok ? state.ft.force.norm() : kNaN;
    if (state.emergency_stop || !ft_ok || stale.joints || stale.ft || !state.position.allFinite() ||
        force > retreat_force_min_ + options_.retreat_force_rise_n || --retreat_ticks_left_ < 0) {
      retreat_left_m_ = 0;
      return finish(tick);
    }
    retreat_force_min_ = std::min(retreat_force_min_, force);
    const Vec<double, 8>& q = state.position;
    const Iso3<double> X_BG = control_pose(q);
    const double length = std::min(options_.retreat_speed_m_s / options_.rate_hz, retreat_left_m_);
    Iso3<double> X_target = X_BG;
    X_target.translation() += X_BG.linear() * (length * retreat_dir_G_);
    Vec<double, 7> q_next;
    if (!choose_ik(X_target, q, q_next)) {
      retreat_left_m_ = 0;
      return finish(tick);
    }
    const double scale = command_joints(q_next, q, command);
    tick.step_G = length / scale * retreat_dir_G_;
    tick.retreating = true;
    retreat_left_m_ = std::max(0.0, retreat_left_m_ - length / scale);
    retreat_done_m_ += length / scale;
    return finish(tick);
  }

  /// Which feedback did not advance since the last tick (none on the first); records the stamps.
  struct Staleness {
    bool joints = false, ft = false, capacitive = false;
  };
  Staleness observe(const State& state) noexcept {
    Staleness s;
    s.joints = have_sample_ && state.sequence == last_sequence_;
    s.ft = have_sample_ && state.ft.stamp <= last_ft_stamp_;
    s.capacitive = have_sample_ && state.capacitive.stamp <= last_capacitive_stamp_;
    have_sample_ = true;
    last_sequence_ = state.sequence;
    last_ft_stamp_ = std::max(last_ft_stamp_, state.ft.stamp);
    last_capacitive_stamp_ = std::max(last_capacitive_stamp_, state.capacitive.stamp);
    return s;
  }

  /// A reading the supervisor may judge the force by: valid, not saturated, finite.
  static bool ft_usable(const Wrench& ft) noexcept { return ft.valid && !ft.saturated && ft.force.allFinite(); }

  /// Commands the joint velocities that reach q_next from q in one nominal period, scaled down
  /// together to the joint speed limit; returns the scale (≥ 1) the step was divided by.
  double command_joints(const Vec<double, 7>& q_next, const Vec<double, 8>& q, Command& command) const noexcept {
    const Vec<double, 7> v = arm_change(q_next, q) * options_.rate_hz;
    double scale = 1;
    for (int i = 0; i < arm_->arm_size(); ++i)
      scale = std::max(scale, std::abs(v[i]) / std::min(options_.joint_speed_limit, arm_->velocity_limit()[i + 1]));
    command.arm_velocity = v / scale;
    return scale;
  }

  /// The servo's frame C in B at q: the tool link G turned so that its z is the sleeve tool
  /// frame's (RobotArm::R_GC; the PR2's G itself). Goals, steps and errors are C's.
  Iso3<double> control_pose(const Vec<double, 8>& q) const noexcept { return arm_->tool_pose(q) * X_GC_; }

  void clear_counters() noexcept {
    e_prev_.setZero();
    last_step_G_.setZero();
    stale_ticks_ = 0;
    capacitive_lost_ticks_ = 0;
    ik_failures_ = 0;
  }

  ExecutorTick& finish(ExecutorTick& tick) const noexcept {
    tick.phase = phase_;
    tick.status = status_;
    tick.goal = goal_;
    return tick;
  }

  /// The change of the arm joints from q to the arm solution [rad] (continuous joints wrapped to
  /// (−π, π]).
  Vec<double, 7> arm_change(const Vec<double, 7>& solution, const Vec<double, 8>& q) const noexcept {
    Vec<double, 7> dq = solution - q.tail<7>();
    for (int i = 0; i < 7; ++i)
      if (arm_->continuous()[static_cast<std::size_t>(i + 1)]) dq[i] = std::remainder(dq[i], 2 * kPi);
    return dq;
  }

  /// Largest joint change from q to the arm solution [rad].
  double joint_step(const Vec<double, 7>& solution, const Vec<double, 8>& q) const noexcept {
    return arm_change(solution, q).cwiseAbs().maxCoeff();
  }

  /// Smallest distance of a solution's limited joints to their limits, over each joint's range.
  double limit_margin(const Vec<double, 7>& solution) const noexcept {
    double margin = 1;
    for (int i = 0; i < arm_->arm_size(); ++i) {
      if (arm_->continuous()[static_cast<std::size_t>(i + 1)]) continue;
      const double lo = arm_->lower()[i + 1], hi = arm_->upper()[i + 1];
      margin = std::min(margin, std::min(solution[i] - lo, hi - solution[i]) / (hi - lo));
    }
    return margin;
  }

  /// The solution in solutions_ nearest to q (largest joint change), if nearer than `best_step`:
  /// updates `best_step` and `best` (ties: the first).
  void nearest_solution(const Vec<double, 8>& q, double& best_step, Vec<double, 7>& best) const noexcept {
    for (int k = 0; k < solutions_.size(); ++k) {
      const double step = joint_step(solutions_[k], q);
      if (step < best_step) {
        best_step = step;
        best = solutions_[k];
      }
    }
  }

  /// The next arm joints for X_BT. Redundancy first: among the IK solutions at free-joint values
  /// (the PR2's upper-arm roll) up to two speed-limited steps from the current one (and at the
  /// value steered toward the plan's, if given) that move no joint more than max_joint_step, the
  /// one farthest from the joint limits (ties to the plan's value). Else the nearest solution with
  /// the free joint moved up to ±0.2 rad, else the nearest over its whole sweep. A 6-joint arm has
  /// no free joint: the solution from the current joints, else the nearest of all.
  bool choose_ik(const Iso3<double>& X_BT, const Vec<double, 8>& q, Vec<double, 7>& best) noexcept {
    const int f = arm_->free_joint();
    const bool redundant = f >= 0;
    const double roll = redundant ? q[f] : 0.0;
    const double roll_range = !redundant                                        ? 1.0
                              : arm_->continuous()[static_cast<std::size_t>(f)] ? 2 * kPi
                                                                                : arm_->upper()[f] - arm_->lower()[f];
    const Iso3<double> X_BT_G = X_BT * X_CG_;
    const double planned = has_plan_ ? planned_roll_[static_cast<std::size_t>(goal_)] : roll;
    const double turn = options_.joint_speed_limit / options_.rate_hz;
    auto solve_at = [&](double r) { arm_->ik_at(X_BT_G, q, r, solutions_); };
    double best_score = -std::numeric_limits<double>::infinity();
    auto consider_best_margin = [&]() {
      for (int k = 0; k < solutions_.size(); ++k) {
        if (!(joint_step(solutions_[k], q) <= options_.max_joint_step)) continue;
        const double off_plan = redundant ? std::abs(solutions_[k][f - 1] - planned) / roll_range : 0.0;
        const double score = std::min(limit_margin(solutions_[k]), kComfortMargin) - kPlanRollWeight * off_plan;
        if (score > best_score) {
          best_score = score;
          best = solutions_[k];
        }
      }
    };
    const int turns = redundant ? 2 : 0;  // a 6-joint arm: one solve, from the current joints
    for (int j = -turns; j <= turns; ++j) {
      solve_at(roll + j * turn);
      consider_best_margin();
    }
    if (redundant && has_plan_) {
      solve_at(roll + std::clamp(planned - roll, -turn, turn));
      consider_best_margin();
    }
    if (best_score > -std::numeric_limits<double>::infinity()) return true;
    double best_step = std::numeric_limits<double>::infinity();
    auto consider_nearest = [&]() { nearest_solution(q, best_step, best); };
    for (int j = 1; redundant && j <= kRollSteps && !(best_step <= options_.max_joint_step); ++j) {
      solve_at(roll + j * kRollStep);
      consider_nearest();
      solve_at(roll - j * kRollStep);
      consider_nearest();
    }
    if (!(best_step <= options_.max_joint_step)) {
      arm_->ik_all(X_BT_G, q, solutions_);
      consider_nearest();
    }
    return best_step <= options_.max_joint_step;
  }

  static constexpr int kRollSteps = 8;
  static constexpr double kRollStep = 0.025;  ///< [rad]: up to ±0.2 rad around the held roll
  /// Margins to the joint limits above this fraction of the range count the same (see choose_ik).
  static constexpr double kComfortMargin = 0.05;
  static constexpr double kPlanRollWeight = 1;      ///< per roll range of distance from the plan's roll
  static constexpr double kReconfiguredRad = 1e-3;  ///< a reconfiguration ends this close to its target [rad]

  std::unique_ptr<RobotArm> arm_;
  Iso3<double> X_GC_ = Iso3<double>::Identity();  ///< the servo's frame C in G (a rotation: RobotArm::R_GC)
  Iso3<double> X_CG_ = Iso3<double>::Identity();
  ExecutorOptions options_;
  std::array<Iso3<double>, kMaxGoals> goals_{};
  std::array<double, kMaxGoals> planned_roll_{};
  bool has_plan_ = false;
  int goal_count_ = 0;
  int goal_ = 0;
  int hold_ticks_left_ = 0;  // ticks still to hold a sleeve out
  ExecutorPhase phase_ = ExecutorPhase::Idle;
  ExecutorStatus status_ = ExecutorStatus::None;
  Vec<double, 3> e_prev_ = Vec<double, 3>::Zero();
  int stale_ticks_ = 0, capacitive_lost_ticks_ = 0, ik_failures_ = 0;
  bool have_sample_ = false;
  bool resuming_ = false;                                ///< waiting after a reset (see reset())
  Vec<double, 3> last_step_G_ = Vec<double, 3>::Zero();  ///< the last tracking step commanded, in G [m]
  Vec<double, 3> retreat_dir_G_ = Vec<double, 3>::UnitZ();
  double retreat_left_m_ = 0, retreat_done_m_ = 0, retreat_force_min_ = 0;
  int retreat_ticks_left_ = 0;
  std::uint64_t last_sequence_ = 0;
  Time last_ft_stamp_, last_capacitive_stamp_;
  ArmSolutions solutions_;
  std::array<bool, 7> arm_continuous_{};
  // Recovery (see the file comment).
  std::array<ExecutorRecovery, 2 * kMaxGoals> recoveries_{};
  int recovery_count_ = 0;
  int ik_solution_goal_ = -1, replan_goal_ = -1;  ///< the goal each recovery was last tried for
  Vec<double, 7> reconfiguration_target_ = Vec<double, 7>::Zero();
  int reconfiguration_ticks_left_ = 0;
  std::vector<Vec<double, 7>> replan_nodes_;  ///< layer l's nodes at [l·kReplanNodes, …)
  std::array<int, kReplanLayers> replan_count_{};
  LayeredGraphWorkspace<double> replan_ws_;
};

}  // namespace toorad

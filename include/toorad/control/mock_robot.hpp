#pragma once
/// @file
/// A mock robot for one dressing subtask — the PR2 or any RobotArm (control/robot_arm.hpp) — in
/// the role of ros2_control's mock_components, but with sensor physics and faults: the base and
/// lift (the PR2's spine) where the plan parks them, the arm integrating joint-velocity commands
/// under the robot's velocity and position limits, a capacitive proximity sensor at the grasp
/// (RobotArm::X_GT_right's origin) (the authors' raw-capacitance model of the distance to the nearest surface,
/// with noise), a 6-axis force-torque sensor (contact springs between the tool and the person and
/// between the tool and the wheelchair, plus the sleeve: a drag profile, or with MockRobotOptions::sleeve
/// the cloth itself simulated in the loop, control/mock_sleeve.hpp), the person's dressed arm moving
/// per a PersonMotion, and a seeded FaultPlan applied to what read() reports.
///
/// Whole body: the sensors see every body part of the person — the dressed arm where its motion
/// puts it, the torso, head, girdles, legs and the other arm at rest, as the planner's scene has
/// them (dressing/dressing_scene.hpp) — and the wheelchair, if the scene has one. The capacitive
/// distance is to the nearest of all these surfaces. The person is one body (a union of
/// capsules: one contact spring on the deepest penetration of the tool's sphere, along that
/// capsule's normal) and the wheelchair another (its own spring); the tool is a sphere of
/// tool_radius_m around the electrode (the rest of the robot is the planner's to keep clear).
///
/// The ground truth of every cycle is kept apart (truth(), and the GroundTruthSource interface a
/// run reports from) so that tests and reports can judge what the controller could not see.
///
/// Lifecycle (driven by a HardwareComponent, control/hardware_component.hpp): set_scenario() while
/// not active, then on_configure() poses the person and prepares everything (the only step that
/// may allocate: the sleeve's arm, with a sleeve in the loop, which also settles there);
/// on_activate() powers the arm, which then accepts commands;
/// read() advances the simulation to `time` under the last command. Time 0 is the scenario's
/// start.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/arm_reach.hpp"
#include "toorad/body/human_model.hpp"
#include "toorad/body/wheelchair.hpp"
#include "toorad/control/capacitive_sensor.hpp"
#include "toorad/control/fault_plan.hpp"
#include "toorad/control/hardware_interface.hpp"
#include "toorad/control/mock_sleeve.hpp"
#include "toorad/control/person_motion.hpp"
#include "toorad/control/pr2_arm.hpp"
#include "toorad/control/robot_arm.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/random.hpp"
#include "toorad/dressing/held_reach.hpp"
#include "toorad/dressing/trajectory_policy.hpp"
#include "toorad/geometry/capsule.hpp"
#include "toorad/geometry/collision_world.hpp"
#include "toorad/robot/pr2_model.hpp"
#include "toorad/robot/robot_base_pose.hpp"
#include "toorad/robot/robot_chain.hpp"

namespace toorad {

/// The mock's physical parameters (not the scenario).
struct MockRobotOptions {
  CapacitiveModel capacitive;
  double tool_radius_m = 0.02;     ///< the tool touches a surface when the electrode is this close [m]
  double contact_stiffness = 800;  ///< tool–person and tool–wheelchair contact springs [N/m]
  double drag_base_n = 0.8;        ///< the sleeve's drag when it starts moving [N]
  double drag_per_metre_n = 3.0;   ///< drag growth with the path travelled [N/m]
  double drag_full_speed = 0.05;   ///< drag is full at or above this tool speed [m/s]
  double ft_noise_n = 0.05;        ///< F/T noise per force channel (standard deviation) [N]
  double ft_range_n = 130;         ///< the F/T's range per force channel [N]
  /// The sleeve simulated in the loop: its force on the tool replaces the drag profile above
  /// (control/mock_sleeve.hpp). None: the drag profile.
  std::optional<MockSleeveOptions> sleeve;
};

/// @throws InvalidArgument naming the field unless every value is finite and physically valid.
inline void validate_mock_robot_options(const MockRobotOptions& o) {
  validate_capacitive_model(o.capacitive);
  const char* owner = "MockRobotOptions";
  check_positive(owner, "tool_radius_m", o.tool_radius_m);
  check_positive(owner, "contact_stiffness", o.contact_stiffness);
  check_positive(owner, "drag_full_speed", o.drag_full_speed);
  check_positive(owner, "ft_range_n", o.ft_range_n);
  check_nonnegative(owner, "drag_base_n", o.drag_base_n);
  check_nonnegative(owner, "drag_per_metre_n", o.drag_per_metre_n);
  check_nonnegative(owner, "ft_noise_n", o.ft_noise_n);
}

/// One subtask's set-up: where the robot stands, how its arm starts, how the person holds and moves
/// the dressed arm, and what goes wrong.
struct MockScenario {
  RobotBasePose<double> robot = RobotBasePose<double>(0, 0, 0, 0.1);  ///< (x, y, θ, spine) in W
  /// Initial arm joints [rad or m]: RobotArm::arm_size() of them.
  ChainConfig<double> arm = ChainConfig<double>::Zero(7);
  Side side = Side::Left;                     ///< the person's dressed arm
  ArmAngles<double> a = ArmAngles<double>();  ///< how the person holds it
  SubtaskKind kind = SubtaskKind::WholeArm;   ///< what the sleeve is pulled onto
  PersonMotionOptions motion;
  std::uint64_t motion_seed = 1;
  std::uint64_t sensor_seed = 1;  ///< the capacitive and F/T noise streams
  /// The person brings the arm toward the tool (a rotation about the shoulder) until its surface is
  /// this far from the electrode [m], over `present_duration_s` from `present_start_s`; 0 duration
  /// or a larger distance than the initial one: no presenting.
  double present_distance_m = 0.035;
  double present_start_s = 0.5;
  double present_duration_s = 1.5;
  FaultPlan faults;
  /// A sleeve held out (dressing/held_sleeve.hpp): the person's arm starts folded and reaches
  /// into the sleeve held where the robot starts (its tool frame), ending in `a`, with these
  /// options; the motion above is added on top, no presenting. With a sleeve in the loop its
  /// cloth is carried by the moving arm.
  bool hold_out = false;
  HoldOutOptions<double> hold_out_options;
};

/// What the mock knows and read() may hide (the latest read()).
struct MockTruth {
  Time time;
  Vec<double, 8> q = Vec<double, 8>::Zero();     ///< torso and right-arm joints
  Iso3<double> X_WG = Iso3<double>::Identity();  ///< gripper tool frame in W
  Vec<double, 3> p_WS = Vec<double, 3>::Zero();  ///< the electrode in W
  double distance_m = 0;  ///< electrode → nearest surface of the person or wheelchair (signed) [m]
  /// The part that surface belongs to: a BodyPart's or a WheelchairPart's name ("left_forearm",
  /// "chest", "left_armrest", …).
  const char* nearest = "";
  Vec<double, 3> force_W = Vec<double, 3>::Zero();        ///< force on the tool [N]
  double force_n = 0;                                     ///< its norm
  double contact_force_n = 0;                             ///< the contact springs' part (person and wheelchair)
  double path_travelled_m = 0;                            ///< electrode path length since activation
  Vec<double, 3> cloth_force_W = Vec<double, 3>::Zero();  ///< the sleeve's part of force_W (with a sleeve) [N]
  double rim_progress_m = kNaN;   ///< the armhole's progress along the arm (with a sleeve, after a frame) [m]
  TaperedCapsule<double> arm[3];  ///< upper arm, forearm, hand in W
};

/// The mock robot (see the file comment).
class MockRobot final : public SystemInterface, public GroundTruthSource {
 public:
  /// The robot, the person and the wheelchair they sit in (none: a person without one).
  /// @throws InvalidArgument from validate_mock_robot_options or the sleeve's construction.
  MockRobot(const RobotArm& robot, const HumanModel<double>& human, const std::optional<Wheelchair<double>>& wheelchair,
            const MockRobotOptions& config = {})
      : robot_(robot.clone()), human_(human), config_(config), p_GS_(robot_->X_GT_right().translation()) {
    validate_mock_robot_options(config);
    if (config.sleeve) sleeve_.emplace(*config.sleeve);
    if (wheelchair) {
      for (int i = 0; i < Wheelchair<double>::kBoxCount; ++i)
        chair_[static_cast<std::size_t>(chair_count_++)] = {CollisionShape<double>::of(wheelchair->box(i)),
                                                            to_string(static_cast<WheelchairPart>(i))};
      for (int i = 0; i < 2; ++i)
        chair_[static_cast<std::size_t>(chair_count_++)] = {
            CollisionShape<double>::of(wheelchair->wheel(i)),
            to_string(i == 0 ? WheelchairPart::LeftWheel : WheelchairPart::RightWheel)};
    }
  }

  /// The mock of the built-in PR2 (Pr2Arm).
  MockRobot(const Pr2Model<double>& robot, const HumanModel<double>& human,
            const std::optional<Wheelchair<double>>& wheelchair, const MockRobotOptions& config = {})
      : MockRobot(Pr2Arm(robot), human, wheelchair, config) {}

  /// Sets up the next subtask (unconfigured or inactive only).
  /// @throws InvalidArgument if the mock is active, or naming the field: a non-finite robot
  ///         configuration, a spine or joint outside the model's limits, a bad motion or present time,
  ///         bad hold-out options or a held sleeve for another subtask than the forearm.
  void set_scenario(const MockScenario& s) {
    TOORAD_CHECK(!powered_, "MockRobot::set_scenario: deactivate first");
    TOORAD_CHECK(s.robot.allFinite(), "MockScenario.robot: must be finite");
    TOORAD_CHECK(s.arm.size() == robot_->arm_size(), "MockScenario.arm: ", s.arm.size(), " joints; robot '",
                 robot_->name(), "' has an arm of ", robot_->arm_size());
    const Vec<double, 8> q = robot_->full_config(s.robot, s.arm);
    TOORAD_CHECK(q.allFinite(), "MockScenario.arm: must be finite");
    for (int i = 0; i < 8; ++i)
      TOORAD_CHECK(robot_->continuous()[static_cast<std::size_t>(i)] ||
                       (q[i] >= robot_->hard_lower()[i] - 1e-9 && q[i] <= robot_->hard_upper()[i] + 1e-9),
                   "MockScenario: joint ", i, " (", robot_->joint_name(i), ") = ", q[i], " is outside [",
                   robot_->hard_lower()[i], ", ", robot_->hard_upper()[i], "]");
    TOORAD_CHECK(s.a.allFinite(), "MockScenario.a: must be finite");
    validate_person_motion_options(s.motion);
    TOORAD_CHECK(std::isfinite(s.present_distance_m) && s.present_distance_m >= 0,
                 "MockScenario.present_distance_m = ", s.present_distance_m, ": must be finite and >= 0");
    TOORAD_CHECK(std::isfinite(s.present_start_s) && s.present_start_s >= 0,
                 "MockScenario.present_start_s = ", s.present_start_s, ": must be finite and >= 0");
    TOORAD_CHECK(std::isfinite(s.present_duration_s) && s.present_duration_s >= 0,
                 "MockScenario.present_duration_s = ", s.present_duration_s, ": must be finite and >= 0");
    if (s.hold_out) {
      validate_hold_out_options(s.hold_out_options);
      TOORAD_CHECK(s.kind == SubtaskKind::Forearm, "MockScenario.hold_out: a held sleeve dresses the forearm, not ",
                   to_string(s.kind));
    }
    scenario_ = s;
    motion_ = PersonMotion(s.motion, s.motion_seed);
    reach_.reset();
    if (s.hold_out) {  // the sleeve is held where the robot starts
      const Iso3<double> X_WT = robot_->base_pose(s.robot) * robot_->tool_pose(q) * robot_->X_GT(s.side);
      reach_ = detail::held_sleeve_reach(human_, s.side, s.a, X_WT, s.hold_out_options);
    }
  }

  const MockScenario& scenario() const noexcept { return scenario_; }
  const MockTruth& truth() const noexcept { return truth_; }
  GroundTruth ground_truth() const noexcept override {
    GroundTruth g{truth_.distance_m, truth_.force_n, truth_.p_WS, truth_.path_travelled_m};
    g.nearest = truth_.nearest;
    if (sleeve_) {
      g.cloth_force_n = truth_.cloth_force_W.norm();
      g.rim_progress_m = truth_.rim_progress_m;
    }
    return g;
  }
  const RobotArm& robot() const noexcept { return *robot_; }
  /// The capacitive electrode and the point where the gown is held, in the tool link's frame G [m].
  const Vec<double, 3>& p_GS() const noexcept { return p_GS_; }
  /// The sleeve in the loop (nullptr without one).
  const MockSleeve* sleeve() const noexcept { return sleeve_ ? &*sleeve_ : nullptr; }
  /// The sleeve's verdict, particles and arm after the latest read() (nothing without a sleeve).
  /// Allocation: the positions.
  std::optional<MockSleeveState> sleeve_state() const {
    if (!sleeve_) return std::nullopt;
    return sleeve_->state();
  }

  CallbackReturn on_configure() override {
    X_WB_ = robot_->base_pose(scenario_.robot);
    q_ = robot_->full_config(scenario_.robot, scenario_.arm);
    command_.setZero();
    velocity_.setZero();
    arm_forward_kinematics(human_, planned_pose_, scenario_.side, scenario_.a, ArmPoseContent::Collision);
    rest_count_ = 0;
    const auto dressed = arm_parts(scenario_.side);
    for (int i = 0; i < kBodyPartCount; ++i) {
      const auto part = static_cast<BodyPart>(i);
      if (std::find(dressed.begin(), dressed.end(), part) != dressed.end()) continue;
      rest_[static_cast<std::size_t>(rest_count_++)] = {CollisionShape<double>::of(human_.rest_capsule(part)),
                                                        to_string(part)};
    }
    compute_present_rotation();
    if (sleeve_) {
      X_GT_ = robot_->X_GT(scenario_.side);
      ArmPose<double> start = planned_pose_;
      ArmAngles<double> angles;
      if (reach_ && !arm_reach_pose(human_, *reach_, 0.0, start, angles)) start = planned_pose_;
      sleeve_->start(start, scenario_.kind, X_WB_ * robot_->tool_pose(q_) * X_GT_);
    }
    rng_capacitive_ = Rng(scenario_.sensor_seed, 1);
    rng_ft_ = Rng(scenario_.sensor_seed, 2);
    last_time_ = Time{0};
    sequence_ = 0;
    comm_failed_ = false;
    stuck_ = false;
    have_last_ = false;
    truth_ = MockTruth{};
    update_truth(Time{0}, Duration{0});
    previous_p_WS_ = truth_.p_WS;
    last_state_ = State{};
    return CallbackReturn::Success;
  }
  /// Powers the arm: commands are accepted and integrated.
  CallbackReturn on_activate() override {
    powered_ = true;
    return CallbackReturn::Success;
  }
  CallbackReturn on_deactivate() override {
    command_.setZero();
    powered_ = false;
    return CallbackReturn::Success;
  }
  CallbackReturn on_error() override {
    command_.setZero();
    powered_ = false;
    return CallbackReturn::Success;
  }

  /// Advances the simulation to `time` under the last command, then reports the sensors as the
  /// fault plan corrupts them. Error when time runs backwards or on a communication failure.
  /// Allocation: none. Complexity: O(faults + jerks).
  ReturnType read(Time time, Duration period, State& out) noexcept override {
    if (time < last_time_) return ReturnType::Error;
    const double t = time.seconds();
    if (comm_failed_ || scenario_.faults.active(FaultKind::CommunicationFailure, t)) {
      comm_failed_ = true;
      return ReturnType::Error;
    }
    const Vec<double, 8> q_before = q_;
    const Time time_before = last_time_;
    integrate(time);
    advance_sleeve(time_before, q_before, time);
    update_truth(time, period);
    // The sensors are sampled every cycle (so a fault never shifts a noise stream), then the
    // faults decide what is reported.
    State fresh;
    fresh.stamp = time;
    fresh.position = q_;
    fresh.velocity = velocity_;
    read_capacitive(t, time, fresh.capacitive);
    read_ft(t, time, fresh.ft);
    fresh.emergency_stop = scenario_.faults.active(FaultKind::EmergencyStop, t) != nullptr;
    if (have_last_ && scenario_.faults.active(FaultKind::MissedTicks, t)) {
      out = last_state_;  // feedback frozen: the previous sample, stamps and sequence unchanged
      return ReturnType::Ok;
    }
    fresh.sequence = ++sequence_;
    out = fresh;
    last_state_ = fresh;
    have_last_ = true;
    return ReturnType::Ok;
  }

  /// Takes joint velocities (applied until the next read). Error when the arm is not powered
  /// (not activated), on a communication failure, or for a non-finite command (which is not
  /// applied).
  /// Allocation: none. Complexity: O(faults).
  ReturnType write(Time time, Duration, const Command& command) noexcept override {
    if (!powered_) return ReturnType::Error;
    if (comm_failed_ || scenario_.faults.active(FaultKind::CommunicationFailure, time.seconds())) {
      comm_failed_ = true;
      return ReturnType::Error;
    }
    if (!command.arm_velocity.allFinite()) return ReturnType::Error;
    command_ = command.arm_velocity;
    return ReturnType::Ok;
  }

  /// The person's dressed arm (upper arm, forearm, hand) at time t [s].
  /// Allocation: none. Complexity: O(jerks).
  void arm_at(double t, TaperedCapsule<double> (&arm)[3]) const noexcept {
    arm_rotated(arm_rotation(present_rotation_vector(t) + motion_.rotation(t)), arm, t);
  }

  /// The person's reach into the held sleeve (MockScenario::hold_out), or nothing.
  const std::optional<ArmReach<double>>& reach() const noexcept { return reach_; }

 private:
  /// The rotation of rotation vector w [rad].
  static Mat<double, 3, 3> arm_rotation(const Vec<double, 3>& w) noexcept {
    const double angle = w.norm();
    return angle > 1e-15 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() : Mat<double, 3, 3>::Identity();
  }

  /// The arm at time t — the planned pose, or where the reach into a held sleeve has it — turned
  /// about the shoulder by R.
  void arm_rotated(const Mat<double, 3, 3>& R, TaperedCapsule<double> (&arm)[3], double t) const noexcept {
    const Vec<double, 3>& o = planned_pose_.shoulder;
    ArmPose<double> reaching;
    const ArmPose<double>* pose = &planned_pose_;
    ArmAngles<double> angles;
    if (reach_ && arm_reach_pose(human_, *reach_, std::max(0.0, t), reaching, angles)) pose = &reaching;
    const TaperedCapsule<double>* parts[3] = {&pose->upper_arm, &pose->forearm, &pose->hand};
    for (int k = 0; k < 3; ++k) {
      arm[k] = *parts[k];
      arm[k].p0 = o + R * (parts[k]->p0 - o);
      arm[k].p1 = o + R * (parts[k]->p1 - o);
    }
  }

  Vec<double, 3> present_rotation_vector(double t) const noexcept {
    if (scenario_.present_duration_s <= 0)
      return t >= scenario_.present_start_s ? present_rotation_ : Vec<double, 3>::Zero();
    const double s = std::clamp((t - scenario_.present_start_s) / scenario_.present_duration_s, 0.0, 1.0);
    return present_rotation_ * (s * s * (3 - 2 * s));
  }

  /// Signed distance from p to the nearest of the arm's capsules, with its outward normal and,
  /// if `index` is given, which capsule (0 upper arm, 1 forearm, 2 hand).
  static double arm_distance(const TaperedCapsule<double> (&arm)[3], const Vec<double, 3>& p, Vec<double, 3>& normal,
                             int* index = nullptr) noexcept {
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      Vec<double, 3> g;
      const double d = capsule_signed_distance(arm[k], p, &g);
      if (d < best) {
        best = d;
        normal = g;
        if (index) *index = k;
      }
    }
    return best;
  }

  /// A named shape the tool can meet.
  struct NamedShape {
    CollisionShape<double> shape;
    const char* name = "";
  };

  /// The nearest of shapes[0, count) to p if nearer than `distance`: updates `distance` and
  /// `normal` and returns its name (nullptr if none is nearer).
  template <std::size_t N>
  static const char* nearest_of(const std::array<NamedShape, N>& shapes, int count, const Vec<double, 3>& p,
                                double& distance, Vec<double, 3>& normal) noexcept {
    const char* name = nullptr;
    for (int i = 0; i < count; ++i) {
      const NamedShape& s = shapes[static_cast<std::size_t>(i)];
      // Distance to the bounding sphere: a lower bound of the distance to the shape.
      if ((p - s.shape.bound.center).norm() - s.shape.bound.radius >= distance) continue;
      Vec<double, 3> g;
      const double d = shape_signed_distance(s.shape, p, &g);
      if (d < distance) {
        distance = d;
        normal = g;
        name = s.name;
      }
    }
    return name;
  }

  /// The rotation about the shoulder that brings the arm's surface to present_distance_m from the
  /// electrode at the start pose (Newton steps on the nearest point, to 0.1 mm).
  void compute_present_rotation() noexcept {
    present_rotation_.setZero();
    if (reach_) return;  // the person reaches in instead
    const Vec<double, 3> p_WS = X_WB_ * (robot_->tool_pose(q_) * p_GS_);
    const Vec<double, 3>& o = planned_pose_.shoulder;
    for (int iteration = 0; iteration < 10; ++iteration) {
      TaperedCapsule<double> arm[3];
      arm_rotated(arm_rotation(present_rotation_), arm, 0);
      Vec<double, 3> n = Vec<double, 3>::UnitZ();
      const double d = arm_distance(arm, p_WS, n);
      const double gap = d - scenario_.present_distance_m;
      if (!(gap > 1e-4)) break;
      const Vec<double, 3> r = (p_WS - d * n) - o;  // shoulder → nearest surface point
      const Vec<double, 3> axis = r.cross(n);
      if (axis.norm() < 1e-9 || r.norm() < 1e-6) break;
      present_rotation_ += axis.normalized() * (gap / r.norm());
    }
  }

  /// The sleeve's cloth frames that end in (before, now]: for each, the joints at its end on the
  /// last integration step (q_before + velocity · elapsed, as integrate() moved them), the tool
  /// pose there by forward kinematics, and the arm at that time.
  void advance_sleeve(Time before, const Vec<double, 8>& q_before, Time now) noexcept {
    if (!sleeve_) return;
    const double t0 = before.seconds(), t1 = now.seconds();
    for (;;) {
      const double t = static_cast<double>(sleeve_->frames() + 1) * sleeve_->frame_dt();
      if (t > t1 + 1e-12) break;
      const Vec<double, 8> q = q_before + velocity_ * std::max(0.0, t - t0);
      const Mat<double, 3, 3> R = arm_rotation(present_rotation_vector(t) + motion_.rotation(t));
      TaperedCapsule<double> arm[3];
      arm_rotated(R, arm, t);
      if (reach_) {  // an arm that changes shape: the cloth follows its capsules
        sleeve_->advance_reshaped(arm, X_WB_ * robot_->tool_pose(q) * X_GT_);
        continue;
      }
      Iso3<double> X_WA = Iso3<double>::Identity();  // the arm's rigid motion about the shoulder
      X_WA.linear() = R;
      X_WA.translation() = planned_pose_.shoulder - R * planned_pose_.shoulder;
      sleeve_->advance(arm, X_WA, X_WB_ * robot_->tool_pose(q) * X_GT_);
    }
  }

  void integrate(Time time) noexcept {
    const double dt = static_cast<double>(time.ns - last_time_.ns) * 1e-9;
    last_time_ = time;
    velocity_.setZero();
    if (!powered_ || dt <= 0) return;
    const Vec<double, 8>& lo = robot_->hard_lower();
    const Vec<double, 8>& hi = robot_->hard_upper();
    for (int i = 1; i < 8; ++i) {
      const double v_max = robot_->velocity_limit()[i];
      const double v = std::clamp(command_[i - 1], -v_max, v_max);
      if (robot_->continuous()[static_cast<std::size_t>(i)]) {
        q_[i] = std::remainder(q_[i] + v * dt, 2 * kPi);
        velocity_[i] = v;
      } else {
        const double q = std::clamp(q_[i] + v * dt, lo[i], hi[i]);  // a joint stops at its limit
        velocity_[i] = (q - q_[i]) / dt;
        q_[i] = q;
      }
    }
  }

  void update_truth(Time time, Duration period) noexcept {
    truth_.time = time;
    truth_.q = q_;
    truth_.X_WG = X_WB_ * robot_->tool_pose(q_);
    truth_.p_WS = truth_.X_WG * p_GS_;
    arm_at(time.seconds(), truth_.arm);
    // The person (the dressed arm as it moves, every other part at rest) and the wheelchair.
    Vec<double, 3> n_person = Vec<double, 3>::UnitZ(), n_chair = Vec<double, 3>::UnitZ();
    int arm_part = 0;
    double person = arm_distance(truth_.arm, truth_.p_WS, n_person, &arm_part);
    truth_.nearest = to_string(arm_parts(scenario_.side)[static_cast<std::size_t>(arm_part)]);
    const char* rest_part = nearest_of(rest_, rest_count_, truth_.p_WS, person, n_person);
    if (rest_part != nullptr) truth_.nearest = rest_part;
    double chair = std::numeric_limits<double>::infinity();
    const char* chair_part = nearest_of(chair_, chair_count_, truth_.p_WS, chair, n_chair);
    truth_.distance_m = std::min(person, chair);
    if (chair_part != nullptr && chair < person) truth_.nearest = chair_part;
    auto spring = [&](double distance, const Vec<double, 3>& normal) {
      const double penetration = config_.tool_radius_m - distance;
      return penetration > 0 ? Vec<double, 3>(config_.contact_stiffness * penetration * normal)
                             : Vec<double, 3>::Zero();
    };
    const Vec<double, 3> contact = spring(person, n_person) + spring(chair, n_chair);
    Vec<double, 3> sleeve = Vec<double, 3>::Zero();  // the sleeve's pull: the cloth's, or the drag profile
    const Vec<double, 3> step = truth_.p_WS - previous_p_WS_;
    previous_p_WS_ = truth_.p_WS;
    const double dt = period.seconds();
    if (powered_ && dt > 0) {
      const double moved = step.norm();
      truth_.path_travelled_m += moved;
      if (moved > 1e-9 && !sleeve_) {
        const double speed_fraction = std::min(1.0, moved / dt / config_.drag_full_speed);
        sleeve = -step / moved *
                 (speed_fraction * (config_.drag_base_n + config_.drag_per_metre_n * truth_.path_travelled_m));
      }
    }
    truth_.contact_force_n = contact.norm();
    if (sleeve_) {
      truth_.cloth_force_W = sleeve_->tool_force_W();
      truth_.rim_progress_m = sleeve_->frames() > 0 ? sleeve_->last_frame().rim_progress : kNaN;
      sleeve = truth_.cloth_force_W;
    }
    truth_.force_W = contact + sleeve;
    truth_.force_n = truth_.force_W.norm();
  }

  void read_capacitive(double t, Time time, CapacitiveReading& out) noexcept {
    const FaultPlan& faults = scenario_.faults;
    const CapacitiveModel& m = config_.capacitive;
    const double raw = capacitive_raw(m, truth_.distance_m) + m.noise_counts * rng_capacitive_.normal();
    double d = capacitive_distance(m, raw);
    const double extra_noise = rng_capacitive_.normal();
    if (const Fault* f = faults.active(FaultKind::CapacitiveNoise, t)) d += f->magnitude * extra_noise;
    if (const Fault* f = faults.active(FaultKind::CapacitiveBias, t)) d += f->magnitude;
    out.stamp = time;
    out.valid = d >= 0 && d <= m.range_m && !faults.active(FaultKind::CapacitiveDropout, t);
    out.distance_m = out.valid ? d : kNaN;
    if (faults.active(FaultKind::CapacitiveStuck, t) && have_last_) {
      if (!stuck_) stuck_reading_ = last_state_.capacitive;  // frozen at the last reading before the fault
      stuck_ = true;
      out = stuck_reading_;
    } else {
      stuck_ = false;
    }
  }

  void read_ft(double t, Time time, Wrench& out) noexcept {
    const FaultPlan& faults = scenario_.faults;
    const Mat<double, 3, 3> R_GW = truth_.X_WG.linear().transpose();
    Vec<double, 3> f = R_GW * truth_.force_W;
    for (int k = 0; k < 3; ++k) f[k] += config_.ft_noise_n * rng_ft_.normal();
    if (const Fault* spike = faults.active(FaultKind::FtSpike, t)) f.z() -= spike->magnitude;
    double range = config_.ft_range_n;
    if (const Fault* s = faults.active(FaultKind::FtSaturation, t)) range = std::min(range, s->magnitude);
    out.saturated = false;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(f[k]) >= range) {
        f[k] = std::copysign(range, f[k]);
        out.saturated = true;
      }
    }
    out.stamp = time;
    if (faults.active(FaultKind::FtDropout, t)) {
      out.force.setConstant(kNaN);
      out.torque.setConstant(kNaN);
      out.valid = false;
      out.saturated = false;
      return;
    }
    out.force = f;
    out.torque = p_GS_.cross(f);
    out.valid = true;
  }

  std::unique_ptr<RobotArm> robot_;
  HumanModel<double> human_;
  MockRobotOptions config_;
  Vec<double, 3> p_GS_;  ///< see p_GS()
  MockScenario scenario_;
  std::optional<MockSleeve> sleeve_;
  Iso3<double> X_GT_ = Iso3<double>::Identity();  ///< the sleeve's tool frame in the gripper's
  PersonMotion motion_{PersonMotionOptions{}, 1};
  std::array<NamedShape, kBodyPartCount - 3> rest_{};  ///< the person's parts at rest (not the dressed arm)
  int rest_count_ = 0;
  std::array<NamedShape, Wheelchair<double>::kBoxCount + 2> chair_{};  ///< the wheelchair's parts
  int chair_count_ = 0;
  bool powered_ = false;  ///< between on_activate and on_deactivate / on_error
  Iso3<double> X_WB_ = Iso3<double>::Identity();
  Vec<double, 8> q_ = Vec<double, 8>::Zero();
  Vec<double, 7> command_ = Vec<double, 7>::Zero();
  Vec<double, 8> velocity_ = Vec<double, 8>::Zero();  ///< over the last integration step
  ArmPose<double> planned_pose_;
  std::optional<ArmReach<double>> reach_;  ///< MockScenario::hold_out's
  Vec<double, 3> present_rotation_ = Vec<double, 3>::Zero();
  Vec<double, 3> previous_p_WS_ = Vec<double, 3>::Zero();
  Rng rng_capacitive_, rng_ft_;
  Time last_time_;
  std::uint64_t sequence_ = 0;
  bool comm_failed_ = false, stuck_ = false, have_last_ = false;
  CapacitiveReading stuck_reading_;
  State last_state_;
  MockTruth truth_;
};

}  // namespace toorad

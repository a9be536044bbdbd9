#pragma once
/// @file
/// A ros2_control-shaped hardware interface in plain C++17 (no ROS types): the lifecycle callbacks
/// on_configure / on_activate / on_deactivate / on_cleanup / on_error, the cyclic read(time, period, State&) and
/// write(time, period, const Command&), and the return codes, with the names and meaning of
/// hardware_interface::SystemInterface. State and Command are fixed-size typed structs instead of
/// string-keyed handles; kStateInterfaces / kCommandInterfaces name every field as the ros2_control
/// interface a later adapter would export ("<joint or sensor>/<interface>").
///
/// Time is integer nanoseconds of a simulated clock the caller owns, so runs are bit-identical on
/// every machine; `period` is the measured duration of the last cycle (jitter shows there), as in
/// ros2_control. "No value" is NaN together with valid = false.

#include <array>
#include <cstdint>
#include <limits>

#include "toorad/core/types.hpp"

namespace toorad {

/// Result of read() / write() (== hardware_interface::return_type).
enum class ReturnType : std::uint8_t {
  Ok = 0,          ///< the cycle went through
  Error = 1,       ///< hardware failure: the caller stops, runs on_error()
  Deactivate = 2,  ///< the hardware asks to be deactivated (controllers using it stop)
};

/// Result of a lifecycle callback (== rclcpp_lifecycle's CallbackReturn).
enum class CallbackReturn : std::uint8_t {
  Success,  ///< transition done
  Failure,  ///< transition refused; may be retried
  Error,    ///< the component goes to on_error()
};

/// The lifecycle states of a hardware component.
enum class LifecycleState : std::uint8_t { Unconfigured, Inactive, Active, Finalized };

constexpr const char* to_string(ReturnType r) noexcept {
  return r == ReturnType::Ok ? "ok" : r == ReturnType::Error ? "error" : "deactivate";
}
constexpr const char* to_string(LifecycleState s) noexcept {
  switch (s) {
    case LifecycleState::Unconfigured:
      return "unconfigured";
    case LifecycleState::Inactive:
      return "inactive";
    case LifecycleState::Active:
      return "active";
    case LifecycleState::Finalized:
      return "finalized";
  }
  return "?";
}

/// A point of simulated time [ns].
struct Time {
  std::int64_t ns = 0;
  double seconds() const noexcept { return static_cast<double>(ns) * 1e-9; }
  friend bool operator==(Time a, Time b) noexcept { return a.ns == b.ns; }
  friend bool operator!=(Time a, Time b) noexcept { return a.ns != b.ns; }
  friend bool operator<(Time a, Time b) noexcept { return a.ns < b.ns; }
  friend bool operator<=(Time a, Time b) noexcept { return a.ns <= b.ns; }
};

/// A span of simulated time [ns].
struct Duration {
  std::int64_t ns = 0;
  double seconds() const noexcept { return static_cast<double>(ns) * 1e-9; }
  static constexpr Duration from_seconds(double s) noexcept {
    return Duration{static_cast<std::int64_t>(s * 1e9 + (s >= 0 ? 0.5 : -0.5))};
  }
};

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The capacitive proximity sensor on the gripper: distance from its electrode to the nearest arm
/// surface [m], about 0–0.10 m; invalid (NaN) out of range or on a fault.
struct CapacitiveReading {
  double distance_m = kNaN;
  bool valid = false;
  Time stamp;  ///< when this sample was taken (a frozen sensor keeps its old stamp)
};

/// A 6-axis force-torque reading at the wrist, in the gripper tool frame [N, N·m].
struct Wrench {
  Vec<double, 3> force = Vec<double, 3>::Constant(kNaN);
  Vec<double, 3> torque = Vec<double, 3>::Constant(kNaN);
  bool valid = false;
  bool saturated = false;  ///< a channel is at the sensor's range (the reading understates the load)
  Time stamp;
};

/// What read() fills (the state interfaces). Joint order: the lift, then the arm's seven joints,
/// as RobotArm has them (control/robot_arm.hpp): the PR2's torso lift and right arm (shoulder pan …
/// wrist roll, robot/pr2_model.hpp); a robot without a lift reports 0 there.
struct State {
  Time stamp;                  ///< when the joint states were sampled
  std::uint64_t sequence = 0;  ///< increments with every fresh sample; unchanged when feedback froze
  Vec<double, 8> position = Vec<double, 8>::Constant(kNaN);  ///< [m, rad]
  Vec<double, 8> velocity = Vec<double, 8>::Constant(kNaN);  ///< [m/s, rad/s]
  CapacitiveReading capacitive;
  Wrench ft;
  bool emergency_stop = false;  ///< the run-stop is pressed
};

/// What write() consumes (the command interfaces): the arm's joint velocities [rad/s]; the lift
/// holds its height during a subtask. Every entry must be finite (zero = hold).
struct Command {
  Vec<double, 7> arm_velocity = Vec<double, 7>::Zero();
};

/// ros2_control interface names of State's fields, in the order of pack_state(), for the built-in PR2
/// (another robot's adapter names its own joints: RobotArm::joint_name).
inline constexpr std::array<const char*, 31> kStateInterfaces = {"torso_lift_joint/position",
                                                                 "r_shoulder_pan_joint/position",
                                                                 "r_shoulder_lift_joint/position",
                                                                 "r_upper_arm_roll_joint/position",
                                                                 "r_elbow_flex_joint/position",
                                                                 "r_forearm_roll_joint/position",
                                                                 "r_wrist_flex_joint/position",
                                                                 "r_wrist_roll_joint/position",
                                                                 "torso_lift_joint/velocity",
                                                                 "r_shoulder_pan_joint/velocity",
                                                                 "r_shoulder_lift_joint/velocity",
                                                                 "r_upper_arm_roll_joint/velocity",
                                                                 "r_elbow_flex_joint/velocity",
                                                                 "r_forearm_roll_joint/velocity",
                                                                 "r_wrist_flex_joint/velocity",
                                                                 "r_wrist_roll_joint/velocity",
                                                                 "gripper_capacitive/distance",
                                                                 "gripper_capacitive/valid",
                                                                 "ft_sensor/force.x",
                                                                 "ft_sensor/force.y",
                                                                 "ft_sensor/force.z",
                                                                 "ft_sensor/torque.x",
                                                                 "ft_sensor/torque.y",
                                                                 "ft_sensor/torque.z",
                                                                 "ft_sensor/valid",
                                                                 "ft_sensor/saturated",
                                                                 "safety/emergency_stop",
                                                                 "state/sequence",
                                                                 "state/stamp_ns",
                                                                 "gripper_capacitive/stamp_ns",
                                                                 "ft_sensor/stamp_ns"};

/// ros2_control interface names of Command's fields, in the order of pack_command().
inline constexpr std::array<const char*, 7> kCommandInterfaces = {
    "r_shoulder_pan_joint/velocity", "r_shoulder_lift_joint/velocity", "r_upper_arm_roll_joint/velocity",
    "r_elbow_flex_joint/velocity",   "r_forearm_roll_joint/velocity",  "r_wrist_flex_joint/velocity",
    "r_wrist_roll_joint/velocity"};

/// State as the doubles an adapter exports, in kStateInterfaces order (flags 0/1).
/// Allocation: none. Complexity: O(1).
inline std::array<double, kStateInterfaces.size()> pack_state(const State& s) noexcept {
  std::array<double, kStateInterfaces.size()> v{};
  std::size_t i = 0;
  for (int k = 0; k < 8; ++k) v[i++] = s.position[k];
  for (int k = 0; k < 8; ++k) v[i++] = s.velocity[k];
  v[i++] = s.capacitive.distance_m;
  v[i++] = s.capacitive.valid ? 1 : 0;
  for (int k = 0; k < 3; ++k) v[i++] = s.ft.force[k];
  for (int k = 0; k < 3; ++k) v[i++] = s.ft.torque[k];
  v[i++] = s.ft.valid ? 1 : 0;
  v[i++] = s.ft.saturated ? 1 : 0;
  v[i++] = s.emergency_stop ? 1 : 0;
  v[i++] = static_cast<double>(s.sequence);
  v[i++] = static_cast<double>(s.stamp.ns);
  v[i++] = static_cast<double>(s.capacitive.stamp.ns);
  v[i++] = static_cast<double>(s.ft.stamp.ns);
  return v;
}

/// Command as the doubles an adapter exports, in kCommandInterfaces order.
inline std::array<double, kCommandInterfaces.size()> pack_command(const Command& c) noexcept {
  std::array<double, kCommandInterfaces.size()> v{};
  for (int k = 0; k < 7; ++k) v[static_cast<std::size_t>(k)] = c.arm_velocity[k];
  return v;
}

/// The hardware side of a control loop (== hardware_interface::SystemInterface). Implementations
/// allocate in on_configure() at the latest; read() and write() never allocate. The default
/// callbacks succeed. The lifecycle state itself is kept by HardwareComponent
/// (control/hardware_component.hpp), which calls these callbacks on its transitions and read() /
/// write() only in the states that allow them.
class SystemInterface {
 public:
  virtual ~SystemInterface() = default;
  /// Unconfigured → Inactive: communication set up, states can be read.
  virtual CallbackReturn on_configure() { return CallbackReturn::Success; }
  /// Inactive → Active: power on, brakes off, commands are accepted.
  virtual CallbackReturn on_activate() { return CallbackReturn::Success; }
  /// Active → Inactive: commands are no longer accepted.
  virtual CallbackReturn on_deactivate() { return CallbackReturn::Success; }
  /// Inactive → Unconfigured: ready to be configured again (e.g. for the next subtask).
  virtual CallbackReturn on_cleanup() { return CallbackReturn::Success; }
  /// After an Error: Success goes back to Unconfigured, anything else ends in Finalized.
  virtual CallbackReturn on_error() { return CallbackReturn::Success; }
  /// Samples the hardware at `time`; `period` is the time since the previous read.
  virtual ReturnType read(Time time, Duration period, State& out) noexcept = 0;
  /// Sends a command at `time`.
  virtual ReturnType write(Time time, Duration period, const Command& command) noexcept = 0;
};

/// What a simulation knows beyond what read() reports, for traces and reports (a mock's ground
/// truth; real hardware has none). Values of the latest read().
struct GroundTruth {
  double distance_m = kNaN;  ///< sensor → nearest surface (the person's or the wheelchair's) [m]
  double force_n = kNaN;     ///< |F| on the tool [N]
  Vec<double, 3> p_WS = Vec<double, 3>::Constant(kNaN);  ///< the sensor in W [m]
  double path_travelled_m = kNaN;                        ///< the sensor's path since activation [m]
  double cloth_force_n = kNaN;   ///< |F| of a simulated sleeve on the tool (part of force_n; NaN: none) [N]
  double rim_progress_m = kNaN;  ///< the sleeve's opening along the arm from the fist's tip (NaN: none) [m]
  const char* nearest = "";      ///< the part that nearest surface belongs to ("": not known)
};

/// A simulation's ground truth (see GroundTruth).
class GroundTruthSource {
 public:
  virtual ~GroundTruthSource() = default;
  virtual GroundTruth ground_truth() const noexcept = 0;
};

}  // namespace toorad

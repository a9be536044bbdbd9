#pragma once
/// @file
/// Labels arm configurations for the sleeve map: a configuration that passes the person's geometric
/// checks (range of motion, self-collision, wheelchair, tool path; dressing/arm_feasibility.hpp) gets
/// one cloth trial along its subtask's path (the trajectory policy's waypoints, at the trial's
/// speed) past the arm's capsules, labelled Success, Caught or Missed; one that fails a check is
/// labelled by that check without a trial. The sleeve map is then a fixed-radius classifier over
/// the simulated labels.
///
/// The trial's arm is always the whole arm (upper arm, forearm, hand: the colliders). The sleeve's
/// goal is the elbow for the forearm subtask and the shoulder otherwise; the upper-arm subtask
/// starts at the forearm end, where the sleeve hangs from the tool around the elbow as a dressed
/// forearm leaves it (an approximation: the trial starts with the settled, hanging sleeve, not one
/// pulled along the forearm).
///
/// With Assistance::HoldOut (the forearm only) a configuration is the target of the person's reach
/// into the held sleeve (dressing/held_sleeve.hpp): after the target's own checks, the reach is
/// checked along its way (its failures get the same labels), and the trial is the held one.

#include <cstdint>
#include <optional>
#include <string_view>
#include <type_traits>
#include <utility>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/human_model.hpp"
#include "toorad/body/range_of_motion.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/body/wheelchair.hpp"
#include "toorad/cloth/sleeve.hpp"
#include "toorad/cloth/sleeve_trial.hpp"
#include "toorad/cloth/xpbd_cloth.hpp"
#include "toorad/core/parallel.hpp"
#include "toorad/dressing/arm_feasibility.hpp"
#include "toorad/dressing/held_sleeve.hpp"
#include "toorad/dressing/trajectory_policy.hpp"

namespace toorad {

/// A configuration's label: a cloth-trial outcome (the first three, equal to SleeveOutcome's
/// values), the geometric check that ruled it out, or — for a configuration that passed every
/// check — no trial (a labelling near the failures, boundary_labelling.hpp, left it out).
enum class ConfigurationLabel : std::uint8_t {
  Success,
  Caught,
  Missed,
  RangeOfMotion,
  SelfCollision,
  Wheelchair,
  ToolPath,
  NotTrialled
};

/// Number of ConfigurationLabel values.
inline constexpr int kConfigurationLabelCount = 8;

/// Snake-case name ("success", …, "tool_path", "not_trialled").
constexpr const char* to_string(ConfigurationLabel label) noexcept {
  constexpr const char* kNames[] = {"success",        "caught",     "missed",    "range_of_motion",
                                    "self_collision", "wheelchair", "tool_path", "not_trialled"};
  const int i = static_cast<int>(label);
  return i >= 0 && i < kConfigurationLabelCount ? kNames[i] : "unknown";
}

/// The label named `name`, or nothing.
inline std::optional<ConfigurationLabel> parse_configuration_label(std::string_view name) noexcept {
  for (int i = 0; i < kConfigurationLabelCount; ++i)
    if (name == to_string(static_cast<ConfigurationLabel>(i))) return static_cast<ConfigurationLabel>(i);
  return std::nullopt;
}

/// True for the labels a cloth trial gave (the sleeve map's training labels).
constexpr bool simulated(ConfigurationLabel label) noexcept { return static_cast<int>(label) <= 2; }

/// The arm a subtask's sleeve trial is run on and judged by (see the file comment): the whole posed
/// arm as colliders, the goal at the elbow for the forearm subtask and at the shoulder otherwise.
/// @throws InvalidArgument from make_sleeve_arm (a pose that is not a valid arm).
/// Allocation: the arm. Complexity: O(1).
template <class Scalar>
SleeveArm<Scalar> subtask_sleeve_arm(const ArmPose<Scalar>& pose, SubtaskKind kind) {
  SleeveArm<Scalar> arm = make_sleeve_arm<Scalar>({pose.upper_arm, pose.forearm, pose.hand});
  if (kind == SubtaskKind::Forearm) arm.goal_progress = arm.axis.arc_length(3);  // the elbow
  return arm;
}

/// One labelled configuration.
template <class Scalar>
struct LabelledConfiguration {
  ArmAngles<Scalar> a = ArmAngles<Scalar>();
  ConfigurationLabel label = ConfigurationLabel::Missed;
  Scalar peak_force = 0;  ///< the trial's peak tool force [N] (0 without a trial)
  Scalar force_cost = 0;  ///< TOORAD's force cost of the trial (0 without a trial)
};

/// A LabelledConfiguration is its bytes (numbers, an enum, a fixed-size vector): labelling shares
/// rows between the processes of a ProcessGroup.
template <class Scalar>
struct is_bytewise_copyable<LabelledConfiguration<Scalar>> : std::true_type {};

/// Everything a labelling run holds fixed: the person, the arm and subtask, the sleeve and its
/// cloth model, the trial's and the checks' settings. Immutable; label() is thread-safe given one
/// ClothData per thread.
template <class Scalar>
class SleeveLabeller {
 public:
  /// @throws InvalidArgument for invalid settings (the sleeve, cloth, range of motion, trial
  ///         options, policy, checks.hold_out) naming the field, or HoldOut for another subtask
  ///         than the forearm.
  SleeveLabeller(const HumanModel<Scalar>& human, const RangeOfMotion<Scalar>& rom,
                 std::optional<Wheelchair<Scalar>> wheelchair, Side side, SubtaskKind kind,
                 const SleeveOptions<Scalar>& sleeve = SleeveOptions<Scalar>{},
                 const SleeveTrialOptions<Scalar>& trial = SleeveTrialOptions<Scalar>{},
                 const ArmFeasibilityOptions<Scalar>& checks = ArmFeasibilityOptions<Scalar>{},
                 Assistance assistance = Assistance::Pull)
      : human_(human),
        rom_(rom),
        wheelchair_(std::move(wheelchair)),
        side_(side),
        kind_(kind),
        sleeve_(make_sleeve(sleeve)),
        cloth_(sleeve_.mesh, sleeve.cloth),
        trial_(trial),
        checks_(checks),
        assistance_(assistance) {
    checks_.tool_clearance = trial.tool_clearance;
    validate_arm_feasibility(context(), checks_);
    TOORAD_CHECK(assistance == Assistance::Pull || kind == SubtaskKind::Forearm,
                 "SleeveLabeller: hold_out is for the forearm subtask, not ", to_string(kind));
  }

  /// The cloth model (build each thread's ClothData from it).
  const ClothModel<Scalar>& cloth_model() const noexcept { return cloth_; }
  Side side() const noexcept { return side_; }
  SubtaskKind kind() const noexcept { return kind_; }
  Assistance assistance() const noexcept { return assistance_; }

  /// The label of the geometric check that rules configuration a out without a trial, or nothing
  /// when a passes every check (it needs a cloth trial). label() gives the same label to such an a.
  /// @throws InvalidArgument for a non-finite a.
  /// Allocation: none. Complexity: the person's checks (~1 µs; HoldOut: along the reach too, ~25 µs).
  std::optional<ConfigurationLabel> check(const ArmAngles<Scalar>& a) const {
    TOORAD_CHECK(a.allFinite(), "SleeveLabeller.check: a = (", a[0], ", ", a[1], ", ", a[2], ", ", a[3],
                 "): must be finite");
    const ArmFeasibility<Scalar> f = check_arm_configuration(context(), side_, kind_, a, checks_);
    if (f.feasible) return std::nullopt;
    return check_label(f.failed);
  }

  /// Labels configuration a (see the file comment), using `data` (built from cloth_model()).
  /// Deterministic: the same a gives the same label bit for bit.
  /// @throws InvalidArgument for a data/model mismatch or a non-finite a.
  /// Allocation: the trial's frames. Complexity: one cloth trial (~0.3–0.5 s for the default sleeve).
  LabelledConfiguration<Scalar> label(const ArmAngles<Scalar>& a, ClothData<Scalar>& data) const {
    TOORAD_CHECK(a.allFinite(), "SleeveLabeller.label: a = (", a[0], ", ", a[1], ", ", a[2], ", ", a[3],
                 "): must be finite");
    LabelledConfiguration<Scalar> out;
    out.a = a;
    ArmPose<Scalar> pose;
    SubtaskPath<Scalar> path;
    const ArmFeasibility<Scalar> f = check_arm_configuration(context(), side_, kind_, a, checks_, &pose, &path);
    if (!f.feasible) {
      out.label = check_label(f.failed);
      return out;
    }
    SleeveTrialResult<Scalar> r;
    if (assistance_ == Assistance::HoldOut) {  // the path is the held pose; the reach passed its checks
      const Iso3<Scalar>& X_WT = path.waypoints[0];
      r = run_held_reach_trial(cloth_, data, sleeve_, human_,
                               held_sleeve_reach(human_, side_, a, X_WT, checks_.hold_out), X_WT, trial_);
    } else {
      r = run_sleeve_trial(cloth_, data, sleeve_, subtask_sleeve_arm(pose, kind_), path.to_vector(), trial_);
    }
    out.label = static_cast<ConfigurationLabel>(r.outcome());
    out.peak_force = r.verdict.peak_tool_force;
    out.force_cost = r.verdict.force_cost;
    return out;
  }

 private:
  static ConfigurationLabel check_label(ArmCheck failed) noexcept {
    return failed == ArmCheck::RangeOfMotion   ? ConfigurationLabel::RangeOfMotion
           : failed == ArmCheck::SelfCollision ? ConfigurationLabel::SelfCollision
           : failed == ArmCheck::Wheelchair    ? ConfigurationLabel::Wheelchair
                                               : ConfigurationLabel::ToolPath;
  }
  ArmFeasibilityContext<Scalar> context() const noexcept {
    ArmFeasibilityContext<Scalar> ctx;
    ctx.human = &human_;
    ctx.rom = &rom_;
    ctx.wheelchair = wheelchair_ ? &*wheelchair_ : nullptr;
    ctx.assistance = assistance_;
    return ctx;
  }

  HumanModel<Scalar> human_;
  RangeOfMotion<Scalar> rom_;
  std::optional<Wheelchair<Scalar>> wheelchair_;
  Side side_;
  SubtaskKind kind_;
  SleeveMesh<Scalar> sleeve_;
  ClothModel<Scalar> cloth_;
  SleeveTrialOptions<Scalar> trial_;
  ArmFeasibilityOptions<Scalar> checks_;
  Assistance assistance_;
};

}  // namespace toorad

#pragma once
/// @file
/// The sleeve in the mock robot's hand: the planner's XPBD sleeve (the mesh, cloth parameters and
/// outcome rule of the sleeve maps' trials, dressing/sleeve_labeller.hpp) hanging from the gripper
/// and pulled along the tool path the robot actually executes, around the person's arm as it moves.
/// Its force on the tool is what the mock's F/T sensor measures, and its frames are judged by the
/// trials' rule as they come (SleeveVerdictAccumulator), so an executed subtask ends with the same
/// Success / Caught / Missed verdict a trial gives.
///
/// Per subtask, start() puts the sleeve at rest under the tool's start pose and lets it settle for
/// the trial's settle time around the arm in its planned pose, as a trial does. Then each cloth
/// frame (ClothOptions::frame_dt, 1/60 s by default) advance() takes the arm's capsules and its
/// rigid motion at the frame's end and the tool pose there, steps the cloth (which moves the tool
/// across its substeps) and reads the frame on the arm's moved axis.
///
/// What is modelled and what is not: the arm is a collider placed anew every frame and static
/// within it (its own speed does not carry the cloth by friction) — except for a person reaching
/// into a sleeve held out (advance_reshaped), whose arm moves through each frame and carries the
/// cloth, as the held trials' does; each subtask starts with a fresh,
/// settled sleeve at its path's start — for the upper-arm subtask hanging at the forearm end, as the
/// sleeve trials start it, not the sleeve the forearm subtask left behind.

#include <array>
#include <cmath>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/cloth/sleeve.hpp"
#include "toorad/cloth/sleeve_outcome.hpp"
#include "toorad/cloth/sleeve_trial.hpp"
#include "toorad/cloth/xpbd_cloth.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dressing/sleeve_labeller.hpp"
#include "toorad/geometry/capsule.hpp"

namespace toorad {

/// The sleeve and how its run is judged: by default the planner's sleeve and trial settings.
struct MockSleeveOptions {
  SleeveOptions<double> sleeve;
  /// settle_time, hold_time and rule are used (the tool's speed and path are the executed ones;
  /// tool_clearance is the mock's contact model's business).
  SleeveTrialOptions<double> trial;
};

/// The sleeve's state at the end of a subtask (for the report and the picture).
struct MockSleeveState {
  SleeveVerdict<double> verdict;
  Mat<double, 3, Eigen::Dynamic> positions;      ///< 3 × particles, W [m]
  std::array<TaperedCapsule<double>, 3> arm;     ///< upper arm, forearm, hand in W, where the cloth last saw them
  Iso3<double> X_WT = Iso3<double>::Identity();  ///< the sleeve's tool frame
};

/// The cloth in the loop (see the file comment).
class MockSleeve {
 public:
  /// @throws InvalidArgument naming the field from make_sleeve, the cloth model or
  ///         validate_sleeve_trial_options, or for a settle or hold time above 60 s (each
  ///         subtask would simulate that much cloth before or after it).
  /// Allocation: the mesh, model and one simulation's data. Complexity: the model's construction.
  explicit MockSleeve(const MockSleeveOptions& options = {})
      : options_((validate(options.trial), options)),
        sleeve_(make_sleeve(options.sleeve)),
        model_(sleeve_.mesh, options.sleeve.cloth),
        data_(model_, 3) {}

  /// Starts a subtask with the arm in its planned pose and the tool at X_WT (see the file comment).
  /// @throws InvalidArgument if the pose is not a valid arm or X_WT is not finite.
  /// Allocation: the arm's axis (at start only). Complexity: settle_time / frame_dt cloth frames.
  void start(const ArmPose<double>& planned, SubtaskKind kind, const Iso3<double>& X_WT) {
    TOORAD_CHECK(X_WT.matrix().allFinite(), "MockSleeve::start: the tool pose is not finite");
    const SleeveArm<double> arm = subtask_sleeve_arm(planned, kind);
    planned_axis_ = arm.axis;
    axis_ = arm.axis;
    accumulator_ = SleeveVerdictAccumulator<double>(arm_outcome_rule(arm, options_.trial.rule));
    for (std::size_t k = 0; k < 3; ++k) arm_[k] = arm.capsules[k];
    set_colliders(model_, data_, arm_);
    reset(model_, data_, X_WT);
    const auto settle_frames = static_cast<long>(std::ceil(options_.trial.settle_time / frame_dt()));
    for (long f = 0; f < settle_frames; ++f) step(model_, data_, X_WT);
  }

  /// One cloth frame: the arm at the frame's end (its capsules, and X_WA, its rigid motion from the
  /// planned pose), the tool's pose X_WT there. The capsules must be those of the planned arm moved
  /// by X_WA (a rigid motion keeps them valid).
  /// Allocation: none. Complexity: one cloth step.
  void advance(const TaperedCapsule<double> (&arm)[3], const Iso3<double>& X_WA, const Iso3<double>& X_WT) noexcept {
    for (std::size_t k = 0; k < 3; ++k) arm_[k] = arm[k];
    set_colliders(model_, data_, arm_);
    step(model_, data_, X_WT);
    axis_.assign_moved(planned_axis_, X_WA);
    const double t = static_cast<double>(frames() + 1) * frame_dt();
    accumulator_.add(read_sleeve_frame(axis_, sleeve_, data_, Vec<double, 3>(X_WT.translation()), t));
  }

  /// One cloth frame for an arm that changes shape as it moves (a person reaching into a sleeve
  /// held out): its capsules at the frame's end, reached through the frame (move_capsules: the arm
  /// carries the cloth it touches), the axis on them, the tool's pose X_WT there.
  /// Allocation: none. Complexity: one cloth step.
  void advance_reshaped(const TaperedCapsule<double> (&arm)[3], const Iso3<double>& X_WT) noexcept {
    for (std::size_t k = 0; k < 3; ++k) arm_[k] = arm[k];
    move_capsules(model_, data_, arm_);
    step(model_, data_, X_WT);
    Vec<double, 3> points[5];
    detail::sleeve_axis_points(arm, 3, points);
    axis_.assign(points, 5);
    const double t = static_cast<double>(frames() + 1) * frame_dt();
    accumulator_.add(read_sleeve_frame(axis_, sleeve_, data_, Vec<double, 3>(X_WT.translation()), t));
  }

  /// The cloth's frame length [s].
  double frame_dt() const noexcept { return model_.parameters().frame_dt; }
  /// Cloth frames since start().
  long frames() const noexcept { return accumulator_.frames(); }
  /// Time since start() [s] (the settling not counted).
  double time() const noexcept { return static_cast<double>(frames()) * frame_dt(); }
  /// The force of the cloth on the tool over the last frame, W [N].
  const Vec<double, 3>& tool_force_W() const noexcept { return data_.tool_force; }
  /// The last frame's signals (zero before the first).
  const SleeveFrame<double>& last_frame() const noexcept { return accumulator_.last_frame(); }
  /// The verdict from the frames since start().
  SleeveVerdict<double> verdict() const noexcept { return accumulator_.verdict(); }
  /// The verdict, the particles and the arm now. Allocation: the positions.
  MockSleeveState state() const {
    MockSleeveState s;
    s.verdict = verdict();
    s.positions.resize(3, model_.particle_count());
    for (int i = 0; i < model_.particle_count(); ++i) s.positions.col(i) = data_.position(i);
    for (std::size_t k = 0; k < 3; ++k) s.arm[k] = arm_[k];
    s.X_WT = data_.X_WT;
    return s;
  }

  const MockSleeveOptions& options() const noexcept { return options_; }
  const SleeveMesh<double>& sleeve() const noexcept { return sleeve_; }

 private:
  static void validate(const SleeveTrialOptions<double>& trial) {
    validate_sleeve_trial_options(trial);
    TOORAD_CHECK(trial.settle_time <= 60, "MockSleeveOptions.trial.settle_time = ", trial.settle_time,
                 ": must be <= 60 s");
    TOORAD_CHECK(trial.hold_time <= 60, "MockSleeveOptions.trial.hold_time = ", trial.hold_time, ": must be <= 60 s");
  }

  MockSleeveOptions options_;
  SleeveMesh<double> sleeve_;
  ClothModel<double> model_;
  ClothData<double> data_;
  ArmAxis<double> planned_axis_, axis_;
  std::array<TaperedCapsule<double>, 3> arm_{};
  SleeveVerdictAccumulator<double> accumulator_;  ///< the frames since start(), judged
};

}  // namespace toorad

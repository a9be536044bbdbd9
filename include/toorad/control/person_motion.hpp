#pragma once
/// @file
/// How the person's dressed arm moves while the robot works: a rotation of the whole arm about the
/// shoulder joint, as a rotation vector in W [rad] that is a function of time. Kinds: hold still,
/// slow drift, tremor, sudden involuntary jerks (out and back), and a step to a different pose.
/// Every random draw is made at construction from the seed, so the motion is a pure function of
/// time and identical for every run with the same seed.

#include <array>
#include <cmath>
#include <string>

#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/random.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

enum class PersonMotionKind { Still, Drift, Tremor, Jerks, Step };

constexpr const char* to_string(PersonMotionKind k) noexcept {
  switch (k) {
    case PersonMotionKind::Still:
      return "still";
    case PersonMotionKind::Drift:
      return "drift";
    case PersonMotionKind::Tremor:
      return "tremor";
    case PersonMotionKind::Jerks:
      return "jerks";
    case PersonMotionKind::Step:
      return "step";
  }
  return "?";
}

/// Parses "still", "drift", "tremor", "jerks" or "step".
/// @throws InvalidArgument naming the value otherwise.
inline PersonMotionKind parse_person_motion_kind(const std::string& s) {
  for (PersonMotionKind k : {PersonMotionKind::Still, PersonMotionKind::Drift, PersonMotionKind::Tremor,
                             PersonMotionKind::Jerks, PersonMotionKind::Step})
    if (s == to_string(k)) return k;
  detail::raise_invalid_argument("person motion '", s, "': expected still, drift, tremor, jerks or step");
}

/// Parameters of each kind (angles of the arm about the shoulder; 1° moves the hand ~1 cm).
struct PersonMotionOptions {
  PersonMotionKind kind = PersonMotionKind::Still;
  double drift_amplitude_rad = 3.0 * kPi / 180;  ///< slow sway, each horizontal axis
  double drift_period_s = 12;
  double tremor_amplitude_rad = 0.5 * kPi / 180;
  double tremor_frequency_hz = 5;               ///< physiological/essential tremor: 4–12 Hz
  double jerk_rate_hz = 0.25;                   ///< mean rate of involuntary jerks (Poisson)
  double jerk_amplitude_rad = 6.0 * kPi / 180;  ///< peak of a jerk (uniform in [½, 1] × this)
  double jerk_duration_s = 0.4;                 ///< out and back
  double step_time_s = 5;                       ///< when the arm moves to a different pose
  double step_amplitude_rad = 5.0 * kPi / 180;
  double step_duration_s = 0.5;
  double horizon_s = 300;  ///< jerks are drawn up to this time
};

/// @throws InvalidArgument naming the field unless every value is finite and ≥ 0, and the
///         periods, durations and the horizon are > 0.
inline void validate_person_motion_options(const PersonMotionOptions& o) {
  const char* owner = "PersonMotionOptions";
  check_nonnegative(owner, "drift_amplitude_rad", o.drift_amplitude_rad);
  check_nonnegative(owner, "tremor_amplitude_rad", o.tremor_amplitude_rad);
  check_nonnegative(owner, "jerk_rate_hz", o.jerk_rate_hz);
  check_nonnegative(owner, "jerk_amplitude_rad", o.jerk_amplitude_rad);
  check_nonnegative(owner, "step_time_s", o.step_time_s);
  check_nonnegative(owner, "step_amplitude_rad", o.step_amplitude_rad);
  check_positive(owner, "drift_period_s", o.drift_period_s);
  check_positive(owner, "tremor_frequency_hz", o.tremor_frequency_hz);
  check_positive(owner, "jerk_duration_s", o.jerk_duration_s);
  check_positive(owner, "step_duration_s", o.step_duration_s);
  check_positive(owner, "horizon_s", o.horizon_s);
}

/// The arm's motion about the shoulder as a function of time.
class PersonMotion {
 public:
  static constexpr int kMaxJerks = 256;

  /// Draws the motion's random parts (axes, phases, jerk times) from `seed`.
  /// @throws InvalidArgument from validate_person_motion_options, or if the jerks drawn up to the
  ///         horizon exceed kMaxJerks.
  PersonMotion(const PersonMotionOptions& options, std::uint64_t seed) : options_(options) {
    validate_person_motion_options(options);
    Rng rng(seed, 0x9e750ULL);
    for (double& phase : phase_) phase = rng.uniform(0, 2 * kPi);
    tremor_axis_ = random_unit(rng);
    step_axis_ = random_unit(rng);
    if (options.kind == PersonMotionKind::Jerks && options.jerk_rate_hz > 0) {
      double t = 0;
      for (;;) {
        t += -std::log(1 - rng.uniform()) / options.jerk_rate_hz;
        if (t >= options.horizon_s) break;
        TOORAD_CHECK(jerk_count_ < kMaxJerks,
                     "PersonMotionOptions: jerk_rate_hz * horizon_s = ", options.jerk_rate_hz * options.horizon_s,
                     " draws more than ", kMaxJerks, " jerks");
        Jerk& j = jerks_[static_cast<std::size_t>(jerk_count_++)];
        j.start_s = t;
        const double size = rng.uniform(0.5, 1);  // before the axis (see random_unit)
        const Vec<double, 3> axis = random_unit(rng);
        j.axis = axis * options.jerk_amplitude_rad * size;
      }
    }
  }

  const PersonMotionOptions& options() const noexcept { return options_; }

  /// The arm's rotation about the shoulder at time t [s], as a rotation vector in W [rad].
  /// Allocation: none. Complexity: O(1), O(jerks) for Jerks.
  Vec<double, 3> rotation(double t) const noexcept {
    const PersonMotionOptions& o = options_;
    Vec<double, 3> w = Vec<double, 3>::Zero();
    switch (o.kind) {
      case PersonMotionKind::Still:
        break;
      case PersonMotionKind::Drift: {
        const double u = 2 * kPi * t / o.drift_period_s;
        w.x() = o.drift_amplitude_rad * std::sin(u + phase_[0]);
        w.y() = o.drift_amplitude_rad * std::sin(0.73 * u + phase_[1]);
        w.z() = 0.5 * o.drift_amplitude_rad * std::sin(0.41 * u + phase_[2]);
        break;
      }
      case PersonMotionKind::Tremor:
        w = tremor_axis_ * (o.tremor_amplitude_rad * std::sin(2 * kPi * o.tremor_frequency_hz * t + phase_[0]));
        break;
      case PersonMotionKind::Jerks:
        for (int i = 0; i < jerk_count_; ++i) {
          const Jerk& j = jerks_[static_cast<std::size_t>(i)];
          const double s = (t - j.start_s) / o.jerk_duration_s;
          if (s > 0 && s < 1) {
            const double bump = std::sin(kPi * s);
            w += j.axis * (bump * bump);
          }
        }
        break;
      case PersonMotionKind::Step: {
        const double s = std::clamp((t - o.step_time_s) / o.step_duration_s, 0.0, 1.0);
        w = step_axis_ * (o.step_amplitude_rad * s * s * (3 - 2 * s));
        break;
      }
    }
    return w;
  }

  /// The jerks drawn (start times [s]); empty unless kind is Jerks.
  int jerk_count() const noexcept { return jerk_count_; }
  double jerk_start(int i) const noexcept { return jerks_[static_cast<std::size_t>(i)].start_s; }

 private:
  struct Jerk {
    double start_s = 0;
    Vec<double, 3> axis = Vec<double, 3>::Zero();  ///< rotation vector at the peak [rad]
  };
  static Vec<double, 3> random_unit(Rng& rng) noexcept {
    // One statement per draw: the order in which a call's arguments or an operator's operands are
    // evaluated is unspecified in C++ (g++ and clang++ differ), and the motion must not depend on
    // the compiler. z, y, x (and a jerk's size before its axis) is the order that every figure of
    // the docs was drawn in.
    const double z = rng.normal();
    const double y = rng.normal();
    const double x = rng.normal();
    const Vec<double, 3> v(x, y, z);
    const double n = v.norm();
    return n > 1e-12 ? Vec<double, 3>(v / n) : Vec<double, 3>::UnitX();
  }

  PersonMotionOptions options_;
  std::array<double, 3> phase_{};
  Vec<double, 3> tremor_axis_ = Vec<double, 3>::UnitX();
  Vec<double, 3> step_axis_ = Vec<double, 3>::UnitX();
  std::array<Jerk, kMaxJerks> jerks_{};
  int jerk_count_ = 0;
};

}  // namespace toorad

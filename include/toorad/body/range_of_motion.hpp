#pragma once
/// @file
/// A person's range of motion for one arm: a box on a = (a0..a3) plus optional predicates, each
/// reporting by how much it is violated (for graded penalties), not only whether.

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"

namespace toorad {

/// The constraints of a RangeOfMotion, in the order they are checked.
enum class RomConstraint : int {
  Box,                ///< a outside [lower, upper]
  UpperArmElevation,  ///< upper arm above max_upper_arm_elevation_rad (e.g. 0: not above horizontal)
  ForearmElevation,   ///< forearm more than forearm_elevation_tolerance_rad from horizontal
  MinElbowFlexion,    ///< a3 below min_elbow_flexion_rad
  Heading,            ///< upper arm's outward heading outside upper_arm_heading_rad
  ElbowCoupling,      ///< a3 outside the elbow range allowed at the current upper-arm elevation
  Count
};

/// Snake-case name of a constraint.
constexpr const char* to_string(RomConstraint c) noexcept {
  constexpr const char* kNames[] = {"box",     "upper_arm_elevation", "forearm_elevation", "min_elbow_flexion",
                                    "heading", "elbow_coupling"};
  const int i = static_cast<int>(c);
  return i >= 0 && i < static_cast<int>(RomConstraint::Count) ? kNames[i] : "none";
}

/// One point of an elbow-coupling table: at this upper-arm elevation, a3 must lie in [min, max].
template <class Scalar>
struct ElbowCouplingPoint {
  Scalar upper_arm_elevation_rad = 0;
  Scalar elbow_min_rad = 0;
  Scalar elbow_max_rad = 0;
};

/// Range of motion of one arm. Angles in radians; predicates are off when unset/empty.
template <class Scalar>
struct RangeOfMotion {
  static constexpr Scalar deg(double d) noexcept { return static_cast<Scalar>(d * kPi / 180.0); }
  /// Box on (a0, a1, a2, a3); default −5..100°, −10..100°, −10..100°, 0..135° (the authors' box).
  ArmAngles<Scalar> lower = ArmAngles<Scalar>(deg(-5), deg(-10), deg(-10), deg(0));
  ArmAngles<Scalar> upper = ArmAngles<Scalar>(deg(100), deg(100), deg(100), deg(135));
  /// Upper-arm elevation above horizontal must be ≤ this (0 = "not above horizontal").
  std::optional<Scalar> max_upper_arm_elevation_rad;
  /// |forearm elevation| must be ≤ this (the authors used 30° for everyone).
  std::optional<Scalar> forearm_elevation_tolerance_rad;
  /// a3 must be ≥ this.
  std::optional<Scalar> min_elbow_flexion_rad;
  /// The upper arm's outward heading (see outward_heading) must lie in [first, second]; not checked
  /// while the upper arm is within ~6° of vertical, where the heading is undefined.
  std::optional<std::pair<Scalar, Scalar>> upper_arm_heading_rad;
  /// Elbow range as a piecewise-linear function of upper-arm elevation (points sorted by elevation,
  /// held constant beyond the ends); empty = off.
  std::vector<ElbowCouplingPoint<Scalar>> elbow_coupling;
};

/// Checks a RangeOfMotion for consistency.
/// @param what prefix for messages (e.g. "arms.left.rom").
/// @throws InvalidArgument naming the field and value.
template <class Scalar>
void validate_range_of_motion(const RangeOfMotion<Scalar>& rom, const char* what = "RangeOfMotion") {
  constexpr const char* kNames[] = {"a0", "a1", "a2", "a3"};
  for (int i = 0; i < 4; ++i) {
    TOORAD_CHECK(std::isfinite(rom.lower[i]) && std::isfinite(rom.upper[i]), what, ".", kNames[i],
                 ": bounds must be finite, got [", rom.lower[i], ", ", rom.upper[i], "]");
    TOORAD_CHECK(rom.lower[i] <= rom.upper[i], what, ".", kNames[i], ".max: ", rom.upper[i], " is below min ",
                 rom.lower[i]);
    TOORAD_CHECK(std::abs(rom.lower[i]) <= Scalar(2 * kPi) && std::abs(rom.upper[i]) <= Scalar(2 * kPi), what, ".",
                 kNames[i], ": bounds must lie within ±2π rad, got [", rom.lower[i], ", ", rom.upper[i], "]");
  }
  if (rom.max_upper_arm_elevation_rad)
    TOORAD_CHECK(std::isfinite(*rom.max_upper_arm_elevation_rad), what,
                 ".max_upper_arm_elevation = ", *rom.max_upper_arm_elevation_rad, ": must be finite");
  if (rom.forearm_elevation_tolerance_rad)
    TOORAD_CHECK(std::isfinite(*rom.forearm_elevation_tolerance_rad) && *rom.forearm_elevation_tolerance_rad >= 0, what,
                 ".forearm_elevation_tolerance = ", *rom.forearm_elevation_tolerance_rad, ": must be finite and >= 0");
  if (rom.min_elbow_flexion_rad)
    TOORAD_CHECK(std::isfinite(*rom.min_elbow_flexion_rad), what, ".min_elbow_flexion = ", *rom.min_elbow_flexion_rad,
                 ": must be finite");
  if (rom.upper_arm_heading_rad) {
    const auto [lo, hi] = *rom.upper_arm_heading_rad;
    TOORAD_CHECK(std::isfinite(lo) && std::isfinite(hi) && lo <= hi, what, ".upper_arm_heading: [", lo, ", ", hi,
                 "] must be finite with min <= max");
  }
  for (std::size_t k = 0; k < rom.elbow_coupling.size(); ++k) {
    const auto& p = rom.elbow_coupling[k];
    TOORAD_CHECK(std::isfinite(p.upper_arm_elevation_rad) && std::isfinite(p.elbow_min_rad) &&
                     std::isfinite(p.elbow_max_rad) && p.elbow_min_rad <= p.elbow_max_rad,
                 what, ".elbow_coupling[", k, "]: (elevation ", p.upper_arm_elevation_rad, ", elbow [", p.elbow_min_rad,
                 ", ", p.elbow_max_rad, "]) must be finite with min <= max");
    if (k > 0)
      TOORAD_CHECK(p.upper_arm_elevation_rad > rom.elbow_coupling[k - 1].upper_arm_elevation_rad, what,
                   ".elbow_coupling[", k, "].upper_arm_elevation = ", p.upper_arm_elevation_rad,
                   ": elevations must increase");
  }
}

/// Result of a range-of-motion check.
template <class Scalar>
struct RomCheck {
  bool feasible = true;
  Scalar violation = 0;                                                             ///< sum of all violations [rad]
  std::array<Scalar, static_cast<std::size_t>(RomConstraint::Count)> violations{};  ///< per constraint [rad]
  RomConstraint first_violated = RomConstraint::Count;  ///< in checking order; Count if feasible
};

/// Evaluates every constraint of `rom` for configuration a and its pose (from arm_forward_kinematics).
/// Allocation: none. Complexity: O(1) plus O(log k) for a k-point coupling table.
template <class Scalar>
RomCheck<Scalar> check_range_of_motion(const RangeOfMotion<Scalar>& rom, const ArmAngles<Scalar>& a,
                                       const ArmPose<Scalar>& pose) noexcept {
  RomCheck<Scalar> out;
  auto add = [&](RomConstraint c, Scalar amount) {
    if (!(amount > 0)) return;
    out.violations[static_cast<std::size_t>(c)] += amount;
    out.violation += amount;
    if (out.feasible) out.first_violated = c;
    out.feasible = false;
  };
  for (int i = 0; i < 4; ++i) {
    add(RomConstraint::Box, rom.lower[i] - a[i]);
    add(RomConstraint::Box, a[i] - rom.upper[i]);
  }
  const Scalar upper_elevation = elevation(pose.upper_arm_direction);
  if (rom.max_upper_arm_elevation_rad)
    add(RomConstraint::UpperArmElevation, upper_elevation - *rom.max_upper_arm_elevation_rad);
  if (rom.forearm_elevation_tolerance_rad)
    add(RomConstraint::ForearmElevation,
        std::abs(elevation(pose.forearm_direction)) - *rom.forearm_elevation_tolerance_rad);
  if (rom.min_elbow_flexion_rad) add(RomConstraint::MinElbowFlexion, *rom.min_elbow_flexion_rad - a[3]);
  if (rom.upper_arm_heading_rad && std::abs(pose.upper_arm_direction.z()) < Scalar(0.995)) {
    const Scalar heading = outward_heading(pose.side, pose.upper_arm_direction);
    add(RomConstraint::Heading, rom.upper_arm_heading_rad->first - heading);
    add(RomConstraint::Heading, heading - rom.upper_arm_heading_rad->second);
  }
  if (!rom.elbow_coupling.empty()) {
    const auto& table = rom.elbow_coupling;
    Scalar lo = table.front().elbow_min_rad, hi = table.front().elbow_max_rad;
    if (upper_elevation >= table.back().upper_arm_elevation_rad) {
      lo = table.back().elbow_min_rad;
      hi = table.back().elbow_max_rad;
    } else if (upper_elevation > table.front().upper_arm_elevation_rad) {
      const auto next =
          std::upper_bound(table.begin(), table.end(), upper_elevation,
                           [](Scalar e, const ElbowCouplingPoint<Scalar>& p) { return e < p.upper_arm_elevation_rad; });
      const auto prev = next - 1;
      const Scalar w = (upper_elevation - prev->upper_arm_elevation_rad) /
                       (next->upper_arm_elevation_rad - prev->upper_arm_elevation_rad);
      lo = prev->elbow_min_rad + w * (next->elbow_min_rad - prev->elbow_min_rad);
      hi = prev->elbow_max_rad + w * (next->elbow_max_rad - prev->elbow_max_rad);
    }
    add(RomConstraint::ElbowCoupling, lo - a[3]);
    add(RomConstraint::ElbowCoupling, a[3] - hi);
  }
  return out;
}

}  // namespace toorad

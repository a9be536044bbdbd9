#pragma once
/// @file
/// The gown's stretch constraint between subtasks: once one arm is in its sleeve, the gown runs from
/// that shoulder's top across the back to the other sleeve, so every later tool goal must stay
/// within reach of it — hard limit 0.50 m, with a soft cost on the excess over 0.46 m
/// (the authors' numbers).

#include <algorithm>
#include <cmath>
#include <vector>

#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

/// Limits of the stretch constraint (defaults: the authors').
template <class Scalar>
struct StretchLimits {
  Scalar allowable = Scalar(0.46);  ///< distance without cost [m]
  Scalar soft_band = Scalar(0.04);  ///< excess over `allowable` tolerated at a cost [m]; beyond it: infeasible
  /// The hard limit, allowable + soft_band [m].
  Scalar hard_limit() const noexcept { return allowable + soft_band; }
};

/// @throws InvalidArgument naming the field if a limit is not finite or is negative.
template <class Scalar>
void validate_stretch_limits(const StretchLimits<Scalar>& s) {
  TOORAD_CHECK(std::isfinite(s.allowable) && s.allowable > 0, "StretchLimits.allowable = ", s.allowable,
               ": must be finite and > 0");
  TOORAD_CHECK(std::isfinite(s.soft_band) && s.soft_band >= 0, "StretchLimits.soft_band = ", s.soft_band,
               ": must be finite and >= 0");
}

/// The stretch of one subtask's goals.
template <class Scalar>
struct Stretch {
  Scalar excess = 0;        ///< max over goals of (distance − allowable), ≥ 0 [m]: C_s when feasible
  Scalar max_distance = 0;  ///< the farthest goal from the anchor [m]
  int farthest_goal = -1;   ///< its index (−1 for no goals)
  bool feasible = true;     ///< excess ≤ soft_band
};

/// The stretch of `n` tool poses in W against `anchor` (p_W of the other armhole's top: the dressed
/// shoulder's top, the last waypoint of that arm's whole-arm path, or where a forearm-only subtask
/// left it: stretch_anchor_for in planner.hpp). Inputs finite, `limits` valid.
/// Allocation: none. Complexity: O(n).
template <class Scalar>
Stretch<Scalar> stretch(const Vec<Scalar, 3>& anchor, const Iso3<Scalar>* tool_poses, int n,
                        const StretchLimits<Scalar>& limits = StretchLimits<Scalar>{}) noexcept {
  Stretch<Scalar> out;
  for (int g = 0; g < n; ++g) {
    const Scalar d = (tool_poses[g].translation() - anchor).norm();
    if (out.farthest_goal < 0 || d > out.max_distance) {
      out.max_distance = d;
      out.farthest_goal = g;
    }
  }
  out.excess = std::max(Scalar(0), out.max_distance - limits.allowable);
  out.feasible = out.excess <= limits.soft_band;
  return out;
}

/// The stretch of a subtask's tool goals (see above).
template <class Scalar>
Stretch<Scalar> stretch(const Vec<Scalar, 3>& anchor, const std::vector<Iso3<Scalar>>& tool_goals,
                        const StretchLimits<Scalar>& limits = StretchLimits<Scalar>{}) noexcept {
  return stretch(anchor, tool_goals.data(), static_cast<int>(tool_goals.size()), limits);
}

}  // namespace toorad

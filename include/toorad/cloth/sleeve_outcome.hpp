#pragma once
/// @file
/// Did the sleeve go on? The signals read from a sleeve simulation every frame (does the opening
/// encircle the arm, how far along the arm has it come compared with the tool) and the rule that
/// turns a run of them into Success, Caught or Missed (the paper's three outcomes, Fig. 3; docs/cloth-simulation.md).

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/geometry/capsule.hpp"

namespace toorad {

/// What happened to the sleeve.
enum class SleeveOutcome {
  Success,  ///< the opening went round the hand and arrived at the goal with the tool
  Caught,   ///< the opening went round the hand (or touched the arm) but stalled behind the tool
  Missed,   ///< the opening passed the hand without going round it
};

/// "success" / "caught" / "missed".
constexpr const char* to_string(SleeveOutcome outcome) noexcept {
  return outcome == SleeveOutcome::Success ? "success" : outcome == SleeveOutcome::Caught ? "caught" : "missed";
}

/// The arm's axis as a polyline from the distal end (the fist's tip) towards the shoulder, with
/// arc length s measured from the first point. Frame: the simulation's.
template <class Scalar>
class ArmAxis {
 public:
  ArmAxis() = default;
  /// @throws InvalidArgument if fewer than 2 points, a point is not finite or two consecutive
  ///         points coincide.
  explicit ArmAxis(std::vector<Vec<Scalar, 3>> points) : points_(std::move(points)) {
    TOORAD_CHECK(points_.size() >= 2, "ArmAxis: ", points_.size(), " points: needs at least 2");
    arc_.assign(points_.size(), 0);
    for (std::size_t i = 0; i < points_.size(); ++i) {
      TOORAD_CHECK(points_[i].allFinite(), "ArmAxis: point ", i, " is not finite");
      if (i == 0) continue;
      const Scalar l = (points_[i] - points_[i - 1]).norm();
      TOORAD_CHECK(l > 0, "ArmAxis: points ", i - 1, " and ", i, " coincide");
      arc_[i] = arc_[i - 1] + l;
    }
  }
  const std::vector<Vec<Scalar, 3>>& points() const noexcept { return points_; }
  /// Makes this axis `rest` moved rigidly by X (points X · p; the arc lengths, which a rigid motion
  /// keeps, copied). Meant for an arm that moves as a whole: give this axis rest's point count
  /// first (a copy of rest) and the call never allocates.
  /// Allocation: none when this axis has rest's point count. Complexity: O(points).
  void assign_moved(const ArmAxis& rest, const Iso3<Scalar>& X) {
    points_.resize(rest.points_.size());
    arc_ = rest.arc_;
    for (std::size_t i = 0; i < points_.size(); ++i) points_[i] = X * rest.points_[i];
  }
  /// Makes this axis the polyline through points[0..count) in order, with their arc lengths: for
  /// an arm that changes shape as it moves. The points must be finite and consecutive ones
  /// distinct (the constructor's rules, not checked here).
  /// Allocation: none when the axis already has `count` points. Complexity: O(count).
  void assign(const Vec<Scalar, 3>* points, std::size_t count) {
    points_.resize(count);
    arc_.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      points_[i] = points[i];
      arc_[i] = i == 0 ? Scalar(0) : arc_[i - 1] + (points_[i] - points_[i - 1]).norm();
    }
  }

  /// Arc length of point i [m].
  Scalar arc_length(std::size_t i) const noexcept { return arc_[i]; }
  Scalar length() const noexcept { return arc_.back(); }

  /// Arc length of the axis point nearest to p, the first segment extended beyond the fist (so a
  /// point ahead of the arm has s < 0: how far it still has to go); at most length().
  /// Allocation: none. Complexity: O(points).
  Scalar project(const Vec<Scalar, 3>& p) const noexcept {
    Scalar best_d2 = std::numeric_limits<Scalar>::infinity(), best_s = 0;
    for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
      const Vec<Scalar, 3> e = points_[i + 1] - points_[i];
      const Scalar lowest = i == 0 ? -std::numeric_limits<Scalar>::infinity() : Scalar(0);
      const Scalar t = std::clamp((p - points_[i]).dot(e) / e.squaredNorm(), lowest, Scalar(1));
      const Scalar d2 = (points_[i] + t * e - p).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best_s = arc_[i] + t * (arc_[i + 1] - arc_[i]);
      }
    }
    return best_s;
  }

 private:
  std::vector<Vec<Scalar, 3>> points_;
  std::vector<Scalar> arc_;
};

/// Does the closed loop `rim` (points in order) go round the axis? TOORAD's "point-in-polygon"
/// test: fit the rim's plane (Newell normal through the centroid), intersect the axis polyline with
/// it, and count the winding number of the intersection nearest to the centroid around the rim
/// projected on the plane. True if that winding number is not zero.
/// @param rim_x,rim_y,rim_z coordinate arrays; `indices` the rim's particles in order.
/// Allocation: none. Complexity: O(rim + axis points).
template <class Scalar>
bool rim_encircles(const ArmAxis<Scalar>& axis, const Scalar* rim_x, const Scalar* rim_y, const Scalar* rim_z,
                   const std::vector<int>& indices) noexcept {
  using V3 = Vec<Scalar, 3>;
  const std::size_t m = indices.size();
  if (m < 3) return false;
  auto at = [&](std::size_t k) {
    const auto i = static_cast<std::size_t>(indices[k % m]);
    return V3(rim_x[i], rim_y[i], rim_z[i]);
  };
  V3 centroid = V3::Zero(), normal = V3::Zero();
  for (std::size_t k = 0; k < m; ++k) {
    const V3 a = at(k), b = at(k + 1);
    centroid += a;
    normal +=
        V3((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()), (a.x() - b.x()) * (a.y() + b.y()));
  }
  centroid /= Scalar(m);
  const Scalar area2 = normal.norm();
  if (!(area2 > Scalar(1e-12))) return false;  // a collapsed rim encircles nothing
  normal /= area2;
  // The axis crossing of the rim's plane nearest to the centroid.
  const auto& pts = axis.points();
  bool found = false;
  V3 hit = V3::Zero();
  Scalar best = std::numeric_limits<Scalar>::infinity();
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const Scalar d0 = normal.dot(pts[i] - centroid), d1 = normal.dot(pts[i + 1] - centroid);
    if ((d0 > 0 && d1 > 0) || (d0 < 0 && d1 < 0) || d0 == d1) continue;
    const V3 q = pts[i] + (d0 / (d0 - d1)) * (pts[i + 1] - pts[i]);
    const Scalar r = (q - centroid).squaredNorm();
    if (r < best) {
      best = r;
      hit = q;
      found = true;
    }
  }
  if (!found) return false;
  // Winding number in the plane (basis u, v ⊥ normal), by signed crossings of the ray +u from hit.
  const V3 u = detail::any_perpendicular(normal);
  const V3 v = normal.cross(u);
  int winding = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const V3 a = at(k) - hit, b = at(k + 1) - hit;
    const Scalar au = a.dot(u), av = a.dot(v), bu = b.dot(u), bv = b.dot(v);
    const Scalar cross = au * bv - av * bu;  // > 0: hit is left of a → b
    if (av <= 0 && bv > 0 && cross > 0) ++winding;
    if (av > 0 && bv <= 0 && cross < 0) --winding;
  }
  return winding != 0;
}

/// What one frame of a sleeve trial shows.
template <class Scalar>
struct SleeveFrame {
  Scalar time = 0;           ///< [s] since the pull started
  Scalar tool_progress = 0;  ///< arc length of the tool's projection on the arm axis [m]
  Scalar rim_progress = 0;   ///< arc length of the armhole centroid's projection [m]
  bool encircled = false;    ///< rim_encircles
  Scalar tool_force = 0;     ///< |force of the cloth on the tool| [N]
  Scalar arm_force = 0;      ///< |sum of the forces of the cloth on the arm's capsules| [N]
};

/// The thresholds of the outcome rule.
template <class Scalar>
struct SleeveOutcomeRule {
  Scalar pass_progress = 0;              ///< arc length of the back of the hand (the wrist) [m]
  Scalar goal_progress = 0;              ///< where the opening should arrive (elbow, shoulder) [m]
  Scalar goal_margin = Scalar(0.06);     ///< the opening may end this far short of the goal [m]
  Scalar stall_distance = Scalar(0.06);  ///< lag of the opening behind the tool at the end, beyond
                                         ///< the lag it had while settling, that means stuck [m]
  Scalar caught_force = Scalar(15);      ///< tool force that means stuck [N] (the executor's stop)
};

/// The decision and the signals that made it.
template <class Scalar>
struct SleeveVerdict {
  SleeveOutcome outcome = SleeveOutcome::Missed;
  bool passed_hand = false;        ///< the opening's centroid came past pass_progress
  bool encircled_at_hand = false;  ///< …and encircled the arm in that frame
  bool reached_goal = false;       ///< final rim progress ≥ goal_progress − goal_margin
  bool stalled = false;            ///< final extra lag > stall_distance or peak force > caught_force
  bool touched_arm = false;        ///< some frame had an arm force
  Scalar final_rim_progress = 0;
  Scalar max_extra_lag = 0;    ///< largest (tool − rim progress) minus its value in frame 0 [m]
  Scalar final_extra_lag = 0;  ///< the same in the last frame [m]
  Scalar peak_tool_force = 0;  ///< [N]
  Scalar force_cost = 0;       ///< TOORAD's: mean over frames of max(0, F − 1 N)/9 N
};

/// The outcome rule read frame by frame: add() each frame of a pull in time order (the first
/// gives the settled lag of the opening behind the tool), verdict() at any time decides from the
/// frames so far — the same decision and the same arithmetic, in the same order, as
/// classify_sleeve over the same frames. For simulations that run on without storing their frames
/// (execution with the cloth in the loop, control/mock_sleeve.hpp).
template <class Scalar>
class SleeveVerdictAccumulator {
 public:
  explicit SleeveVerdictAccumulator(const SleeveOutcomeRule<Scalar>& rule = {}) noexcept : rule_(rule) {}

  /// Allocation: none. Complexity: O(1).
  void add(const SleeveFrame<Scalar>& f) noexcept {
    if (frames_ == 0) lag0_ = f.tool_progress - f.rim_progress;
    ++frames_;
    if (!v_.passed_hand && f.rim_progress >= rule_.pass_progress) {
      v_.passed_hand = true;
      v_.encircled_at_hand = f.encircled;
    }
    v_.touched_arm = v_.touched_arm || f.arm_force > 0;
    v_.max_extra_lag = std::max(v_.max_extra_lag, f.tool_progress - f.rim_progress - lag0_);
    v_.peak_tool_force = std::max(v_.peak_tool_force, f.tool_force);
    cost_ += std::max(Scalar(0), f.tool_force - 1) / 9;
    last_ = f;
  }

  /// Frames added so far.
  long frames() const noexcept { return frames_; }
  /// Whether no later frame can change verdict().outcome: the opening came past the hand without
  /// encircling the arm (Missed), or encircled it there and the tool force has passed
  /// caught_force (Caught). A Success is never decided before the last frame (the opening may
  /// still stall). Allocation: none. Complexity: O(1).
  bool decided() const noexcept {
    return v_.passed_hand && (!v_.encircled_at_hand || v_.peak_tool_force > rule_.caught_force);
  }
  /// The last frame added (a default frame before the first).
  const SleeveFrame<Scalar>& last_frame() const noexcept { return last_; }

  /// The decision from the frames so far (classify_sleeve's rule); Missed with no frames.
  /// Allocation: none. Complexity: O(1).
  SleeveVerdict<Scalar> verdict() const noexcept {
    SleeveVerdict<Scalar> v = v_;
    if (frames_ == 0) return v;
    v.force_cost = cost_ / Scalar(frames_);
    v.final_rim_progress = last_.rim_progress;
    v.final_extra_lag = last_.tool_progress - last_.rim_progress - lag0_;
    v.reached_goal = v.final_rim_progress >= rule_.goal_progress - rule_.goal_margin;
    v.stalled = v.final_extra_lag > rule_.stall_distance || v.peak_tool_force > rule_.caught_force;
    if (!v.passed_hand) {
      v.outcome = v.touched_arm ? SleeveOutcome::Caught : SleeveOutcome::Missed;
    } else if (!v.encircled_at_hand) {
      v.outcome = SleeveOutcome::Missed;
    } else {
      v.outcome = v.reached_goal && !v.stalled ? SleeveOutcome::Success : SleeveOutcome::Caught;
    }
    return v;
  }

 private:
  SleeveOutcomeRule<Scalar> rule_;
  SleeveVerdict<Scalar> v_;
  SleeveFrame<Scalar> last_;
  Scalar lag0_ = 0, cost_ = 0;
  long frames_ = 0;
};

/// Classifies a trial from its frames (those of the pull, in time order; the first frame gives the
/// settled lag of the opening behind the tool):
///  - the opening never came past the hand: Caught if the cloth touched the arm, else Missed;
///  - it came past the hand without encircling the arm: Missed;
///  - it encircled the arm and arrived at the goal without stalling (lag and force): Success;
///  - otherwise Caught.
/// Allocation: none. Complexity: O(frames).
template <class Scalar>
SleeveVerdict<Scalar> classify_sleeve(const std::vector<SleeveFrame<Scalar>>& frames,
                                      const SleeveOutcomeRule<Scalar>& rule) noexcept {
  SleeveVerdictAccumulator<Scalar> accumulator(rule);
  for (const SleeveFrame<Scalar>& f : frames) accumulator.add(f);
  return accumulator.verdict();
}

}  // namespace toorad

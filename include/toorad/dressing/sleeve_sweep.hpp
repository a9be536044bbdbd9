#pragma once
/// @file
/// The paper's Fig. 3 sweep: the sleeve pulled along a 50th-percentile forearm held at several
/// angles from horizontal, from tool start offsets (Y, Z) on a grid, one sleeve trial each
/// (cloth/sleeve_trial.hpp). Y is the tool's lateral offset (horizontal, positive to the left of
/// the direction of travel), Z its height above the forearm's axis [m].

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

#include "toorad/body/measurements.hpp"
#include "toorad/cloth/sleeve.hpp"
#include "toorad/cloth/sleeve_outcome.hpp"
#include "toorad/cloth/sleeve_trial.hpp"
#include "toorad/cloth/xpbd_cloth.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/parallel.hpp"
#include "toorad/core/types.hpp"
#include "toorad/geometry/capsule.hpp"

namespace toorad {

/// min + i·step up to max. When the steps end on max, the upper half counts down from max, so that
/// a range symmetric about 0 gives exactly opposite values (the mirror cells of a sweep).
/// @throws InvalidArgument unless the bounds are finite, step > 0, max ≥ min and there are at most
///         1001 values.
inline std::vector<double> symmetric_range(double min, double max, double step) {
  TOORAD_CHECK(std::isfinite(min) && std::isfinite(max) && std::isfinite(step) && step > 0 && max >= min &&
                   (max - min) / step <= 1000,
               "symmetric_range(", min, ", ", max, ", ", step,
               "): needs finite bounds, step > 0, max >= min and at most 1001 values");
  std::vector<double> v;
  const double steps = (max - min) / step;
  const int count = static_cast<int>(std::floor(steps + 1e-9)) + 1;
  const bool ends_on_max = std::abs(steps - (count - 1)) <= 1e-9 * std::max(1.0, steps);
  for (int i = 0; i < count; ++i)
    v.push_back(ends_on_max && 2 * i > count - 1 ? max - (count - 1 - i) * step : min + i * step);
  return v;
}

/// The 50th-percentile forearm and hand, elbow at the origin, raised by `angle_rad` from
/// horizontal in the x–z plane.
inline SleeveArm<double> raised_forearm(double angle_rad) {
  const ArmMeasurements<double> m;
  const Vec<double, 3> d(std::cos(angle_rad), 0, std::sin(angle_rad));
  const Vec<double, 3> elbow = Vec<double, 3>::Zero();
  const Vec<double, 3> wrist = elbow + m.forearm_length_m * d, fist = wrist + m.hand_length_m * d;
  return make_sleeve_arm<double>(
      {make_tapered_capsule<double>(elbow, wrist, m.forearm_proximal_radius_m, m.forearm_distal_radius_m),
       make_tapered_capsule<double>(wrist, fist, m.hand_proximal_radius_m, m.fist_radius_m)});
}

/// One cell of the sweep and its trial's outcome.
struct SleeveSweepTrial {
  double angle_deg = 0, y_m = 0, z_m = 0;
  SleeveOutcome outcome = SleeveOutcome::Missed;
  bool tool_arm_collision = false;
  double peak_force_n = 0;
};

/// Runs one sleeve trial of `parameters`' sleeve (default: the hospital gown) per (angle, y, z),
/// angles outermost, in parallel on `pool` (null: serially); the result is in that order and the
/// same for any thread count. `progress`, if set, is called with the number of finished trials
/// (from any thread, in no particular order).
/// @throws InvalidArgument for an angle outside (−90°, 90°) or an invalid sleeve.
/// Allocation: the result and one cloth state per trial. Complexity: one sleeve trial per cell.
inline std::vector<SleeveSweepTrial> run_sleeve_sweep(const std::vector<double>& angles_deg,
                                                      const std::vector<double>& ys_m, const std::vector<double>& zs_m,
                                                      ThreadPool* pool = nullptr,
                                                      const std::function<void(std::size_t)>& progress = {},
                                                      const SleeveOptions<double>& parameters = {}) {
  for (double angle : angles_deg)
    TOORAD_CHECK(std::isfinite(angle) && std::abs(angle) < 90, "run_sleeve_sweep: angle ", angle,
                 " deg: must be in (-90, 90)");
  const auto sleeve = make_sleeve(parameters);
  const ClothModel<double> model(sleeve.mesh, parameters.cloth);
  std::vector<SleeveSweepTrial> trials;
  for (double angle : angles_deg)
    for (double y : ys_m)
      for (double z : zs_m) trials.push_back({angle, y, z});
  std::atomic<std::size_t> done{0};
  parallel_for(pool, trials.size(), [&](std::size_t k) {
    SleeveSweepTrial& t = trials[k];
    const SleeveArm<double> arm = raised_forearm(t.angle_deg * kPi / 180);
    ClothData<double> data(model);
    const auto result = run_sleeve_trial(model, data, sleeve, arm, straight_pull_path(arm, t.y_m, t.z_m));
    t.outcome = result.outcome();
    t.tool_arm_collision = result.tool_arm_collision;
    t.peak_force_n = result.verdict.peak_tool_force;
    const std::size_t n = ++done;
    if (progress) progress(n);
  });
  return trials;
}

}  // namespace toorad

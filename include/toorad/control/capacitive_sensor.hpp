#pragma once
/// @file
/// The capacitive proximity sensor of the authors' dressing tool (their public code, hrl-assistive's
/// hrl_dressing package): the raw capacitance c falls as the arm comes closer; with baseline b (the
/// mean far-from-the-arm reading taken when zeroing), x = max(b − c, −3.5) and the distance is
/// d = 1.101 / (x + 6.187) m (the "new slim tool"). The −3.5 clamp caps d at 1.101 / 2.687 ≈ 0.41 m;
/// the tool is used within about 0.10 m, beyond which a reading is reported invalid.

#include <algorithm>
#include <cmath>

#include "toorad/core/check.hpp"

namespace toorad {

/// The raw-capacitance ↔ distance model and the sensor's usable range.
struct CapacitiveModel {
  double gain_m = 1.101;       ///< numerator of the distance model [m·count]
  double offset = 6.187;       ///< added to the baseline-subtracted reading [count]
  double clamp = -3.5;         ///< lowest baseline-subtracted reading [count]
  double baseline = 0;         ///< raw reading with no arm near [count]
  double range_m = 0.10;       ///< readings farther than this are invalid [m]
  double noise_counts = 0.05;  ///< standard deviation of the raw reading's noise [count]
};

/// @throws InvalidArgument naming the field unless every value is finite, gain_m, range_m > 0,
///         noise_counts ≥ 0, and offset + clamp > 0 (so every distance is finite).
inline void validate_capacitive_model(const CapacitiveModel& o) {
  TOORAD_CHECK(std::isfinite(o.gain_m) && o.gain_m > 0, "CapacitiveModel.gain_m = ", o.gain_m,
               ": must be finite and > 0");
  TOORAD_CHECK(std::isfinite(o.offset) && std::isfinite(o.clamp) && o.offset + o.clamp > 0,
               "CapacitiveModel.offset + clamp = ", o.offset + o.clamp, ": must be finite and > 0");
  TOORAD_CHECK(std::isfinite(o.baseline), "CapacitiveModel.baseline = ", o.baseline, ": must be finite");
  TOORAD_CHECK(std::isfinite(o.range_m) && o.range_m > 0, "CapacitiveModel.range_m = ", o.range_m,
               ": must be finite and > 0");
  TOORAD_CHECK(std::isfinite(o.noise_counts) && o.noise_counts >= 0, "CapacitiveModel.noise_counts = ", o.noise_counts,
               ": must be finite and >= 0");
}

/// Distance [m] for a raw reading (the authors' formula). Allocation: none. Complexity: O(1).
inline double capacitive_distance(const CapacitiveModel& m, double raw) noexcept {
  return m.gain_m / (std::max(m.baseline - raw, m.clamp) + m.offset);
}

/// The raw reading the sensor gives at distance d > 0 [m] from the arm surface (the inverse of
/// capacitive_distance wherever the clamp is not active).
/// Allocation: none. Complexity: O(1).
inline double capacitive_raw(const CapacitiveModel& m, double distance_m) noexcept {
  return m.baseline - (m.gain_m / std::max(distance_m, 1e-6) - m.offset);
}

}  // namespace toorad

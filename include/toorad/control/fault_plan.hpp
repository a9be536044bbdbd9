#pragma once
/// @file
/// A declarative, seeded plan of hardware faults for the mock robot: each fault has a kind, a time
/// window [start_s, end_s) of simulated time and a magnitude whose unit depends on the kind.

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "toorad/core/check.hpp"

namespace toorad {

/// What goes wrong (magnitude's meaning in brackets).
enum class FaultKind {
  CapacitiveDropout,    ///< readings invalid (NaN) [unused]
  CapacitiveNoise,      ///< extra Gaussian noise on the distance [m, standard deviation]
  CapacitiveBias,       ///< distance offset [m]
  CapacitiveStuck,      ///< the reading freezes at its value and stamp at start_s [unused]
  FtSpike,              ///< an added force along the tool's −z [N]
  FtDropout,            ///< F/T readings invalid (NaN) [unused]
  FtSaturation,         ///< channels clamp at ± magnitude and the sensor flags saturation [N]
  MissedTicks,          ///< read() returns the previous sample (feedback frozen) [unused]
  Jitter,               ///< each cycle's period is off by up to ± magnitude [s] (the runner applies it)
  EmergencyStop,        ///< the run-stop is pressed from start_s on [unused]
  CommunicationFailure  ///< read() and write() return Error from start_s on [unused]
};
inline constexpr int kFaultKindCount = 11;

constexpr const char* to_string(FaultKind k) noexcept {
  switch (k) {
    case FaultKind::CapacitiveDropout:
      return "capacitive_dropout";
    case FaultKind::CapacitiveNoise:
      return "capacitive_noise";
    case FaultKind::CapacitiveBias:
      return "capacitive_bias";
    case FaultKind::CapacitiveStuck:
      return "capacitive_stuck";
    case FaultKind::FtSpike:
      return "ft_spike";
    case FaultKind::FtDropout:
      return "ft_dropout";
    case FaultKind::FtSaturation:
      return "ft_saturation";
    case FaultKind::MissedTicks:
      return "missed_ticks";
    case FaultKind::Jitter:
      return "jitter";
    case FaultKind::EmergencyStop:
      return "emergency_stop";
    case FaultKind::CommunicationFailure:
      return "communication_failure";
  }
  return "?";
}

/// Parses a fault kind's name (to_string's spelling).
/// @throws InvalidArgument naming the value otherwise.
inline FaultKind parse_fault_kind(const std::string& s) {
  for (int i = 0; i < kFaultKindCount; ++i)
    if (s == to_string(static_cast<FaultKind>(i))) return static_cast<FaultKind>(i);
  detail::raise_invalid_argument("fault kind '", s, "' is not known");
}

/// One fault.
struct Fault {
  FaultKind kind = FaultKind::CapacitiveDropout;
  double start_s = 0;                                      ///< simulated time it begins [s]
  double end_s = std::numeric_limits<double>::infinity();  ///< when it ends [s] (may be infinite)
  double magnitude = 0;                                    ///< see FaultKind

  bool active(double t) const noexcept { return t >= start_s && t < end_s; }
};

/// Up to kCapacity faults (fixed size: the mock copies it without allocating).
class FaultPlan {
 public:
  static constexpr int kCapacity = 32;

  /// Adds a fault.
  /// @throws InvalidArgument naming the field unless start_s is finite and ≥ 0, end_s > start_s
  ///         (infinity allowed), the magnitude is finite (> 0 for noise, saturation and jitter,
  ///         ≥ 0 for a spike), and the plan has room.
  FaultPlan& add(const Fault& f) {
    const std::string name = std::string("fault ") + to_string(f.kind);
    TOORAD_CHECK(count_ < kCapacity, "FaultPlan: more than ", kCapacity, " faults");
    TOORAD_CHECK(std::isfinite(f.start_s) && f.start_s >= 0, name, ".start_s = ", f.start_s,
                 ": must be finite and >= 0");
    TOORAD_CHECK(!std::isnan(f.end_s) && f.end_s > f.start_s, name, ".end_s = ", f.end_s,
                 ": must be > start_s = ", f.start_s);
    TOORAD_CHECK(std::isfinite(f.magnitude), name, ".magnitude = ", f.magnitude, ": must be finite");
    const bool positive =
        f.kind == FaultKind::CapacitiveNoise || f.kind == FaultKind::FtSaturation || f.kind == FaultKind::Jitter;
    TOORAD_CHECK(!positive || f.magnitude > 0, name, ".magnitude = ", f.magnitude, ": must be > 0");
    TOORAD_CHECK(f.kind != FaultKind::FtSpike || f.magnitude >= 0, name, ".magnitude = ", f.magnitude,
                 ": must be >= 0");
    TOORAD_CHECK(f.kind != FaultKind::Jitter || f.magnitude < 0.025, name, ".magnitude = ", f.magnitude,
                 ": must be < 0.025 s (half the 20 Hz period)");
    faults_[static_cast<std::size_t>(count_++)] = f;
    return *this;
  }

  int size() const noexcept { return count_; }
  bool empty() const noexcept { return count_ == 0; }
  const Fault& operator[](int i) const noexcept { return faults_[static_cast<std::size_t>(i)]; }

  /// The first fault of `kind` active at t, or nullptr. Allocation: none. Complexity: O(size).
  const Fault* active(FaultKind kind, double t) const noexcept {
    for (int i = 0; i < count_; ++i) {
      const Fault& f = faults_[static_cast<std::size_t>(i)];
      if (f.kind == kind && f.active(t)) return &f;
    }
    return nullptr;
  }

 private:
  std::array<Fault, kCapacity> faults_{};
  int count_ = 0;
};

}  // namespace toorad

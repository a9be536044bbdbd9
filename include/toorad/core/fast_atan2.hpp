#pragma once
/// @file
/// atan2 inline, for kinematics hot loops (the closed-form IK takes up to five per solution;
/// glibc's atan2 is an out-of-line call of several hundred instructions).
///
/// Method: with t = min(|x|, |y|) / max(|x|, |y|) ∈ [0, 1] and c = k/8 the nearest eighth,
/// atan t = atan c + atan u, u = (t − c)/(1 + t·c), |u| ≤ 1/16; t − c is exact (Sterbenz) and
/// atan c is tabulated as a sum of two doubles (computed to 60 digits), atan u is its Taylor series
/// to u¹³ (truncation below 1e-19 relative); then the octant is restored with π/2 and π as
/// two-double sums. Accuracy: within 2 ulp of std::atan2 (tests/core checks 4 million arguments).
/// Zeros, infinities and NaN go to std::atan2, so every special case is the standard one.

#include <cmath>

namespace toorad {

namespace detail {
// atan(k/8) = kAtanEighthHi[k] + kAtanEighthLo[k], k = 0 … 8.
inline constexpr double kAtanEighthHi[9] = {
    0.0,
    0x1.fd5ba9aac2f6ep-4,
    0x1.f5b75f92c80ddp-3,
    0x1.6f61941e4def1p-2,
    0x1.dac670561bb4fp-2,
    0x1.1e00babdefeb4p-1,
    0x1.4978fa3269ee1p-1,
    0x1.700a7c5784634p-1,
    0x1.921fb54442d18p-1,
};
inline constexpr double kAtanEighthLo[9] = {
    0.0,
    -0x1.cd37686760c17p-59,
    0x1.8ab6e3cf7afbdp-57,
    -0x1.c63aae6f6e918p-56,
    0x1.a2b7f222f65e2p-56,
    -0x1.928df287a668fp-58,
    0x1.2419a87f2a458p-56,
    -0x1.8c34d25aadef6p-56,
    0x1.1a62633145c07p-55,
};
inline constexpr double kPiHi = 0x1.921fb54442d18p+1, kPiLo = 0x1.1a62633145c07p-53;
inline constexpr double kHalfPiHi = 0x1.921fb54442d18p+0, kHalfPiLo = 0x1.1a62633145c07p-54;
}  // namespace detail

/// The angle of (x, y) in (−π, π], as std::atan2(y, x).
/// Allocation: none. Complexity: 2 divisions and ~25 flops (special cases: one std::atan2).
template <class Scalar>
inline Scalar fast_atan2(Scalar y, Scalar x) noexcept {
  const double yd = static_cast<double>(y), xd = static_cast<double>(x);
  const double ax = std::abs(xd), ay = std::abs(yd);
  // Both finite and not both zero, else the standard conventions (quiet for NaN: no FE_INVALID).
  if (!(std::isless(ax, HUGE_VAL) && std::isless(ay, HUGE_VAL)) || (ax == 0 && ay == 0))
    return static_cast<Scalar>(std::atan2(yd, xd));
  const bool steep = ay > ax;
  const double t = steep ? ax / ay : ay / ax;  // [0, 1]
  const int k = static_cast<int>(t * 8 + 0.5);
  const double c = k * 0.125;
  const double u = (t - c) / (1 + t * c);
  const double u2 = u * u;
  const double series =
      u * u2 * (-1.0 / 3 + u2 * (1.0 / 5 + u2 * (-1.0 / 7 + u2 * (1.0 / 9 + u2 * (-1.0 / 11 + u2 * (1.0 / 13))))));
  double r = detail::kAtanEighthHi[k] + (u + (series + detail::kAtanEighthLo[k]));  // atan t ∈ [0, π/4]
  if (steep) r = (detail::kHalfPiHi - r) + detail::kHalfPiLo;
  if (xd < 0) r = (detail::kPiHi - r) + detail::kPiLo;
  return static_cast<Scalar>(std::signbit(yd) ? -r : r);
}

}  // namespace toorad

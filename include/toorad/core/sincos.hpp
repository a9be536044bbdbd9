#pragma once
/// @file
/// sin and cos of an angle together, inline and branch-light, one at a time or for a fixed-size
/// vector of angles at once, for kinematics hot loops (a chain's forward kinematics needs one pair
/// per joint; libm's sincos is an out-of-line call of ~10 ns).
///
/// Method: x = n·π/2 + r with n = round(2x/π) and r ∈ [−π/4, π/4] computed with π/2 split in three
/// parts (Cody & Waite; the split constants are fdlibm's), then the Taylor polynomials of sin r (to
/// r¹⁷) and cos r (to r¹⁸), whose truncation error on [−π/4, π/4] is below 1e-19, and the quadrant
/// swap, done on the bits without branches; n is rounded by adding and subtracting 1.5·2^52 (no
/// libm call). Accuracy: within 2 ulp of the true values for |x| ≤ 1e5 (tested against
/// std::sin/cos); larger |x| and non-finite x fall back to std::sin and std::cos.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "toorad/core/types.hpp"

namespace toorad {

namespace detail {

/// The reduction and polynomials for |x| ≤ 1e5, without the range test: branch-free (quadrant
/// selection and sign on the bits), so a loop over several angles vectorizes.
inline void sincos_in_range(double x, double& s, double& c) noexcept {
  // round(2x/π) to nearest, ties to even: adding 1.5·2^52 leaves no fraction bits (|2x/π| < 2^51
  // here), and the low bits of the sum's representation are then n's (two's complement).
  constexpr double kRound = 0x1.8p52;
  const double shifted = x * 0.63661977236758134308 + kRound;  // 2/π
  const double n = shifted - kRound;
  constexpr double kPio2Part1 = 1.57079632673412561417e+00;
  constexpr double kPio2Part2 = 6.07710050630396597660e-11;
  constexpr double kPio2Part3 = 2.02226624871116645580e-21;
  const double r = ((x - n * kPio2Part1) - n * kPio2Part2) - n * kPio2Part3;
  const double r2 = r * r;
  // sin r = r (1 − r²/3! + r⁴/5! − …), cos r = 1 − r²/2! + r⁴/4! − … (Horner).
  const double sp =
      r + r * r2 *
              (-1.0 / 6 +
               r2 * (1.0 / 120 +
                     r2 * (-1.0 / 5040 +
                           r2 * (1.0 / 362880 + r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800 +
                                                                              r2 * (-1.0 / 1307674368000 +
                                                                                    r2 * (1.0 / 355687428096000))))))));
  const double cp =
      1 + r2 * (-0.5 +
                r2 * (1.0 / 24 +
                      r2 * (-1.0 / 720 +
                            r2 * (1.0 / 40320 +
                                  r2 * (-1.0 / 3628800 +
                                        r2 * (1.0 / 479001600 +
                                              r2 * (-1.0 / 87178291200 +
                                                    r2 * (1.0 / 20922789888000 + r2 * (-1.0 / 6402373705728000)))))))));
  // Quadrant q = n mod 4: (sin, cos) = (sp, cp), (cp, −sp), (−sp, −cp), (−cp, sp).
  std::uint64_t quadrant, sp_bits, cp_bits;
  std::memcpy(&quadrant, &shifted, sizeof quadrant);
  std::memcpy(&sp_bits, &sp, sizeof sp_bits);
  std::memcpy(&cp_bits, &cp, sizeof cp_bits);
  const std::uint64_t odd = 0 - (quadrant & 1);  // all ones in quadrants 1 and 3
  const std::uint64_t s_bits = ((cp_bits & odd) | (sp_bits & ~odd)) ^ ((quadrant & 2) << 62);
  const std::uint64_t c_bits = ((sp_bits & odd) | (cp_bits & ~odd)) ^ (((quadrant + 1) & 2) << 62);
  std::memcpy(&s, &s_bits, sizeof s);
  std::memcpy(&c, &c_bits, sizeof c);
}

/// Whether sincos_in_range applies (quiet for NaN: no FE_INVALID).
template <class Scalar>
bool sincos_reducible(Scalar x) noexcept {
  return std::islessequal(std::abs(x), Scalar(1e5));
}

}  // namespace detail

/// Sets s = sin(x) and c = cos(x).
/// Allocation: none. Complexity: ~25 flops.
template <class Scalar>
inline void sincos(Scalar x, Scalar& s, Scalar& c) noexcept {
  if (!detail::sincos_reducible(x)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  double sd, cd;
  detail::sincos_in_range(static_cast<double>(x), sd, cd);
  s = static_cast<Scalar>(sd);
  c = static_cast<Scalar>(cd);
}

/// Sets s_i = sin(x_i) and c_i = cos(x_i) for every entry of a fixed-size vector, with the same
/// results as the scalar form; when every |x_i| ≤ 1e5 the angles are reduced and evaluated
/// together (two per SSE2 instruction in double), which for the 8 angles of a chain takes about
/// half the time of 8 scalar calls.
/// Allocation: none. Complexity: ~25 flops per entry.
template <class Scalar, int N>
inline void sincos(const Vec<Scalar, N>& x, Vec<Scalar, N>& s, Vec<Scalar, N>& c) noexcept {
  static_assert(N > 0, "sincos: a fixed-size vector");
  bool reducible = true;
  for (int i = 0; i < N; ++i) reducible = reducible && detail::sincos_reducible(x[i]);
  if (!reducible) {
    for (int i = 0; i < N; ++i) sincos(x[i], s[i], c[i]);
    return;
  }
  constexpr auto kN = static_cast<std::size_t>(N);
  double xd[kN], sd[kN], cd[kN];
  for (std::size_t i = 0; i < kN; ++i) xd[i] = static_cast<double>(x[static_cast<Eigen::Index>(i)]);
  for (std::size_t i = 0; i < kN; ++i) detail::sincos_in_range(xd[i], sd[i], cd[i]);
  for (std::size_t i = 0; i < kN; ++i) {
    s[static_cast<Eigen::Index>(i)] = static_cast<Scalar>(sd[i]);
    c[static_cast<Eigen::Index>(i)] = static_cast<Scalar>(cd[i]);
  }
}

}  // namespace toorad

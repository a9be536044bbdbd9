#pragma once
/// @file
/// sin and cos of one angle together, inline and branch-light, for kinematics hot loops (a chain's
/// forward kinematics needs one pair per joint; libm's sincos is an out-of-line call of ~10 ns).
///
/// Method: x = n·π/2 + r with n = round(2x/π) and r ∈ [−π/4, π/4] computed with π/2 split in three
/// parts (Cody & Waite; the split constants are fdlibm's), then the Taylor polynomials of sin r (to
/// r¹⁷) and cos r (to r¹⁸), whose truncation error on [−π/4, π/4] is below 1e-19, and the quadrant
/// swap; n is rounded by adding and subtracting 1.5·2^52 (no libm call). Accuracy: within 2 ulp of
/// the true values for |x| ≤ 1e5 (tested against std::sin/cos); larger |x| and non-finite x fall
/// back to std::sin and std::cos.

#include <cmath>

namespace toorad {

/// Sets s = sin(x) and c = cos(x).
/// Allocation: none. Complexity: ~25 flops.
template <class Scalar>
inline void sincos(Scalar x, Scalar& s, Scalar& c) noexcept {
  if (!std::islessequal(std::abs(x), Scalar(1e5))) {  // quiet for NaN (no FE_INVALID)
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  const double xd = static_cast<double>(x);
  // round(2x/π) to nearest, ties to even: adding and subtracting 1.5·2^52 leaves no fraction bits
  // (|2x/π| < 2^51 here). Without SSE4.1, std::nearbyint is an out-of-line libm call.
  constexpr double kRound = 0x1.8p52;
  const double n = (xd * 0.63661977236758134308 + kRound) - kRound;  // 2/π
  constexpr double kPio2Part1 = 1.57079632673412561417e+00;
  constexpr double kPio2Part2 = 6.07710050630396597660e-11;
  constexpr double kPio2Part3 = 2.02226624871116645580e-21;
  const double r = ((xd - n * kPio2Part1) - n * kPio2Part2) - n * kPio2Part3;
  const double r2 = r * r;
  // sin r = r (1 − r²/3! + r⁴/5! − …), cos r = 1 − r²/2! + r⁴/4! − … (Horner).
  const double sp =
      r + r * r2 *
              (-1.0 / 6 +
               r2 * (1.0 / 120 +
                     r2 * (-1.0 / 5040 +
                           r2 * (1.0 / 362880 +
                                 r2 * (-1.0 / 39916800 +
                                       r2 * (1.0 / 6227020800 + r2 * (-1.0 / 1307674368000 + r2 * (1.0 / 355687428096000))))))));
  const double cp =
      1 + r2 * (-0.5 +
                r2 * (1.0 / 24 +
                      r2 * (-1.0 / 720 +
                            r2 * (1.0 / 40320 +
                                  r2 * (-1.0 / 3628800 +
                                        r2 * (1.0 / 479001600 +
                                              r2 * (-1.0 / 87178291200 +
                                                    r2 * (1.0 / 20922789888000 + r2 * (-1.0 / 6402373705728000)))))))));
  // Quadrant q: (sin, cos) = (sp, cp), (cp, −sp), (−sp, −cp), (−cp, sp) for q = 0 … 3 (selects, no branches).
  const long quadrant = static_cast<long>(n) & 3;
  const bool odd = (quadrant & 1) != 0;
  const double sv = (odd ? cp : sp) * ((quadrant & 2) ? -1.0 : 1.0);
  const double cv = (odd ? sp : cp) * (((quadrant + 1) & 2) ? -1.0 : 1.0);
  s = static_cast<Scalar>(sv);
  c = static_cast<Scalar>(cv);
}

}  // namespace toorad

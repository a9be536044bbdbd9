#pragma once
/// @file
/// Kinematic isotropy and the joint-limit-weighted kinematic isotropy (JLWKI) TOORAD scores robot
/// dexterity with.
///
/// For an M×N Jacobian J and A = J·T·Jᵀ (T = I for plain isotropy):
///   Δ = det(A)^(1/M) / (tr(A)/M),
/// the geometric over the arithmetic mean of A's eigenvalues, in [0, 1]: 1 when J·Jᵀ ∝ I, 0 when J
/// is rank-deficient. M is the number of rows (6 for the PR2 arm, linear rows over angular rows,
/// unscaled, as the authors computed it; the paper's text writes n).
///
/// JLWKI weights joint i by t_i = 1 − φ^κ_i with κ_i = δ_i/λ + 1 and δ_i = (distance from q_i to
/// its nearest limit)/(half range) = (q_r − |q_r − (q_i − q_i⁻)|)/q_r, q_r = (q_i⁺ − q_i⁻)/2:
/// t = 1 − φ (0.5 for φ = 0.5) at a limit, → 1 toward the middle (0.875 at δ = 0.1 for the
/// defaults φ = 0.5, λ = 0.05), t = 1 for continuous joints. Outside the limits δ < 0 and t < 1 − φ;
/// t is clamped at 0 (reached at δ = −λ), so a joint far outside its limits removes its column.
///
/// Numerics: det(A) comes from a Cholesky factorization. A pivot below 1e3·M·ε·tr(A) is treated
/// as exactly rank-deficient and the result is 0: in double precision Δ cannot be resolved below
/// about (1e3·M·ε)^(1/M) ≈ 0.02 for M = 6 anyway. The result is never NaN: non-finite input gives 0.

#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

namespace detail {
/// det(A)^(1/M) / (tr(A)/M) for a symmetric positive semi-definite A; 0 when (numerically) singular.
template <class Scalar, int M>
Scalar isotropy_of_gram(const Mat<Scalar, M, M>& A) noexcept {
  const Scalar trace = A.trace();
  if (!(trace > 0) || !std::isfinite(trace)) return 0;
  const Eigen::LLT<Mat<Scalar, M, M>> llt(A);
  if (llt.info() != Eigen::Success) return 0;
  const Scalar tolerance = Scalar(1e3) * Scalar(M) * std::numeric_limits<Scalar>::epsilon() * trace;
  Scalar log_det = 0;
  for (int i = 0; i < M; ++i) {
    const Scalar pivot = llt.matrixLLT()(i, i);
    if (!(pivot * pivot > tolerance)) return 0;
    log_det += 2 * std::log(pivot);
  }
  return std::exp(log_det / Scalar(M)) / (trace / Scalar(M));
}
}  // namespace detail

/// Kinematic isotropy Δ = det(J·Jᵀ)^(1/M) / (tr(J·Jᵀ)/M) ∈ [0, 1].
/// Allocation: none. Complexity: O(M²·N + M³).
template <class Scalar, int M, int N>
Scalar kinematic_isotropy(const Mat<Scalar, M, N>& J) noexcept {
  if (!J.allFinite()) return 0;
  const Mat<Scalar, M, M> A = J * J.transpose();
  return detail::isotropy_of_gram<Scalar, M>(A);
}

/// The JLWKI weight t_i of one joint (see the file comment); 1 for a continuous joint.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Scalar jlwki_joint_weight(Scalar q, Scalar lower, Scalar upper, bool continuous, Scalar phi = Scalar(0.5),
                          Scalar lambda = Scalar(0.05)) noexcept {
  if (continuous) return 1;
  const Scalar half_range = (upper - lower) / 2;
  const Scalar delta = (half_range - std::abs(half_range - (q - lower))) / half_range;
  const Scalar t = 1 - std::pow(phi, delta / lambda + 1);
  return t > 0 ? t : Scalar(0);
}

/// JLWKI = det(J·T·Jᵀ)^(1/M) / (tr(J·T·Jᵀ)/M), T = diag(jlwki_joint_weight(q_i, …)).
/// @throws InvalidArgument naming the argument when phi ∉ (0, 1), lambda is not finite and > 0,
///         or a non-continuous joint's limits are not finite with lower < upper.
/// @return a value in [0, 1]; 0 for a rank-deficient J·T·Jᵀ or non-finite J or q.
/// Allocation: none. Complexity: O(M²·N + M³).
template <class Scalar, int M, int N>
Scalar jlwki(const Mat<Scalar, M, N>& J, const Vec<Scalar, N>& q, const Vec<Scalar, N>& lower,
             const Vec<Scalar, N>& upper, const std::array<bool, static_cast<std::size_t>(N)>& continuous,
             Scalar phi = Scalar(0.5), Scalar lambda = Scalar(0.05)) {
  TOORAD_CHECK(phi > 0 && phi < 1, "jlwki: phi = ", phi, ": must be in (0, 1)");
  TOORAD_CHECK(std::isfinite(lambda) && lambda > 0, "jlwki: lambda = ", lambda, ": must be finite and > 0");
  for (int i = 0; i < N; ++i) {
    if (continuous[static_cast<std::size_t>(i)]) continue;
    TOORAD_CHECK(std::isfinite(lower[i]) && std::isfinite(upper[i]) && lower[i] < upper[i], "jlwki: joint ", i,
                 " limits [", lower[i], ", ", upper[i], "]: must be finite with lower < upper");
  }
  if (!J.allFinite() || !q.allFinite()) return 0;
  Vec<Scalar, N> t;
  for (int i = 0; i < N; ++i)
    t[i] = jlwki_joint_weight(q[i], lower[i], upper[i], continuous[static_cast<std::size_t>(i)], phi, lambda);
  const Mat<Scalar, M, M> A = J * t.asDiagonal() * J.transpose();
  return detail::isotropy_of_gram<Scalar, M>(A);
}

}  // namespace toorad

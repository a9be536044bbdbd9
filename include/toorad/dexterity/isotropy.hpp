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
/// Numerics: det(A) comes from a fraction-free elimination of A / (tr(A)/M). A squared Cholesky
/// pivot below 1e3·M·ε there is treated as exactly rank-deficient and the result is 0: in double
/// precision Δ cannot be resolved below about (1e3·M·ε)^(1/M) ≈ 0.01 for M = 6 anyway. The result
/// is never NaN: non-finite input gives 0.

#include <array>
#include <cmath>
#include <cstddef>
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
  const Eigen::Index m = A.rows();
  const Scalar mean = trace / Scalar(m);
  const Scalar tolerance = Scalar(1e3) * Scalar(m) * std::numeric_limits<Scalar>::epsilon();  // relative to mean
  if constexpr (M == Eigen::Dynamic) {
    // Run-time size (allocates): Eigen's Cholesky, same pivot rule.
    const Eigen::LLT<Mat<Scalar, M, M>> llt(A / mean);
    if (llt.info() != Eigen::Success) return 0;
    Scalar det_ratio = 1;
    for (Eigen::Index i = 0; i < m; ++i) {
      const Scalar d = llt.matrixLLT()(i, i) * llt.matrixLLT()(i, i);
      if (!(d > tolerance)) return 0;
      det_ratio *= d;
    }
    return std::pow(det_ratio, Scalar(1) / Scalar(m));
  }
  // Fraction-free (Bareiss) elimination of B = A/mean: after step k, B_kk is the leading
  // (k+1)×(k+1) minor of B, and B_kk / B_(k−1)(k−1) the k-th Cholesky pivot (squared), so the
  // last B_kk is det(B) ≤ 1 and no quantity over- or underflows. The only division, by the
  // previous minor, is known a step ahead and off the elimination's critical path (a Cholesky
  // factorization waits for a square root and a division per column). Only the lower triangle of
  // A is read. Plain loops over the compile-time size.
  constexpr std::size_t kM = M == Eigen::Dynamic ? 1 : static_cast<std::size_t>(M);
  const Scalar inv_mean = Scalar(1) / mean;
  Scalar B[kM][kM];
  for (std::size_t j = 0; j < kM; ++j)
    for (std::size_t i = j; i < kM; ++i)
      B[i][j] = A(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) * inv_mean;
  Scalar minor = 1;  // the previous leading minor
  for (std::size_t k = 0; k < kM; ++k) {
    const Scalar pivot = B[k][k];
    // Cholesky pivot pivot/minor: (numerically) rank-deficient, or not positive semi-definite.
    if (!(pivot > tolerance * minor)) return 0;
    const Scalar inv_minor = Scalar(1) / minor;
    for (std::size_t j = k + 1; j < kM; ++j)
      for (std::size_t i = j; i < kM; ++i) B[i][j] = (pivot * B[i][j] - B[i][k] * B[j][k]) * inv_minor;
    minor = pivot;
  }
  return std::pow(minor, Scalar(1) / Scalar(m));
}

/// The lower triangle of J·diag(t)·Jᵀ (the upper is left unset): what isotropy_of_gram reads, in
/// half the products of the full matrix.
template <class Scalar, int M, int N>
void lower_weighted_gram(const Mat<Scalar, M, N>& J, const Vec<Scalar, N>& t, Mat<Scalar, M, M>& A) noexcept {
  const Eigen::Index m = J.rows(), n = J.cols();
  for (Eigen::Index j = 0; j < m; ++j) {
    for (Eigen::Index i = j; i < m; ++i) {
      Scalar sum = 0;
      for (Eigen::Index k = 0; k < n; ++k) sum += J(i, k) * t[k] * J(j, k);
      A(i, j) = sum;
    }
  }
}

/// The JLWKI weight with log φ given: t = 1 − exp(κ·log φ), clamped at 0.
template <class Scalar>
Scalar jlwki_weight(Scalar q, Scalar lower, Scalar upper, bool continuous, Scalar log_phi, Scalar lambda) noexcept {
  if (continuous) return 1;
  const Scalar half_range = (upper - lower) / 2;
  const Scalar delta = (half_range - std::abs(half_range - (q - lower))) / half_range;
  const Scalar t = 1 - std::exp((delta / lambda + 1) * log_phi);
  return t > 0 ? t : Scalar(0);
}

/// jlwki() without the checks of phi, lambda and the limits, which the caller has made
/// (log_phi = ln φ): for hot loops that validated them once.
template <class Scalar, int M, int N>
Scalar jlwki_validated(const Mat<Scalar, M, N>& J, const Vec<Scalar, N>& q, const Vec<Scalar, N>& lower,
                       const Vec<Scalar, N>& upper, const std::array<bool, static_cast<std::size_t>(N)>& continuous,
                       Scalar log_phi, Scalar lambda) noexcept {
  if (!J.allFinite() || !q.allFinite()) return 0;
  Vec<Scalar, N> t;
  for (int i = 0; i < N; ++i)
    t[i] = jlwki_weight(q[i], lower[i], upper[i], continuous[static_cast<std::size_t>(i)], log_phi, lambda);
  if constexpr (M == Eigen::Dynamic) {  // (N is fixed: `continuous` is a std::array)
    const Mat<Scalar, M, M> A = J * t.asDiagonal() * J.transpose();
    return isotropy_of_gram<Scalar, M>(A);
  } else {
    Mat<Scalar, M, M> A;
    lower_weighted_gram(J, t, A);
    return isotropy_of_gram<Scalar, M>(A);
  }
}
}  // namespace detail

/// Kinematic isotropy Δ = det(J·Jᵀ)^(1/M) / (tr(J·Jᵀ)/M) ∈ [0, 1].
/// Allocation: none for fixed sizes (a run-time-sized J allocates). Complexity: O(M²·N + M³).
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
  return detail::jlwki_weight(q, lower, upper, continuous, std::log(phi), lambda);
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
  return detail::jlwki_validated(J, q, lower, upper, continuous, std::log(phi), lambda);
}

}  // namespace toorad

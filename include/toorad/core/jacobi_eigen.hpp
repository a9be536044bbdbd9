#pragma once
/// @file
/// Symmetric eigendecomposition by cyclic Jacobi rotations, warm-started from a basis that nearly
/// diagonalizes the matrix. For a matrix that changes a little between calls (CMA-ES's covariance)
/// the previous eigenvectors leave only small off-diagonal terms, and one or two sweeps finish the
/// job: several times faster than a cold tridiagonal QL for small n, and allocation-free for fixed
/// and dynamic sizes.

#include <cmath>
#include <limits>

#include "toorad/core/types.hpp"

namespace toorad {

/// Eigen-decomposition A = V diag(λ) Vᵀ of a symmetric n×n matrix.
///
/// @tparam N size, fixed or Eigen::Dynamic.
/// Allocation: the constructor sizes the workspace (for Dynamic); compute() allocates nothing.
/// Thread-safety: one instance per thread.
template <class Scalar, int N>
class JacobiEigenSolver {
 public:
  using MatN = Mat<Scalar, N, N>;
  using VecN = Vec<Scalar, N>;

  /// @param n the matrix size (must equal N when N is fixed).
  explicit JacobiEigenSolver(Eigen::Index n = (N == Eigen::Dynamic ? 0 : N))
      : vectors_(MatN::Identity(n, n)),
        values_(VecN::Zero(n)),
        rotated_(MatN::Zero(n, n)),
        product_(MatN::Zero(n, n)) {}

  /// Decomposes the symmetric matrix A, starting from the eigenvectors of the previous call (or the
  /// identity before the first call, or after reset_basis()). Only A's values are read, both
  /// triangles. Rotations are applied until every off-diagonal entry satisfies
  /// |a_pq| ≤ ε √|a_pp a_qq| (ε = machine epsilon), i.e. the eigenvalues are found to high
  /// relative accuracy.
  /// @return true on convergence within `max_sweeps` sweeps; on false the result is the last
  ///         iterate (still an orthogonal similarity of A, not fully diagonal).
  /// Allocation: none. Complexity: O(n³) per sweep plus 4n³ for the warm start.
  template <class Derived>
  bool compute(const Eigen::MatrixBase<Derived>& A, int max_sweeps = 50) noexcept {
    const Eigen::Index n = values_.size();
    product_.noalias() = A * vectors_;
    rotated_.noalias() = vectors_.transpose() * product_;
    constexpr Scalar eps = std::numeric_limits<Scalar>::epsilon();
    Mat<Scalar, N, N>& a = rotated_;
    MatN& v = vectors_;
    bool converged = false;
    for (int sweep = 0; sweep < max_sweeps && !converged; ++sweep) {
      converged = true;
      for (Eigen::Index p = 0; p < n; ++p) {
        for (Eigen::Index q = p + 1; q < n; ++q) {
          const Scalar apq = a(p, q);
          if (apq * apq <= eps * eps * std::abs(a(p, p) * a(q, q))) continue;
          converged = false;
          // Rotation J (J_pp = J_qq = c, J_pq = s, J_qp = −s) with (JᵀAJ)_pq = 0, the smaller angle;
          // entries updated in Rutishauser's form with tau = s/(1 + c) for accuracy.
          const Scalar theta = (a(q, q) - a(p, p)) / (2 * apq);
          const Scalar t = std::abs(theta) > Scalar(1e150)
                               ? 1 / (2 * theta)
                               : (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(theta * theta + 1));
          const Scalar c = 1 / std::sqrt(t * t + 1);
          const Scalar s = t * c;
          const Scalar tau = s / (1 + c);
          a(p, p) -= t * apq;
          a(q, q) += t * apq;
          a(p, q) = a(q, p) = 0;
          for (Eigen::Index r = 0; r < n; ++r) {
            if (r == p || r == q) continue;
            const Scalar g = a(r, p);
            const Scalar h = a(r, q);
            a(r, p) = a(p, r) = g - s * (h + g * tau);
            a(r, q) = a(q, r) = h + s * (g - h * tau);
          }
          for (Eigen::Index r = 0; r < n; ++r) {
            const Scalar g = v(r, p);
            const Scalar h = v(r, q);
            v(r, p) = g - s * (h + g * tau);
            v(r, q) = h + s * (g - h * tau);
          }
        }
      }
    }
    values_ = rotated_.diagonal();
    return converged;
  }

  /// Forgets the warm start: the next compute() starts from the identity.
  void reset_basis() noexcept { vectors_.setIdentity(); }

  /// Eigenvalues (unsorted; entry i belongs to column i of eigenvectors()).
  const VecN& eigenvalues() const noexcept { return values_; }
  /// Orthonormal eigenvectors, one per column.
  const MatN& eigenvectors() const noexcept { return vectors_; }

 private:
  MatN vectors_;
  VecN values_;
  MatN rotated_;
  MatN product_;
};

}  // namespace toorad

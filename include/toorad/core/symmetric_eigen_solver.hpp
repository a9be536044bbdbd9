#pragma once
/// @file
/// Eigendecomposition of a symmetric matrix that is recomputed often (CMA-ES's covariance), with
/// the faster method for the size: the warm-started Jacobi solver of jacobi_eigen.hpp up to
/// n = kJacobiMaxSize, Eigen's tridiagonal QL (SelfAdjointEigenSolver) above. Measured on the
/// project's 2-core machine (g++ 12, -O3), one decomposition of a slowly changing SPD matrix:
/// n = 4: Jacobi 0.53 µs, QL 0.75 µs; n = 10: Jacobi 6.7 µs, QL 4.7 µs; n = 40: 240 µs vs 80 µs.

#include <type_traits>

#include <Eigen/Eigenvalues>

#include "toorad/core/jacobi_eigen.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

/// A = V diag(λ) Vᵀ for symmetric n×n A, by the method that is faster for n.
///
/// @tparam N size, fixed or Eigen::Dynamic.
/// Allocation: the constructor sizes the workspace. compute() allocates nothing for fixed N and for
/// n ≤ kJacobiMaxSize; for N = Eigen::Dynamic with n > kJacobiMaxSize, Eigen's QL allocates one
/// workspace vector per call.
/// Thread-safety: one instance per thread.
template <class Scalar, int N>
class SymmetricEigenSolver {
 public:
  using MatN = Mat<Scalar, N, N>;
  using VecN = Vec<Scalar, N>;
  /// Largest size decomposed by warm-started Jacobi rotations.
  static constexpr int kJacobiMaxSize = 4;

  /// @param n the matrix size (must equal N when N is fixed).
  explicit SymmetricEigenSolver(Eigen::Index n = (N == Eigen::Dynamic ? 0 : N))
      : use_jacobi_(n <= kJacobiMaxSize),
        jacobi_(make<JacobiStorage>(use_jacobi_ ? n : 0)),
        ql_(make<QlStorage>(use_jacobi_ ? 0 : n)) {}

  /// Decomposes the symmetric matrix A (Jacobi reads both triangles, QL the lower one).
  /// @return false if the method did not converge (the result is then unreliable).
  /// Complexity: O(n³).
  template <class Derived>
  bool compute(const Eigen::MatrixBase<Derived>& A) noexcept {
    if constexpr (!kFixedLarge) {
      if (use_jacobi_) return jacobi_.compute(A);
    }
    if constexpr (!kFixedSmall) {
      ql_.compute(A);
      return ql_.info() == Eigen::Success;
    }
    return false;
  }

  /// Forgets the Jacobi warm start (no effect for QL).
  void reset_basis() noexcept {
    if constexpr (!kFixedLarge) {
      if (use_jacobi_) jacobi_.reset_basis();
    }
  }

  /// Eigenvalues, entry i belonging to column i of eigenvectors() (order unspecified).
  const VecN& eigenvalues() const noexcept {
    if constexpr (kFixedSmall) {
      return jacobi_.eigenvalues();
    } else if constexpr (kFixedLarge) {
      return ql_.eigenvalues();
    } else {
      return use_jacobi_ ? jacobi_.eigenvalues() : ql_.eigenvalues();
    }
  }

  /// Orthonormal eigenvectors, one per column.
  const MatN& eigenvectors() const noexcept {
    if constexpr (kFixedSmall) {
      return jacobi_.eigenvectors();
    } else if constexpr (kFixedLarge) {
      return ql_.eigenvectors();
    } else {
      return use_jacobi_ ? jacobi_.eigenvectors() : ql_.eigenvectors();
    }
  }

 private:
  static constexpr bool kFixedSmall = N != Eigen::Dynamic && N <= kJacobiMaxSize;
  static constexpr bool kFixedLarge = N != Eigen::Dynamic && N > kJacobiMaxSize;
  struct Unused {};

  using JacobiStorage = std::conditional_t<kFixedLarge, Unused, JacobiEigenSolver<Scalar, N>>;
  using QlStorage = std::conditional_t<kFixedSmall, Unused, Eigen::SelfAdjointEigenSolver<MatN>>;

  // Built in place (guaranteed copy elision): assigning a size-constructed Eigen solver would copy
  // its not-yet-initialized status field.
  template <class T>
  static T make(Eigen::Index n) {
    if constexpr (std::is_same_v<T, Unused>) {
      static_cast<void>(n);
      return T{};
    } else {
      return T(n);
    }
  }

  bool use_jacobi_;
  JacobiStorage jacobi_;
  QlStorage ql_;
};

}  // namespace toorad

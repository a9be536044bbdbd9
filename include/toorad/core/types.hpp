#pragma once
/// @file
/// Short names for the Eigen types toorad uses everywhere. Sizes are compile-time where small
/// (N fixed) or Eigen::Dynamic.

#include <Eigen/Core>
#include <Eigen/Geometry>

/// `inline`, and inlined whatever the compiler's size heuristics say: for the few-flop kernels of
/// kinematics hot loops (a 3×3 column rotation), where a call costs as much as the work.
#if defined(__GNUC__) || defined(__clang__)
#define TOORAD_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define TOORAD_ALWAYS_INLINE inline
#endif

namespace toorad {

/// Marker for a size known only at run time (Eigen::Dynamic).
inline constexpr int kDynamic = Eigen::Dynamic;

/// Column vector of size N.
template <class Scalar, int N>
using Vec = Eigen::Matrix<Scalar, N, 1>;

/// Dynamic-size column vector.
template <class Scalar>
using VecX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

/// R×C matrix (row vectors get Eigen's row-major default automatically).
template <class Scalar, int R, int C>
using Mat = Eigen::Matrix<Scalar, R, C>;

/// Rigid transform in 3-D: X_AB maps coordinates in B to coordinates in A.
template <class Scalar>
using Iso3 = Eigen::Transform<Scalar, 3, Eigen::Isometry>;

}  // namespace toorad

#pragma once
/// @file
/// A fixed-size coordinate tuple that is not an Eigen vector: the storage of the small value types
/// (an arm's angles, a robot's base pose) that must not convert into each other silently.
///
/// Each such type derives from `Coordinates<Scalar, N>` and adds its constructors and named
/// accessors. Nothing converts implicitly in either direction: an Eigen expression becomes a value
/// only through the derived type's `explicit` constructor, and a value becomes an Eigen vector only
/// through `coeffs()`, so an optimizer's vector, an arm configuration and a base pose meet only
/// where the code says so (as manif's and Sophus' Lie-group types keep their `coeffs()`).

#include <type_traits>

#include "toorad/core/types.hpp"

namespace toorad {

/// N coordinates of one Scalar type, zero by default. Not for direct use: see the file comment.
template <class Scalar, int N>
class Coordinates {
 public:
  static constexpr int kSize = N;
  using ScalarType = Scalar;
  using Vector = Vec<Scalar, N>;

  /// The coordinates as an Eigen vector (for arithmetic, optimizers and files).
  const Vector& coeffs() const noexcept { return v_; }
  Vector& coeffs() noexcept { return v_; }

  /// Coordinate i, 0 ≤ i < N (checked by Eigen's assertions in debug builds).
  Scalar operator[](int i) const noexcept { return v_[i]; }
  Scalar& operator[](int i) noexcept { return v_[i]; }

  /// Whether every coordinate is finite.
  bool allFinite() const noexcept { return v_.allFinite(); }

 protected:
  Coordinates() noexcept : v_(Vector::Zero()) {}
  template <class Derived>
  explicit Coordinates(const Eigen::MatrixBase<Derived>& v) noexcept : v_(v) {}
  ~Coordinates() = default;
  Coordinates(const Coordinates&) = default;
  Coordinates& operator=(const Coordinates&) = default;

 private:
  Vector v_;
};

/// Exact equality of two values of the same coordinate type (never of two different ones).
template <class T, class = std::enable_if_t<std::is_base_of_v<Coordinates<typename T::ScalarType, T::kSize>, T>>>
bool operator==(const T& a, const T& b) noexcept {
  return a.coeffs() == b.coeffs();
}
template <class T, class = std::enable_if_t<std::is_base_of_v<Coordinates<typename T::ScalarType, T::kSize>, T>>>
bool operator!=(const T& a, const T& b) noexcept {
  return !(a == b);
}

}  // namespace toorad

#pragma once
/// @file
/// Solid cylinders and their exact signed distance with gradient.

#include <cmath>

#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

/// A solid cylinder: centre, unit axis, radius and full length (all in W, metres).
template <class Scalar>
struct Cylinder {
  Vec<Scalar, 3> center = Vec<Scalar, 3>::Zero();
  Vec<Scalar, 3> axis = Vec<Scalar, 3>::UnitZ();  ///< unit
  Scalar radius = 0;
  Scalar length = 0;
};

/// A validated cylinder (the axis is normalized).
/// @throws InvalidArgument (naming `what`) for non-finite values, a zero axis or a negative size.
template <class Scalar>
Cylinder<Scalar> make_cylinder(const Vec<Scalar, 3>& center, const Vec<Scalar, 3>& axis, Scalar radius, Scalar length,
                               const char* what = "cylinder") {
  TOORAD_CHECK(center.allFinite(), what, ".center must be finite");
  TOORAD_CHECK(axis.allFinite() && axis.norm() > 0, what, ".axis = (", axis.x(), ", ", axis.y(), ", ", axis.z(),
               "): must be finite and non-zero");
  TOORAD_CHECK(std::isfinite(radius) && radius >= 0, what, ".radius = ", radius, ": must be finite and >= 0");
  TOORAD_CHECK(std::isfinite(length) && length >= 0, what, ".length = ", length, ": must be finite and >= 0");
  return Cylinder<Scalar>{center, axis.normalized(), radius, length};
}

/// Signed distance from p to the cylinder surface (negative inside) and optionally its gradient.
/// On the axis, where the radial direction is undefined, a fixed perpendicular is used.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Scalar cylinder_signed_distance(const Cylinder<Scalar>& c, const Vec<Scalar, 3>& p,
                                Vec<Scalar, 3>* gradient = nullptr) noexcept {
  const Vec<Scalar, 3> w = p - c.center;
  const Scalar z = w.dot(c.axis);
  const Vec<Scalar, 3> radial = w - z * c.axis;
  const Scalar rho = radial.norm();
  const Vec<Scalar, 3> radial_unit = rho > 0 ? Vec<Scalar, 3>(radial / rho) : Vec<Scalar, 3>(c.axis.unitOrthogonal());
  const Vec<Scalar, 3> axial_unit = z >= 0 ? c.axis : Vec<Scalar, 3>(-c.axis);
  const Scalar dr = rho - c.radius;              // radial excess
  const Scalar dz = std::abs(z) - c.length / 2;  // axial excess
  if (dr > 0 && dz > 0) {                        // beyond the rim
    const Scalar d = std::hypot(dr, dz);
    if (gradient) *gradient = (dr * radial_unit + dz * axial_unit) / d;
    return d;
  }
  if (dr >= dz) {
    if (gradient) *gradient = radial_unit;
    return dr;
  }
  if (gradient) *gradient = axial_unit;
  return dz;
}

}  // namespace toorad

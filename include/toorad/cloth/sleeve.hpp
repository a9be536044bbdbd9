#pragma once
/// @file
/// The hospital-gown sleeve: a tapered open tube whose leading opening (the armhole) is gripped at
/// its top by a parallel-jaw tool, with the material and solver parameters of its simulation.

#include <cmath>
#include <vector>

#include "toorad/cloth/cloth_mesh.hpp"
#include "toorad/cloth/xpbd_cloth.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

/// Sleeve geometry, grip and material. Lengths in metres. Nobody published the PhysX sleeve's
/// numbers: the starting values were cloth.md §2.4's and the authors' "opening is 28 cm long" (a
/// 0.56 m perimeter); the defaults below are those calibrated against the paper's Fig. 3 (README,
/// "Sleeve calibration"): a 0.70 m armhole held over 0.16 m of its rim (the gripped arc keeps the
/// top of the opening spread, as the gown's own weight does on the real rig), limp fabric, low
/// friction.
template <class Scalar>
struct SleeveParameters {
  Scalar armhole_perimeter = Scalar(0.70);  ///< leading opening, gripped [m]
  Scalar cuff_perimeter = Scalar(0.40);     ///< trailing opening [m]
  Scalar length = Scalar(0.45);             ///< armhole → cuff along the seam [m]
  int around = 40;                          ///< particles per ring, even, ≥ 8
  int rings = 25;                           ///< rings from armhole to cuff, ≥ 2
  Scalar mass = Scalar(0.05);               ///< [kg]
  Scalar jaw_width = Scalar(0.16);  ///< grip footprint along the rim, centred on the top [m]
  Scalar jaw_depth = Scalar(0.015); ///< grip footprint from the rim along the sleeve [m]
  ClothParameters<Scalar> cloth = default_cloth();  ///< material and solver

  /// The calibrated material: inextensible with tethers, limp (bending stiffness 1e-6 N m), light
  /// air damping, friction μ = 0.1 against skin, 60 frames/s × 15 substeps.
  static ClothParameters<Scalar> default_cloth() {
    ClothParameters<Scalar> p;
    p.substeps = 15;
    p.bending_compliance = Scalar(1e6);
    p.damping = Scalar(1);
    p.static_friction = Scalar(0.1);
    p.kinetic_friction = Scalar(0.1);
    p.thickness = Scalar(0.004);
    return p;
  }
};

/// A sleeve mesh with its two openings (particle indices in ring order).
template <class Scalar>
struct SleeveMesh {
  ClothMesh<Scalar> mesh;
  std::vector<int> armhole;  ///< the leading rim, gripped at its top
  std::vector<int> cuff;
};

/// Builds the sleeve in the tool frame T (x: direction of travel, z: up): the armhole ring in the
/// plane x = 0 with its top at the tool origin, the tube trailing along −x to the cuff, every
/// ring's top on the line y = z = 0 (the seam), perimeter linear from armhole to cuff. Ring k,
/// particle j sits at angle φ = 2πj/around from the top; index k·around + j. Quads are split
/// along diagonals alternating with k + j, so the mesh is mirror-symmetric about y = 0. The
/// gripped particles are those within jaw_depth of the armhole and jaw_width/2 (arc) of the top
/// (at least the top particle).
/// @throws InvalidArgument naming the field for non-finite or non-positive sizes, an odd or too
///         small `around`, or rings < 2.
/// Allocation: the mesh. Complexity: O(around · rings).
template <class Scalar>
SleeveMesh<Scalar> make_sleeve(const SleeveParameters<Scalar>& p) {
  auto positive = [](Scalar value, const char* field) {
    TOORAD_CHECK(std::isfinite(value) && value > 0, "SleeveParameters.", field, " = ", value, ": must be finite and > 0");
  };
  positive(p.armhole_perimeter, "armhole_perimeter");
  positive(p.cuff_perimeter, "cuff_perimeter");
  positive(p.length, "length");
  positive(p.mass, "mass");
  positive(p.jaw_width, "jaw_width");
  TOORAD_CHECK(std::isfinite(p.jaw_depth) && p.jaw_depth >= 0, "SleeveParameters.jaw_depth = ", p.jaw_depth,
               ": must be finite and >= 0");
  TOORAD_CHECK(p.around >= 8 && p.around % 2 == 0, "SleeveParameters.around = ", p.around, ": must be even and >= 8");
  TOORAD_CHECK(p.rings >= 2, "SleeveParameters.rings = ", p.rings, ": must be >= 2");
  const Scalar pi = Scalar(3.14159265358979323846);
  SleeveMesh<Scalar> sleeve;
  ClothMesh<Scalar>& mesh = sleeve.mesh;
  mesh.mass = p.mass;
  mesh.positions.resize(3, p.around * p.rings);
  for (int k = 0; k < p.rings; ++k) {
    const Scalar f = Scalar(k) / Scalar(p.rings - 1);
    const Scalar radius = ((1 - f) * p.armhole_perimeter + f * p.cuff_perimeter) / (2 * pi);
    for (int j = 0; j < p.around; ++j) {
      const Scalar phi = 2 * pi * Scalar(j) / Scalar(p.around);
      const Scalar x = -f * p.length;
      mesh.positions.col(k * p.around + j) = Vec<Scalar, 3>(x, radius * std::sin(phi), radius * (std::cos(phi) - 1));
      const Scalar arc = radius * std::min(phi, 2 * pi - phi);
      if (-x <= p.jaw_depth && arc <= p.jaw_width / 2) mesh.gripped.push_back(k * p.around + j);
    }
  }
  for (int k = 0; k + 1 < p.rings; ++k) {
    for (int j = 0; j < p.around; ++j) {
      const int a = k * p.around + j, b = k * p.around + (j + 1) % p.around;
      append_quad(mesh.triangles, a, b, a + p.around, b + p.around, (k + j) % 2 == 0);
    }
  }
  for (int j = 0; j < p.around; ++j) {
    sleeve.armhole.push_back(j);
    sleeve.cuff.push_back((p.rings - 1) * p.around + j);
  }
  return sleeve;
}

}  // namespace toorad

#pragma once
/// @file
/// The hospital-gown sleeve: a tapered open tube whose leading opening (the armhole) is gripped at
/// its top by a parallel-jaw tool, with the material and solver parameters of its simulation.

#include <algorithm>
#include <cmath>
#include <vector>

#include "toorad/cloth/cloth_mesh.hpp"
#include "toorad/cloth/xpbd_cloth.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

/// Sleeve geometry, grip and material. Lengths in metres. Nobody published the PhysX sleeve's
/// numbers: the starting values were the authors' "opening is 28 cm long" (a 0.56 m perimeter);
/// the defaults below are those calibrated against the paper's Fig. 3 (docs/cloth-simulation.md, "The
/// sleeve"): a 0.70 m armhole held over 0.16 m of its rim (the gripped arc keeps the top of the
/// opening spread, as the gown's own weight does on the real rig), limp fabric, low friction, 46
/// particles per ring (the rim's resolution sets how much of the jaw's arc the gripped particles
/// span, which the outcomes at steep forearms depend on).
template <class Scalar>
struct SleeveOptions {
  Scalar armhole_perimeter = Scalar(0.70);       ///< leading opening, gripped [m]
  Scalar cuff_perimeter = Scalar(0.40);          ///< trailing opening [m]
  Scalar length = Scalar(0.45);                  ///< armhole → cuff along the seam [m]
  int around = 46;                               ///< particles per ring, even, ≥ 8 (1,150 particles in all)
  int rings = 25;                                ///< rings from armhole to cuff, ≥ 2
  Scalar mass = Scalar(0.05);                    ///< [kg]
  Scalar jaw_width = Scalar(0.16);               ///< grip footprint along the rim, centred on the top [m]
  Scalar jaw_depth = Scalar(0.015);              ///< grip footprint from the rim along the sleeve [m]
  ClothOptions<Scalar> cloth = default_cloth();  ///< material and solver

  /// The calibrated material: inextensible with tethers, limp (bending stiffness 1e-6 N m), light
  /// air damping, friction μ = 0.1 against skin, 60 frames/s × 15 substeps.
  static ClothOptions<Scalar> default_cloth() {
    ClothOptions<Scalar> p;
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
/// particle j sits at angle φ = 2π(j + ½)/around from the top (so that no particle lies on the
/// plane y = 0); index k·around + j. The mesh is exactly mirror-symmetric about y = 0 and says so
/// (ClothMesh::mirror: (k, j) ↔ (k, around − 1 − j), the positions of one half negated in y): the
/// quads are split along diagonals alternating with k + j on one half and mirrored on the other,
/// and the two columns of quads that straddle the plane (at the top and at the bottom) carry both
/// diagonals and their rungs as stretch-only edges, without triangles. Masses are lumped by quad
/// area (a quarter to each corner). The gripped particles are those within jaw_depth of the
/// armhole and jaw_width/2 (arc) of the top (at least the two beside it).
/// @throws InvalidArgument naming the field for non-finite or non-positive sizes, an odd or too
///         small `around`, or rings < 2.
/// Allocation: the mesh. Complexity: O(around · rings).
template <class Scalar>
SleeveMesh<Scalar> make_sleeve(const SleeveOptions<Scalar>& p) {
  auto positive = [](Scalar value, const char* field) {
    TOORAD_CHECK(std::isfinite(value) && value > 0, "SleeveOptions.", field, " = ", value, ": must be finite and > 0");
  };
  positive(p.armhole_perimeter, "armhole_perimeter");
  positive(p.cuff_perimeter, "cuff_perimeter");
  positive(p.length, "length");
  positive(p.mass, "mass");
  positive(p.jaw_width, "jaw_width");
  TOORAD_CHECK(std::isfinite(p.jaw_depth) && p.jaw_depth >= 0, "SleeveOptions.jaw_depth = ", p.jaw_depth,
               ": must be finite and >= 0");
  TOORAD_CHECK(p.around >= 8 && p.around % 2 == 0, "SleeveOptions.around = ", p.around, ": must be even and >= 8");
  TOORAD_CHECK(p.rings >= 2, "SleeveOptions.rings = ", p.rings, ": must be >= 2");
  const Scalar pi = Scalar(3.14159265358979323846);
  const int n = p.around, half = p.around / 2;
  SleeveMesh<Scalar> sleeve;
  ClothMesh<Scalar>& mesh = sleeve.mesh;
  mesh.positions.resize(3, n * p.rings);
  mesh.mirror.resize(static_cast<std::size_t>(n * p.rings));
  for (int k = 0; k < p.rings; ++k) {
    const Scalar f = Scalar(k) / Scalar(p.rings - 1);
    const Scalar radius = ((1 - f) * p.armhole_perimeter + f * p.cuff_perimeter) / (2 * pi);
    const Scalar x = -f * p.length;
    for (int j = 0; j < n; ++j) {
      const int left = std::min(j, n - 1 - j);  // the column on the +y half
      const Scalar phi = 2 * pi * (Scalar(left) + Scalar(0.5)) / Scalar(n);
      const Scalar side = j < half ? radius * std::sin(phi) : -(radius * std::sin(phi));
      mesh.positions.col(k * n + j) = Vec<Scalar, 3>(x, side, radius * (std::cos(phi) - 1));
      mesh.mirror[static_cast<std::size_t>(k * n + j)] = k * n + n - 1 - j;
      if (-x <= p.jaw_depth && (radius * phi <= p.jaw_width / 2 || left == 0)) mesh.gripped.push_back(k * n + j);
    }
  }
  std::vector<Scalar> mass(static_cast<std::size_t>(n * p.rings), 0);
  auto triangle_area = [&](int a, int b, int c) {
    const Vec<Scalar, 3> pa = mesh.positions.col(a);
    return (Vec<Scalar, 3>(mesh.positions.col(b)) - pa).cross(Vec<Scalar, 3>(mesh.positions.col(c)) - pa).norm() / 2;
  };
  Scalar total = 0;
  for (int k = 0; k + 1 < p.rings; ++k) {
    for (int j = 0; j < n; ++j) {
      const int a = k * n + j, b = k * n + (j + 1) % n, c = a + n, d = b + n;
      const Scalar area = triangle_area(a, b, d) + triangle_area(a, d, c);
      total += area;
      for (int v : {a, b, c, d}) mass[static_cast<std::size_t>(v)] += area / 4;
      if (j == n - 1 || j == half - 1) {  // straddles the plane y = 0: both diagonals, no triangles
        mesh.edges.push_back({a, d});
        mesh.edges.push_back({b, c});
      } else {
        append_quad(mesh.triangles, a, b, c, d, (k + j + (j >= half ? 1 : 0)) % 2 == 0);
      }
    }
  }
  for (int k = 0; k < p.rings; ++k) {  // the rungs of the straddling columns
    mesh.edges.push_back({k * n + n - 1, k * n});
    mesh.edges.push_back({k * n + half - 1, k * n + half});
  }
  for (std::size_t i = 0; i < mass.size(); ++i) {
    const auto image = static_cast<std::size_t>(mesh.mirror[i]);
    mesh.particle_masses.push_back(p.mass / total * mass[std::min(i, image)]);  // mirror pairs weigh the same
  }
  mesh.mass = p.mass;
  for (int j = 0; j < n; ++j) {
    sleeve.armhole.push_back(j);
    sleeve.cuff.push_back((p.rings - 1) * n + j);
  }
  return sleeve;
}

}  // namespace toorad

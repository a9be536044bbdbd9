#pragma once
/// @file
/// The input of a cloth simulation: a triangle mesh at rest, its mass, and the particles a tool
/// holds. Plus a generator for rectangular sheets (tests, benchmarks, tablecloths).

#include <array>
#include <vector>

#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

/// A cloth at rest. The simulation's frame is the frame of `positions` (W for the sleeve; keep the
/// origin near the cloth in float, see ClothOptions).
template <class Scalar>
struct ClothMesh {
  /// Rest positions, 3 × n [m]. Edge lengths at rest are the stretch constraints' rest lengths.
  Eigen::Matrix<Scalar, 3, Eigen::Dynamic> positions;
  /// Triangles (particle indices, any orientation). Every edge of a triangle is a stretch
  /// constraint; every edge shared by two triangles carries a bending constraint.
  std::vector<std::array<int, 3>> triangles;
  /// Extra stretch-only edges (particle pairs), e.g. seams or strings; may be the only edges (a
  /// chain has no triangles). Pairs already on a triangle are not repeated.
  std::vector<std::array<int, 2>> edges;
  /// Total mass [kg], lumped to the particles by area (a third of each triangle to each corner).
  /// Used only when particle_masses is empty.
  Scalar mass = Scalar(0.05);
  /// Optional per-particle masses [kg] (size n, each > 0), replacing the lumped `mass`.
  std::vector<Scalar> particle_masses;
  /// Particles held by the tool (kinematic, infinite mass), each listed once. They follow the tool
  /// rigidly: particle k sits at X_WT · (X_WT_rest⁻¹ · positions.col(k)).
  std::vector<int> gripped;
  /// The tool's pose in the simulation frame when the cloth is at rest.
  Iso3<Scalar> X_WT_rest = Iso3<Scalar>::Identity();
  /// Optional mirror symmetry (size n, or empty for none): particle i's image under a reflection
  /// of the rest mesh is mirror[i]. It must be an involution that maps edges onto edges, triangles
  /// onto triangles and gripped particles onto gripped ones, and a free particle may not be its own
  /// image (a constraint and its image would both move it). ClothModel then solves every
  /// constraint in the same colour as its image, with corresponding particle roles and identical
  /// parameters, so that a simulation started from exactly mirrored positions, with a mirrored
  /// tool path and mirrored colliders, stays the exact mirror image of the other, bit for bit (for
  /// a reflection that negates one coordinate of the simulation frame, e.g. y → −y). One caveat:
  /// where the compiler contracts a·b + c·d into a fused multiply-add, a bending stencil that is its
  /// own image (possible only around gripped particles on the plane) may differ in the last bit.
  std::vector<int> mirror;
};

/// Appends the two triangles of the quad (a, b) on one row, (c, d) on the next (a above c, b above
/// d), split along a–d when `even`, else along b–c. Alternating `even` with the parity of the quad's
/// row + column gives a mesh without a preferred shear direction that is symmetric under reversing
/// the columns (the diagonal flips with the parity).
/// Allocation: the triangles. Complexity: O(1).
inline void append_quad(std::vector<std::array<int, 3>>& triangles, int a, int b, int c, int d, bool even) {
  if (even) {
    triangles.push_back({a, b, d});
    triangles.push_back({a, d, c});
  } else {
    triangles.push_back({a, b, c});
    triangles.push_back({b, d, c});
  }
}

/// A rectangular sheet: (columns × rows) particles at origin + i/(columns−1)·edge_u +
/// j/(rows−1)·edge_v, particle index j·columns + i, quads split by append_quad with the parity of
/// i + j (so the mesh is symmetric under i → columns−1−i when columns is odd). Nothing gripped; the tool rests at the
/// identity.
/// @throws InvalidArgument if columns or rows < 2, or an edge vector is not finite or zero.
/// Allocation: the mesh. Complexity: O(columns · rows).
template <class Scalar>
ClothMesh<Scalar> make_grid_mesh(const Vec<Scalar, 3>& origin, const Vec<Scalar, 3>& edge_u,
                                 const Vec<Scalar, 3>& edge_v, int columns, int rows, Scalar mass) {
  TOORAD_CHECK(columns >= 2, "make_grid_mesh: columns = ", columns, ": must be >= 2");
  TOORAD_CHECK(rows >= 2, "make_grid_mesh: rows = ", rows, ": must be >= 2");
  TOORAD_CHECK(origin.allFinite(), "make_grid_mesh: origin must be finite");
  TOORAD_CHECK(edge_u.allFinite() && edge_u.squaredNorm() > 0, "make_grid_mesh: edge_u must be finite and non-zero");
  TOORAD_CHECK(edge_v.allFinite() && edge_v.squaredNorm() > 0, "make_grid_mesh: edge_v must be finite and non-zero");
  ClothMesh<Scalar> mesh;
  mesh.mass = mass;
  mesh.positions.resize(3, columns * rows);
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      mesh.positions.col(j * columns + i) =
          origin + (Scalar(i) / Scalar(columns - 1)) * edge_u + (Scalar(j) / Scalar(rows - 1)) * edge_v;
    }
  }
  mesh.triangles.reserve(static_cast<std::size_t>(2 * (columns - 1) * (rows - 1)));
  for (int j = 0; j + 1 < rows; ++j) {
    for (int i = 0; i + 1 < columns; ++i) {
      const int a = j * columns + i, b = a + 1, c = a + columns, d = c + 1;
      append_quad(mesh.triangles, a, b, c, d, (i + j) % 2 == 0);
    }
  }
  return mesh;
}

}  // namespace toorad

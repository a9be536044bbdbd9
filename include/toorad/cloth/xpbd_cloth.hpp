#pragma once
/// @file
/// Position-based cloth: XPBD (Macklin, Müller, Chentanez 2016) with small steps (Macklin et al.
/// 2019: many substeps of one iteration each). Particles in structure-of-arrays storage; stretch
/// (distance) constraints on every mesh edge, isometric bending (Bergou et al. 2006) on every
/// interior edge, long-range attachments (tethers, Kim et al. 2012) from the gripped particles,
/// kinematic particles driven by a tool pose, tapered-capsule and plane colliders with Coulomb
/// friction (Macklin et al. 2014), velocity damping. Model/Data split: ClothModel is built once
/// from a ClothMesh and is immutable; ClothData holds one simulation's state; step() advances one
/// frame and never allocates. Runs are bit-identical for the same inputs; run many simulations in
/// parallel with one ClothData per thread sharing one model.
///
/// One substep of length h = frame_dt / substeps:
///   1. the gripped particles move to the tool pose interpolated at the substep's end (position
///      linearly, orientation by slerp): no jumps, no injected energy;
///   2. free particles: v += h g, x_prev = x, x += h v;
///   3. `iterations` Gauss-Seidel sweeps (default 1) over stretch, bending and tether constraints,
///      each type stored sorted by graph colour (no two consecutive constraints of one colour
///      share a particle, which breaks the store-to-load dependency chain);
///   4. collisions and friction against every collider, last, so that no particle ends a substep
///      inside a collider (closer than `thickness`); capsules that move over the frame
///      (move_capsules) are first placed where they are at the substep's end, and friction acts on
///      a particle's slide relative to the moving surface, so a moving limb carries cloth along;
///   5. v = (x − x_prev)/h, scaled by max(0, 1 − damping · h).
///
/// Bending: the quadratic isometric energy E = ½ k xᵀQx of the stencil of an interior edge, with
/// Q = 3/(A₀+A₁) K Kᵀ (K the cotangent weights of the rest triangles, A their areas). Q has rank 1
/// (per coordinate), so E = ½ k |v|² with v = Σ_i κ_i x_i, κ = √(3/(A₀+A₁)) K; toorad solves the
/// XPBD constraint C = |v| with compliance 1/k, whose energy ½ C²/α is exactly E. The rest state
/// of bending is flat (v = 0), as for fabric sewn from flat panels, whatever the rest mesh's shape.
/// The corrections are translation- and rotation-invariant (Σ κ_i = 0, Δx ∥ v). Like every
/// internal correction here they conserve linear momentum exactly; angular momentum, as in any
/// position-based scheme (v = Δx/h), only to first order in h.
///
/// Forces: the force the cloth exerts on the tool is Σ λ_j ∇_k C_j / h² over the constraints that
/// touch gripped particles (stretch, bending, tethers), and the force on collider c is −Σ m_i Δx_i
/// / h² over the collision and friction corrections of the particles touching it; both are
/// averaged over the frame's substeps and kept in ClothData after each step().

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

#include "toorad/cloth/cloth_mesh.hpp"
#include "toorad/cloth/constraint_colouring.hpp"
#include "toorad/cloth/mesh_geodesics.hpp"
#include "toorad/cloth/mirror_pairing.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/geometry/capsule.hpp"

namespace toorad {

/// Solver and material parameters. Defaults: a light woven fabric at 60 frames/s × 20 substeps.
template <class Scalar>
struct ClothOptions {
  Scalar frame_dt = Scalar(1) / Scalar(60);                      ///< [s] time advanced by one step(), > 0
  int substeps = 20;                                             ///< substeps per frame, ≥ 1
  int iterations = 1;                                            ///< Gauss-Seidel sweeps per substep, ≥ 1
  Vec<Scalar, 3> gravity = Vec<Scalar, 3>(0, 0, Scalar(-9.81));  ///< [m/s²], simulation frame
  Scalar stretch_compliance = 0;                                 ///< [m/N] of every edge; 0 = inextensible
  /// [1/(N m)] = 1/k of the isometric bending energy; ≥ 0, +∞ = no bending constraints at all.
  Scalar bending_compliance = Scalar(1e4);
  /// Tethers from each free particle to its nearest gripped ones (by geodesic distance; anchors
  /// tied with the last one are added too); ≥ 0.
  int tethers_per_particle = 1;
  Scalar tether_slack = 1;                ///< tether length = slack × rest geodesic distance; ≥ 1
  Scalar damping = 0;                     ///< [1/s] velocity damping rate; ≥ 0
  Scalar static_friction = Scalar(0.5);   ///< Coulomb μ_s against colliders; ≥ 0
  Scalar kinetic_friction = Scalar(0.3);  ///< Coulomb μ_k against colliders; ≥ 0
  Scalar thickness = Scalar(0.004);       ///< [m] particles are kept this far outside colliders; ≥ 0
};

/// A half-space collider: points x with normal · x ≥ offset are outside.
template <class Scalar>
struct ClothPlane {
  Vec<Scalar, 3> normal = Vec<Scalar, 3>::UnitZ();  ///< unit outward normal (simulation frame)
  Scalar offset = 0;                                ///< [m]
};

template <class Scalar>
class ClothData;
namespace detail {
template <class Scalar>
class ClothSubstep;
}  // namespace detail

/// The immutable part of a cloth simulation: particles' masses, constraints sorted by colour,
/// tethers, the gripped particles and the parameters.
template <class Scalar>
class ClothModel {
 public:
  /// Builds the constraints from a mesh.
  /// @throws InvalidArgument naming the field and value: non-finite positions, a triangle with an
  ///         index out of range, a repeated corner or zero area, mass ≤ 0, a gripped index out of
  ///         range or repeated, a `mirror` that is not a symmetry of the mesh (see ClothMesh::mirror),
  ///         parameters out of their documented ranges.
  /// Allocation: O(particles · (tethers_per_particle + 6) + gripped · particles) at construction.
  /// Complexity: O(gripped · edges · log particles) (one Dijkstra per gripped particle for the
  /// tethers' geodesic lengths) + O(constraints · colours) for the colouring.
  ClothModel(const ClothMesh<Scalar>& mesh, const ClothOptions<Scalar>& parameters);

  int particle_count() const noexcept { return n_; }
  const ClothOptions<Scalar>& parameters() const noexcept { return parameters_; }
  /// Rest positions, 3 × n [m].
  const Eigen::Matrix<Scalar, 3, Eigen::Dynamic>& rest_positions() const noexcept { return rest_; }
  /// 1/m per particle [1/kg]; 0 for gripped particles.
  const std::vector<Scalar>& inverse_masses() const noexcept { return inverse_mass_; }
  /// Lumped mass per particle [kg] (also for gripped ones).
  const std::vector<Scalar>& masses() const noexcept { return mass_; }
  const std::vector<int>& gripped() const noexcept { return gripped_; }
  /// ClothMesh::mirror (empty when the mesh declared no symmetry).
  const std::vector<int>& mirror() const noexcept { return mirror_; }
  /// The tool's pose at rest (ClothMesh::X_WT_rest).
  const Iso3<Scalar>& tool_pose_at_rest() const noexcept { return X_WT_rest_; }
  /// Number of stretch constraints (mesh edges with at least one free end).
  int distance_count() const noexcept { return static_cast<int>(distance_rest_.size()); }
  /// Number of bending stencils (interior edges with at least one free particle).
  int bending_count() const noexcept { return static_cast<int>(bending_wk2_.size()); }
  int tether_count() const noexcept { return static_cast<int>(tether_length_.size()); }
  /// Number of colours of the stretch and bending constraints (diagnostics).
  int distance_colours() const noexcept { return distance_colours_; }
  int bending_colours() const noexcept { return bending_colours_; }
  /// Stretch constraint j: its particles and rest length [m].
  std::pair<int, int> distance_particles(int j) const noexcept {
    return {distance_a_[static_cast<std::size_t>(j)], distance_b_[static_cast<std::size_t>(j)]};
  }
  Scalar distance_rest_length(int j) const noexcept { return distance_rest_[static_cast<std::size_t>(j)]; }

 private:
  template <class S>
  friend void step(const ClothModel<S>&, ClothData<S>&, const Iso3<S>&) noexcept;
  friend class detail::ClothSubstep<Scalar>;

  // The order in which constraints are solved (see detail::colour_order), their colour count and
  // the number touching no gripped particle.
  template <std::size_t K>
  std::vector<std::size_t> solve_order(const std::vector<std::array<int, K>>& sets,
                                       const std::vector<std::size_t>& partner, int& colours, int& free_count) const;
  void build_distance(const std::vector<std::array<int, 2>>& edges, const std::vector<std::size_t>& partner);
  void build_bending(std::vector<std::array<int, 4>> stencils, const std::vector<std::size_t>& partner);
  void build_tethers(const std::vector<std::array<int, 2>>& edges);

  int n_ = 0;
  ClothOptions<Scalar> parameters_;
  Eigen::Matrix<Scalar, 3, Eigen::Dynamic> rest_;
  std::vector<Scalar> inverse_mass_, mass_;
  std::vector<int> gripped_;
  std::vector<int> mirror_;                        // ClothMesh::mirror (empty: none)
  Eigen::Matrix<Scalar, 3, Eigen::Dynamic> p_TG_;  // gripped particles in the tool frame
  Iso3<Scalar> X_WT_rest_ = Iso3<Scalar>::Identity();
  // Stretch: [0, distance_free_) all-free, then anchored ones with the gripped end in b.
  std::vector<int> distance_a_, distance_b_;
  std::vector<Scalar> distance_rest_;
  int distance_free_ = 0, distance_colours_ = 0;
  // Bending: 4 indices and 4 weights κ per stencil, Σ w κ²; [0, bending_free_) touch no gripped one.
  std::vector<int> bending_index_;
  std::vector<Scalar> bending_kappa_, bending_wk2_;
  int bending_free_ = 0, bending_colours_ = 0;
  // Tethers: free particle, gripped anchor, length; sorted by particle.
  std::vector<int> tether_particle_, tether_anchor_;
  std::vector<Scalar> tether_length_;
};

/// One simulation's state: particles (SoA), multipliers, colliders, tool pose, forces of the last
/// frame. Sized once from the model; reused across trials with reset().
template <class Scalar>
class ClothData {
 public:
  /// At rest, with the tool at the model's rest pose and no colliders.
  /// @param max_colliders capsules + planes that set_colliders accepts (≥ 0).
  /// Allocation: O(particles + constraints + max_colliders). Complexity: the same.
  explicit ClothData(const ClothModel<Scalar>& model, int max_colliders = 32);

  /// Positions and velocities [m], [m/s], simulation frame, one array per coordinate.
  std::vector<Scalar> x, y, z, vx, vy, vz;
  /// Current tool pose (end of the last frame) and simulated time [s] since reset.
  Iso3<Scalar> X_WT = Iso3<Scalar>::Identity();
  Scalar time = 0;
  /// Force of the cloth on the tool [N], mean over the last frame's substeps.
  Vec<Scalar, 3> tool_force = Vec<Scalar, 3>::Zero();
  /// Force of the cloth on each collider [N] (capsules first, then planes), mean over the last
  /// frame's substeps. Sized by set_colliders; read it, do not resize it.
  std::vector<Vec<Scalar, 3>> contact_forces;

  Vec<Scalar, 3> position(int i) const noexcept {
    const auto k = static_cast<std::size_t>(i);
    return {x[k], y[k], z[k]};
  }
  int capsule_count() const noexcept { return static_cast<int>(capsules_.size()); }
  /// The capsule colliders as set_colliders prepared them.
  const std::vector<PreparedCapsule<Scalar>>& capsules() const noexcept { return capsules_; }
  int plane_count() const noexcept { return static_cast<int>(planes_.size()); }
  int max_colliders() const noexcept { return max_colliders_; }

 private:
  template <class S>
  friend void step(const ClothModel<S>&, ClothData<S>&, const Iso3<S>&) noexcept;
  friend class detail::ClothSubstep<Scalar>;
  template <class S, class C, class P>
  friend void set_colliders(const ClothModel<S>&, ClothData<S>&, const C&, const P&);
  template <class S, class C>
  friend void move_capsules(const ClothModel<S>&, ClothData<S>&, const C&);

  int max_colliders_ = 0;
  Scalar margin_ = 0;                 // the model's thickness, which the boxes are inflated by
  std::vector<Scalar> px_, py_, pz_;  // positions at the start of the substep
  std::vector<Scalar> lambda_distance_, lambda_bending_;
  std::vector<PreparedCapsule<Scalar>> capsules_;
  std::vector<std::array<Scalar, 6>> capsule_boxes_;  // inflated AABB: min xyz, max xyz
  std::vector<ClothPlane<Scalar>> planes_;
  // move_capsules: the capsules at the frame's start and end; empty while they are static.
  std::vector<TaperedCapsule<Scalar>> capsules_from_, capsules_to_;
};

namespace detail {
/// The capsule's bounding box inflated by `margin`: min xyz, max xyz.
template <class Scalar>
std::array<Scalar, 6> capsule_box(const TaperedCapsule<Scalar>& c, Scalar margin) noexcept {
  std::array<Scalar, 6> box{};
  for (int a = 0; a < 3; ++a) {
    box[static_cast<std::size_t>(a)] = std::min(c.p0[a] - c.r0, c.p1[a] - c.r1) - margin;
    box[static_cast<std::size_t>(a + 3)] = std::max(c.p0[a] + c.r0, c.p1[a] + c.r1) + margin;
  }
  return box;
}

/// The capsule a fraction t ∈ [0, 1] of the way from `from` to `to` (end points and radii linearly;
/// exactly `to` at t = 1, exactly `from` all the way when the two are equal).
template <class Scalar>
TaperedCapsule<Scalar> capsule_between(const TaperedCapsule<Scalar>& from, const TaperedCapsule<Scalar>& to,
                                       Scalar t) noexcept {
  if (t == 1) return to;
  return {from.p0 + t * (to.p0 - from.p0), from.p1 + t * (to.p1 - from.p1), from.r0 + t * (to.r0 - from.r0),
          from.r1 + t * (to.r1 - from.r1)};
}
}  // namespace detail

/// Puts the cloth at rest, rigidly moved with the tool to X_WT (particle i at X_WT · X_WT_rest⁻¹ ·
/// rest_i), velocities and time zero. Colliders are kept.
/// Allocation: none. Complexity: O(particles).
template <class Scalar>
void reset(const ClothModel<Scalar>& model, ClothData<Scalar>& data, const Iso3<Scalar>& X_WT) noexcept {
  const Iso3<Scalar> X_rest_to_now = X_WT * model.tool_pose_at_rest().inverse();
  for (int i = 0; i < model.particle_count(); ++i) {
    const Vec<Scalar, 3> p = X_rest_to_now * Vec<Scalar, 3>(model.rest_positions().col(i));
    const auto k = static_cast<std::size_t>(i);
    data.x[k] = p.x();
    data.y[k] = p.y();
    data.z[k] = p.z();
    data.vx[k] = data.vy[k] = data.vz[k] = 0;
  }
  data.X_WT = X_WT;
  data.time = 0;
  data.tool_force.setZero();
  for (auto& f : data.contact_forces) f.setZero();
}

/// Replaces the colliders (static during steps; call again when they move between frames, or let
/// the capsules move through a frame with move_capsules).
/// `capsules` and `planes` are ranges of TaperedCapsule<Scalar> and ClothPlane<Scalar>.
/// @throws InvalidArgument if there are more than data.max_colliders() in all, a capsule is not
///         valid (make_tapered_capsule's rules) or a plane's normal is not a finite unit vector.
/// Allocation: none (capacity reserved by ClothData). Complexity: O(colliders).
template <class Scalar, class Capsules, class Planes>
void set_colliders(const ClothModel<Scalar>& model, ClothData<Scalar>& data, const Capsules& capsules,
                   const Planes& planes) {
  TOORAD_CHECK(data.x.size() == static_cast<std::size_t>(model.particle_count()), "set_colliders: the data has ",
               data.x.size(), " particles, the model ", model.particle_count(), " (data of another model)");
  const auto capsule_total = static_cast<int>(std::distance(std::begin(capsules), std::end(capsules)));
  const auto plane_total = static_cast<int>(std::distance(std::begin(planes), std::end(planes)));
  TOORAD_CHECK(capsule_total + plane_total <= data.max_colliders_, "set_colliders: ", capsule_total, " capsules + ",
               plane_total, " planes: more than max_colliders = ", data.max_colliders_);
  for (const auto& c : capsules) make_tapered_capsule(c.p0, c.p1, c.r0, c.r1, "set_colliders: capsule");
  for (const auto& p : planes) {
    TOORAD_CHECK(p.normal.allFinite() && std::isfinite(p.offset) && std::abs(p.normal.norm() - 1) < Scalar(1e-4),
                 "set_colliders: plane normal = (", p.normal.x(), ", ", p.normal.y(), ", ", p.normal.z(),
                 "), offset = ", p.offset, ": must be a finite unit vector and a finite offset");
  }
  data.margin_ = model.parameters().thickness;
  data.capsules_.clear();
  data.capsule_boxes_.clear();
  data.capsules_from_.clear();
  data.capsules_to_.clear();
  for (const auto& c : capsules) {
    data.capsules_.emplace_back(c);
    data.capsule_boxes_.push_back(detail::capsule_box(c, data.margin_));
  }
  data.planes_.assign(std::begin(planes), std::end(planes));
  data.contact_forces.assign(static_cast<std::size_t>(capsule_total + plane_total), Vec<Scalar, 3>::Zero());
}

/// Lets the capsule colliders move over the next step(): from where they are (the last
/// set_colliders, or the end of the last move) to `capsules_end`, each capsule's end points and
/// radii linearly in time across the frame's substeps; friction then acts on each particle's slide
/// relative to the surface under it (the motion of the capsule's axis point nearest to the
/// particle: a limb that moves carries the cloth touching it, as skin does). After that step the
/// capsules rest at `capsules_end` until the next call. The planes stay where they are.
/// @throws InvalidArgument if `capsules_end` has another number of capsules than the data holds,
///         or a capsule is not valid (make_tapered_capsule's rules).
/// Allocation: none (capacity reserved by ClothData). Complexity: O(capsules).
template <class Scalar, class Capsules>
void move_capsules(const ClothModel<Scalar>& model, ClothData<Scalar>& data, const Capsules& capsules_end) {
  TOORAD_CHECK(data.x.size() == static_cast<std::size_t>(model.particle_count()), "move_capsules: the data has ",
               data.x.size(), " particles, the model ", model.particle_count(), " (data of another model)");
  const auto count = static_cast<std::size_t>(std::distance(std::begin(capsules_end), std::end(capsules_end)));
  TOORAD_CHECK(count == data.capsules_.size(), "move_capsules: ", count, " capsules for the data's ",
               data.capsules_.size(), " (set them with set_colliders first)");
  for (const auto& c : capsules_end) make_tapered_capsule(c.p0, c.p1, c.r0, c.r1, "move_capsules: capsule");
  data.capsules_from_.clear();
  data.capsules_to_.clear();
  for (const auto& c : data.capsules_) data.capsules_from_.push_back(c.capsule);
  for (const auto& c : capsules_end) data.capsules_to_.push_back(c);
}

/// Capsule colliders only (no planes).
template <class Scalar, class Capsules>
void set_colliders(const ClothModel<Scalar>& model, ClothData<Scalar>& data, const Capsules& capsules) {
  set_colliders(model, data, capsules, std::vector<ClothPlane<Scalar>>{});
}

/// Relative stretch (|x_a − x_b| − L)/L of stretch constraint j.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Scalar edge_strain(const ClothModel<Scalar>& model, const ClothData<Scalar>& data, int j) noexcept {
  const auto [a, b] = model.distance_particles(j);
  const Scalar rest = model.distance_rest_length(j);
  return ((data.position(a) - data.position(b)).norm() - rest) / rest;
}

/// The largest edge_strain over the stretch constraints.
/// Allocation: none. Complexity: O(edges).
template <class Scalar>
Scalar max_edge_strain(const ClothModel<Scalar>& model, const ClothData<Scalar>& data) noexcept {
  Scalar worst = 0;
  for (int j = 0; j < model.distance_count(); ++j) worst = std::max(worst, edge_strain(model, data, j));
  return worst;
}

/// The mean of |edge_strain| over the stretch constraints (0 for a cloth without edges).
/// Allocation: none. Complexity: O(edges).
template <class Scalar>
Scalar mean_edge_strain(const ClothModel<Scalar>& model, const ClothData<Scalar>& data) noexcept {
  Scalar sum = 0;
  for (int j = 0; j < model.distance_count(); ++j) sum += std::abs(edge_strain(model, data, j));
  return model.distance_count() > 0 ? sum / Scalar(model.distance_count()) : Scalar(0);
}

// ------------------------------------------------------------------------------------------------
// Implementation
// ------------------------------------------------------------------------------------------------

namespace detail {

template <class Scalar>
Scalar cotangent(const Vec<Scalar, 3>& a, const Vec<Scalar, 3>& b) noexcept {
  return a.dot(b) / a.cross(b).norm();
}

}  // namespace detail

template <class Scalar>
ClothModel<Scalar>::ClothModel(const ClothMesh<Scalar>& mesh, const ClothOptions<Scalar>& parameters)
    : n_(static_cast<int>(mesh.positions.cols())), parameters_(parameters), rest_(mesh.positions) {
  const ClothOptions<Scalar>& p = parameters;
  TOORAD_CHECK(std::isfinite(p.frame_dt) && p.frame_dt > 0, "ClothOptions.frame_dt = ", p.frame_dt,
               ": must be finite and > 0");
  TOORAD_CHECK(p.substeps >= 1, "ClothOptions.substeps = ", p.substeps, ": must be >= 1");
  TOORAD_CHECK(p.iterations >= 1, "ClothOptions.iterations = ", p.iterations, ": must be >= 1");
  TOORAD_CHECK(p.gravity.allFinite(), "ClothOptions.gravity must be finite");
  auto check_non_negative = [](Scalar value, const char* field) {
    TOORAD_CHECK(std::isfinite(value) && value >= 0, "ClothOptions.", field, " = ", value, ": must be finite and >= 0");
  };
  check_non_negative(p.stretch_compliance, "stretch_compliance");
  TOORAD_CHECK(!std::isnan(p.bending_compliance) && p.bending_compliance >= 0,
               "ClothOptions.bending_compliance = ", p.bending_compliance, ": must be >= 0 (+inf: no bending)");
  check_non_negative(p.damping, "damping");
  check_non_negative(p.static_friction, "static_friction");
  check_non_negative(p.kinetic_friction, "kinetic_friction");
  check_non_negative(p.thickness, "thickness");
  TOORAD_CHECK(p.tethers_per_particle >= 0, "ClothOptions.tethers_per_particle = ", p.tethers_per_particle,
               ": must be >= 0");
  TOORAD_CHECK(std::isfinite(p.tether_slack) && p.tether_slack >= 1, "ClothOptions.tether_slack = ", p.tether_slack,
               ": must be finite and >= 1");
  TOORAD_CHECK(n_ >= 1, "ClothMesh.positions: no particles");
  TOORAD_CHECK(rest_.allFinite(), "ClothMesh.positions: must be finite");
  TOORAD_CHECK(!mesh.triangles.empty() || !mesh.edges.empty(), "ClothMesh: no triangles and no edges");
  TOORAD_CHECK(mesh.X_WT_rest.matrix().allFinite(), "ClothMesh.X_WT_rest must be finite");
  X_WT_rest_ = mesh.X_WT_rest;

  // Edges (with the triangles on each side of them) and, unless given, masses lumped by area.
  mass_.assign(static_cast<std::size_t>(n_), 0);
  Scalar total_area = 0;
  std::vector<std::array<int, 3>> edge_side;  // (lo, hi, opposite corner or −1 for an extra edge)
  edge_side.reserve(mesh.triangles.size() * 3 + mesh.edges.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int v = tri[static_cast<std::size_t>(k)];
      TOORAD_CHECK(v >= 0 && v < n_, "ClothMesh.triangles[", t, "][", k, "] = ", v, ": must be in [0, ", n_, ")");
    }
    TOORAD_CHECK(tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2], "ClothMesh.triangles[", t,
                 "]: repeated corner ", tri[0], ", ", tri[1], ", ", tri[2]);
    const Vec<Scalar, 3> a = rest_.col(tri[0]), b = rest_.col(tri[1]), c = rest_.col(tri[2]);
    const Scalar area = (b - a).cross(c - a).norm() / 2;
    TOORAD_CHECK(area > 0, "ClothMesh.triangles[", t, "]: zero area");
    total_area += area;
    for (int v : tri) mass_[static_cast<std::size_t>(v)] += area / 3;
    for (int k = 0; k < 3; ++k) {
      const int u = tri[static_cast<std::size_t>(k)], v = tri[static_cast<std::size_t>((k + 1) % 3)];
      edge_side.push_back({std::min(u, v), std::max(u, v), tri[static_cast<std::size_t>((k + 2) % 3)]});
    }
  }
  for (std::size_t e = 0; e < mesh.edges.size(); ++e) {
    const int u = mesh.edges[e][0], v = mesh.edges[e][1];
    TOORAD_CHECK(u >= 0 && u < n_ && v >= 0 && v < n_ && u != v, "ClothMesh.edges[", e, "] = (", u, ", ", v,
                 "): must be two different indices in [0, ", n_, ")");
    edge_side.push_back({std::min(u, v), std::max(u, v), -1});
  }
  if (mesh.particle_masses.empty()) {
    TOORAD_CHECK(std::isfinite(mesh.mass) && mesh.mass > 0, "ClothMesh.mass = ", mesh.mass, ": must be finite and > 0");
    for (std::size_t i = 0; i < mass_.size(); ++i) {
      TOORAD_CHECK(mass_[i] > 0, "ClothMesh: particle ", i, " belongs to no triangle (give particle_masses)");
      mass_[i] *= mesh.mass / total_area;
    }
  } else {
    TOORAD_CHECK(mesh.particle_masses.size() == mass_.size(), "ClothMesh.particle_masses: size ",
                 mesh.particle_masses.size(), " != ", mass_.size(), " particles");
    for (std::size_t i = 0; i < mass_.size(); ++i) {
      TOORAD_CHECK(std::isfinite(mesh.particle_masses[i]) && mesh.particle_masses[i] > 0, "ClothMesh.particle_masses[",
                   i, "] = ", mesh.particle_masses[i], ": must be finite and > 0");
    }
    mass_ = mesh.particle_masses;
  }

  std::vector<bool> is_gripped(static_cast<std::size_t>(n_), false);
  for (std::size_t k = 0; k < mesh.gripped.size(); ++k) {
    const int g = mesh.gripped[k];
    TOORAD_CHECK(g >= 0 && g < n_, "ClothMesh.gripped[", k, "] = ", g, ": must be in [0, ", n_, ")");
    TOORAD_CHECK(!is_gripped[static_cast<std::size_t>(g)], "ClothMesh.gripped[", k, "] = ", g, ": listed twice");
    is_gripped[static_cast<std::size_t>(g)] = true;
  }
  gripped_ = mesh.gripped;
  if (!mesh.mirror.empty()) {
    TOORAD_CHECK(mesh.mirror.size() == mass_.size(), "ClothMesh.mirror: size ", mesh.mirror.size(), " != ", n_,
                 " particles");
    for (std::size_t i = 0; i < mesh.mirror.size(); ++i) {
      const int m = mesh.mirror[i];
      TOORAD_CHECK(m >= 0 && m < n_, "ClothMesh.mirror[", i, "] = ", m, ": must be in [0, ", n_, ")");
      const auto image = static_cast<std::size_t>(m);
      TOORAD_CHECK(mesh.mirror[image] == static_cast<int>(i), "ClothMesh.mirror[", i, "] = ", m, " but mirror[", m,
                   "] = ", mesh.mirror[image], ": must be an involution");
      TOORAD_CHECK(is_gripped[i] == is_gripped[image], "ClothMesh.mirror[", i, "] = ", m,
                   ": one of the two is gripped, the other not");
      TOORAD_CHECK(image != i || is_gripped[i], "ClothMesh.mirror[", i, "] = ", m,
                   ": a free particle may not be its own image");
      if (image < i) {  // the same mass, bit for bit
        TOORAD_CHECK(std::abs(mass_[i] - mass_[image]) <= Scalar(1e-6) * mass_[image], "ClothMesh.mirror: particles ",
                     m, " and ", i, " weigh ", mass_[image], " and ", mass_[i], " kg: not mirror-symmetric");
        mass_[i] = mass_[image];
      }
    }
  }
  mirror_ = mesh.mirror;
  inverse_mass_.resize(static_cast<std::size_t>(n_));
  for (std::size_t i = 0; i < inverse_mass_.size(); ++i) {
    inverse_mass_[i] = is_gripped[i] ? Scalar(0) : 1 / mass_[i];
  }
  p_TG_.resize(3, static_cast<Eigen::Index>(gripped_.size()));
  const Iso3<Scalar> X_TW = X_WT_rest_.inverse();
  for (std::size_t k = 0; k < gripped_.size(); ++k) {
    p_TG_.col(static_cast<Eigen::Index>(k)) = X_TW * Vec<Scalar, 3>(rest_.col(gripped_[k]));
  }

  std::sort(edge_side.begin(), edge_side.end());
  std::vector<std::array<int, 2>> edges;
  std::vector<std::array<int, 4>> stencils;
  for (std::size_t s = 0; s < edge_side.size();) {
    std::size_t e = s;
    while (e < edge_side.size() && edge_side[e][0] == edge_side[s][0] && edge_side[e][1] == edge_side[s][1]) ++e;
    const int a = edge_side[s][0], b = edge_side[s][1];
    if (!is_gripped[static_cast<std::size_t>(a)] || !is_gripped[static_cast<std::size_t>(b)]) edges.push_back({a, b});
    // Bending on edges shared by exactly two triangles (extra edges sort first, opposite = −1).
    std::size_t first_triangle = s;
    while (first_triangle < e && edge_side[first_triangle][2] < 0) ++first_triangle;
    if (e - first_triangle == 2)
      stencils.push_back({a, b, edge_side[first_triangle][2], edge_side[first_triangle + 1][2]});
    s = e;
  }
  build_distance(edges, detail::mirror_partners(edges, mirror_, is_gripped, "stretch constraint"));
  // Bending stencils that move something (not all four gripped).
  std::vector<std::array<int, 4>> moving;
  for (const auto& st : stencils) {
    if (std::any_of(st.begin(), st.end(), [&](int v) { return !is_gripped[static_cast<std::size_t>(v)]; })) {
      moving.push_back(st);
    }
  }
  if (std::isinf(p.bending_compliance)) moving.clear();
  build_bending(moving, detail::mirror_partners(moving, mirror_, is_gripped, "bending stencil"));
  build_tethers(edges);
}

template <class Scalar>
template <std::size_t K>
std::vector<std::size_t> ClothModel<Scalar>::solve_order(const std::vector<std::array<int, K>>& sets,
                                                         const std::vector<std::size_t>& partner, int& colours,
                                                         int& free_count) const {
  std::vector<bool> gripped(static_cast<std::size_t>(n_));
  for (std::size_t i = 0; i < gripped.size(); ++i) gripped[i] = inverse_mass_[i] == 0;
  const auto coloured = detail::greedy_colours(sets, n_, gripped, partner);
  colours = coloured.second;
  std::size_t free = 0;
  auto order = detail::colour_order(sets, coloured.first, gripped, free);
  free_count = static_cast<int>(free);
  return order;
}

template <class Scalar>
void ClothModel<Scalar>::build_distance(const std::vector<std::array<int, 2>>& edges,
                                        const std::vector<std::size_t>& partner) {
  std::vector<Scalar> rest(edges.size());
  for (std::size_t j = 0; j < edges.size(); ++j) {
    const int a = edges[j][0], b = edges[j][1];
    rest[j] = (rest_.col(a) - rest_.col(b)).norm();
    TOORAD_CHECK(rest[j] > 0, "ClothMesh.positions: particles ", a, " and ", b, " coincide");
    const std::size_t image = partner.empty() ? j : partner[j];
    if (image < j) {  // the same rest length as its image, bit for bit
      TOORAD_CHECK(std::abs(rest[j] - rest[image]) <= Scalar(1e-6) * rest[image], "ClothMesh.mirror: edge (", a, ", ",
                   b, ") is ", rest[j], " m long, its image ", rest[image], " m: not mirror-symmetric");
      rest[j] = rest[image];
    }
  }
  for (std::size_t j : solve_order(edges, partner, distance_colours_, distance_free_)) {
    int a = edges[j][0], b = edges[j][1];
    if (inverse_mass_[static_cast<std::size_t>(a)] == 0) std::swap(a, b);  // the gripped end (if any) is b
    distance_a_.push_back(a);
    distance_b_.push_back(b);
    distance_rest_.push_back(rest[j]);
  }
}

template <class Scalar>
void ClothModel<Scalar>::build_bending(std::vector<std::array<int, 4>> stencils,
                                       const std::vector<std::size_t>& partner) {
  // With a mirror, the image of stencil j takes the images of j's particles in j's roles, so that
  // both evaluate the same expressions on mirrored positions.
  const auto image_of = [&](int v) { return mirror_[static_cast<std::size_t>(v)]; };
  for (std::size_t j = 0; j < partner.size(); ++j) {
    const std::size_t image = partner[j];
    const auto& s = stencils[j];
    const auto& t = stencils[image];
    const int c = image_of(s[2]), d = image_of(s[3]);
    TOORAD_CHECK((c == t[2] && d == t[3]) || (c == t[3] && d == t[2]), "ClothMesh.mirror: the triangles beside edge (",
                 s[0], ", ", s[1], ") do not map onto those beside its image (", t[0], ", ", t[1],
                 "): the mesh is not mirror-symmetric");
    if (image > j) stencils[image] = {image_of(s[0]), image_of(s[1]), c, d};
  }
  std::vector<std::array<Scalar, 4>> kappa(stencils.size());
  for (std::size_t j = 0; j < stencils.size(); ++j) {
    const auto& s = stencils[j];
    const Vec<Scalar, 3> x0 = rest_.col(s[0]), x1 = rest_.col(s[1]), x2 = rest_.col(s[2]), x3 = rest_.col(s[3]);
    const Vec<Scalar, 3> e0 = x1 - x0, e1 = x2 - x0, e2 = x3 - x0, e3 = x2 - x1, e4 = x3 - x1;
    const Scalar c01 = detail::cotangent<Scalar>(e0, e1), c02 = detail::cotangent<Scalar>(e0, e2);
    const Scalar c03 = detail::cotangent<Scalar>(-e0, e3), c04 = detail::cotangent<Scalar>(-e0, e4);
    const Scalar area = (e0.cross(e1).norm() + e0.cross(e2).norm()) / 2;
    const Scalar scale = std::sqrt(3 / area);
    kappa[j] = {scale * (c03 + c04), scale * (c01 + c02), -scale * (c01 + c03), -scale * (c02 + c04)};
    if (partner.empty()) continue;
    const std::size_t image = partner[j];
    if (image == j) {  // its own image: roles swap in pairs, so pairs of swapped roles get one weight
      for (std::size_t r = 0; r < 4; ++r) {
        const auto swapped = static_cast<std::size_t>(std::find(s.begin(), s.end(), image_of(s[r])) - s.begin());
        if (r < swapped) kappa[j][r] = kappa[j][swapped] = (kappa[j][r] + kappa[j][swapped]) / 2;
      }
    } else if (image < j) {  // the same weights as its image, bit for bit
      Scalar largest = 0, gap = 0;
      for (std::size_t r = 0; r < 4; ++r) {
        largest = std::max(largest, std::abs(kappa[image][r]));
        gap = std::max(gap, std::abs(kappa[j][r] - kappa[image][r]));
      }
      TOORAD_CHECK(gap <= Scalar(1e-5) * largest, "ClothMesh.mirror: the bending weights of edge (", s[0], ", ", s[1],
                   ") differ from its image's by ", gap, ": not mirror-symmetric");
      kappa[j] = kappa[image];
    }
  }
  for (std::size_t j : solve_order(stencils, partner, bending_colours_, bending_free_)) {
    std::array<Scalar, 4> wk2{};
    for (std::size_t k = 0; k < 4; ++k) {
      bending_index_.push_back(stencils[j][k]);
      bending_kappa_.push_back(kappa[j][k]);
      wk2[k] = inverse_mass_[static_cast<std::size_t>(stencils[j][k])] * kappa[j][k] * kappa[j][k];
    }
    bending_wk2_.push_back((wk2[0] + wk2[1]) + (wk2[2] + wk2[3]));  // pairwise, like the solve's sums
  }
}

template <class Scalar>
void ClothModel<Scalar>::build_tethers(const std::vector<std::array<int, 2>>& edges) {
  const int per_particle = parameters_.tethers_per_particle;
  if (per_particle == 0 || gripped_.empty()) return;
  // Geodesic (shortest edge path) distance from every gripped particle.
  const std::vector<std::vector<Scalar>> distance = edge_geodesic_distances(rest_, edges, gripped_);
  const Scalar infinity = std::numeric_limits<Scalar>::infinity();
  std::vector<std::pair<Scalar, int>> candidates(gripped_.size());
  std::vector<std::size_t> first(static_cast<std::size_t>(n_) + 1,
                                 0);  // particle i's tethers: [first[i], first[i + 1])
  for (int i = 0; i < n_; ++i) {
    first[static_cast<std::size_t>(i)] = tether_length_.size();
    first[static_cast<std::size_t>(i) + 1] = tether_length_.size();
    if (inverse_mass_[static_cast<std::size_t>(i)] == 0) continue;
    const int image = mirror_.empty() ? i : mirror_[static_cast<std::size_t>(i)];
    if (image < i) {  // the images of its image's tethers, in the same order
      for (std::size_t k = first[static_cast<std::size_t>(image)]; k < first[static_cast<std::size_t>(image) + 1];
           ++k) {
        const int anchor = mirror_[static_cast<std::size_t>(tether_anchor_[k])];
        const Scalar tether = tether_length_[k];
        tether_particle_.push_back(i);
        tether_anchor_.push_back(anchor);
        tether_length_.push_back(tether);
      }
      first[static_cast<std::size_t>(i) + 1] = tether_length_.size();
      continue;
    }
    for (std::size_t g = 0; g < gripped_.size(); ++g)
      candidates[g] = {distance[g][static_cast<std::size_t>(i)], static_cast<int>(g)};
    const auto keep = std::min(static_cast<std::size_t>(per_particle), candidates.size());
    std::partial_sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(keep), candidates.end());
    // Anchors tied with the last one kept are kept too (to 1e-9 relative), so that a mesh's
    // symmetry is not broken by the order of the gripped list.
    std::size_t count = keep;
    if (keep > 0) {
      const Scalar last = candidates[keep - 1].first;
      std::sort(candidates.begin() + static_cast<std::ptrdiff_t>(keep), candidates.end());
      while (count < candidates.size() && candidates[count].first <= last * (1 + Scalar(1e-9))) ++count;
    }
    for (std::size_t k = 0; k < count; ++k) {
      if (!(candidates[k].first < infinity)) break;  // not connected to the gripped particles
      tether_particle_.push_back(i);
      tether_anchor_.push_back(gripped_[static_cast<std::size_t>(candidates[k].second)]);
      tether_length_.push_back(parameters_.tether_slack * candidates[k].first);
    }
    first[static_cast<std::size_t>(i) + 1] = tether_length_.size();
  }
}

template <class Scalar>
ClothData<Scalar>::ClothData(const ClothModel<Scalar>& model, int max_colliders) {
  TOORAD_CHECK(max_colliders >= 0, "ClothData: max_colliders = ", max_colliders, ": must be >= 0");
  max_colliders_ = max_colliders;
  const auto n = static_cast<std::size_t>(model.particle_count());
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &px_, &py_, &pz_}) v->assign(n, 0);
  lambda_distance_.assign(static_cast<std::size_t>(model.distance_count()), 0);
  lambda_bending_.assign(static_cast<std::size_t>(model.bending_count()), 0);
  capsules_.reserve(static_cast<std::size_t>(max_colliders));
  capsule_boxes_.reserve(static_cast<std::size_t>(max_colliders));
  capsules_from_.reserve(static_cast<std::size_t>(max_colliders));
  capsules_to_.reserve(static_cast<std::size_t>(max_colliders));
  planes_.reserve(static_cast<std::size_t>(max_colliders));
  contact_forces.reserve(static_cast<std::size_t>(max_colliders));
  reset(model, *this, model.tool_pose_at_rest());
}

namespace detail {

/// The five passes of one substep (see the file comment) over one model and one simulation's
/// state: raw views of the structure-of-arrays storage and the frame's constants, set up once per
/// step(). Allocation: none. Complexity: per pass, as in step().
template <class Scalar>
class ClothSubstep {
 public:
  using V3 = Vec<Scalar, 3>;

  ClothSubstep(const ClothModel<Scalar>& model, ClothData<Scalar>& data) noexcept
      : m_(model),
        d_(data),
        h_(model.parameters_.frame_dt / Scalar(model.parameters_.substeps)),
        inv_h_(1 / h_),
        alpha_stretch_(model.parameters_.stretch_compliance / (h_ * h_)),
        alpha_bend_(model.parameters_.bending_compliance / (h_ * h_)),
        keep_(std::max(Scalar(0), 1 - model.parameters_.damping * h_)),
        dv_(h_ * model.parameters_.gravity),
        x_(data.x.data()),
        y_(data.y.data()),
        z_(data.z.data()),
        px_(data.px_.data()),
        py_(data.py_.data()),
        pz_(data.pz_.data()),
        w_(model.inverse_mass_.data()),
        mass_(model.mass_.data()),
        distance_a_(model.distance_a_.data()),
        distance_b_(model.distance_b_.data()),
        distance_rest_(model.distance_rest_.data()),
        lambda_distance_(data.lambda_distance_.data()),
        bending_index_(model.bending_index_.data()),
        bending_kappa_(model.bending_kappa_.data()),
        bending_wk2_(model.bending_wk2_.data()),
        lambda_bending_(data.lambda_bending_.data()),
        moving_(!data.capsules_to_.empty()) {}

  Scalar h() const noexcept { return h_; }

  /// 1. The gripped particles jump to the tool pose X_WT (their previous positions kept).
  TOORAD_ALWAYS_INLINE void move_gripped(const Iso3<Scalar>& X_WT) noexcept {
    for (std::size_t g = 0; g < m_.gripped_.size(); ++g) {
      const int i = m_.gripped_[g];
      const V3 p = X_WT * V3(m_.p_TG_.col(static_cast<Eigen::Index>(g)));
      px_[i] = x_[i];
      py_[i] = y_[i];
      pz_[i] = z_[i];
      x_[i] = p.x();
      y_[i] = p.y();
      z_[i] = p.z();
    }
  }

  /// 2. Free particles: v += h g, x_prev = x, x += h v.
  TOORAD_ALWAYS_INLINE void integrate() noexcept {
    Scalar* vx = d_.vx.data();
    Scalar* vy = d_.vy.data();
    Scalar* vz = d_.vz.data();
    for (int i = 0; i < m_.n_; ++i) {
      if (w_[i] == 0) continue;
      vx[i] += dv_.x();
      vy[i] += dv_.y();
      vz[i] += dv_.z();
      px_[i] = x_[i];
      py_[i] = y_[i];
      pz_[i] = z_[i];
      x_[i] += h_ * vx[i];
      y_[i] += h_ * vy[i];
      z_[i] += h_ * vz[i];
    }
  }

  /// 3. The Gauss-Seidel sweeps over stretch, bending and tethers, multipliers from zero; returns
  /// Σ Δλ ∇C over the gripped particles (the cloth's pull on the tool times h²).
  TOORAD_ALWAYS_INLINE V3 solve_constraints() noexcept {
    std::fill(d_.lambda_distance_.begin(), d_.lambda_distance_.end(), Scalar(0));
    std::fill(d_.lambda_bending_.begin(), d_.lambda_bending_.end(), Scalar(0));
    const int n_dist = m_.distance_count(), n_bend = m_.bending_count();
    V3 force = V3::Zero();
    for (int it = 0; it < m_.parameters_.iterations; ++it) {
      for (int j = 0; j < m_.distance_free_; ++j) solve_distance(j);
      for (int j = m_.distance_free_; j < n_dist; ++j) force += solve_distance(j);
      for (int j = 0; j < m_.bending_free_; ++j) solve_bending(j);
      for (int j = m_.bending_free_; j < n_bend; ++j) {
        const V3 dn = solve_bending(j);
        for (int k = 0; k < 4; ++k) {
          const std::size_t slot = static_cast<std::size_t>(4 * j + k);
          if (w_[bending_index_[slot]] == 0) force += bending_kappa_[slot] * dn;
        }
      }
      solve_tethers(force);
    }
    return force;
  }

  /// 4. Collisions and friction against every collider; accumulates the contact forces (× h²).
  TOORAD_ALWAYS_INLINE void collide() noexcept {
    const std::size_t capsule_total = d_.capsules_.size();
    const Scalar delta = m_.parameters_.thickness;
    for (int i = 0; i < m_.n_; ++i) {
      if (w_[i] == 0) continue;
      V3 p(x_[i], y_[i], z_[i]);
      const V3 before = p;
      const V3 start(px_[i], py_[i], pz_[i]);
      for (std::size_t c = 0; c < capsule_total; ++c) {
        const auto& box = d_.capsule_boxes_[c];
        if (p.x() < box[0] || p.y() < box[1] || p.z() < box[2] || p.x() > box[3] || p.y() > box[4] || p.z() > box[5]) {
          continue;
        }
        V3 normal;
        const Scalar phi = d_.capsules_[c].signed_distance(p, &normal);
        if (!(phi < delta)) continue;
        if (moving_) {
          respond(p, start + surface_motion(c, p), mass_[i], delta - phi, normal, c);
        } else {
          respond(p, start, mass_[i], delta - phi, normal, c);
        }
      }
      for (std::size_t c = 0; c < d_.planes_.size(); ++c) {
        const ClothPlane<Scalar>& plane = d_.planes_[c];
        const Scalar phi = plane.normal.dot(p) - plane.offset;
        if (phi < delta) respond(p, start, mass_[i], delta - phi, plane.normal, capsule_total + c);
      }
      if (p != before) {
        x_[i] = p.x();
        y_[i] = p.y();
        z_[i] = p.z();
      }
    }
  }

  /// Places moving capsules (move_capsules) where they are at fraction t of the frame, and keeps
  /// t_prev → t for surface_motion(). No-op for static capsules.
  TOORAD_ALWAYS_INLINE void place_capsules(Scalar t_prev, Scalar t) noexcept {
    if (!moving_) return;
    for (std::size_t c = 0; c < d_.capsules_.size(); ++c) {
      const TaperedCapsule<Scalar> now = capsule_between(d_.capsules_from_[c], d_.capsules_to_[c], t);
      d_.capsules_[c] = PreparedCapsule<Scalar>(now);
      d_.capsule_boxes_[c] = capsule_box(now, d_.margin_);
    }
    t_prev_ = t_prev;
    t_ = t;
  }

  /// 5. v = (x − x_prev)/h, damped for the free particles.
  TOORAD_ALWAYS_INLINE void update_velocities() noexcept {
    Scalar* vx = d_.vx.data();
    Scalar* vy = d_.vy.data();
    Scalar* vz = d_.vz.data();
    for (int i = 0; i < m_.n_; ++i) {
      const Scalar k = w_[i] == 0 ? inv_h_ : keep_ * inv_h_;
      vx[i] = (x_[i] - px_[i]) * k;
      vy[i] = (y_[i] - py_[i]) * k;
      vz[i] = (z_[i] - pz_[i]) * k;
    }
  }

 private:
  // Stretch constraint j; returns the multiplier increment times the unit direction a − b, the
  // force direction on b (used for the gripped end).
  TOORAD_ALWAYS_INLINE V3 solve_distance(int j) noexcept {
    const int a = distance_a_[j], b = distance_b_[j];
    const Scalar ex = x_[a] - x_[b], ey = y_[a] - y_[b], ez = z_[a] - z_[b];
    const Scalar len = std::sqrt(ex * ex + ey * ey + ez * ez);
    if (!(len > Scalar(1e-9))) return V3::Zero();
    const Scalar wa = w_[a], wb = w_[b];
    Scalar& lambda = lambda_distance_[j];
    const Scalar dlambda = (-(len - distance_rest_[j]) - alpha_stretch_ * lambda) / (wa + wb + alpha_stretch_);
    lambda += dlambda;
    const Scalar s = dlambda / len;
    x_[a] += wa * s * ex;
    y_[a] += wa * s * ey;
    z_[a] += wa * s * ez;
    x_[b] -= wb * s * ex;
    y_[b] -= wb * s * ey;
    z_[b] -= wb * s * ez;
    return V3(-s * ex, -s * ey, -s * ez);  // Δλ ∇_b C
  }

  // Bending stencil j; returns Δλ n (∇_i C = κ_i n).
  TOORAD_ALWAYS_INLINE V3 solve_bending(int j) noexcept {
    const int* idx = bending_index_ + 4 * j;
    const Scalar* k = bending_kappa_ + 4 * j;
    // Summed in pairs (edge, opposite corners): the same bits when a mirror swaps the roles of a pair.
    const int i0 = idx[0], i1 = idx[1], i2 = idx[2], i3 = idx[3];
    const Scalar ux = (k[0] * x_[i0] + k[1] * x_[i1]) + (k[2] * x_[i2] + k[3] * x_[i3]);
    const Scalar uy = (k[0] * y_[i0] + k[1] * y_[i1]) + (k[2] * y_[i2] + k[3] * y_[i3]);
    const Scalar uz = (k[0] * z_[i0] + k[1] * z_[i1]) + (k[2] * z_[i2] + k[3] * z_[i3]);
    const Scalar c = std::sqrt(ux * ux + uy * uy + uz * uz);
    if (!(c > Scalar(1e-12))) return V3::Zero();
    Scalar& lambda = lambda_bending_[j];
    const Scalar dlambda = (-c - alpha_bend_ * lambda) / (bending_wk2_[j] + alpha_bend_);
    lambda += dlambda;
    const Scalar s = dlambda / c;
    for (int m = 0; m < 4; ++m) {
      const Scalar f = w_[idx[m]] * k[m] * s;
      x_[idx[m]] += f * ux;
      y_[idx[m]] += f * uy;
      z_[idx[m]] += f * uz;
    }
    return V3(s * ux, s * uy, s * uz);
  }

  // Every tether longer than its limit is pulled back to it (the anchor does not move); adds
  // Δλ ∇_anchor C to `force`.
  TOORAD_ALWAYS_INLINE void solve_tethers(V3& force) noexcept {
    for (int j = 0; j < m_.tether_count(); ++j) {
      const auto k = static_cast<std::size_t>(j);
      const int i = m_.tether_particle_[k];
      const int a = m_.tether_anchor_[k];
      const Scalar ex = x_[i] - x_[a], ey = y_[i] - y_[a], ez = z_[i] - z_[a];
      const Scalar len2 = ex * ex + ey * ey + ez * ez;
      const Scalar limit = m_.tether_length_[k];
      if (len2 <= limit * limit) continue;
      const Scalar len = std::sqrt(len2);
      const Scalar s = limit / len;
      // C = len − limit, Δλ = −C / w_i, ∇_a C = −(x_i − x_a)/len: Δλ ∇_a C = (x_i − x_a) C m_i / len.
      force += ((len - limit) * mass_[i] / len) * V3(ex, ey, ez);
      x_[i] = x_[a] + s * ex;
      y_[i] = y_[a] + s * ey;
      z_[i] = z_[a] + s * ez;
    }
  }

  // How far the surface of moving capsule c under p moved over this substep: the motion of the
  // capsule's axis point nearest to p (its end points' motions blended by the point's place on the
  // axis). Rotation about the capsule's own axis is not modelled (a limb's roll).
  TOORAD_ALWAYS_INLINE V3 surface_motion(std::size_t c, const V3& p) const noexcept {
    const TaperedCapsule<Scalar>& from = d_.capsules_from_[c];
    const TaperedCapsule<Scalar>& to = d_.capsules_to_[c];
    const PreparedCapsule<Scalar>& now = d_.capsules_[c];
    const Scalar u = now.is_ball
                         ? Scalar(0.5)
                         : std::clamp((p - now.capsule.p0).dot(now.axis_unit) / now.length, Scalar(0), Scalar(1));
    const Scalar dt = t_ - t_prev_;
    return dt * ((1 - u) * (to.p0 - from.p0) + u * (to.p1 - from.p1));
  }

  // Pushes p (of mass `mass`, at `start` when the substep began) out of a collider by `depth`
  // along `normal`, then applies Coulomb friction to its slide; records the force on `collider`.
  TOORAD_ALWAYS_INLINE void respond(V3& p, const V3& start, Scalar mass, Scalar depth, const V3& normal,
                                    std::size_t collider) noexcept {
    const V3 entry = p;
    p += depth * normal;
    const V3 slide = (p - start) - (p - start).dot(normal) * normal;
    const Scalar slide_length = slide.norm();
    if (slide_length < m_.parameters_.static_friction * depth) {
      p -= slide;
    } else if (slide_length > 0) {
      p -= std::min(m_.parameters_.kinetic_friction * depth / slide_length, Scalar(1)) * slide;
    }
    d_.contact_forces[collider] -= mass * (p - entry);
  }

  const ClothModel<Scalar>& m_;
  ClothData<Scalar>& d_;
  const Scalar h_, inv_h_, alpha_stretch_, alpha_bend_, keep_;
  const V3 dv_;
  Scalar *x_, *y_, *z_, *px_, *py_, *pz_;
  const Scalar *w_, *mass_;
  const int *distance_a_, *distance_b_;
  const Scalar* distance_rest_;
  Scalar* lambda_distance_;
  const int* bending_index_;
  const Scalar *bending_kappa_, *bending_wk2_;
  Scalar* lambda_bending_;
  const bool moving_;
  Scalar t_prev_ = 0, t_ = 0;
};

}  // namespace detail

/// Advances the simulation by one frame (parameters().frame_dt) while the tool moves from
/// data.X_WT to X_WT_end: `substeps` substeps of the five passes of the file comment
/// (detail::ClothSubstep). Records data.tool_force and data.contact_forces (means over the frame's
/// substeps). `data` must have been built from `model` (asserted in debug builds).
/// Allocation: none. Complexity: O(substeps · iterations · (particles + constraints) + substeps ·
/// particles · colliders).
template <class Scalar>
void step(const ClothModel<Scalar>& model, ClothData<Scalar>& data, const Iso3<Scalar>& X_WT_end) noexcept {
  using V3 = Vec<Scalar, 3>;
  TOORAD_ASSERT(data.x.size() == static_cast<std::size_t>(model.particle_count()) &&
                data.lambda_distance_.size() == model.distance_rest_.size() &&
                data.lambda_bending_.size() == model.bending_wk2_.size());
  const int substeps = model.parameters_.substeps;
  detail::ClothSubstep<Scalar> pass(model, data);
  const Eigen::Quaternion<Scalar> q0(data.X_WT.rotation()), q1(X_WT_end.rotation());
  const V3 t0 = data.X_WT.translation(), t1 = X_WT_end.translation();
  const std::size_t collider_total = data.capsules_.size() + data.planes_.size();
  for (std::size_t c = 0; c < collider_total; ++c) data.contact_forces[c].setZero();
  V3 tool_force = V3::Zero();
  for (int sub = 1; sub <= substeps; ++sub) {
    // The tool pose at the substep's end: position linearly, orientation by slerp.
    const Scalar t = Scalar(sub) / Scalar(substeps);
    Iso3<Scalar> X_WT = Iso3<Scalar>::Identity();
    X_WT.linear() = q0.slerp(t, q1).toRotationMatrix();
    X_WT.translation() = (1 - t) * t0 + t * t1;
    pass.move_gripped(X_WT);
    pass.integrate();
    tool_force += pass.solve_constraints();
    pass.place_capsules(Scalar(sub - 1) / Scalar(substeps), t);
    if (collider_total != 0) pass.collide();
    pass.update_velocities();
  }
  const Scalar to_force = 1 / (pass.h() * pass.h() * Scalar(substeps));
  data.tool_force = tool_force * to_force;
  for (std::size_t c = 0; c < collider_total; ++c) data.contact_forces[c] *= to_force;
  data.capsules_from_.clear();  // moved capsules now rest at their end
  data.capsules_to_.clear();
  data.X_WT = X_WT_end;
  data.time += model.parameters_.frame_dt;
}

}  // namespace toorad

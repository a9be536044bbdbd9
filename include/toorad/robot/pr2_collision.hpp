#pragma once
/// @file
/// The PR2's coarse collision primitives posed in W for a base pose and a configuration, and the
/// robot's own self-collision pairs.

#include <array>

#include "toorad/core/types.hpp"
#include "toorad/geometry/collision_world.hpp"
#include "toorad/robot/pr2_model.hpp"
#include "toorad/robot/serial_chain.hpp"

namespace toorad {

/// The model's primitives as collision shapes in W, in Pr2Model::primitives() order.
template <class Scalar>
struct Pr2Shapes {
  std::array<CollisionShape<Scalar>, Pr2Model<Scalar>::kPrimitives> shapes{};
};

/// Poses primitive i of `model` into `out`, given the link frames in `data` (forward_kinematics of
/// the chain at the configuration) and the base pose X_WB. Only the members of out's kind (and its
/// bound) are written.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
void pose_pr2_primitive(const Pr2Model<Scalar>& model, int i, const Iso3<Scalar>& X_WB,
                        const SerialChainData<Scalar, 8>& data, CollisionShape<Scalar>& out) noexcept {
  const Pr2CollisionPrimitive<Scalar>& p = model.primitives()[static_cast<std::size_t>(i)];
  if (p.kind == Pr2CollisionPrimitive<Scalar>::Kind::Capsule) {
    // The two ends into B, then into W (cheaper than composing R_WL for two points).
    Vec<Scalar, 3> p0_B = p.p0, p1_B = p.p1;
    if (p.link >= 0) {
      const auto l = static_cast<std::size_t>(p.link);
      p0_B = data.R_BL[l] * p.p0 + data.p_BL[l];
      p1_B = data.R_BL[l] * p.p1 + data.p_BL[l];
    }
    out.kind = CollisionShape<Scalar>::Kind::Capsule;
    out.capsule = {X_WB * p0_B, X_WB * p1_B, p.radius, p.radius};
    out.bound = {(out.capsule.p0 + out.capsule.p1) / 2, p.bound_radius};
    return;
  }
  Mat<Scalar, 3, 3> R_WL = X_WB.linear();
  Vec<Scalar, 3> p_WL = X_WB.translation();
  if (p.link >= 0) {
    p_WL.noalias() += X_WB.linear() * data.p_BL[static_cast<std::size_t>(p.link)];
    R_WL = X_WB.linear() * data.R_BL[static_cast<std::size_t>(p.link)];
  }
  out.kind = CollisionShape<Scalar>::Kind::Box;
  out.box.X_WB.linear() = R_WL;
  out.box.X_WB.translation() = R_WL * ((p.p0 + p.p1) / 2) + p_WL;
  out.box.half_size = (p.p1 - p.p0) / 2;
  out.bound = {out.box.X_WB.translation(), p.bound_radius};
}

/// Poses primitives [first, last) into `out.shapes`.
/// Allocation: none. Complexity: O(last − first).
template <class Scalar>
void pose_pr2_primitives(const Pr2Model<Scalar>& model, const Iso3<Scalar>& X_WB,
                         const SerialChainData<Scalar, 8>& data, Pr2Shapes<Scalar>& out, int first = 0,
                         int last = Pr2Model<Scalar>::kPrimitives) noexcept {
  for (int i = first; i < last; ++i) pose_pr2_primitive(model, i, X_WB, data, out.shapes[static_cast<std::size_t>(i)]);
}

/// True when primitive i is one of the arm's distal primitives (elbow, forearm, wrist, gripper:
/// links ≥ 4), which can reach the base and the torso; the others are never tested against them
/// (neighbouring links' conservative primitives overlap at the joints).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
bool pr2_primitive_reaches_body(const Pr2Model<Scalar>& model, int i) noexcept {
  return model.primitives()[static_cast<std::size_t>(i)].link >= 4;
}

/// True when primitive i is part of the base or the torso (links −1 and 0).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
bool pr2_primitive_is_body(const Pr2Model<Scalar>& model, int i) noexcept {
  return model.primitives()[static_cast<std::size_t>(i)].link <= 0;
}

/// True when primitive i reaches the body (pr2_primitive_reaches_body) and comes closer than
/// `margin` to one of the base's or the torso's primitives.
/// Allocation: none. Complexity: 7 pair tests, mostly rejected by bounding spheres.
template <class Scalar>
bool pr2_primitive_hits_body(const Pr2Model<Scalar>& model, const Pr2Shapes<Scalar>& posed, int i,
                             Scalar margin = 0) noexcept {
  if (!pr2_primitive_reaches_body(model, i)) return false;
  for (int j = 0; j < Pr2Model<Scalar>::kPrimitives; ++j) {
    if (!pr2_primitive_is_body(model, j)) continue;
    if (shapes_within(posed.shapes[static_cast<std::size_t>(i)], posed.shapes[static_cast<std::size_t>(j)], margin))
      return true;
  }
  return false;
}

/// Robot self-collision: pr2_primitive_hits_body for every primitive.
/// Allocation: none. Complexity: 4 × 7 pair tests, mostly rejected by bounding spheres.
template <class Scalar>
bool pr2_self_collision(const Pr2Model<Scalar>& model, const Pr2Shapes<Scalar>& posed, Scalar margin = 0) noexcept {
  for (int i = 0; i < Pr2Model<Scalar>::kPrimitives; ++i)
    if (pr2_primitive_hits_body(model, posed, i, margin)) return true;
  return false;
}

}  // namespace toorad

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

/// Poses primitive i of `model` given the link frames in `data` (forward_kinematics of the chain at
/// the configuration) and the base pose X_WB.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
CollisionShape<Scalar> pose_pr2_primitive(const Pr2Model<Scalar>& model, int i, const Iso3<Scalar>& X_WB,
                                          const SerialChainData<Scalar, 8>& data) noexcept {
  const Pr2CollisionPrimitive<Scalar>& p = model.primitives()[static_cast<std::size_t>(i)];
  Iso3<Scalar> X_WL = X_WB;
  if (p.link >= 0) X_WL = X_WB * data.X_BL(p.link);
  if (p.kind == Pr2CollisionPrimitive<Scalar>::Kind::Capsule)
    return CollisionShape<Scalar>::of(TaperedCapsule<Scalar>{X_WL * p.p0, X_WL * p.p1, p.radius, p.radius});
  OrientedBox<Scalar> box;
  box.X_WB = X_WL;
  box.X_WB.translation() = X_WL * ((p.p0 + p.p1) / 2);
  box.half_size = (p.p1 - p.p0) / 2;
  return CollisionShape<Scalar>::of(box);
}

/// Poses primitives [first, last) into `out.shapes`.
/// Allocation: none. Complexity: O(last − first).
template <class Scalar>
void pose_pr2_primitives(const Pr2Model<Scalar>& model, const Iso3<Scalar>& X_WB, const SerialChainData<Scalar, 8>& data,
                         Pr2Shapes<Scalar>& out, int first = 0, int last = Pr2Model<Scalar>::kPrimitives) noexcept {
  for (int i = first; i < last; ++i) out.shapes[static_cast<std::size_t>(i)] = pose_pr2_primitive(model, i, X_WB, data);
}

/// True when one of the arm's distal primitives (elbow, forearm, wrist, gripper: links ≥ 4) is
/// closer than `margin` to the base or the torso (links −1 and 0). Neighbouring links are not
/// tested: their conservative primitives overlap at the joints by construction.
/// Allocation: none. Complexity: 4 × 7 pair tests, mostly rejected by bounding spheres.
template <class Scalar>
bool pr2_self_collision(const Pr2Model<Scalar>& model, const Pr2Shapes<Scalar>& posed, Scalar margin = 0) noexcept {
  const auto& prims = model.primitives();
  for (int i = 0; i < Pr2Model<Scalar>::kPrimitives; ++i) {
    if (prims[static_cast<std::size_t>(i)].link < 4) continue;
    for (int j = 0; j < Pr2Model<Scalar>::kPrimitives; ++j) {
      if (prims[static_cast<std::size_t>(j)].link > 0) continue;
      if (shapes_within(posed.shapes[static_cast<std::size_t>(i)], posed.shapes[static_cast<std::size_t>(j)], margin)) return true;
    }
  }
  return false;
}

}  // namespace toorad

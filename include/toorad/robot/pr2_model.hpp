#pragma once
/// @file
/// The stock PR2 (base_footprint → torso lift → right arm → r_gripper_tool_frame) from its URDF
/// numbers: the 8-joint chain, hard and soft joint limits, the geometry the closed-form IK uses,
/// and coarse collision primitives per link; plus its tool pose and Jacobian.
///
/// q = (torso, shoulder pan, shoulder lift, upper-arm roll, elbow flex, forearm roll, wrist flex,
/// wrist roll) [m, rad]. Every joint origin on the chain has rpy = 0, so all link frames are
/// parallel at q = 0, where the tool frame is at (0.951, −0.188, 0.790675) in base_footprint with
/// identity orientation; its x axis points out of the palm between the fingers.
///
/// Origin of the numbers (data, BSD-licensed): the PR2's URDF as published in moveit_resources
/// (`pr2_description/urdf/robot.xml`, commit ef5836dd, package moveit_resources_pr2_description,
/// BSD), the xacro output of Willow Garage's pr2_description (PR2/pr2_common, BSD); its torso and
/// arm joints equal pr2_common's xacro sources at 1.13.1. The collision primitives are toorad's
/// own, chosen to enclose the URDF's collision meshes.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/sincos.hpp"
#include "toorad/core/types.hpp"
#include "toorad/robot/serial_chain.hpp"

namespace toorad {

/// Which joint limits a Pr2Model enforces.
enum class Pr2LimitSet {
  Hard,    ///< the URDF's <limit> values (the model's default)
  Soft,    ///< the URDF's <safety_controller> values, which the real robot and TOORAD's IK enforced
  Custom,  ///< limits given to the constructor
};

/// A coarse collision primitive attached to a link: a capsule (a sphere when p0 = p1) or a box, in
/// that link's frame.
template <class Scalar>
struct Pr2CollisionPrimitive {
  enum class Kind { Capsule, Box };
  /// −1: base_footprint (the mobile base); 0…7: the link moved by joint 0…7 (0 = torso_lift_link,
  /// 1 = shoulder pan, 2 = shoulder lift, 3 = upper arm, 4 = elbow flex, 5 = forearm, 6 = wrist
  /// flex, 7 = wrist roll / gripper palm).
  int link = -1;
  Kind kind = Kind::Capsule;
  Vec<Scalar, 3> p0 = Vec<Scalar, 3>::Zero();  ///< capsule: segment ends; box: min corner
  Vec<Scalar, 3> p1 = Vec<Scalar, 3>::Zero();  ///< capsule: segment ends; box: max corner
  Scalar radius = 0;                           ///< capsule radius [m]
  const char* name = "";
  /// Rigid with the tool frame: the same in W for every arm configuration that puts the tool at a
  /// given pose (on the last link, or a sphere at a link origin that no later joint moves). Set by
  /// Pr2Model.
  bool tool_rigid = false;
  /// Radius of the bounding sphere about the primitive's centre (capsule: half length + radius;
  /// box: half diagonal), which posing does not change. Set by Pr2Model.
  Scalar bound_radius = 0;
};

/// The PR2 model. Default = stock PR2 with the URDF's hard limits.
template <class Scalar>
class Pr2Model {
 public:
  static constexpr int kJoints = 8;
  static constexpr int kPrimitives = 15;
  /// The last link whose primitives shoulder_bound_radius() holds (the lift link).
  static constexpr int kLastShoulderLink = 2;
  using Chain = SerialChain<Scalar, kJoints>;
  using Config = Vec<Scalar, kJoints>;

  /// Geometry of the arm, from the URDF's joint origins [m].
  static constexpr Scalar kShoulderOffset = Scalar(0.1);  ///< a: pan axis → lift/roll point
  static constexpr Scalar kUpperArm = Scalar(0.4);        ///< L1: lift/roll point → elbow
  static constexpr Scalar kForearm = Scalar(0.321);       ///< L2: elbow → wrist centre
  static constexpr Scalar kToolOffset = Scalar(0.18);     ///< d: wrist centre → tool frame (along tool x)
  /// The tool frame's reach from the shoulder-pan joint origin, a + L1 + L2 + d [m]: no arm
  /// configuration puts the tool point farther from it.
  static constexpr Scalar kArmReach = kShoulderOffset + kUpperArm + kForearm + kToolOffset;
  /// Torso lift joint in base_footprint at torso 0: x, and z = base_link 0.051 + torso 0.739675.
  static constexpr Scalar kTorsoX = Scalar(-0.05), kTorsoZ = Scalar(0.790675);
  static constexpr Scalar kPanY = Scalar(-0.188);  ///< right shoulder pan joint in the torso link (y)
  /// Torso link origin in base_footprint.
  static Vec<Scalar, 3> torso_origin(Scalar torso) noexcept { return {kTorsoX, 0, kTorsoZ + torso}; }
  /// Shoulder-pan joint in base_footprint.
  static Vec<Scalar, 3> pan_origin(Scalar torso) noexcept { return {kTorsoX, kPanY, kTorsoZ + torso}; }

  /// @throws InvalidArgument for Pr2LimitSet::Custom (use the constructor that takes the limits).
  explicit Pr2Model(Pr2LimitSet limits = Pr2LimitSet::Hard) : chain_(make_chain()), limit_set_(limits) {
    TOORAD_CHECK(limits != Pr2LimitSet::Custom,
                 "Pr2Model(Pr2LimitSet::Custom): pass the limits, Pr2Model(lower, upper)");
    // torso, pan, lift, upper-arm roll, elbow, forearm roll (continuous), wrist flex, wrist roll (continuous)
    const Scalar pi = Scalar(kPi);
    hard_lower_ << Scalar(0.0), Scalar(-2.2853981634), Scalar(-0.5236), Scalar(-3.9), Scalar(-2.3213), -pi,
        Scalar(-2.18), -pi;
    hard_upper_ << Scalar(0.33), Scalar(0.714601836603), Scalar(1.3963), Scalar(0.8), Scalar(0.0), pi, Scalar(0.0), pi;
    soft_lower_ << Scalar(0.0115), Scalar(-2.1353981634), Scalar(-0.3536), Scalar(-3.75), Scalar(-2.1213), -pi,
        Scalar(-2.0), -pi;
    soft_upper_ << Scalar(0.325), Scalar(0.564601836603), Scalar(1.2963), Scalar(0.65), Scalar(-0.15), pi, Scalar(-0.1),
        pi;
    velocity_limit_ << Scalar(0.013), Scalar(2.088), Scalar(2.082), Scalar(3.27), Scalar(3.3), Scalar(3.6),
        Scalar(3.078), Scalar(3.6);
    continuous_ = {false, false, false, false, false, true, false, true};
    primitives_ = make_primitives();
    for (auto& p : primitives_) {
      bool rigid = p.link == kJoints - 1;
      if (!rigid && p.link >= 0 && p.kind == Pr2CollisionPrimitive<Scalar>::Kind::Capsule && p.p0.isZero(0) &&
          p.p1.isZero(0)) {
        rigid = true;  // a sphere at the link origin: rigid if no later joint translates it
        for (int j = p.link + 1; j < kJoints; ++j) rigid = rigid && !chain_.info(j).origin_translated;
      }
      p.tool_rigid = rigid;
      p.bound_radius = p.kind == Pr2CollisionPrimitive<Scalar>::Kind::Capsule ? (p.p1 - p.p0).norm() / 2 + p.radius
                                                                              : (p.p1 - p.p0).norm() / 2;
    }
    // Bounds for culling obstacles per goal: the link-1 and link-2 primitives around the pan joint
    // (a link-2 point v lies within |lift origin| + |v| of it, whatever the lift angle), and the
    // primitives of links 2 … 6 around the lift → elbow → wrist chain (when they lie on it).
    shoulder_bound_radius_ = 0;
    chain_bound_radius_ = 0;
    const Scalar link_length[kJoints] = {0, 0, 0, kUpperArm, 0, kForearm, 0, 0};
    for (const auto& p : primitives_) {
      if (p.link >= 1 && p.link <= kLastShoulderLink) {
        Scalar offset = 0;  // |link origin − pan joint| ≤ Σ of the joint offsets in between
        for (int j = 2; j <= p.link; ++j) offset += chain_.joint(j).origin.translation().norm();
        for (int corner = 0; corner < 8; ++corner) {
          const Vec<Scalar, 3> v((corner & 1) ? p.p1.x() : p.p0.x(), (corner & 2) ? p.p1.y() : p.p0.y(),
                                 (corner & 4) ? p.p1.z() : p.p0.z());
          shoulder_bound_radius_ = std::max(shoulder_bound_radius_, offset + v.norm() + p.radius);
        }
      }
      if (p.link >= 2 && p.link <= 6) {
        const bool on_chain = p.kind == Pr2CollisionPrimitive<Scalar>::Kind::Capsule && p.p0.tail(2).isZero(0) &&
                              p.p1.tail(2).isZero(0) && p.p0.x() >= 0 && p.p1.x() >= 0 &&
                              p.p0.x() <= link_length[p.link] && p.p1.x() <= link_length[p.link];
        chain_bound_radius_ =
            on_chain ? std::max(chain_bound_radius_, p.radius) : std::numeric_limits<Scalar>::infinity();
      }
    }
    custom_lower_ = hard_lower_;
    custom_upper_ = hard_upper_;
  }

  /// The stock PR2 with custom limits (e.g. a conservative workspace) for the 6 non-continuous
  /// joints; the entries of the continuous joints (5 and 7) are ignored.
  /// @throws InvalidArgument naming the joint unless lower < upper and both are finite, and the
  ///         revolute ranges are at most 2π wide.
  Pr2Model(const Config& lower, const Config& upper) : Pr2Model(Pr2LimitSet::Hard) {
    limit_set_ = Pr2LimitSet::Custom;
    for (int i = 0; i < kJoints; ++i) {
      if (continuous_[static_cast<std::size_t>(i)]) continue;
      TOORAD_CHECK(std::isfinite(lower[i]) && std::isfinite(upper[i]) && lower[i] < upper[i] &&
                       (i == 0 || upper[i] - lower[i] <= Scalar(2 * kPi)),
                   "Pr2Model limits of joint ", i, " (", chain_.joint(i).name, "): [", lower[i], ", ", upper[i],
                   "] must be finite with lower < upper", i == 0 ? "" : " and at most 2*pi wide");
      custom_lower_[i] = lower[i];
      custom_upper_[i] = upper[i];
    }
  }

  const Chain& chain() const noexcept { return chain_; }
  Pr2LimitSet limit_set() const noexcept { return limit_set_; }
  /// Lower / upper limits of the selected set [m, rad]; ±π for the continuous joints (for sampling;
  /// they are never enforced on those).
  const Config& lower() const noexcept { return lower(limit_set_); }
  const Config& upper() const noexcept { return upper(limit_set_); }
  /// Limits of a given set.
  const Config& lower(Pr2LimitSet set) const noexcept {
    return set == Pr2LimitSet::Hard ? hard_lower_ : set == Pr2LimitSet::Soft ? soft_lower_ : custom_lower_;
  }
  const Config& upper(Pr2LimitSet set) const noexcept {
    return set == Pr2LimitSet::Hard ? hard_upper_ : set == Pr2LimitSet::Soft ? soft_upper_ : custom_upper_;
  }
  /// The URDF's velocity limits [m/s for the torso, rad/s for the arm joints].
  const Config& velocity_limit() const noexcept { return velocity_limit_; }
  /// Forearm roll (5) and wrist roll (7) are continuous.
  const std::array<bool, kJoints>& continuous() const noexcept { return continuous_; }
  /// True when every non-continuous joint of q is within the selected limits (± tolerance).
  bool within_limits(const Config& q, Scalar tolerance = 0) const noexcept {
    for (int i = 0; i < kJoints; ++i)
      if (!continuous_[static_cast<std::size_t>(i)] &&
          !(q[i] >= lower()[i] - tolerance && q[i] <= upper()[i] + tolerance))
        return false;
    return true;
  }
  /// Coarse collision primitives (toorad's, conservative against the URDF's meshes): the
  /// base (4 boxes + bellows), the torso (2 boxes), and per arm link capsules, spheres and the
  /// closed-gripper box.
  const std::array<Pr2CollisionPrimitive<Scalar>, kPrimitives>& primitives() const noexcept { return primitives_; }
  /// Radius around the shoulder-pan joint that holds the primitives of links 1 … kLastShoulderLink
  /// (pan and lift) in every configuration [m].
  Scalar shoulder_bound_radius() const noexcept { return shoulder_bound_radius_; }
  /// Largest distance of a link 2 … 6 primitive from the lift → elbow → wrist polyline [m]
  /// (infinite if one does not lie along it).
  Scalar chain_bound_radius() const noexcept { return chain_bound_radius_; }

 private:
  static Chain make_chain() {
    using J = ChainJoint<Scalar>;
    auto at = [](Scalar x, Scalar y, Scalar z) {
      Iso3<Scalar> X = Iso3<Scalar>::Identity();
      X.translation() = Vec<Scalar, 3>(x, y, z);
      return X;
    };
    const Vec<Scalar, 3> ex = Vec<Scalar, 3>::UnitX(), ey = Vec<Scalar, 3>::UnitY(), ez = Vec<Scalar, 3>::UnitZ();
    typename Chain::Joints joints = {J{JointType::Prismatic, at(kTorsoX, 0, kTorsoZ), ez, "torso_lift_joint"},
                                     J{JointType::Revolute, at(0, kPanY, 0), ez, "r_shoulder_pan_joint"},
                                     J{JointType::Revolute, at(kShoulderOffset, 0, 0), ey, "r_shoulder_lift_joint"},
                                     J{JointType::Revolute, at(0, 0, 0), ex, "r_upper_arm_roll_joint"},
                                     J{JointType::Revolute, at(kUpperArm, 0, 0), ey, "r_elbow_flex_joint"},
                                     J{JointType::Revolute, at(0, 0, 0), ex, "r_forearm_roll_joint"},
                                     J{JointType::Revolute, at(kForearm, 0, 0), ey, "r_wrist_flex_joint"},
                                     J{JointType::Revolute, at(0, 0, 0), ex, "r_wrist_roll_joint"}};
    return Chain(joints, at(kToolOffset, 0, 0));
  }

  static std::array<Pr2CollisionPrimitive<Scalar>, kPrimitives> make_primitives() {
    using P = Pr2CollisionPrimitive<Scalar>;
    using V = Vec<Scalar, 3>;
    const auto box = P::Kind::Box;
    const auto cap = P::Kind::Capsule;
    auto v = [](double x, double y, double z) { return V(Scalar(x), Scalar(y), Scalar(z)); };
    // base_link boxes are given in base_footprint (base_link z + 0.051).
    return {P{-1, box, v(-0.335, -0.335, 0.0), v(0.335, 0.335, 0.282), 0, "base_plinth"},
            P{-1, box, v(-0.335, -0.300, 0.282), v(-0.190, 0.300, 0.315), 0, "base_skirt"},
            P{-1, box, v(-0.335, -0.241, 0.315), v(-0.219, 0.241, 0.708), 0, "base_column"},
            P{-1, box, v(0.158, -0.047, 0.282), v(0.303, 0.047, 0.346), 0, "base_laser"},
            P{-1, box, v(-0.315, -0.185, 0.701), v(-0.265, 0.185, 1.001), 0, "base_bellows"},
            P{0, box, v(-0.289, -0.264, -0.045), v(0.112, 0.264, 0.315), 0, "torso_shoulder_block"},
            P{0, box, v(-0.289, -0.209, -0.507), v(-0.016, 0.209, -0.045), 0, "torso_column"},
            P{1, cap, v(0, 0, -0.471), v(0, 0, -0.160), Scalar(0.129), "shoulder_counterbalance"},
            P{1, box, v(-0.128, -0.128, -0.160), v(0.227, 0.128, 0.143), 0, "shoulder_housing"},
            P{2, cap, v(0, 0, 0), v(0, 0, 0), Scalar(0.160), "shoulder_lift"},
            P{3, cap, v(0.042, 0, 0), v(0.400, 0, 0), Scalar(0.098), "upper_arm"},
            P{4, cap, v(0, 0, 0), v(0, 0, 0), Scalar(0.117), "elbow"},
            P{5, cap, v(0.048, 0, 0), v(0.301, 0, 0), Scalar(0.074), "forearm"},
            P{6, cap, v(0, 0, 0), v(0, 0, 0), Scalar(0.049), "wrist"},
            P{7, box, v(0.024, -0.056, -0.028), v(0.200, 0.056, 0.028), 0, "gripper"}};
  }

  Chain chain_;
  Pr2LimitSet limit_set_;
  Config hard_lower_, hard_upper_, soft_lower_, soft_upper_, custom_lower_, custom_upper_, velocity_limit_;
  std::array<bool, kJoints> continuous_{};
  std::array<Pr2CollisionPrimitive<Scalar>, kPrimitives> primitives_{};
  Scalar shoulder_bound_radius_ = 0;
  Scalar chain_bound_radius_ = 0;
};

namespace detail {

/// The PR2 chain's product of joint transforms written out for the structure make_chain() builds
/// (every origin has rpy = 0 and lies on one axis; joint axes z, z, y, x, y, x, y, x; the tool
/// kToolOffset along x), from q (the torso) and cos/sin of the arm joints (entries 1 … 7 of c and
/// s). The same frames as forward_kinematics(model.chain(), …) to rounding (tests/robot compares
/// them link by link) in fewer flops: x-rolls leave the x column that the next offset follows
/// unchanged, and products with zeros are not formed. Link frames are stored only when `links` is
/// not null.
template <class Scalar>
void pr2_chain_product(const Vec<Scalar, 8>& q, const Vec<Scalar, 8>& c, const Vec<Scalar, 8>& s,
                       SerialChainData<Scalar, 8>* links, Mat<Scalar, 3, 3>& R_BT, Vec<Scalar, 3>& p_BT) noexcept {
  using M = Pr2Model<Scalar>;
  using V3 = Vec<Scalar, 3>;
  using M3 = Mat<Scalar, 3, 3>;
  const V3 p_torso = M::torso_origin(q[0]);
  const V3 p_pan = M::pan_origin(q[0]);
  // Pan (z) then lift (y): R = Rz(q1)·Ry(q2) in closed form.
  M3 R;
  R << c[1] * c[2], -s[1], c[1] * s[2],  //
      s[1] * c[2], c[1], s[1] * s[2],    //
      -s[2], 0, c[2];
  const V3 p_lift = p_pan + M::kShoulderOffset * V3(c[1], s[1], 0);
  auto store = [links](int link, const M3& R_BL, const V3& p_BL) {
    if (!links) return;
    links->R_BL[static_cast<std::size_t>(link)] = R_BL;
    links->p_BL[static_cast<std::size_t>(link)] = p_BL;
  };
  store(0, M3::Identity(), p_torso);
  store(1, (M3() << c[1], -s[1], 0, s[1], c[1], 0, 0, 0, 1).finished(), p_pan);
  store(2, R, p_lift);
  rotate_columns<1, 2>(R, c[3], s[3]);  // upper-arm roll (x)
  const V3 p_elbow = p_lift + M::kUpperArm * R.col(0);
  store(3, R, p_lift);
  rotate_columns<2, 0>(R, c[4], s[4]);  // elbow flex (y)
  store(4, R, p_elbow);
  rotate_columns<1, 2>(R, c[5], s[5]);  // forearm roll (x)
  const V3 p_wrist = p_elbow + M::kForearm * R.col(0);
  store(5, R, p_elbow);
  rotate_columns<2, 0>(R, c[6], s[6]);  // wrist flex (y)
  store(6, R, p_wrist);
  rotate_columns<1, 2>(R, c[7], s[7]);  // wrist roll (x)
  store(7, R, p_wrist);
  p_BT = p_wrist + M::kToolOffset * R.col(0);
  R_BT = R;
}

template <class Scalar>
void pr2_sincos(const Vec<Scalar, 8>& q, Vec<Scalar, 8>& c, Vec<Scalar, 8>& s) noexcept {
  sincos(q, s, c);
  c[0] = 1;  // the torso is prismatic
  s[0] = 0;
}

}  // namespace detail

/// Forward kinematics of the PR2 chain: every link frame and the tool frame in base_footprint, the
/// same as forward_kinematics(model.chain(), data, q) in fewer flops (the PR2's structure written
/// out). Allocation: none. Complexity: 7 sincos and ~200 flops.
template <class Scalar>
void pr2_forward_kinematics(const Pr2Model<Scalar>&, SerialChainData<Scalar, 8>& data,
                            const Vec<Scalar, 8>& q) noexcept {
  Vec<Scalar, 8> c, s;
  detail::pr2_sincos(q, c, s);
  detail::pr2_chain_product(q, c, s, &data, data.R_BT, data.p_BT);
}

/// The same from given cos q_i and sin q_i of the arm joints (entries 0 unused): for callers that
/// have them, such as the closed-form IK verifying its solutions. Allocation: none.
/// Complexity: ~200 flops, no trigonometry.
template <class Scalar>
void pr2_forward_kinematics(const Pr2Model<Scalar>&, SerialChainData<Scalar, 8>& data, const Vec<Scalar, 8>& q,
                            const Vec<Scalar, 8>& cos_q, const Vec<Scalar, 8>& sin_q) noexcept {
  detail::pr2_chain_product(q, cos_q, sin_q, &data, data.R_BT, data.p_BT);
}

/// Pose of r_gripper_tool_frame in base_footprint at configuration q (no limit check).
/// Allocation: none. Complexity: 7 sincos and ~120 flops.
template <class Scalar>
Iso3<Scalar> pr2_tool_pose(const Pr2Model<Scalar>&, const Vec<Scalar, 8>& q) noexcept {
  Vec<Scalar, 8> c, s;
  detail::pr2_sincos(q, c, s);
  Iso3<Scalar> X;
  Mat<Scalar, 3, 3> R;
  Vec<Scalar, 3> p;
  detail::pr2_chain_product(q, c, s, static_cast<SerialChainData<Scalar, 8>*>(nullptr), R, p);
  X.linear() = R;
  X.translation() = p;
  X.makeAffine();
  return X;
}

/// Geometric Jacobian of the tool frame at q: rows 0–2 the linear velocity of the tool-frame
/// origin, rows 3–5 the angular velocity, both in base_footprint; column 0 is the torso (prismatic).
/// Allocation: none. Complexity: one forward kinematics plus O(8).
template <class Scalar>
Mat<Scalar, 6, 8> pr2_jacobian(const Pr2Model<Scalar>& model, const Vec<Scalar, 8>& q) noexcept {
  SerialChainData<Scalar, 8> data;
  pr2_forward_kinematics(model, data, q);
  Mat<Scalar, 6, 8> J;
  geometric_jacobian(model.chain(), data, J);
  return J;
}

}  // namespace toorad

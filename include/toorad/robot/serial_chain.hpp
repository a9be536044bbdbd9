#pragma once
/// @file
/// A fixed-size serial chain of N joints (revolute, prismatic or fixed): forward kinematics of
/// every link frame and the geometric Jacobian of the tip.
///
/// Convention (URDF-like): the frame of link i (child of joint i) is
///   X_B,i = X_B,i−1 · origin_i · Motion_i(q_i),
/// with X_B,−1 = identity (the chain's base frame B), Motion a rotation by q_i about `axis` for a
/// revolute joint, a translation by q_i along it for a prismatic one, identity for a fixed one. The
/// tip (tool) frame is X_BT = X_B,N−1 · tip.

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "toorad/core/check.hpp"
#include "toorad/core/sincos.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

/// Kind of a chain joint.
enum class JointType : std::uint8_t { Revolute, Prismatic, Fixed };

/// One joint of a chain: its origin in the parent link frame (at q = 0) and its axis (unit, in the
/// joint frame; ignored for a fixed joint).
template <class Scalar>
struct ChainJoint {
  JointType type = JointType::Revolute;
  Iso3<Scalar> origin = Iso3<Scalar>::Identity();
  Vec<Scalar, 3> axis = Vec<Scalar, 3>::UnitZ();
  const char* name = "";
};

/// Per-joint facts used by the fast paths of forward kinematics.
struct ChainJointInfo {
  bool origin_rotated = false;
  bool origin_translated = false;
  int axis_index = -1;  ///< k if the axis is exactly e_k, else −1
};

namespace detail {
/// The pose with rotation R and origin p.
template <class Scalar>
Iso3<Scalar> rigid_pose(const Mat<Scalar, 3, 3>& R, const Vec<Scalar, 3>& p) noexcept {
  Iso3<Scalar> X = Iso3<Scalar>::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

/// Throws unless X is a finite rigid transform; `what` names it in the message.
template <class Scalar>
void check_rigid_transform(const Iso3<Scalar>& X, const std::string& what) {
  const bool finite = X.matrix().allFinite();
  const bool rigid =
      finite && (X.linear().transpose() * X.linear()).isIdentity(Scalar(1e-9)) && X.linear().determinant() > 0;
  TOORAD_CHECK(rigid, what, ": must be a finite rigid transform");
}

/// Validates a chain joint (named by `label` in messages), normalizes its axis and fills `info`.
template <class Scalar>
void prepare_chain_joint(const std::string& label, ChainJoint<Scalar>& j, ChainJointInfo& info) {
  check_rigid_transform(j.origin, label + ".origin");
  if (j.type != JointType::Fixed) {
    TOORAD_CHECK(j.axis.allFinite() && j.axis.norm() > Scalar(1e-9), label, ".axis = (", j.axis.x(), ", ", j.axis.y(),
                 ", ", j.axis.z(), "): must be finite and non-zero");
    j.axis.normalize();
  }
  info.origin_rotated = !j.origin.linear().isIdentity(0);
  info.origin_translated = !j.origin.translation().isZero(0);
  info.axis_index = -1;
  for (int k = 0; k < 3; ++k)
    if (j.axis == Vec<Scalar, 3>::Unit(k)) info.axis_index = k;
}

template <class Scalar>
void check_chain_tip(const std::string& chain, const Iso3<Scalar>& tip) {
  check_rigid_transform(tip, chain + " tip");
}
}  // namespace detail

/// Immutable chain model, validated at construction. Joint limits live with the robot models
/// (a chain may be used with several limit sets).
template <class Scalar, int N>
class SerialChain {
  static_assert(N >= 1, "a chain has at least one joint");

 public:
  using Joints = std::array<ChainJoint<Scalar>, static_cast<std::size_t>(N)>;
  static constexpr int kJoints = N;

  /// @throws InvalidArgument naming the joint when an origin is not a finite rigid transform or a
  ///         movable joint's axis is not finite and non-zero (axes are normalized).
  SerialChain(const Joints& joints, const Iso3<Scalar>& tip) : joints_(joints), tip_(tip) {
    for (int i = 0; i < N; ++i) {
      ChainJoint<Scalar>& j = joints_[static_cast<std::size_t>(i)];
      detail::prepare_chain_joint("SerialChain joint " + std::to_string(i) + " (" + j.name + ")", j,
                                  info_[static_cast<std::size_t>(i)]);
    }
    detail::check_chain_tip("SerialChain", tip_);
  }

  /// Number of joints, N.
  static constexpr int size() noexcept { return N; }
  const Joints& joints() const noexcept { return joints_; }
  const ChainJoint<Scalar>& joint(int i) const noexcept { return joints_[static_cast<std::size_t>(i)]; }
  /// Tip (tool) frame in the last link's frame.
  const Iso3<Scalar>& tip() const noexcept { return tip_; }

  using Info = ChainJointInfo;
  const Info& info(int i) const noexcept { return info_[static_cast<std::size_t>(i)]; }

 private:
  Joints joints_;
  Iso3<Scalar> tip_;
  std::array<Info, static_cast<std::size_t>(N)> info_{};
};

/// Workspace of a chain's kinematics: every link frame and the tip, in the base frame B.
template <class Scalar, int N>
struct SerialChainData {
  std::array<Mat<Scalar, 3, 3>, static_cast<std::size_t>(N)> R_BL{};  ///< link i orientation
  std::array<Vec<Scalar, 3>, static_cast<std::size_t>(N)> p_BL{};     ///< link i origin [m]
  Mat<Scalar, 3, 3> R_BT = Mat<Scalar, 3, 3>::Identity();             ///< tip orientation
  Vec<Scalar, 3> p_BT = Vec<Scalar, 3>::Zero();                       ///< tip origin [m]

  /// Pose of link i in B.
  Iso3<Scalar> X_BL(int i) const noexcept {
    return detail::rigid_pose(R_BL[static_cast<std::size_t>(i)], p_BL[static_cast<std::size_t>(i)]);
  }
  /// Pose of the tip in B.
  Iso3<Scalar> X_BT() const noexcept { return detail::rigid_pose(R_BT, p_BT); }
};

namespace detail {
/// R ← R · Rot(e_k, angle) for a compile-time axis k: only columns A = k + 1 and B = k + 2 (mod 3) change.
template <int A, int B, class Scalar>
TOORAD_ALWAYS_INLINE void rotate_columns(Mat<Scalar, 3, 3>& R, Scalar c, Scalar s) noexcept {
  const Vec<Scalar, 3> ca = R.col(A), cb = R.col(B);
  R.col(A) = c * ca + s * cb;
  R.col(B) = c * cb - s * ca;
}

/// R ← R · Rot(e_k, angle), dispatching to the compile-time form (keeps R in registers).
template <class Scalar>
void rotate_columns(Mat<Scalar, 3, 3>& R, int k, Scalar c, Scalar s) noexcept {
  switch (k) {
    case 0:
      rotate_columns<1, 2>(R, c, s);
      break;
    case 1:
      rotate_columns<2, 0>(R, c, s);
      break;
    default:
      rotate_columns<0, 1>(R, c, s);
      break;
  }
}

/// The product of joint transforms; link frames are stored only when `links` is not null. Chain is
/// a SerialChain or a RobotChain (size(), joint(i), info(i), tip()); Links has R_BL[i] and p_BL[i].
template <class Scalar, class Chain, class Config, class Links>
void chain_product(const Chain& chain, const Config& q, const Config& cos_q, const Config& sin_q, Links* links,
                   Mat<Scalar, 3, 3>& R_BT, Vec<Scalar, 3>& p_BT) noexcept {
  Mat<Scalar, 3, 3> R = Mat<Scalar, 3, 3>::Identity();
  Vec<Scalar, 3> p = Vec<Scalar, 3>::Zero();
  const int n = chain.size();
  for (int i = 0; i < n; ++i) {
    const ChainJoint<Scalar>& j = chain.joint(i);
    const ChainJointInfo& info = chain.info(i);
    if (info.origin_translated) p.noalias() += R * j.origin.translation();
    if (info.origin_rotated) R = R * j.origin.linear();
    switch (j.type) {
      case JointType::Revolute:
        if (info.axis_index >= 0) {
          rotate_columns(R, info.axis_index, cos_q[i], sin_q[i]);
        } else {
          // Rodrigues' formula with the given cosine and sine.
          const Vec<Scalar, 3>& k = j.axis;
          Mat<Scalar, 3, 3> K;
          K << 0, -k.z(), k.y(), k.z(), 0, -k.x(), -k.y(), k.x(), 0;
          R = R * (Mat<Scalar, 3, 3>::Identity() + sin_q[i] * K + (1 - cos_q[i]) * K * K);
        }
        break;
      case JointType::Prismatic:
        p += (q[i] * R) * j.axis;
        break;
      case JointType::Fixed:
        break;
    }
    if (links) {
      links->R_BL[static_cast<std::size_t>(i)] = R;
      links->p_BL[static_cast<std::size_t>(i)] = p;
    }
  }
  p_BT = p + R * chain.tip().translation();
  R_BT = R * chain.tip().linear();
}

/// Column i of the tip's geometric Jacobian from the link frames (see geometric_jacobian).
template <class Scalar, class Links, class Column>
TOORAD_ALWAYS_INLINE void jacobian_column(const ChainJoint<Scalar>& j, const Links& data, int i,
                                          Column&& column) noexcept {
  const Vec<Scalar, 3> axis = data.R_BL[static_cast<std::size_t>(i)] * j.axis;
  switch (j.type) {
    case JointType::Revolute:
      column.template head<3>() = axis.cross(data.p_BT - data.p_BL[static_cast<std::size_t>(i)]);
      column.template tail<3>() = axis;
      break;
    case JointType::Prismatic:
      column.template head<3>() = axis;
      column.template tail<3>().setZero();
      break;
    case JointType::Fixed:
      column.setZero();
      break;
  }
}

template <class Scalar, int N>
void chain_sincos(const SerialChain<Scalar, N>& chain, const Vec<Scalar, N>& q, Vec<Scalar, N>& c,
                  Vec<Scalar, N>& s) noexcept {
  sincos(q, s, c);  // all at once; the non-revolute entries are then reset
  for (int i = 0; i < N; ++i) {
    if (chain.joint(i).type == JointType::Revolute) continue;
    c[i] = 1;
    s[i] = 0;
  }
}
}  // namespace detail

/// Forward kinematics from precomputed cos q_i and sin q_i of the revolute joints (entries of
/// other joints are not used; prismatic joints use q_i): for callers that already have them, such
/// as closed-form IK verifying its solutions.
/// Allocation: none. Complexity: O(N), no trigonometry.
template <class Scalar, int N>
void forward_kinematics(const SerialChain<Scalar, N>& chain, SerialChainData<Scalar, N>& data, const Vec<Scalar, N>& q,
                        const Vec<Scalar, N>& cos_q, const Vec<Scalar, N>& sin_q) noexcept {
  detail::chain_product<Scalar>(chain, q, cos_q, sin_q, &data, data.R_BT, data.p_BT);
}

/// Forward kinematics: every link frame and the tip for joint values q (q_i ignored for fixed
/// joints; metres for prismatic, radians for revolute).
/// Allocation: none. Complexity: O(N), one sincos per revolute joint.
template <class Scalar, int N>
void forward_kinematics(const SerialChain<Scalar, N>& chain, SerialChainData<Scalar, N>& data,
                        const Vec<Scalar, N>& q) noexcept {
  Vec<Scalar, N> c, s;
  detail::chain_sincos(chain, q, c, s);
  detail::chain_product<Scalar>(chain, q, c, s, &data, data.R_BT, data.p_BT);
}

/// The tip pose X_BT only (no link frames stored: the cheapest forward kinematics).
/// Allocation: none. Complexity: O(N), one sincos per revolute joint.
template <class Scalar, int N>
Iso3<Scalar> tip_pose(const SerialChain<Scalar, N>& chain, const Vec<Scalar, N>& q) noexcept {
  Vec<Scalar, N> c, s;
  detail::chain_sincos(chain, q, c, s);
  Mat<Scalar, 3, 3> R;
  Vec<Scalar, 3> p;
  detail::chain_product<Scalar>(chain, q, c, s, static_cast<SerialChainData<Scalar, N>*>(nullptr), R, p);
  return detail::rigid_pose(R, p);
}

/// Geometric Jacobian of the tip after forward_kinematics(chain, data, q): rows 0–2 the linear
/// velocity of the tip origin, rows 3–5 the angular velocity, both in B (KDL's convention);
/// column i is zero for a fixed joint.
/// Allocation: none. Complexity: O(N).
template <class Scalar, int N>
void geometric_jacobian(const SerialChain<Scalar, N>& chain, const SerialChainData<Scalar, N>& data,
                        Mat<Scalar, 6, N>& J) noexcept {
  for (int i = 0; i < N; ++i) detail::jacobian_column(chain.joint(i), data, i, J.col(i));
}

}  // namespace toorad

#pragma once
/// @file
/// A serial chain whose joint count is known only at run time (a robot read from a file): its
/// movable joints with names and limits, forward kinematics of every link frame and the tip's
/// geometric Jacobian. The arithmetic is SerialChain's (the same product of joint transforms), so a
/// chain built from the same joints gives the same poses to the last bit.
///
/// Conventions as in serial_chain.hpp: X_B,i = X_B,i−1 · origin_i · Motion_i(q_i), X_BT = X_B,n−1 ·
/// tip; B is the chain's base link, T its tool link. Only movable joints are joints of the chain:
/// fixed joints between them are folded into the next origin (or into the tip).

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/random.hpp"
#include "toorad/core/sincos.hpp"
#include "toorad/core/types.hpp"
#include "toorad/robot/serial_chain.hpp"

namespace toorad {

/// The most movable joints a RobotChain may have (fixed-capacity vectors keep its kinematics and
/// IK free of heap allocation).
inline constexpr int kMaxChainJoints = 12;

/// A joint vector of a RobotChain: run-time size ≤ kMaxChainJoints, storage inline (no heap).
template <class Scalar>
using ChainConfig = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, 0, kMaxChainJoints, 1>;

/// The tip's geometric Jacobian of a RobotChain: 6 × n, storage inline.
template <class Scalar>
using ChainJacobian = Eigen::Matrix<Scalar, 6, Eigen::Dynamic, 0, 6, kMaxChainJoints>;

/// What a movable joint of a robot is, beyond its kinematics.
template <class Scalar>
struct RobotJointDescription {
  std::string name;         ///< the joint's name in the robot file
  std::string child_link;   ///< the link the joint moves
  bool continuous = false;  ///< revolute without limits (lower = −∞, upper = +∞)
  Scalar lower = 0;         ///< hard lower limit [rad or m]
  Scalar upper = 0;         ///< hard upper limit [rad or m]
  Scalar soft_lower = 0;    ///< safety-controller lower limit (= lower when the file has none)
  Scalar soft_upper = 0;    ///< safety-controller upper limit (= upper when the file has none)
  Scalar max_velocity = 0;  ///< [rad/s or m/s]; 0 when the file gives none
  Scalar max_effort = 0;    ///< [N·m or N]; 0 when the file gives none
};

/// A link of the robot and the chain frame that carries it: frame −1 is the base link's, frame i
/// the child link's of movable joint i. Links off the chain (a gripper's fingers, a second arm)
/// are carried rigidly with their own joints at 0 (clamped into their limits).
template <class Scalar>
struct ChainLink {
  std::string name;
  std::string parent;  ///< the link it hangs from in the robot file ("" for the root)
  int frame = -1;
  Iso3<Scalar> X_FL = Iso3<Scalar>::Identity();  ///< the link's frame in the carrying frame
};

/// Which of a robot's joint limits to enforce.
enum class JointLimitSet {
  Hard,  ///< the robot file's <limit> values
  Soft,  ///< its <safety_controller> values, where the file gives them (the PR2's controllers enforce these)
};

/// Joint limits of a chain, one entry per movable joint (±∞ for a continuous joint) [rad or m].
template <class Scalar>
struct ChainLimits {
  ChainConfig<Scalar> lower;
  ChainConfig<Scalar> upper;
  /// Whether q is within the limits (NaN is not).
  template <class Derived>
  bool contains(const Eigen::MatrixBase<Derived>& q) const noexcept {
    for (Eigen::Index i = 0; i < lower.size(); ++i)
      if (!(q[i] >= lower[i] && q[i] <= upper[i])) return false;
    return true;
  }
  /// The middle of each joint's range; 0 for a continuous joint.
  ChainConfig<Scalar> middle() const noexcept {
    ChainConfig<Scalar> q(lower.size());
    for (Eigen::Index i = 0; i < lower.size(); ++i) q[i] = std::isfinite(lower[i]) ? (lower[i] + upper[i]) / 2 : 0;
    return q;
  }
  /// A configuration uniform within the limits, drawn joint by joint in order (a continuous joint
  /// in [−π, π]).
  ChainConfig<Scalar> sample(Rng& rng) const noexcept {
    ChainConfig<Scalar> q(lower.size());
    for (Eigen::Index i = 0; i < lower.size(); ++i)
      q[i] = static_cast<Scalar>(std::isfinite(lower[i]) ? rng.uniform(lower[i], upper[i]) : rng.uniform(-kPi, kPi));
    return q;
  }
};

/// Immutable run-time chain model, validated at construction.
template <class Scalar>
class RobotChain {
 public:
  /// `joints[i]` is the kinematics of movable joint i (type Revolute or Prismatic; its name is not
  /// used), `descriptions[i]` its name and limits; `tip` is the tool frame in the last link's frame.
  /// @throws InvalidArgument naming the chain and the joint when the sizes differ, there are no
  ///         joints or more than kMaxChainJoints, a joint is Fixed, an origin or the tip is not a
  ///         finite rigid transform, an axis is zero or not finite, or limits are not ordered
  ///         (lower ≤ soft_lower ≤ soft_upper ≤ upper, finite unless continuous).
  RobotChain(std::string name, std::string base_link, std::string tool_link, std::vector<ChainJoint<Scalar>> joints,
             std::vector<RobotJointDescription<Scalar>> descriptions, const Iso3<Scalar>& tip,
             std::vector<ChainLink<Scalar>> links = {})
      : name_(std::move(name)),
        base_link_(std::move(base_link)),
        tool_link_(std::move(tool_link)),
        joints_(std::move(joints)),
        descriptions_(std::move(descriptions)),
        info_(joints_.size()),
        tip_(tip),
        links_(std::move(links)) {
    const std::string chain = "robot '" + name_ + "' chain " + base_link_ + " -> " + tool_link_;
    TOORAD_CHECK(!joints_.empty(), chain, ": has no movable joint");
    TOORAD_CHECK(joints_.size() <= static_cast<std::size_t>(kMaxChainJoints), chain, ": has ", joints_.size(),
                 " movable joints, more than ", kMaxChainJoints);
    TOORAD_CHECK(joints_.size() == descriptions_.size(), chain, ": ", joints_.size(), " joints but ",
                 descriptions_.size(), " descriptions");
    for (std::size_t i = 0; i < joints_.size(); ++i) {
      ChainJoint<Scalar>& j = joints_[i];
      const RobotJointDescription<Scalar>& d = descriptions_[i];
      j.name = "";
      const std::string what = chain + " joint '" + d.name + "'";
      TOORAD_CHECK(j.type != JointType::Fixed, what, ": a fixed joint is not a joint of the chain (fold it)");
      detail::prepare_chain_joint(what, j, info_[i]);
      if (d.continuous) {
        TOORAD_CHECK(j.type == JointType::Revolute, what, ": only a revolute joint can be continuous");
        TOORAD_CHECK(d.lower == -kInf && d.upper == kInf && d.soft_lower == -kInf && d.soft_upper == kInf, what,
                     ": a continuous joint has infinite limits");
      } else {
        TOORAD_CHECK(std::isfinite(d.lower) && std::isfinite(d.upper) && d.lower <= d.upper, what, ": limits [",
                     d.lower, ", ", d.upper, "]: must be finite with lower <= upper");
        TOORAD_CHECK(d.lower <= d.soft_lower && d.soft_lower <= d.soft_upper && d.soft_upper <= d.upper, what,
                     ": soft limits [", d.soft_lower, ", ", d.soft_upper, "]: must lie within [", d.lower, ", ",
                     d.upper, "] in order");
      }
      TOORAD_CHECK(std::isfinite(d.max_velocity) && d.max_velocity >= 0, what, ": max_velocity = ", d.max_velocity,
                   ": must be finite and >= 0");
      TOORAD_CHECK(std::isfinite(d.max_effort) && d.max_effort >= 0, what, ": max_effort = ", d.max_effort,
                   ": must be finite and >= 0");
    }
    detail::check_chain_tip(chain, tip_);
    for (std::size_t k = 0; k < links_.size(); ++k) {
      const ChainLink<Scalar>& link = links_[k];
      const std::string what = chain + " link '" + link.name + "'";
      TOORAD_CHECK(!link.name.empty(), chain, ": link ", k, " has no name");
      TOORAD_CHECK(link.frame >= -1 && link.frame < size(), what, ": frame ", link.frame,
                   " is not -1 (the base) or a joint");
      detail::check_rigid_transform(link.X_FL, what + ".X_FL");
      for (std::size_t m = 0; m < k; ++m) TOORAD_CHECK(links_[m].name != link.name, what, ": listed twice");
    }
  }

  /// Number of movable joints n (1 ≤ n ≤ kMaxChainJoints).
  int size() const noexcept { return static_cast<int>(joints_.size()); }
  const std::string& name() const noexcept { return name_; }
  const std::string& base_link() const noexcept { return base_link_; }
  const std::string& tool_link() const noexcept { return tool_link_; }
  /// Kinematics of movable joint i (origin in the previous movable joint's child frame, folded).
  const ChainJoint<Scalar>& joint(int i) const noexcept { return joints_[static_cast<std::size_t>(i)]; }
  const ChainJointInfo& info(int i) const noexcept { return info_[static_cast<std::size_t>(i)]; }
  const RobotJointDescription<Scalar>& description(int i) const noexcept {
    return descriptions_[static_cast<std::size_t>(i)];
  }
  /// Tool frame in the last movable joint's child frame.
  const Iso3<Scalar>& tip() const noexcept { return tip_; }
  /// The robot's links with their carrying frames (empty for a chain built without them).
  const std::vector<ChainLink<Scalar>>& links() const noexcept { return links_; }
  /// Index into links() of the link named `link`, or −1.
  int find_link(const std::string& link) const noexcept {
    for (std::size_t k = 0; k < links_.size(); ++k)
      if (links_[k].name == link) return static_cast<int>(k);
    return -1;
  }

  /// The limits of one set, one entry per joint.
  /// Allocation: none (inline storage). Complexity: O(n).
  ChainLimits<Scalar> limits(JointLimitSet set) const noexcept {
    ChainLimits<Scalar> out;
    out.lower.resize(size());
    out.upper.resize(size());
    for (int i = 0; i < size(); ++i) {
      const RobotJointDescription<Scalar>& d = description(i);
      out.lower[i] = set == JointLimitSet::Soft ? d.soft_lower : d.lower;
      out.upper[i] = set == JointLimitSet::Soft ? d.soft_upper : d.upper;
    }
    return out;
  }

  /// Index of the joint named `joint`, or −1.
  int find_joint(const std::string& joint) const noexcept {
    for (int i = 0; i < size(); ++i)
      if (description(i).name == joint) return i;
    return -1;
  }

 private:
  static constexpr Scalar kInf = std::numeric_limits<Scalar>::infinity();

  std::string name_, base_link_, tool_link_;
  std::vector<ChainJoint<Scalar>> joints_;
  std::vector<RobotJointDescription<Scalar>> descriptions_;
  std::vector<ChainJointInfo> info_;
  Iso3<Scalar> tip_;
  std::vector<ChainLink<Scalar>> links_;
};

/// Workspace of a RobotChain's kinematics: every link frame and the tip, in the base frame B.
/// Sized once for a chain; then forward kinematics allocates nothing.
template <class Scalar>
struct RobotChainData {
  explicit RobotChainData(const RobotChain<Scalar>& chain)
      : R_BL(static_cast<std::size_t>(chain.size()), Mat<Scalar, 3, 3>::Identity()),
        p_BL(static_cast<std::size_t>(chain.size()), Vec<Scalar, 3>::Zero()) {}

  std::vector<Mat<Scalar, 3, 3>> R_BL;                     ///< link i orientation
  std::vector<Vec<Scalar, 3>> p_BL;                        ///< link i origin [m]
  Mat<Scalar, 3, 3> R_BT = Mat<Scalar, 3, 3>::Identity();  ///< tip orientation
  Vec<Scalar, 3> p_BT = Vec<Scalar, 3>::Zero();            ///< tip origin [m]

  /// Pose of link i's frame in B.
  Iso3<Scalar> X_BL(int i) const noexcept {
    return detail::rigid_pose(R_BL[static_cast<std::size_t>(i)], p_BL[static_cast<std::size_t>(i)]);
  }
  /// Pose of carrying frame f in B: the base's (identity) for f = −1, else link f's (ChainLink::frame).
  Iso3<Scalar> X_BF(int f) const noexcept { return f < 0 ? Iso3<Scalar>::Identity() : X_BL(f); }
  /// Pose of the tip in B.
  Iso3<Scalar> X_BT() const noexcept { return detail::rigid_pose(R_BT, p_BT); }
};

namespace detail {
template <class Scalar, class Derived>
void chain_sincos(const RobotChain<Scalar>& chain, const Eigen::MatrixBase<Derived>& q, ChainConfig<Scalar>& c,
                  ChainConfig<Scalar>& s) noexcept {
  const int n = chain.size();
  c.resize(n);
  s.resize(n);
  for (int i = 0; i < n; ++i) {
    if (chain.joint(i).type == JointType::Revolute) {
      sincos(static_cast<Scalar>(q[i]), s[i], c[i]);
    } else {
      c[i] = 1;
      s[i] = 0;
    }
  }
}
}  // namespace detail

/// Forward kinematics: every link frame and the tip for q (n entries; radians or metres). A data
/// made for another chain size is a precondition violation (asserted).
/// Allocation: none. Complexity: O(n), one sincos per revolute joint.
template <class Scalar, class Derived>
void forward_kinematics(const RobotChain<Scalar>& chain, RobotChainData<Scalar>& data,
                        const Eigen::MatrixBase<Derived>& q) noexcept {
  TOORAD_ASSERT(q.size() == chain.size() && data.R_BL.size() == static_cast<std::size_t>(chain.size()));
  ChainConfig<Scalar> c, s;
  detail::chain_sincos(chain, q, c, s);
  const ChainConfig<Scalar> qc = q;
  detail::chain_product<Scalar>(chain, qc, c, s, &data, data.R_BT, data.p_BT);
}

/// The tip pose X_BT only.
/// Allocation: none. Complexity: O(n), one sincos per revolute joint.
template <class Scalar, class Derived>
Iso3<Scalar> tip_pose(const RobotChain<Scalar>& chain, const Eigen::MatrixBase<Derived>& q) noexcept {
  TOORAD_ASSERT(q.size() == chain.size());
  ChainConfig<Scalar> c, s;
  detail::chain_sincos(chain, q, c, s);
  const ChainConfig<Scalar> qc = q;
  Mat<Scalar, 3, 3> R;
  Vec<Scalar, 3> p;
  detail::chain_product<Scalar>(chain, qc, c, s, static_cast<RobotChainData<Scalar>*>(nullptr), R, p);
  return detail::rigid_pose(R, p);
}

/// Geometric Jacobian of the tip after forward_kinematics(chain, data, q): rows 0–2 the linear
/// velocity of the tip origin, rows 3–5 the angular velocity, both in B (KDL's convention); J is
/// resized to 6 × n (inline storage).
/// Allocation: none. Complexity: O(n).
template <class Scalar>
void geometric_jacobian(const RobotChain<Scalar>& chain, const RobotChainData<Scalar>& data,
                        ChainJacobian<Scalar>& J) noexcept {
  J.resize(6, chain.size());
  for (int i = 0; i < chain.size(); ++i) detail::jacobian_column(chain.joint(i), data, i, J.col(i));
}

}  // namespace toorad

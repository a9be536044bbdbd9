#pragma once
// Shared helpers of the robot tests: random configurations, an independent reference FK, and the
// PR2 as a generic robot.
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/robot/chain_robot.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/robot_chain.hpp>
#include <toorad/robot/robot_collision.hpp>

namespace toorad::test {

/// A configuration uniform within the model's limits (continuous joints in [−π, π]).
inline Vec<double, 8> random_pr2_config(const Pr2Model<double>& model, Rng& rng) {
  Vec<double, 8> q;
  for (int i = 0; i < 8; ++i) q[i] = rng.uniform(model.lower()[i], model.upper()[i]);
  return q;
}

/// Tool pose by a naive product of 4×4 homogeneous matrices, one per URDF joint on the chain
/// (fixed ones included), typed in from the URDF's joint table: independent of SerialChain.
inline Eigen::Matrix4d naive_pr2_tool_pose(const Vec<double, 8>& q) {
  struct Row {
    double x, y, z;
    char type;
    int axis;
    int index;
  };  // type: f fixed, p prismatic, r revolute
  const std::array<Row, 13> urdf = {{{0, 0, 0.051, 'f', 0, -1},
                                     {-0.05, 0, 0.739675, 'p', 2, 0},
                                     {0, -0.188, 0, 'r', 2, 1},
                                     {0.1, 0, 0, 'r', 1, 2},
                                     {0, 0, 0, 'r', 0, 3},
                                     {0, 0, 0, 'f', 0, -1},
                                     {0.4, 0, 0, 'r', 1, 4},
                                     {0, 0, 0, 'r', 0, 5},
                                     {0, 0, 0, 'f', 0, -1},
                                     {0.321, 0, 0, 'r', 1, 6},
                                     {0, 0, 0, 'r', 0, 7},
                                     {0, 0, 0, 'f', 0, -1},
                                     {0.18, 0, 0, 'f', 0, -1}}};
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (const Row& r : urdf) {
    Eigen::Matrix4d origin = Eigen::Matrix4d::Identity();
    origin(0, 3) = r.x;
    origin(1, 3) = r.y;
    origin(2, 3) = r.z;
    Eigen::Matrix4d motion = Eigen::Matrix4d::Identity();
    if (r.type == 'r') {
      motion.block<3, 3>(0, 0) = Eigen::AngleAxisd(q[r.index], Eigen::Vector3d::Unit(r.axis)).toRotationMatrix();
    } else if (r.type == 'p') {
      motion(r.axis, 3) = q[r.index];
    }
    T = T * origin * motion;
  }
  return T;
}

/// Rotation angle of Ra·Rbᵀ [rad].
inline double rotation_distance(const Mat<double, 3, 3>& Ra, const Mat<double, 3, 3>& Rb) {
  return Eigen::AngleAxisd(Ra * Rb.transpose()).angle();
}

/// The PR2's SerialChain as a RobotChain (names and limits from the model; the forearm and wrist
/// rolls continuous, as in the URDF).
inline RobotChain<double> pr2_robot_chain(const Pr2Model<double>& model) {
  static const char* const names[8] = {"torso_lift_joint",       "r_shoulder_pan_joint", "r_shoulder_lift_joint",
                                       "r_upper_arm_roll_joint", "r_elbow_flex_joint",   "r_forearm_roll_joint",
                                       "r_wrist_flex_joint",     "r_wrist_roll_joint"};
  std::vector<ChainJoint<double>> joints(model.chain().joints().begin(), model.chain().joints().end());
  std::vector<RobotJointDescription<double>> descriptions(8);
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 8; ++i) {
    RobotJointDescription<double>& d = descriptions[static_cast<std::size_t>(i)];
    d.name = names[i];
    d.continuous = i == 5 || i == 7;
    d.lower = d.soft_lower = d.continuous ? -inf : model.lower()[i];
    d.upper = d.soft_upper = d.continuous ? inf : model.upper()[i];
  }
  return RobotChain<double>("pr2", "base_footprint", "r_gripper_tool_frame", joints, descriptions, model.chain().tip());
}

/// The link pairs of the PR2 (pr2_as_chain_robot) its self-collision test leaves out.
inline std::vector<std::pair<std::string, std::string>> pr2_excluded_pairs() {
  return {{"base_footprint", "r_shoulder_pan_link"},        {"base_footprint", "r_shoulder_lift_link"},
          {"base_footprint", "r_upper_arm_roll_link"},      {"torso_lift_link", "r_shoulder_lift_link"},
          {"torso_lift_link", "r_upper_arm_roll_link"},     {"r_shoulder_pan_link", "r_upper_arm_roll_link"},
          {"r_upper_arm_roll_link", "r_forearm_roll_link"}, {"r_forearm_roll_link", "r_wrist_roll_link"}};
}

/// The PR2 as a generic robot: its chain with one link per frame (the URDF's names), the
/// built-in model's primitives as shapes, the torso as lift, and the link pairs the built-in
/// self-collision test does not look at (neighbours' conservative primitives overlap by design).
/// On a stand or a fixed mount the torso is not a lift: the IK holds it at its middle.
inline ChainRobot pr2_as_chain_robot(const Pr2Model<double>& model, const RobotMounting& mount = {}) {
  const RobotChain<double> bare = pr2_robot_chain(model);
  const char* const names[9] = {"base_footprint",       "torso_lift_link",       "r_shoulder_pan_link",
                                "r_shoulder_lift_link", "r_upper_arm_roll_link", "r_elbow_flex_link",
                                "r_forearm_roll_link",  "r_wrist_flex_link",     "r_wrist_roll_link"};
  std::vector<ChainLink<double>> links;
  for (int f = -1; f < 8; ++f) links.push_back({names[f + 1], f < 0 ? "" : names[f], f, Iso3<double>::Identity()});
  std::vector<ChainJoint<double>> joints;
  std::vector<RobotJointDescription<double>> descriptions;
  for (int i = 0; i < 8; ++i) {
    joints.push_back(bare.joint(i));
    descriptions.push_back(bare.description(i));
  }
  const RobotChain<double> chain("pr2", "base_footprint", "r_gripper_tool_frame", joints, descriptions, bare.tip(),
                                 links);
  std::vector<RobotShape> shapes;
  for (const auto& p : model.primitives()) {
    const std::string link = names[p.link + 1];
    shapes.push_back(p.kind == Pr2CollisionPrimitive<double>::Kind::Box ? box_shape(link, p.p0, p.p1)
                                                                        : capsule_shape(link, p.p0, p.p1, p.radius));
  }
  Iso3<double> grasp = Iso3<double>::Identity();
  grasp.linear() = Eigen::AngleAxisd(0.5 * kPi, Vec<double, 3>::UnitZ()).toRotationMatrix();
  return ChainRobot(chain, chain.limits(JointLimitSet::Hard), RobotCollisionModel(chain, shapes, pr2_excluded_pairs()),
                    grasp, mount.type == RobotMount::Mobile ? 0 : -1, mount);
}

/// `robot` with movable joint `locked` held at `value` [rad or m]: the joint folded into the next
/// joint's origin (or the tip), the links it carried carried by the joint before it. A 7-joint
/// arm becomes a 6-joint one (the PR2 with its upper-arm roll locked).
inline ChainRobot robot_with_joint_locked(const ChainRobot& robot, int locked, double value,
                                          const std::vector<std::pair<std::string, std::string>>& excluded) {
  const RobotChain<double>& c = robot.chain();
  const ChainJoint<double>& j = c.joint(locked);
  Iso3<double> X_PC = j.origin;  // the locked joint's child frame in its parent's
  if (j.type == JointType::Prismatic) X_PC.translate(value * j.axis.normalized());
  else X_PC.rotate(Eigen::AngleAxisd(value, j.axis.normalized()));
  std::vector<ChainJoint<double>> joints;
  std::vector<RobotJointDescription<double>> descriptions;
  for (int i = 0; i < c.size(); ++i) {
    if (i == locked) continue;
    joints.push_back(c.joint(i));
    if (i == locked + 1) joints.back().origin = X_PC * c.joint(i).origin;
    descriptions.push_back(c.description(i));
  }
  const Iso3<double> tip = locked == c.size() - 1 ? X_PC * c.tip() : c.tip();
  std::vector<ChainLink<double>> links = c.links();
  for (ChainLink<double>& link : links) {
    if (link.frame == locked) link.X_FL = X_PC * link.X_FL;
    if (link.frame >= locked) --link.frame;
  }
  const RobotChain<double> chain(c.name(), c.base_link(), c.tool_link(), joints, descriptions, tip, links);
  std::vector<RobotShape> shapes;
  for (int k = 0; k < robot.collision().size(); ++k) shapes.push_back(robot.collision().shape(k));
  ChainLimits<double> limits;
  limits.lower.resize(chain.size());
  limits.upper.resize(chain.size());
  for (int i = 0, n = 0; i < c.size(); ++i) {
    if (i == locked) continue;
    limits.lower[n] = robot.limits().lower[i];
    limits.upper[n++] = robot.limits().upper[i];
  }
  return ChainRobot(chain, limits, RobotCollisionModel(chain, shapes, excluded), robot.X_GT_right(), robot.lift_joint(),
                    robot.mount());
}

}  // namespace toorad::test

#pragma once
/// @file
/// A robot file: which URDF, which chain, which limits, how the robot stands, how it holds the
/// sleeve, and which collision geometry to use. JSON, read with the project's one JSON reader;
/// every error names the file and the field. docs/robots.md#robot-files has the format:
///
///   { "toorad_robot": 1, "name": "panda-mobile", "urdf": "panda/panda.urdf",
///     "base_link": "panda_link0", "tool_link": "panda_grasptarget", "limits": "soft",
///     "grasp": { "p_m": [0, 0, 0], "q_wxyz": [1, 0, 0, 0] },
///     "mount": { "type": "mobile", "height_m": 0.45 },
///     "collision": "urdf" }
///
/// `urdf` is relative to the robot file's folder. `mount.type` is `mobile` (the planner chooses the
/// base's x, y and heading for each subtask, and the lift joint's height if `lift_joint` names the
/// chain's first joint), `stand` (x, y and heading chosen for each subtask as for a mobile base —
/// the stand is moved between subtasks — at a fixed height, no lift) or `fixed` (`pose`: the base
/// link's pose in the world frame W, e.g. on the wheelchair's side; only the arm moves). `height_m`
/// is the base link's height above the floor for `mobile` and `stand`. `collision` is `"urdf"` (the
/// URDF's own collision elements) or a list of primitives in the named links' frames: capsules
/// `{ "link", "p0_m", "p1_m", "radius_m" }` and axis-aligned boxes `{ "link", "min_m", "max_m" }`.
/// `allowed_collisions` (optional) lists link pairs the self-collision test skips, as a MoveIt
/// SRDF's disable_collisions does.

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/types.hpp"
#include "toorad/io/json_reader.hpp"
#include "toorad/robot/chain_robot.hpp"
#include "toorad/robot/robot_chain.hpp"
#include "toorad/robot/robot_collision.hpp"
#include "toorad/urdf/urdf_chain.hpp"
#include "toorad/urdf/urdf_collision.hpp"

namespace toorad {

/// A primitive of a robot's collision geometry in a link's frame [m]: a capsule (segment p0–p1,
/// radius; a sphere when p0 = p1) or an axis-aligned box (corners p0 ≤ p1).
struct RobotPrimitive {
  enum class Kind { Capsule, Box };
  std::string link;
  Kind kind = Kind::Capsule;
  Vec<double, 3> p0 = Vec<double, 3>::Zero();
  Vec<double, 3> p1 = Vec<double, 3>::Zero();
  double radius = 0;
};

/// A robot file, read and checked, with its chain loaded.
struct RobotDescription {
  std::string name;
  std::string file;       ///< the robot file's path as given
  std::string urdf_path;  ///< the URDF's path (relative to the robot file's folder, resolved)
  std::string file_hash;  ///< 16 hex digits over the robot file's and the URDF's bytes
  RobotChain<double> chain;
  JointLimitSet limit_set = JointLimitSet::Soft;
  /// The sleeve-holding tool frame T in the tool link's frame G for the person's right arm; the
  /// left arm's is this turned half a turn about T's z (the PR2's: +90° and −90° about G's z).
  Iso3<double> X_GT_right = Iso3<double>::Identity();
  RobotMounting mount;         ///< how it stands: type, height (mobile, stand) or pose (fixed)
  int lift_joint = -1;         ///< mobile: the chain's prismatic lift joint (0), or −1
  bool urdf_collision = true;  ///< the URDF's collision elements, else `primitives`
  std::vector<RobotPrimitive> primitives;
  /// Link pairs never tested against each other (conservative shapes that overlap by design), on
  /// top of the links a joint joins (RobotCollisionModel).
  std::vector<std::pair<std::string, std::string>> allowed_collisions;
  /// The URDF's text as read (and hashed): its collision elements are read from it, not from the
  /// file again.
  std::string urdf_text;
};

/// The PR2's grasp: TOORAD's tool frame in r_gripper_tool_frame for the right arm (the authors'
/// gripper_B_tool: 3.03 cm along x, −3.875 cm along z, turned +90° about z).
inline Iso3<double> pr2_grasp_right() {
  Iso3<double> X = Iso3<double>::Identity();
  X.translation() = Vec<double, 3>(0.0303, 0, -0.03875);
  X.linear() = Eigen::AngleAxisd(0.5 * kPi, Vec<double, 3>::UnitZ()).toRotationMatrix();
  return X;
}

/// Robot files larger than this are refused [bytes].
inline constexpr std::size_t kMaxRobotFileBytes = std::size_t(1) << 20;

/// Reads and checks the robot file at `path`, and loads its URDF chain.
/// @throws InvalidArgument "<path>: <field>: <what is wrong>" (unknown or missing keys, a wrong
///         version, a mount or limit set that is not one of the choices, a lift joint that is not
///         the chain's first prismatic joint, a chain without 6 or 7 arm joints, a primitive on a link
///         the robot does not have, a non-unit quaternion, …), or the URDF loader's errors.
/// Allocation: the description. Complexity: O(file sizes).
inline RobotDescription load_robot_file(const std::string& path) {
  const std::string text = detail::read_text_file(path, "robot file", kMaxRobotFileBytes);
  const nlohmann::json document = detail::parse_json_text(text, path, kMaxRobotFileBytes);
  const detail::JsonReader root(document, path);
  root.expect_object({"toorad_robot", "name", "urdf", "base_link", "tool_link", "limits", "grasp", "mount", "collision",
                      "allowed_collisions"});
  if (root.at("toorad_robot").unsigned_integer() != 1)
    root.at("toorad_robot").fail("this reader knows version 1 of the robot file");
  const std::string name = root.at("name").string(256);
  const std::string urdf = root.at("urdf").string();
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  const std::string urdf_path = (folder / urdf).lexically_normal().string();
  const std::string base_link = root.at("base_link").string(256);
  const std::string tool_link = root.at("tool_link").string(256);
  const std::string urdf_text = detail::read_text_file(urdf_path, path + ": urdf", UrdfChainOptions{}.max_bytes);
  RobotDescription d{name,
                     path,
                     urdf_path,
                     detail::hex64(detail::fnv1a(text + '\0' + urdf_text)),
                     parse_urdf_chain(urdf_text, urdf_path, base_link, tool_link),
                     JointLimitSet::Soft,
                     pr2_grasp_right(),
                     RobotMounting{},
                     -1,
                     true,
                     {},
                     {},
                     urdf_text};
  const std::string limits = root.at("limits").string();
  if (limits != "hard" && limits != "soft") root.at("limits").fail("'" + limits + "': must be hard or soft");
  d.limit_set = limits == "hard" ? JointLimitSet::Hard : JointLimitSet::Soft;
  if (root.has("grasp")) d.X_GT_right = root.at("grasp").pose();

  const detail::JsonReader mount = root.at("mount");
  mount.expect_object({"type", "lift_joint", "height_m", "pose"});
  const std::string type = mount.at("type").string();
  const int n = d.chain.size();
  if (type == "mobile" || type == "stand") {
    d.mount.type = type == "mobile" ? RobotMount::Mobile : RobotMount::Stand;
    d.mount.height_m = mount.at("height_m").number({0, 3});
    if (mount.has("pose")) mount.at("pose").fail("only a fixed mount has a pose");
    if (mount.has("lift_joint")) {
      if (d.mount.type != RobotMount::Mobile) mount.at("lift_joint").fail("only a mobile mount has a lift joint");
      const std::string lift = mount.at("lift_joint").string(256);
      d.lift_joint = d.chain.find_joint(lift);
      if (d.lift_joint != 0 || d.chain.joint(0).type != JointType::Prismatic)
        mount.at("lift_joint").fail("'" + lift + "' must be the chain's first joint, and prismatic");
    }
  } else if (type == "fixed") {
    d.mount.type = RobotMount::Fixed;
    d.mount.X_WB = mount.at("pose").pose();
    if (mount.has("height_m")) mount.at("height_m").fail("a fixed mount's height is in its pose");
    if (mount.has("lift_joint")) mount.at("lift_joint").fail("only a mobile mount has a lift joint");
  } else {
    mount.at("type").fail("'" + type + "': must be mobile, stand or fixed");
  }
  const int arm = n - (d.lift_joint >= 0 ? 1 : 0);
  if (arm != 6 && arm != 7)
    root.at("tool_link")
        .fail("the chain " + base_link + " -> " + tool_link + " has " + std::to_string(arm) + " arm joints" +
              (d.lift_joint >= 0 ? " after the lift" : "") +
              "; toorad plans for arms of 6 or 7 (name a lift joint for a joint before them)");

  const detail::JsonReader collision = root.at("collision");
  if (collision.node().is_string()) {
    const std::string what = collision.string();
    if (what != "urdf") collision.fail("'" + what + "': must be \"urdf\" or a list of primitives");
  } else {
    d.urdf_collision = false;
    const std::size_t count = collision.array(1, 256);
    for (std::size_t k = 0; k < count; ++k) {
      const detail::JsonReader c = collision.element(k);
      c.expect_object({"link", "p0_m", "p1_m", "radius_m", "min_m", "max_m"});
      RobotPrimitive primitive;
      primitive.link = c.at("link").string(256);
      if (d.chain.find_link(primitive.link) < 0)
        c.at("link").fail("'" + primitive.link + "' is not a link of robot '" + d.chain.name() + "'");
      if (c.has("min_m") || c.has("max_m")) {
        if (c.has("p0_m") || c.has("p1_m") || c.has("radius_m"))
          c.fail("a box (min_m, max_m) or a capsule (p0_m, p1_m, radius_m), not both");
        primitive.kind = RobotPrimitive::Kind::Box;
        primitive.p0 = c.at("min_m").vec<3>({-5, 5});
        primitive.p1 = c.at("max_m").vec<3>({-5, 5});
        if (!(primitive.p0.array() < primitive.p1.array()).all()) c.at("max_m").fail("must exceed min_m in x, y and z");
      } else {
        primitive.p0 = c.at("p0_m").vec<3>({-5, 5});
        primitive.p1 = c.at("p1_m").vec<3>({-5, 5});
        primitive.radius = c.at("radius_m").number({0, 2, true});
      }
      d.primitives.push_back(primitive);
    }
  }
  if (root.has("allowed_collisions")) {
    const detail::JsonReader allowed = root.at("allowed_collisions");
    const std::size_t count = allowed.array(1, 4096);
    for (std::size_t k = 0; k < count; ++k) {
      const detail::JsonReader pair = allowed.element(k);
      pair.array(2, 2);
      std::string links[2];
      for (std::size_t e = 0; e < 2; ++e) {
        links[e] = pair.element(e).string(256);
        if (d.chain.find_link(links[e]) < 0)
          pair.element(e).fail("'" + links[e] + "' is not a link of robot '" + d.chain.name() + "'");
      }
      d.allowed_collisions.emplace_back(links[0], links[1]);
    }
  }
  return d;
}

/// The robot's collision shapes: the file's primitives, or the URDF's own collision elements.
/// @throws InvalidArgument as parse_urdf_collision (a mesh that is missing or unreadable, …).
/// Allocation: the shapes. Complexity: O(URDF + meshes).
inline std::vector<RobotShape> robot_collision_shapes(const RobotDescription& d, const UrdfMeshOptions& options = {}) {
  if (d.urdf_collision) return parse_urdf_collision(d.urdf_text, d.urdf_path, d.chain, options);
  std::vector<RobotShape> shapes;
  for (const RobotPrimitive& p : d.primitives)
    shapes.push_back(p.kind == RobotPrimitive::Kind::Box ? box_shape(p.link, p.p0, p.p1)
                                                         : capsule_shape(p.link, p.p0, p.p1, p.radius));
  return shapes;
}

/// The robot's collision model: robot_collision_shapes with the file's allowed collisions.
/// @throws InvalidArgument as robot_collision_shapes and RobotCollisionModel.
inline RobotCollisionModel robot_collision_model(const RobotDescription& d, const UrdfMeshOptions& options = {}) {
  return RobotCollisionModel(d.chain, robot_collision_shapes(d, options), d.allowed_collisions);
}

/// The robot of a robot file for the planner: its chain (named as the file names the robot) with
/// the file's limit set, its collision model, grasp, lift and mount.
/// @throws InvalidArgument as robot_collision_model and ChainRobot.
/// Allocation: the model. Complexity: O(URDF + meshes).
inline ChainRobot chain_robot(const RobotDescription& d, const UrdfMeshOptions& options = {}) {
  std::vector<ChainJoint<double>> joints;
  std::vector<RobotJointDescription<double>> descriptions;
  for (int i = 0; i < d.chain.size(); ++i) {
    joints.push_back(d.chain.joint(i));
    descriptions.push_back(d.chain.description(i));
  }
  const RobotChain<double> chain(d.name, d.chain.base_link(), d.chain.tool_link(), std::move(joints),
                                 std::move(descriptions), d.chain.tip(), d.chain.links());
  return ChainRobot(chain, chain.limits(d.limit_set), robot_collision_model(d, options), d.X_GT_right, d.lift_joint,
                    d.mount);
}

}  // namespace toorad

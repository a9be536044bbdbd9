#pragma once
/// @file
/// A RobotChain from a URDF file, read with liburdfdom: the serial chain from a base link to a tool
/// link, fixed joints folded into the next movable joint's origin (or into the tip).
///
/// Needs the optional CMake target toorad::urdf (liburdfdom; Debian `liburdfdom-dev`); the rest of
/// toorad does not. Joint types: revolute, continuous and prismatic; a floating or planar joint, a
/// mimic joint or an unknown type on the chain is refused. A revolute joint whose limits are both at
/// least `continuous_limit_rad` in magnitude is read as continuous (Kinova writes its unlimited
/// actuators as ±100 rad). Soft limits come from `<safety_controller>`; where a file gives none (or
/// both as 0, which is how urdfdom reports them absent) they equal the hard limits, and soft limits
/// beyond the hard ones are clipped to them (the hard stop binds first). docs/robots.md has the
/// rules with examples.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/io/json_reader.hpp"
#include "toorad/robot/robot_chain.hpp"

namespace toorad {

/// How a URDF chain is read.
struct UrdfChainOptions {
  /// A revolute joint with |lower| and |upper| both ≥ this is continuous [rad] (20π: Kinova's ±100 rad).
  double continuous_limit_rad = 20 * kPi;
  /// Files larger than this are refused before parsing [bytes].
  std::size_t max_bytes = std::size_t(32) << 20;
};

namespace detail {

/// Collects urdfdom's error and warning messages (console_bridge) while it parses one document,
/// so that they go into the exception instead of onto stderr. Restores the previous handler.
class UrdfMessageCapture : public console_bridge::OutputHandler {
 public:
  UrdfMessageCapture() { console_bridge::useOutputHandler(this); }
  ~UrdfMessageCapture() override { console_bridge::restorePreviousOutputHandler(); }
  UrdfMessageCapture(const UrdfMessageCapture&) = delete;
  UrdfMessageCapture& operator=(const UrdfMessageCapture&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR || !messages_.empty()) return;
    messages_ = text;  // the first error is the cause; later ones repeat it
    while (!messages_.empty() && (messages_.back() == '\n' || messages_.back() == ' ')) messages_.pop_back();
  }
  const std::string& first_error() const noexcept { return messages_; }

 private:
  std::string messages_;
};

/// Clears every link's child lists when it goes out of scope: in a file where a link is the child
/// of two joints, urdfdom's links own each other in a cycle of shared pointers, which would leak.
class UrdfModelCycleBreaker {
 public:
  explicit UrdfModelCycleBreaker(const urdf::ModelInterfaceSharedPtr& model) : model_(model) {}
  ~UrdfModelCycleBreaker() {
    if (!model_) return;
    std::vector<urdf::LinkSharedPtr> links;
    model_->getLinks(links);
    for (const urdf::LinkSharedPtr& link : links) {
      link->child_links.clear();
      link->child_joints.clear();
    }
  }
  UrdfModelCycleBreaker(const UrdfModelCycleBreaker&) = delete;
  UrdfModelCycleBreaker& operator=(const UrdfModelCycleBreaker&) = delete;

 private:
  const urdf::ModelInterfaceSharedPtr& model_;
};

inline Iso3<double> urdf_pose(const urdf::Pose& pose) {
  Iso3<double> X = Iso3<double>::Identity();
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  X.translation() = Vec<double, 3>(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

inline const char* urdf_joint_type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

/// The motion of an off-chain joint at 0 (clamped into its limits): identity for fixed ones.
inline Iso3<double> urdf_joint_at_rest(const urdf::Joint& joint) {
  Iso3<double> X = urdf_pose(joint.parent_to_joint_origin_transform);
  double q = 0;
  if (joint.limits && joint.type != urdf::Joint::CONTINUOUS)
    q = std::clamp(0.0, std::min(joint.limits->lower, joint.limits->upper), joint.limits->upper);
  const Vec<double, 3> axis(joint.axis.x, joint.axis.y, joint.axis.z);
  if (q != 0 && axis.allFinite() && axis.norm() > 1e-9) {
    if (joint.type == urdf::Joint::PRISMATIC) X.translate(q * axis.normalized());
    if (joint.type == urdf::Joint::REVOLUTE) X.rotate(Eigen::AngleAxisd(q, axis.normalized()));
  }
  return X;
}

/// Every link of the model with its carrying chain frame: a walk over the tree from the base link
/// (down through child joints, up through parent joints), where a movable joint of the chain
/// (`path`) starts its child's frame and every other joint is held at rest.
inline std::vector<ChainLink<double>> urdf_chain_links(const urdf::ModelInterface& model, const std::string& base,
                                                       const std::vector<urdf::JointConstSharedPtr>& path) {
  auto chain_index = [&](const std::string& joint) {
    int movable = static_cast<int>(std::count_if(
        path.begin(), path.end(), [](const urdf::JointConstSharedPtr& j) { return j->type != urdf::Joint::FIXED; }));
    for (const urdf::JointConstSharedPtr& j : path) {  // path runs tool → base
      if (j->type != urdf::Joint::FIXED) --movable;
      if (j->name == joint) return j->type == urdf::Joint::FIXED ? -2 : movable;
    }
    return -2;
  };
  std::vector<ChainLink<double>> links;
  std::vector<std::string> seen{base};
  auto visited = [&](const std::string& name) { return std::find(seen.begin(), seen.end(), name) != seen.end(); };
  const urdf::LinkConstSharedPtr root_link = model.getLink(base);
  links.push_back({base, root_link->parent_joint ? root_link->parent_joint->parent_link_name : std::string(), -1,
                   Iso3<double>::Identity()});
  for (std::size_t k = 0; k < links.size(); ++k) {
    const ChainLink<double> here = links[k];
    const urdf::LinkConstSharedPtr link = model.getLink(here.name);
    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      if (visited(joint->child_link_name) || !model.getLink(joint->child_link_name)) continue;
      seen.push_back(joint->child_link_name);
      const int i = chain_index(joint->name);
      if (i >= 0) {
        links.push_back({joint->child_link_name, here.name, i, Iso3<double>::Identity()});
      } else {
        links.push_back({joint->child_link_name, here.name, here.frame, here.X_FL * urdf_joint_at_rest(*joint)});
      }
    }
    const urdf::JointConstSharedPtr up = link->parent_joint;
    if (up && !visited(up->parent_link_name) && model.getLink(up->parent_link_name)) {
      seen.push_back(up->parent_link_name);
      const urdf::LinkConstSharedPtr parent = model.getLink(up->parent_link_name);
      links.push_back({up->parent_link_name, parent->parent_joint ? parent->parent_joint->parent_link_name : "",
                       here.frame, here.X_FL * urdf_joint_at_rest(*up).inverse()});
    }
  }
  return links;
}

}  // namespace detail

/// The chain from `base_link` to `tool_link` of the URDF document `xml`; `source` names it in
/// messages (the file's path).
/// @throws InvalidArgument "<source>: …" naming the link or joint and the field: a document urdfdom
///         cannot parse (with its message), a base or tool link that is not in the file, a tool
///         that is not below the base, a joint type, axis, origin or limit that is not usable.
/// Allocation: the chain. Complexity: O(size of the document).
inline RobotChain<double> parse_urdf_chain(const std::string& xml, const std::string& source,
                                           const std::string& base_link, const std::string& tool_link,
                                           const UrdfChainOptions& options = {}) {
  TOORAD_CHECK(xml.size() <= options.max_bytes, source, ": ", xml.size(), " bytes, more than the ", options.max_bytes,
               " allowed");
  TOORAD_CHECK(xml.find('\0') == std::string::npos, source, ": contains a NUL byte; not a URDF document");
  urdf::ModelInterfaceSharedPtr model;
  {
    detail::UrdfMessageCapture capture;
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      TOORAD_CHECK(false, source, ": not a valid URDF document: ", e.what());
    }
    TOORAD_CHECK(model != nullptr, source, ": not a valid URDF document",
                 capture.first_error().empty() ? std::string() : ": " + capture.first_error());
  }
  const detail::UrdfModelCycleBreaker cycle_breaker(model);
  const std::string robot = model->getName();
  TOORAD_CHECK(model->getLink(base_link) != nullptr, source, ": base link '", base_link, "' is not in robot '", robot,
               "'");
  urdf::LinkConstSharedPtr link = model->getLink(tool_link);
  TOORAD_CHECK(link != nullptr, source, ": tool link '", tool_link, "' is not in robot '", robot, "'");

  // The joints from the tool up to the base, then in chain order.
  std::vector<urdf::JointConstSharedPtr> path;
  while (link->name != base_link) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    TOORAD_CHECK(joint != nullptr, source, ": tool link '", tool_link, "' is not below base link '", base_link,
                 "' (the path from the tool ends at the root link '", link->name, "')");
    // A link claimed as child by two joints can make urdfdom's tree a cycle that never reaches
    // the base: a path longer than the file's joint count has gone round one.
    TOORAD_CHECK(path.size() < model->joints_.size(), source, ": joint '", joint->name,
                 "' is on a loop of joints (a link is the child of more than one joint)");
    path.push_back(joint);
    link = model->getLink(joint->parent_link_name);
    TOORAD_CHECK(link != nullptr, source, ": joint '", joint->name, "'.parent: link '", joint->parent_link_name,
                 "' is not in the file");
  }

  std::vector<ChainJoint<double>> joints;
  std::vector<RobotJointDescription<double>> descriptions;
  Iso3<double> X_folded = Iso3<double>::Identity();
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const urdf::Joint& joint = **it;
    const std::string what = source + ": joint '" + joint.name + "'";
    const Iso3<double> origin = detail::urdf_pose(joint.parent_to_joint_origin_transform);
    TOORAD_CHECK(origin.matrix().allFinite(), what, ".origin: must be finite (xyz and rpy)");
    X_folded = X_folded * origin;
    if (joint.type == urdf::Joint::FIXED) continue;
    const bool revolute = joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS;
    TOORAD_CHECK(revolute || joint.type == urdf::Joint::PRISMATIC, what,
                 ".type: ", detail::urdf_joint_type_name(joint.type),
                 " is not a joint of a serial arm (revolute, continuous, prismatic or fixed)");
    TOORAD_CHECK(joint.mimic == nullptr, what, ".mimic: a mimic joint on the chain is not supported");
    ChainJoint<double> kinematics;
    kinematics.type = revolute ? JointType::Revolute : JointType::Prismatic;
    kinematics.origin = X_folded;
    kinematics.axis = Vec<double, 3>(joint.axis.x, joint.axis.y, joint.axis.z);
    TOORAD_CHECK(kinematics.axis.allFinite() && kinematics.axis.norm() > 1e-9, what, ".axis = (", joint.axis.x, " ",
                 joint.axis.y, " ", joint.axis.z, "): must be finite and non-zero");
    X_folded.setIdentity();

    RobotJointDescription<double> d;
    d.name = joint.name;
    d.child_link = joint.child_link_name;
    const double inf = std::numeric_limits<double>::infinity();
    if (joint.limits) {
      const urdf::JointLimits& l = *joint.limits;
      TOORAD_CHECK(std::isfinite(l.velocity) && l.velocity >= 0, what, ".limit.velocity = ", l.velocity,
                   ": must be finite and >= 0");
      TOORAD_CHECK(std::isfinite(l.effort) && l.effort >= 0, what, ".limit.effort = ", l.effort,
                   ": must be finite and >= 0");
      d.max_velocity = l.velocity;
      d.max_effort = l.effort;
    }
    d.continuous = joint.type == urdf::Joint::CONTINUOUS;
    if (!d.continuous) {
      TOORAD_CHECK(joint.limits != nullptr, what, ".limit: missing (a ", detail::urdf_joint_type_name(joint.type),
                   " joint needs lower and upper)");
      const double lower = joint.limits->lower, upper = joint.limits->upper;
      TOORAD_CHECK(std::isfinite(lower) && std::isfinite(upper), what, ".limit: lower = ", lower, ", upper = ", upper,
                   ": must be finite");
      TOORAD_CHECK(lower <= upper, what, ".limit: lower = ", lower, " > upper = ", upper);
      d.continuous = revolute && std::fabs(lower) >= options.continuous_limit_rad &&
                     std::fabs(upper) >= options.continuous_limit_rad;
      if (!d.continuous) {
        TOORAD_CHECK(!(revolute && lower == upper), what, ".limit: lower = upper = ", lower,
                     ": a joint that cannot move (make it fixed)");
        d.lower = d.soft_lower = lower;
        d.upper = d.soft_upper = upper;
        if (joint.safety && (joint.safety->soft_lower_limit != 0 || joint.safety->soft_upper_limit != 0)) {
          const double soft_lower = joint.safety->soft_lower_limit, soft_upper = joint.safety->soft_upper_limit;
          TOORAD_CHECK(std::isfinite(soft_lower) && std::isfinite(soft_upper) && soft_lower <= soft_upper, what,
                       ".safety_controller: soft_lower_limit = ", soft_lower, ", soft_upper_limit = ", soft_upper,
                       ": must be finite with soft_lower_limit <= soft_upper_limit");
          d.soft_lower = std::clamp(soft_lower, lower, upper);
          d.soft_upper = std::clamp(soft_upper, lower, upper);
        }
      }
    }
    if (d.continuous) d.lower = d.soft_lower = -inf, d.upper = d.soft_upper = inf;
    joints.push_back(kinematics);
    descriptions.push_back(std::move(d));
  }
  TOORAD_CHECK(!joints.empty(), source, ": the chain '", base_link, "' -> '", tool_link, "' has no movable joint");
  TOORAD_CHECK(joints.size() <= static_cast<std::size_t>(kMaxChainJoints), source, ": the chain '", base_link, "' -> '",
               tool_link, "' has ", joints.size(), " movable joints, more than ", kMaxChainJoints);
  std::vector<ChainLink<double>> links = detail::urdf_chain_links(*model, base_link, path);
  return RobotChain<double>(robot, base_link, tool_link, std::move(joints), std::move(descriptions), X_folded,
                            std::move(links));
}

/// The chain from `base_link` to `tool_link` of the URDF file at `path`.
/// @throws InvalidArgument "urdf: cannot open '<path>'", "<path>: more than the M bytes allowed", or as
///         parse_urdf_chain with the path.
/// Allocation: the file's text and the chain. Complexity: O(file size).
inline RobotChain<double> load_urdf_chain(const std::string& path, const std::string& base_link,
                                          const std::string& tool_link, const UrdfChainOptions& options = {}) {
  const std::string xml = detail::read_text_file(path, "urdf", options.max_bytes);
  return parse_urdf_chain(xml, path, base_link, tool_link, options);
}

}  // namespace toorad

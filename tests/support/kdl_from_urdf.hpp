#pragma once
// A KDL chain from a URDF file, for comparisons in tests and benchmarks (KDL: liborocos-kdl-dev).
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <urdf_parser/urdf_parser.h>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>

namespace toorad::test {

/// The chain from `base` to `tool` built from urdfdom's model directly, as kdl_parser builds its
/// trees (each joint at its origin's position, its axis turned into the parent frame; the segment's
/// tip at the origin): independent of toorad's folding of fixed joints. Throws std::runtime_error
/// on a file that does not parse or a tool not below the base.
inline KDL::Chain kdl_chain(const std::string& path, const std::string& base, const std::string& tool) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  if (!model || !model->getLink(tool) || !model->getLink(base)) throw std::runtime_error(path + ": no such chain");
  std::vector<urdf::JointConstSharedPtr> joints;
  for (urdf::LinkConstSharedPtr link = model->getLink(tool); link->name != base;
       link = model->getLink(link->parent_joint->parent_link_name)) {
    if (!link->parent_joint) throw std::runtime_error(path + ": " + tool + " is not below " + base);
    joints.insert(joints.begin(), link->parent_joint);
  }
  KDL::Chain chain;
  for (const urdf::JointConstSharedPtr& j : joints) {
    const urdf::Pose& o = j->parent_to_joint_origin_transform;
    double x = 0, y = 0, z = 0, w = 1;
    o.rotation.getQuaternion(x, y, z, w);
    const KDL::Frame origin(KDL::Rotation::Quaternion(x, y, z, w),
                            KDL::Vector(o.position.x, o.position.y, o.position.z));
    const KDL::Vector axis = origin.M * KDL::Vector(j->axis.x, j->axis.y, j->axis.z);
    KDL::Joint joint(j->name, KDL::Joint::None);
    if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS)
      joint = KDL::Joint(j->name, origin.p, axis, KDL::Joint::RotAxis);
    else if (j->type == urdf::Joint::PRISMATIC) joint = KDL::Joint(j->name, origin.p, axis, KDL::Joint::TransAxis);
    chain.addSegment(KDL::Segment(j->child_link_name, joint, origin));
  }
  return chain;
}

}  // namespace toorad::test

#pragma once
/// @file
/// Collision geometry of a RobotChain through FCL: boxes, spheres, cylinders, capsules and
/// triangle meshes attached to the chain's frames, posed from forward kinematics and tested
/// against obstacles (the person, the wheelchair: any FCL object) and against the robot itself.
///
/// Shapes follow FCL's conventions: a box centred on its frame (full extents), a cylinder and a
/// capsule centred with their axis along z, a mesh in its own frame (vertices in metres). The
/// PR2's hand-written primitives (pr2_collision.hpp) stay its fast path; this is the general one.
///
/// Self-collision: two shapes are tested when their carrying frames are neither the same nor
/// consecutive on the chain (the base and joint 0's child, joint i's and joint i+1's children are
/// joined by a joint and may touch), and their links are not a pair the caller excludes.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/geometry/axis_frame.hpp"
#include "toorad/robot/robot_chain.hpp"

namespace toorad {

/// A triangle mesh [m]: vertices and triangles as vertex indices.
struct TriangleMesh {
  std::vector<Vec<double, 3>> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// One collision shape of a robot, in the frame of one of its links.
struct RobotShape {
  enum class Kind { Box, Sphere, Cylinder, Capsule, Mesh };
  std::string link;  ///< a link of the chain (RobotChain::links())
  Kind kind = Kind::Sphere;
  Iso3<double> X_LS = Iso3<double>::Identity();  ///< the shape's frame in the link's frame
  /// Box: full extents x, y, z; sphere: (radius, –, –); cylinder and capsule: (radius, length, –) [m].
  Vec<double, 3> size = Vec<double, 3>::Zero();
  std::shared_ptr<const TriangleMesh> mesh;  ///< Kind::Mesh only
};

/// "box" / "sphere" / "cylinder" / "capsule" / "mesh".
constexpr const char* to_string(RobotShape::Kind k) noexcept {
  switch (k) {
    case RobotShape::Kind::Box:
      return "box";
    case RobotShape::Kind::Sphere:
      return "sphere";
    case RobotShape::Kind::Cylinder:
      return "cylinder";
    case RobotShape::Kind::Capsule:
      return "capsule";
    case RobotShape::Kind::Mesh:
      return "mesh";
  }
  return "unknown";
}

/// A capsule on `link` from p0 to p1 with `radius`, in the link's frame [m] (a sphere when p0 = p1).
inline RobotShape capsule_shape(std::string link, const Vec<double, 3>& p0, const Vec<double, 3>& p1, double radius) {
  RobotShape s;
  s.link = std::move(link);
  s.kind = RobotShape::Kind::Capsule;
  const Vec<double, 3> axis = p1 - p0;
  s.X_LS.translation() = 0.5 * (p0 + p1);
  s.X_LS.linear() = rotation_z_to(axis);
  s.size = Vec<double, 3>(radius, axis.norm(), 0);
  return s;
}

/// An axis-aligned box on `link` with corners lo < hi, in the link's frame [m].
inline RobotShape box_shape(std::string link, const Vec<double, 3>& lo, const Vec<double, 3>& hi) {
  RobotShape s;
  s.link = std::move(link);
  s.kind = RobotShape::Kind::Box;
  s.X_LS.translation() = 0.5 * (lo + hi);
  s.size = hi - lo;
  return s;
}

/// A robot's collision model: FCL geometry per shape, the carrying frame and offset of each, and
/// the pairs the self-collision test checks. Immutable, validated at construction.
class RobotCollisionModel {
 public:
  /// @throws InvalidArgument naming the shape: a link the chain does not have, a non-finite or
  ///         non-positive size, a mesh without triangles or with an index out of range or a
  ///         non-finite vertex; or an excluded pair naming a link the chain does not have.
  RobotCollisionModel(const RobotChain<double>& chain, std::vector<RobotShape> shapes,
                      const std::vector<std::pair<std::string, std::string>>& excluded_pairs = {})
      : shapes_(std::move(shapes)) {
    TOORAD_CHECK(!chain.links().empty(), "RobotCollisionModel of robot '", chain.name(),
                 "': the chain carries no links (build it with its links, as load_urdf_chain does)");
    for (std::size_t k = 0; k < shapes_.size(); ++k) {
      const RobotShape& s = shapes_[k];
      const std::string what = "robot '" + chain.name() + "' collision shape " + std::to_string(k) + " (" +
                               to_string(s.kind) + " on link '" + s.link + "')";
      const int link = chain.find_link(s.link);
      TOORAD_CHECK(link >= 0, what, ": the link is not one of the robot's");
      detail::check_rigid_transform(s.X_LS, what + ".origin");
      frames_.push_back(chain.links()[static_cast<std::size_t>(link)].frame);
      X_FS_.push_back(chain.links()[static_cast<std::size_t>(link)].X_FL * s.X_LS);
      geometries_.push_back(make_geometry(s, what));
    }
    auto link_pair_excluded = [&](const std::string& a, const std::string& b) {
      for (const auto& [p, q] : excluded_pairs)
        if ((p == a && q == b) || (p == b && q == a)) return true;
      return false;
    };
    for (const auto& [p, q] : excluded_pairs)
      TOORAD_CHECK(chain.find_link(p) >= 0 && chain.find_link(q) >= 0, "robot '", chain.name(),
                   "' excluded collision pair (", p, ", ", q, "): a link is not one of the robot's");
    for (std::size_t a = 0; a < shapes_.size(); ++a)
      for (std::size_t b = a + 1; b < shapes_.size(); ++b)
        if (std::abs(frames_[a] - frames_[b]) > 1 && !link_pair_excluded(shapes_[a].link, shapes_[b].link))
          self_pairs_.emplace_back(static_cast<int>(a), static_cast<int>(b));
  }

  int size() const noexcept { return static_cast<int>(shapes_.size()); }
  const RobotShape& shape(int k) const noexcept { return shapes_[static_cast<std::size_t>(k)]; }
  /// The carrying frame of shape k (−1 the base, i joint i's child) and its pose in that frame.
  int frame(int k) const noexcept { return frames_[static_cast<std::size_t>(k)]; }
  const Iso3<double>& X_FS(int k) const noexcept { return X_FS_[static_cast<std::size_t>(k)]; }
  const std::shared_ptr<fcl::CollisionGeometryd>& geometry(int k) const noexcept {
    return geometries_[static_cast<std::size_t>(k)];
  }
  /// The shape pairs the self-collision test checks.
  const std::vector<std::pair<int, int>>& self_pairs() const noexcept { return self_pairs_; }

 private:
  static std::shared_ptr<fcl::CollisionGeometryd> make_geometry(const RobotShape& s, const std::string& what) {
    const Vec<double, 3>& z = s.size;
    auto positive = [&](double v, const char* field) {
      TOORAD_CHECK(std::isfinite(v) && v > 0, what, ".", field, " = ", v, ": must be finite and > 0");
    };
    switch (s.kind) {
      case RobotShape::Kind::Box:
        positive(z.x(), "size x");
        positive(z.y(), "size y");
        positive(z.z(), "size z");
        return std::make_shared<fcl::Boxd>(z.x(), z.y(), z.z());
      case RobotShape::Kind::Sphere:
        positive(z.x(), "radius");
        return std::make_shared<fcl::Sphered>(z.x());
      case RobotShape::Kind::Cylinder:
        positive(z.x(), "radius");
        positive(z.y(), "length");
        return std::make_shared<fcl::Cylinderd>(z.x(), z.y());
      case RobotShape::Kind::Capsule:
        positive(z.x(), "radius");
        TOORAD_CHECK(std::isfinite(z.y()) && z.y() >= 0, what, ".length = ", z.y(), ": must be finite and >= 0");
        if (z.y() == 0) return std::make_shared<fcl::Sphered>(z.x());
        return std::make_shared<fcl::Capsuled>(z.x(), z.y());
      case RobotShape::Kind::Mesh: {
        TOORAD_CHECK(s.mesh && !s.mesh->triangles.empty(), what, ": the mesh has no triangles");
        const TriangleMesh& mesh = *s.mesh;
        std::vector<fcl::Vector3d> points;
        points.reserve(mesh.vertices.size());
        for (const Vec<double, 3>& v : mesh.vertices) {
          TOORAD_CHECK(v.allFinite(), what, ": a vertex is not finite");
          points.push_back(v);
        }
        std::vector<fcl::Triangle> triangles;
        triangles.reserve(mesh.triangles.size());
        const int n = static_cast<int>(mesh.vertices.size());
        for (const std::array<int, 3>& t : mesh.triangles) {
          TOORAD_CHECK(t[0] >= 0 && t[0] < n && t[1] >= 0 && t[1] < n && t[2] >= 0 && t[2] < n, what,
                       ": a triangle's vertex index is outside [0, ", n, ")");
          triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                                 static_cast<std::size_t>(t[2]));
        }
        auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
        bvh->addSubModel(points, triangles);
        bvh->endModel();
        return bvh;
      }
    }
    TOORAD_CHECK(false, what, ": unknown kind");
    return nullptr;
  }

  std::vector<RobotShape> shapes_;
  std::vector<int> frames_;
  std::vector<Iso3<double>> X_FS_;
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometries_;
  std::vector<std::pair<int, int>> self_pairs_;
};

/// The posed collision objects of a RobotCollisionModel (one per shape), in the world frame W.
struct RobotCollisionData {
  explicit RobotCollisionData(const RobotCollisionModel& model) {
    objects.reserve(static_cast<std::size_t>(model.size()));
    for (int k = 0; k < model.size(); ++k) objects.emplace_back(model.geometry(k));
  }
  std::vector<fcl::CollisionObjectd> objects;
};

/// Poses every shape for the link frames of `frames` (forward_kinematics of the same chain) with
/// the base link at X_WB.
/// Allocation: none. Complexity: O(shapes).
inline void pose_robot_collision(const RobotCollisionModel& model, RobotCollisionData& data,
                                 const RobotChainData<double>& frames, const Iso3<double>& X_WB) noexcept {
  for (int k = 0; k < model.size(); ++k) {
    fcl::CollisionObjectd& object = data.objects[static_cast<std::size_t>(k)];
    object.setTransform(X_WB * frames.X_BF(model.frame(k)) * model.X_FS(k));
    object.computeAABB();
  }
}

/// The smallest distance between the posed robot and `obstacle` [m]; 0 when they touch or overlap
/// (FCL's distance with the GJK solver of libccd). Stops early at 0.
/// Allocation: FCL's (its distance queries). Complexity: O(shapes) queries.
inline double robot_obstacle_distance(const RobotCollisionModel& model, const RobotCollisionData& data,
                                      const fcl::CollisionObjectd& obstacle) {
  double best = std::numeric_limits<double>::infinity();
  fcl::DistanceRequestd request;
  for (int k = 0; k < model.size() && best > 0; ++k) {
    fcl::DistanceResultd result;
    const double d = fcl::distance(&data.objects[static_cast<std::size_t>(k)], &obstacle, request, result);
    best = std::min(best, std::max(d, 0.0));
  }
  return best;
}

namespace detail {
/// Whether two posed FCL objects touch: their AABBs (computed after their last move) first, then
/// FCL's narrow phase.
inline bool objects_collide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  if (!a.getAABB().overlap(b.getAABB())) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&a, &b, request, result) > 0;
}
}  // namespace detail

/// Whether any shape of the posed robot touches `obstacle` (whose AABB must be computed: FCL's
/// computeAABB after its last move). Shapes whose boxes do not overlap the obstacle's are skipped.
/// Allocation: FCL's. Complexity: O(shapes) collision queries.
inline bool robot_collides(const RobotCollisionModel& model, const RobotCollisionData& data,
                           const fcl::CollisionObjectd& obstacle) {
  for (int k = 0; k < model.size(); ++k)
    if (detail::objects_collide(data.objects[static_cast<std::size_t>(k)], obstacle)) return true;
  return false;
}

/// The first self-colliding shape pair of the posed robot (indices into the model), or (−1, −1);
/// pairs whose AABBs do not overlap are skipped.
/// Allocation: FCL's. Complexity: O(self_pairs()) collision queries.
inline std::pair<int, int> robot_self_collision(const RobotCollisionModel& model, const RobotCollisionData& data) {
  for (const auto& [a, b] : model.self_pairs())
    if (detail::objects_collide(data.objects[static_cast<std::size_t>(a)], data.objects[static_cast<std::size_t>(b)]))
      return {a, b};
  return {-1, -1};
}

}  // namespace toorad

#pragma once
/// @file
/// A URDF's collision elements as RobotShapes: boxes, cylinders, spheres and meshes (OBJ, STL and
/// the other formats assimp reads; Debian `libassimp-dev`), on every link a RobotChain carries.
///
/// Mesh files: `package://NAME/rest` and plain relative names resolve against the URDF's folder
/// (first `NAME/rest`, then `rest`), `file:///abs` to the absolute path. The mesh's node
/// transforms and the URDF's `scale` are applied; vertices are in metres as the file gives them.

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "toorad/core/check.hpp"
#include "toorad/io/json_reader.hpp"
#include "toorad/robot/robot_chain.hpp"
#include "toorad/robot/robot_collision.hpp"
#include "toorad/urdf/urdf_chain.hpp"

namespace toorad {

/// Limits on what a mesh may hold.
struct UrdfMeshOptions {
  std::size_t max_triangles = std::size_t(1) << 21;  ///< per mesh file
  std::size_t max_bytes = std::size_t(64) << 20;     ///< per mesh file
};

namespace detail {

/// The file a URDF mesh filename names, or "" when none of the candidates exists.
inline std::string urdf_mesh_path(const std::string& filename, const std::filesystem::path& folder) {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  const std::string package = "package://", file = "file://";
  if (filename.rfind(package, 0) == 0) {
    const std::string rest = filename.substr(package.size());
    candidates.push_back(folder / rest);
    const std::size_t slash = rest.find('/');
    if (slash != std::string::npos) candidates.push_back(folder / rest.substr(slash + 1));
  } else if (filename.rfind(file, 0) == 0) {
    candidates.emplace_back(filename.substr(file.size()));
  } else {
    candidates.push_back(fs::path(filename).is_absolute() ? fs::path(filename) : folder / filename);
  }
  for (const fs::path& p : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.lexically_normal().string();
  }
  return {};
}

inline void collect_mesh(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, TriangleMesh& out,
                         std::size_t max_triangles, const std::string& what) {
  const aiMatrix4x4 X = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int first = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = X * mesh.mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      out.triangles.push_back({first + static_cast<int>(face.mIndices[0]), first + static_cast<int>(face.mIndices[1]),
                               first + static_cast<int>(face.mIndices[2])});
      TOORAD_CHECK(out.triangles.size() <= max_triangles, what, ": more than ", max_triangles, " triangles");
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect_mesh(scene, *node.mChildren[c], X, out, max_triangles, what);
}

}  // namespace detail

/// The triangles of the mesh file at `path`, each vertex scaled by `scale`.
/// @throws InvalidArgument "<what>: cannot read mesh '<path>': <assimp's message>", or for a file
///         larger than max_bytes, with more than max_triangles triangles, or without any.
inline std::shared_ptr<const TriangleMesh> load_triangle_mesh(const std::string& path, const Vec<double, 3>& scale,
                                                              const std::string& what,
                                                              const UrdfMeshOptions& options = {}) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  TOORAD_CHECK(!ec, what, ": cannot read mesh '", path, "'");
  TOORAD_CHECK(bytes <= options.max_bytes, what, ": mesh '", path, "' has ", bytes, " bytes, more than the ",
               options.max_bytes, " allowed");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  TOORAD_CHECK(scene != nullptr && scene->mRootNode != nullptr, what, ": cannot read mesh '", path,
               "': ", importer.GetErrorString());
  auto mesh = std::make_shared<TriangleMesh>();
  detail::collect_mesh(*scene, *scene->mRootNode, aiMatrix4x4(), *mesh, options.max_triangles,
                       what + ": mesh '" + path + "'");
  TOORAD_CHECK(!mesh->triangles.empty(), what, ": mesh '", path, "' has no triangles");
  for (Vec<double, 3>& v : mesh->vertices) {
    v = v.cwiseProduct(scale);
    TOORAD_CHECK(v.allFinite(), what, ": mesh '", path, "' has a vertex that is not finite");
  }
  return mesh;
}

/// The collision elements of every link `chain` carries, from the URDF document `xml` (the one the
/// chain was loaded from; `urdf_path` locates its meshes).
/// @throws InvalidArgument "<urdf_path>: link '<link>' collision <k>: …" for a mesh file that is
///         missing or unreadable, a non-finite origin or size, or a geometry type it cannot use.
/// Allocation: the shapes and meshes. Complexity: O(document + meshes).
inline std::vector<RobotShape> parse_urdf_collision(const std::string& xml, const std::string& urdf_path,
                                                    const RobotChain<double>& chain,
                                                    const UrdfMeshOptions& options = {}) {
  urdf::ModelInterfaceSharedPtr model;
  {
    detail::UrdfMessageCapture capture;
    model = urdf::parseURDF(xml);
    TOORAD_CHECK(model != nullptr, urdf_path, ": not a valid URDF document: ", capture.first_error());
  }
  const detail::UrdfModelCycleBreaker cycle_breaker(model);
  const std::filesystem::path folder = std::filesystem::path(urdf_path).parent_path();
  std::vector<RobotShape> shapes;
  for (const ChainLink<double>& link : chain.links()) {
    const urdf::LinkConstSharedPtr l = model->getLink(link.name);
    if (!l) continue;
    for (std::size_t k = 0; k < l->collision_array.size(); ++k) {
      const urdf::Collision& c = *l->collision_array[k];
      const std::string what = urdf_path + ": link '" + link.name + "' collision " + std::to_string(k);
      if (!c.geometry) continue;
      RobotShape s;
      s.link = link.name;
      s.X_LS = detail::urdf_pose(c.origin);
      TOORAD_CHECK(s.X_LS.matrix().allFinite(), what, ".origin: must be finite");
      switch (c.geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(*c.geometry);
          s.kind = RobotShape::Kind::Box;
          s.size = Vec<double, 3>(box.dim.x, box.dim.y, box.dim.z);
          break;
        }
        case urdf::Geometry::SPHERE:
          s.kind = RobotShape::Kind::Sphere;
          s.size = Vec<double, 3>(static_cast<const urdf::Sphere&>(*c.geometry).radius, 0, 0);
          break;
        case urdf::Geometry::CYLINDER: {
          const auto& cylinder = static_cast<const urdf::Cylinder&>(*c.geometry);
          s.kind = RobotShape::Kind::Cylinder;
          s.size = Vec<double, 3>(cylinder.radius, cylinder.length, 0);
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& mesh = static_cast<const urdf::Mesh&>(*c.geometry);
          const std::string file = detail::urdf_mesh_path(mesh.filename, folder);
          TOORAD_CHECK(!file.empty(), what, ": mesh '", mesh.filename, "' not found (looked beside ", urdf_path, ")");
          s.kind = RobotShape::Kind::Mesh;
          s.mesh = load_triangle_mesh(file, Vec<double, 3>(mesh.scale.x, mesh.scale.y, mesh.scale.z), what, options);
          break;
        }
        default:
          TOORAD_CHECK(false, what, ": a geometry type toorad cannot use");
      }
      shapes.push_back(std::move(s));
    }
  }
  return shapes;
}

}  // namespace toorad

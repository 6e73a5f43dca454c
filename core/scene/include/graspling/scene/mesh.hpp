#pragma once
/// Loading triangle meshes from files (OBJ, STL, PLY, glTF and whatever else assimp reads) as
/// closed, outward-wound solids in metres, and the checks that make a mesh usable as a target.

#include <filesystem>
#include <string>

#include "graspling/common/errors.hpp"
#include "graspling/physics/convex_hull.hpp"

namespace graspling::scene {

/// A mesh file that does not exist, does not load, holds no triangles or is not a closed
/// solid. A ConfigError on the field "MeshSpec.path" (a ValueError in Python); the message
/// is "MeshSpec.path: <file>: <problem>".
class MeshError : public ConfigError {
 public:
  MeshError(const std::filesystem::path& file, const std::string& problem)
      : ConfigError("MeshSpec.path", file.string() + ": " + problem),
        file_(file),
        problem_(problem) {}
  const std::filesystem::path& file() const { return file_; }
  const std::string& problem() const { return problem_; }

 private:
  std::filesystem::path file_;
  std::string problem_;
};

/// Reads every triangle of every mesh in `path`'s scene (node transforms applied), multiplies
/// coordinates by `scale` (metres per file unit), welds vertices closer than 1e-6 of the
/// mesh's size, and checks the result is closed; an inward-wound solid is turned outward.
/// Throws MeshError naming the file and the problem.
physics::TriangleMesh load_mesh(const std::filesystem::path& path, double scale = 1.0);

/// The mesh with vertices closer than `tolerance` (m) merged into one and triangles that
/// collapse to a line or a point removed.
physics::TriangleMesh weld_vertices(const physics::TriangleMesh& mesh, double tolerance);

/// Empty when every edge of the mesh is shared by exactly two triangles (a closed surface);
/// otherwise a description of the first offending edge and how many edges are open.
std::string closed_mesh_problem(const physics::TriangleMesh& mesh);

/// Signed volume (m^3) enclosed by a closed mesh: positive when wound outward.
double signed_volume(const physics::TriangleMesh& mesh);

}  // namespace graspling::scene

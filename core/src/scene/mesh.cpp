#include "graspling/scene/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <map>
#include <sstream>
#include <system_error>
#include <unordered_map>

namespace graspling::scene {

using physics::TriangleMesh;
using physics::Vec3;

namespace {

// Deeper node trees than this are refused rather than recursed into.
constexpr int kMaxNodeDepth = 256;

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, TriangleMesh& out,
             const std::filesystem::path& path, int depth = 0) {
  if (depth > kMaxNodeDepth)
    throw MeshError(path, "nests its nodes deeper than " + std::to_string(kMaxNodeDepth));
  const aiMatrix4x4 m = parent * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[k]];
    const int base = int(out.vertices.size());
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D p = m * mesh->mVertices[i];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out.triangles.push_back({base + int(face.mIndices[0]), base + int(face.mIndices[1]),
                               base + int(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    collect(scene, node->mChildren[c], m, out, path, depth + 1);
}

// Empty when every mesh of the scene is made of faces with 1 or more corners, each a vertex of
// the mesh, and announces polygons (faces of more than 3 corners) only when it has one.
std::string structure_problem(const aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    const std::string which = "mesh " + std::to_string(m);
    if (!mesh || (mesh->mNumVertices > 0 && !mesh->mVertices) ||
        (mesh->mNumFaces > 0 && !mesh->mFaces))
      return which + " is malformed (no vertex or face storage)";
    unsigned most = 0;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices == 0 || !face.mIndices)
        return which + " has a face without corners (face " + std::to_string(f) + ")";
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= mesh->mNumVertices)
          return which + " has a face corner that is no vertex (face " + std::to_string(f) + ")";
      most = std::max(most, face.mNumIndices);
    }
    if ((mesh->mPrimitiveTypes & aiPrimitiveType_POLYGON) && most <= 3)
      return which + " announces polygons and has none";
  }
  return {};
}

struct KeyHash {
  std::size_t operator()(const std::array<long long, 3>& k) const noexcept {
    return std::size_t(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
  }
};

}  // namespace

TriangleMesh weld_vertices(const TriangleMesh& mesh, double tolerance) {
  TriangleMesh out;
  std::unordered_map<std::array<long long, 3>, std::vector<int>, KeyHash> cells;
  std::vector<int> remap(mesh.vertices.size());
  const double cell = tolerance > 0 ? tolerance : 1e-12;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& p = mesh.vertices[i];
    const std::array<long long, 3> key{(long long)std::floor(p.x() / cell),
                                       (long long)std::floor(p.y() / cell),
                                       (long long)std::floor(p.z() / cell)};
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = cells.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it == cells.end()) continue;
          for (int j : it->second)
            if ((out.vertices[j] - p).norm() <= tolerance) {
              found = j;
              break;
            }
        }
    if (found < 0) {
      found = int(out.vertices.size());
      out.vertices.push_back(p);
      cells[key].push_back(found);
    }
    remap[i] = found;
  }
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> r{remap[t[0]], remap[t[1]], remap[t[2]]};
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
    out.triangles.push_back(r);
  }
  return out;
}

std::string closed_mesh_problem(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  int bad = 0;
  std::pair<int, int> first{-1, -1};
  int first_count = 0;
  for (const auto& [e, n] : edges)
    if (n != 2) {
      if (bad++ == 0) {
        first = e;
        first_count = n;
      }
    }
  if (bad == 0) return {};
  std::ostringstream s;
  s << "not closed: " << bad << " of " << edges.size()
    << " edges are not shared by exactly two triangles (edge between vertices " << first.first
    << " and " << first.second << " has " << first_count << ")";
  return s.str();
}

double signed_volume(const TriangleMesh& mesh) {
  double v = 0;
  for (const auto& t : mesh.triangles)
    v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return v / 6.0;
}

namespace {

// Every triangle of every mesh in the file's scene, node transforms applied, in file units, as
// assimp reads it. MeshError when it does not load.
TriangleMesh read_with_assimp(const std::filesystem::path& path) {
  Assimp::Importer importer;
  // What the file's reader made is checked before any processing step runs on it: assimp's
  // own check (aiProcess_ValidateDataStructure), then ours for what it lets through and its
  // triangulation asserts on (aborting the process): a face without corners, polygons
  // announced that are not there.
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode)
    throw MeshError(path, std::string("does not load: ") + importer.GetErrorString());
  if (const std::string p = structure_problem(*scene); !p.empty()) throw MeshError(path, p);
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode)
    throw MeshError(path, std::string("does not load: ") + importer.GetErrorString());
  TriangleMesh raw;
  collect(scene, scene->mRootNode, aiMatrix4x4(), raw, path);
  return raw;
}

}  // namespace

TriangleMesh load_mesh(const std::filesystem::path& path, double scale) {
  if (!(scale > 0) || !std::isfinite(scale))
    throw MeshError(path, "scale must be > 0 m per unit, got " + std::to_string(scale));
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw MeshError(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw MeshError(path, "is a directory");
  TriangleMesh raw = read_with_assimp(path);
  if (raw.triangles.empty()) throw MeshError(path, "holds no triangles (empty mesh)");
  for (auto& v : raw.vertices) {
    v *= scale;
    if (!v.allFinite()) throw MeshError(path, "has a vertex that is not finite");
  }
  Vec3 lo = raw.vertices[0], hi = raw.vertices[0];
  for (const auto& v : raw.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double size = (hi - lo).norm();
  if (!(size > 0)) throw MeshError(path, "all vertices coincide");
  TriangleMesh mesh = weld_vertices(raw, 1e-6 * size);
  if (mesh.triangles.empty()) throw MeshError(path, "every triangle is degenerate");
  if (std::string p = closed_mesh_problem(mesh); !p.empty()) throw MeshError(path, p);
  const double vol = signed_volume(mesh);
  if (std::abs(vol) <= 1e-12 * size * size * size)
    throw MeshError(path, "encloses no volume (flat)");
  if (vol < 0)
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  return mesh;
}

}  // namespace graspling::scene

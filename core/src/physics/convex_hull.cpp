#include "graspling/physics/convex_hull.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "graspling/physics/errors.hpp"

namespace graspling::physics {

namespace {

struct Face {
  std::array<int, 3> v;
  Vec3 n;    // outward unit normal
  double d;  // plane offset: n.x = d on the face
  bool alive = true;
};

Face make_face(const std::vector<Vec3>& p, int a, int b, int c) {
  Face f;
  f.v = {a, b, c};
  Vec3 n = (p[b] - p[a]).cross(p[c] - p[a]);
  double len = n.norm();
  f.n = len > 0 ? Vec3(n / len) : Vec3::Zero();
  f.d = f.n.dot(p[a]);
  return f;
}

}  // namespace

TriangleMesh convex_hull(std::span<const Vec3> in) {
  std::vector<Vec3> p(in.begin(), in.end());
  if (p.size() < 4) throw ConfigError("points", "a convex hull needs at least 4 points");
  for (const auto& q : p)
    if (!q.allFinite()) throw ConfigError("points", "a point is not finite");
  double scale = 0;
  for (const auto& q : p) scale = std::max(scale, q.cwiseAbs().maxCoeff());
  const double eps = 1e-10 * std::max(scale, 1e-9);

  // Initial tetrahedron: two extreme points, the farthest from their line, the farthest
  // from that plane.
  int i0 = 0, i1 = 0;
  for (int i = 0; i < int(p.size()); ++i) {
    if (p[i].x() < p[i0].x()) i0 = i;
    if (p[i].x() > p[i1].x()) i1 = i;
  }
  if ((p[i1] - p[i0]).norm() <= eps) {
    for (int i = 0; i < int(p.size()); ++i)
      if ((p[i] - p[i0]).norm() > (p[i1] - p[i0]).norm()) i1 = i;
  }
  Vec3 dir = (p[i1] - p[i0]);
  if (dir.norm() <= eps) throw ConfigError("points", "all points coincide");
  dir.normalize();
  int i2 = -1;
  double best = eps;
  for (int i = 0; i < int(p.size()); ++i) {
    Vec3 r = p[i] - p[i0];
    double dist = (r - dir * r.dot(dir)).norm();
    if (dist > best) best = dist, i2 = i;
  }
  if (i2 < 0) throw ConfigError("points", "all points are collinear");
  Vec3 n = (p[i1] - p[i0]).cross(p[i2] - p[i0]).normalized();
  int i3 = -1;
  best = eps;
  for (int i = 0; i < int(p.size()); ++i) {
    double dist = std::abs(n.dot(p[i] - p[i0]));
    if (dist > best) best = dist, i3 = i;
  }
  if (i3 < 0) throw ConfigError("points", "all points are coplanar: the hull has no volume");

  std::vector<Face> faces;
  auto add = [&](int a, int b, int c, const Vec3& inside) {
    Face f = make_face(p, a, b, c);
    if (f.n.dot(inside) - f.d > 0) {  // wound inward: flip
      f = make_face(p, a, c, b);
    }
    faces.push_back(f);
  };
  Vec3 centre = (p[i0] + p[i1] + p[i2] + p[i3]) / 4.0;
  add(i0, i1, i2, centre);
  add(i0, i1, i3, centre);
  add(i0, i2, i3, centre);
  add(i1, i2, i3, centre);

  for (int i = 0; i < int(p.size()); ++i) {
    if (i == i0 || i == i1 || i == i2 || i == i3) continue;
    std::vector<int> visible;
    for (int f = 0; f < int(faces.size()); ++f)
      if (faces[f].alive && faces[f].n.dot(p[i]) - faces[f].d > eps) visible.push_back(f);
    if (visible.empty()) continue;
    // Horizon: directed edges of visible faces whose reverse is not on a visible face.
    std::map<std::pair<int, int>, int> edges;
    for (int f : visible) {
      faces[f].alive = false;
      for (int k = 0; k < 3; ++k) edges[{faces[f].v[k], faces[f].v[(k + 1) % 3]}]++;
    }
    for (const auto& [e, count] : edges) {
      if (edges.count({e.second, e.first})) continue;
      Face f = make_face(p, e.first, e.second, i);
      faces.push_back(f);
    }
  }

  TriangleMesh mesh;
  std::map<int, int> remap;
  for (const auto& f : faces) {
    if (!f.alive) continue;
    std::array<int, 3> t;
    for (int k = 0; k < 3; ++k) {
      auto it = remap.find(f.v[k]);
      if (it == remap.end()) {
        it = remap.emplace(f.v[k], int(mesh.vertices.size())).first;
        mesh.vertices.push_back(p[f.v[k]]);
      }
      t[k] = it->second;
    }
    mesh.triangles.push_back(t);
  }
  return mesh;
}

void mesh_mass_properties(const TriangleMesh& mesh, double& volume, Vec3& centroid, Mat3& inertia) {
  // Signed tetrahedra from the origin (Tonon 2004 style covariance integration).
  double V = 0;
  Vec3 c = Vec3::Zero();
  Mat3 C = Mat3::Zero();  // second moment (covariance) integral of x x^T
  const Mat3 canonical = (Mat3() << 2, 1, 1, 1, 2, 1, 1, 1, 2).finished() / 120.0;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& d = mesh.vertices[t[2]];
    Mat3 A;
    A.col(0) = a;
    A.col(1) = b;
    A.col(2) = d;
    double det = A.determinant();
    V += det / 6.0;
    c += det / 24.0 * (a + b + d);
    C += det * A * canonical * A.transpose();
  }
  volume = V;
  if (!(V > 0)) throw ConfigError("mesh", "the mesh encloses no volume (open or inward-wound)");
  centroid = c / V;
  // Covariance about the centroid, then inertia = trace(C) I - C, per unit mass.
  Mat3 Cc = C - V * centroid * centroid.transpose();
  inertia = (Cc.trace() * Mat3::Identity() - Cc) / V;
}

std::vector<Vec3> centered_hull(std::span<const Vec3> points, Vec3* offset) {
  TriangleMesh m = convex_hull(points);
  double V;
  Vec3 c;
  Mat3 I;
  mesh_mass_properties(m, V, c, I);
  std::vector<Vec3> out(points.begin(), points.end());
  for (auto& q : out) q -= c;
  if (offset) *offset = c;
  return out;
}

}  // namespace graspling::physics

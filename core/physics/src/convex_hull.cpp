#include "graspling/physics/convex_hull.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>
#include <utility>

#include "graspling/common/errors.hpp"

namespace graspling::physics {

namespace {

// A hull face: counter-clockwise from outside, with the face across each of its edges
// (edge k runs v[k] -> v[k + 1]) and the points still outside it (its conflict list).
struct Face {
  std::array<int, 3> v;
  Vec3 n;    // outward unit normal
  double d;  // plane offset: n.x = d on the face
  std::array<int, 3> across{-1, -1, -1};
  std::vector<int> outside;
  bool alive = true;
  int visit = -1;  // the last step that looked at it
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

double height(const Face& f, const Vec3& q) {
  return f.n.dot(q) - f.d;
}

// Which edge of `f` runs a -> b (-1: none).
int edge_of(const Face& f, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (f.v[k] == a && f.v[(k + 1) % 3] == b) return k;
  return -1;
}

// Quickhull from the tetrahedron `t4`; false when rounding made a horizon that is not one
// simple loop (the faces are then of no use).
bool quickhull(const std::vector<Vec3>& p, std::array<int, 4> t4, double eps,
               std::vector<Face>& faces) {
  const auto [i0, i1, i2, i3] = t4;
  const Vec3 centre = (p[i0] + p[i1] + p[i2] + p[i3]) / 4.0;
  for (const auto& t : {std::array<int, 3>{i0, i1, i2}, std::array<int, 3>{i0, i1, i3},
                        std::array<int, 3>{i0, i2, i3}, std::array<int, 3>{i1, i2, i3}}) {
    Face f = make_face(p, t[0], t[1], t[2]);
    if (height(f, centre) > 0) f = make_face(p, t[0], t[2], t[1]);  // wound inward: flip
    faces.push_back(std::move(f));
  }
  for (int a = 0; a < 4; ++a)
    for (int k = 0; k < 3; ++k)
      for (int b = 0; b < 4; ++b)
        if (b != a && edge_of(faces[b], faces[a].v[(k + 1) % 3], faces[a].v[k]) >= 0)
          faces[a].across[k] = b;

  // Hands each of `points` to the first of `to` it lies above; the rest are inside.
  auto assign = [&](const std::vector<int>& points, const std::vector<int>& to) {
    for (int i : points)
      for (int f : to)
        if (height(faces[f], p[i]) > eps) {
          faces[f].outside.push_back(i);
          break;
        }
  };
  {
    std::vector<int> rest;
    for (int i = 0; i < int(p.size()); ++i)
      if (i != i0 && i != i1 && i != i2 && i != i3) rest.push_back(i);
    assign(rest, {0, 1, 2, 3});
  }

  std::vector<int> pending = {0, 1, 2, 3};  // faces that may have points outside
  std::vector<int> visible, stack, orphans, made;
  std::unordered_map<int, int> starting;     // a new face by the horizon vertex it starts at
  std::vector<std::pair<int, int>> horizon;  // (visible face, its edge on the horizon)
  int step = 0;
  while (!pending.empty()) {
    const int start = pending.back();
    if (!faces[start].alive || faces[start].outside.empty()) {
      pending.pop_back();
      continue;
    }
    ++step;
    // The point farthest above this face is on the hull.
    int eye = faces[start].outside[0];
    for (int i : faces[start].outside)
      if (height(faces[start], p[i]) > height(faces[start], p[eye])) eye = i;
    // The faces it sees: connected, found across edges from this one.
    visible.clear();
    horizon.clear();
    stack.assign(1, start);
    faces[start].visit = step;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      visible.push_back(f);
      for (int k = 0; k < 3; ++k) {
        const int g = faces[f].across[k];
        if (g < 0) return false;
        if (faces[g].visit == step) continue;
        if (height(faces[g], p[eye]) > eps) {
          faces[g].visit = step;
          stack.push_back(g);
        }
      }
    }
    const auto seen = [&](int g) {
      return faces[g].visit == step && height(faces[g], p[eye]) > eps;
    };
    for (int f : visible)
      for (int k = 0; k < 3; ++k)
        if (!seen(faces[f].across[k])) horizon.emplace_back(f, k);
    // A cone of new faces from the horizon to the eye.
    orphans.clear();
    for (int f : visible) {
      faces[f].alive = false;
      for (int i : faces[f].outside)
        if (i != eye) orphans.push_back(i);
      std::vector<int>().swap(faces[f].outside);
    }
    made.clear();
    for (const auto& [f, k] : horizon) {
      const int a = faces[f].v[k], b = faces[f].v[(k + 1) % 3];
      const int beyond = faces[f].across[k];
      Face nf = make_face(p, a, b, eye);
      nf.across[0] = beyond;
      const int id = int(faces.size());
      const int back = edge_of(faces[beyond], b, a);
      if (back < 0) return false;
      faces[beyond].across[back] = id;
      faces.push_back(std::move(nf));
      made.push_back(id);
    }
    // The new faces' sides: x = (a, b, eye) meets y = (b, c, eye) across x's edge b -> eye
    // and y's edge eye -> b. On one simple horizon loop every vertex starts one edge.
    starting.clear();
    for (int x : made)
      if (!starting.emplace(faces[x].v[0], x).second) return false;
    for (int x : made) {
      const auto it = starting.find(faces[x].v[1]);
      if (it == starting.end() || faces[it->second].across[2] != -1) return false;
      faces[x].across[1] = it->second;
      faces[it->second].across[2] = x;
    }
    assign(orphans, made);
    for (int f : made)
      if (!faces[f].outside.empty()) pending.push_back(f);
  }
  return true;
}

// The plain incremental hull: every point against every face made so far; O(n^2), kept for
// inputs whose rounding defeats quickhull.
void plain_hull(const std::vector<Vec3>& p, std::array<int, 4> t4, double eps,
                std::vector<Face>& faces) {
  const auto [i0, i1, i2, i3] = t4;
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
}

TriangleMesh mesh_of(const std::vector<Vec3>& p, const std::vector<Face>& faces) {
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

}  // namespace

// Quickhull (Barber, Dobkin and Huhdanpaa 1996): every point not yet inside waits on one face
// it lies above; the farthest point of a face is added at a time, the faces it sees found by
// walking across edges from that face, and only their points are handed to the new faces.
// Expected O(n log n); the plain incremental hull this replaced tested every point against
// every face ever made (60,000 vertices took over 100 s).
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
  if (!quickhull(p, {i0, i1, i2, i3}, eps, faces)) {
    faces.clear();
    plain_hull(p, {i0, i1, i2, i3}, eps, faces);
  }
  return mesh_of(p, faces);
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

#include "bullet_shapes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <vector>

#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>
#include <LinearMath/btConvexHullComputer.h>
#include <Eigen/Eigenvalues>

#include "bullet_convert.hpp"

namespace graspling::bullet {

namespace {

using physics::Mat3;
using physics::Vec3;

// Collision margins. Bullet's default margin is 4 cm, larger than the 6 mm pad cubes, so
// every shape gets one deliberately, and none of them inflates the shape:
//  - boxes and cylinders: a tenth of the smallest half-dimension (Bullet's own "safe
//    margin" fraction), at most 1 mm, carried inside their half extents (Bullet subtracts
//    it from the implicit dimensions), so only edges and corners round off by the margin;
//  - spheres and capsules are a point or a segment whose whole radius is the margin;
//  - hulls keep their points and get a 10 um margin. Against boxes and other hulls they
//    collide through their exact polyhedron (polyhedral clipping ignores margins), so only
//    hull-sphere, hull-capsule and hull-cylinder contacts see the 10 um. (Shrinking the
//    points by a larger margin is not exact in Bullet: btConvexHullComputer works on a grid
//    of 1/10216 of the extent, and its polyhedron would then lie inside the hull.)
constexpr double kMaxMargin = 1e-3;      // m
constexpr double kMarginFraction = 0.1;  // of the smallest half-dimension
constexpr double kHullMargin = 1e-5;     // m
// Inertia tensors whose off-diagonal terms are below this fraction of the trace are taken
// as diagonal (a symmetric hull's computed tensor has round-off off-diagonals).
constexpr double kDiagonalTolerance = 1e-12;

bool is_diagonal(const Mat3& I) {
  const double off = std::max({std::abs(I(0, 1)), std::abs(I(0, 2)), std::abs(I(1, 2))});
  return off <= kDiagonalTolerance * std::abs(I.trace());
}

btFace make_face(const btAlignedObjectArray<btVector3>& vertices, btAlignedObjectArray<int> loop) {
  // Newell's normal of the loop: outward for Bullet's counter-clockwise-from-outside loops.
  btVector3 n(0, 0, 0);
  for (int i = 0; i < loop.size(); ++i) {
    const btVector3& a = vertices[loop[i]];
    const btVector3& b = vertices[loop[(i + 1) % loop.size()]];
    n += btVector3((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                   (a.x() - b.x()) * (a.y() + b.y()));
  }
  n.normalize();
  double offset = -1e300;
  for (int i = 0; i < loop.size(); ++i) offset = std::max(offset, n.dot(vertices[loop[i]]));
  btFace f;
  f.m_indices = loop;
  f.m_plane[0] = n.x();
  f.m_plane[1] = n.y();
  f.m_plane[2] = n.z();
  f.m_plane[3] = -offset;  // inside: n.x + d < 0
  return f;
}

// The exact polyhedron of a box, for polyhedral contact clipping. Bullet's own
// initializePolyhedralFeatures rounds the corners onto btConvexHullComputer's grid (up to a
// cell, 1/10216 of the extent: 0.4 mm on a 4 m floor).
btConvexPolyhedron box_polyhedron(const btVector3& h) {
  btConvexPolyhedron p;
  for (int i = 0; i < 8; ++i)
    p.m_vertices.push_back(
        btVector3(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z()));
  // Counter-clockwise seen from outside (vertex bit 0 = +x, bit 1 = +y, bit 2 = +z).
  const int faces[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3},
                           {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
  for (const auto& q : faces) {
    btAlignedObjectArray<int> loop;
    for (int v : q) loop.push_back(v);
    p.m_faces.push_back(make_face(p.m_vertices, loop));
  }
  p.initialize();
  return p;
}

// box_polyhedron, built once per size in the process. Its initialize() searches for the
// polyhedron's inner box by repeated containment tests, about 0.1 ms a box: for the ~65
// boxes of a padded hand that was 4 % of a Stage 1 trial on Bullet, every trial building
// the same few sizes again. The result depends only on `h`, so a copy of the first one is
// the same polyhedron bit for bit. Sizes beyond kMaxCachedBoxes (a sweep over many sizes)
// are built afresh rather than kept for the life of the process.
constexpr std::size_t kMaxCachedBoxes = 256;

btConvexPolyhedron cached_box_polyhedron(const btVector3& h) {
  static std::mutex mutex;
  static std::map<std::array<btScalar, 3>, btConvexPolyhedron> cache;
  const std::array<btScalar, 3> key{h.x(), h.y(), h.z()};
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = cache.find(key); it != cache.end()) return it->second;
  btConvexPolyhedron p = box_polyhedron(h);
  if (cache.size() < kMaxCachedBoxes) cache.emplace(key, p);
  return p;
}

std::unique_ptr<btConvexHullShape> make_hull(const std::vector<Vec3>& points) {
  auto hull = std::make_unique<btConvexHullShape>();
  hull->setMargin(kHullMargin);
  // The hull's faces from btConvexHullComputer, on the original (not grid-rounded) points.
  btConvexHullComputer conv;
  conv.compute(points.front().data(), int(sizeof(Vec3)), int(points.size()), 0.0, 0.0);
  btConvexPolyhedron poly;
  for (int i = 0; i < conv.vertices.size(); ++i) {
    const btVector3 v = to_bt(points[std::size_t(conv.original_vertex_index[i])]);
    poly.m_vertices.push_back(v);
    hull->addPoint(v, false);
  }
  for (int f = 0; f < conv.faces.size(); ++f) {
    btAlignedObjectArray<int> loop;
    const btConvexHullComputer::Edge* first = &conv.edges[conv.faces[f]];
    const btConvexHullComputer::Edge* e = first;
    do {
      loop.push_back(e->getSourceVertex());
      e = e->getNextEdgeOfFace();
    } while (e != first);
    if (loop.size() >= 3) poly.m_faces.push_back(make_face(poly.m_vertices, loop));
  }
  hull->recalcLocalAabb();
  if (poly.m_vertices.size() >= 4 && poly.m_faces.size() >= 4) {
    poly.initialize();
    hull->setPolyhedralFeatures(poly);
  }
  return hull;
}

}  // namespace

double collision_margin(double half_size) {
  return std::min(kMaxMargin, kMarginFraction * half_size);
}

BodyShape make_body_shape(const physics::Shape& shape, const Mat3& inertia) {
  BodyShape out;
  // Principal axes: V's columns are the principal axes in the body frame B, a proper
  // rotation, so P = B * V and the inertia in P is diag(eigenvalues).
  Mat3 V = Mat3::Identity();
  if (is_diagonal(inertia)) {
    out.principal_inertia = btVector3(inertia(0, 0), inertia(1, 1), inertia(2, 2));
  } else {
    Eigen::SelfAdjointEigenSolver<Mat3> es(inertia);
    V = es.eigenvectors();
    if (V.determinant() < 0) V.col(2) = -V.col(2);
    const Vec3& d = es.eigenvalues();
    out.principal_inertia = btVector3(d.x(), d.y(), d.z());
    out.principal = to_bt(physics::Quat(V).normalized());
    out.rotated = true;
  }

  if (const auto* h = std::get_if<physics::ConvexHull>(&shape)) {
    // A hull is rotated into P directly: its points, not a compound child.
    std::vector<Vec3> points;
    points.reserve(h->points.size());
    for (const Vec3& p : h->points) points.push_back(V.transpose() * p);
    out.shape = make_hull(points);
    return out;
  }
  if (const auto* s = std::get_if<physics::Sphere>(&shape)) {
    // A sphere looks the same in every orientation: no compound needed.
    out.shape = std::make_unique<btSphereShape>(s->radius);
    return out;
  }

  std::unique_ptr<btCollisionShape> local;
  if (const auto* b = std::get_if<physics::Box>(&shape)) {
    auto box = std::make_unique<btBoxShape>(to_bt(b->half_extents));
    box->setMargin(collision_margin(b->half_extents.minCoeff()));
    btConvexPolyhedron poly = cached_box_polyhedron(to_bt(b->half_extents));
    box->setPolyhedralFeatures(poly);
    local = std::move(box);
  } else if (const auto* c = std::get_if<physics::Capsule>(&shape)) {
    local = std::make_unique<btCapsuleShapeX>(c->radius, c->length);
  } else if (const auto* y = std::get_if<physics::Cylinder>(&shape)) {
    auto cyl = std::make_unique<btCylinderShapeX>(btVector3(0.5 * y->length, y->radius, y->radius));
    cyl->setMargin(collision_margin(std::min(y->radius, 0.5 * y->length)));
    local = std::move(cyl);
  }

  if (!out.rotated) {
    out.shape = std::move(local);
    return out;
  }
  // A user-given non-diagonal inertia on a box, capsule or cylinder: the shape sits in P
  // rotated by V^T, as the single child of a compound.
  auto compound = std::make_unique<btCompoundShape>(false, 1);
  compound->addChildShape(btTransform(out.principal.inverse()), local.get());
  out.child = std::move(local);
  out.shape = std::move(compound);
  return out;
}

}  // namespace graspling::bullet

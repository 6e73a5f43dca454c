// The distance between two convex shapes: GJK on their support functions.

#include "graspling/physics/convex_distance.hpp"

#include <limits>

#include <algorithm>
#include <cmath>

namespace graspling::physics {

namespace {

// The farthest point of a shape in direction d (both in the body frame).
Vec3 local_support(const Shape& s, const Vec3& d) {
  auto sgn = [](double x) { return x < 0 ? -1.0 : 1.0; };
  if (const auto* b = std::get_if<Box>(&s)) {
    const Vec3& h = b->half_extents;
    return {sgn(d.x()) * h.x(), sgn(d.y()) * h.y(), sgn(d.z()) * h.z()};
  }
  if (const auto* c = std::get_if<Cylinder>(&s)) {
    const double n = std::hypot(d.y(), d.z());
    const double k = n > 0 ? c->radius / n : 0.0;
    return {sgn(d.x()) * c->length / 2, k * d.y(), k * d.z()};
  }
  const double n = d.norm();
  const Vec3 u = n > 0 ? Vec3(d / n) : Vec3::Zero();
  if (const auto* p = std::get_if<Sphere>(&s)) return p->radius * u;
  if (const auto* p = std::get_if<Capsule>(&s))
    return Vec3(sgn(d.x()) * p->length / 2, 0, 0) + p->radius * u;
  const auto& pts = std::get<ConvexHull>(s).points;
  std::size_t best = 0;
  double best_dot = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double v = pts[i].dot(d);
    if (v > best_dot) best_dot = v, best = i;
  }
  return pts.empty() ? Vec3::Zero() : pts[best];
}

Vec3 support(const Shape& s, const Pose& p, const Vec3& d) {
  return p.position + p.orientation * local_support(s, p.orientation.conjugate() * d);
}

}  // namespace

double bounding_radius(const Shape& s) {
  if (const auto* b = std::get_if<Box>(&s)) return b->half_extents.norm();
  if (const auto* c = std::get_if<Cylinder>(&s)) return std::hypot(c->radius, c->length / 2);
  if (const auto* p = std::get_if<Sphere>(&s)) return p->radius;
  if (const auto* p = std::get_if<Capsule>(&s)) return p->radius + p->length / 2;
  double r = 0;
  for (const Vec3& v : std::get<ConvexHull>(s).points) r = std::max(r, v.norm());
  return r;
}

namespace {

// The simplex of GJK: up to four points of the Minkowski difference A - B.
struct Simplex {
  Vec3 p[4];
  int n = 0;
};

// Closest point to the origin on triangle abc (Ericson, Real-Time Collision Detection 5.1.5);
// reduces `s` to the vertices of the feature it lies on.
Vec3 closest_on_triangle(const Vec3& a, const Vec3& b, const Vec3& c, Simplex& s) {
  const Vec3 ab = b - a, ac = c - a, ap = -a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return s.p[0] = a, s.n = 1, a;
  const Vec3 bp = -b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return s.p[0] = b, s.n = 1, b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    s.p[0] = a, s.p[1] = b, s.n = 2;
    return a + v * ab;
  }
  const Vec3 cp = -c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return s.p[0] = c, s.n = 1, c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    s.p[0] = a, s.p[1] = c, s.n = 2;
    return a + w * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    s.p[0] = b, s.p[1] = c, s.n = 2;
    return b + w * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  s.p[0] = a, s.p[1] = b, s.p[2] = c, s.n = 3;
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Closest point to the origin on the simplex; reduces it to the supporting feature. Returns
// false when the origin lies inside a tetrahedron (the shapes overlap).
bool closest_on_simplex(Simplex& s, Vec3& v) {
  if (s.n == 1) {
    v = s.p[0];
    return true;
  }
  if (s.n == 2) {
    const Vec3 a = s.p[0], ab = s.p[1] - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? -a.dot(ab) / len2 : 0.0;
    if (t <= 0) {
      s.n = 1;
      v = a;
    } else if (t >= 1) {
      s.p[0] = s.p[1];
      s.n = 1;
      v = s.p[0];
    } else {
      v = a + t * ab;
    }
    return true;
  }
  if (s.n == 3) {
    const Vec3 a = s.p[0], b = s.p[1], c = s.p[2];
    v = closest_on_triangle(a, b, c, s);
    return true;
  }
  // A tetrahedron: the best of the faces the origin lies outside of.
  const Vec3 q[4] = {s.p[0], s.p[1], s.p[2], s.p[3]};
  static constexpr int faces[4][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 3, 2, 0}};
  double best = std::numeric_limits<double>::infinity();
  bool outside_any = false;
  Simplex best_s;
  for (const auto& f : faces) {
    const Vec3 &a = q[f[0]], &b = q[f[1]], &c = q[f[2]], &d = q[f[3]];
    const Vec3 n = (b - a).cross(c - a);
    const double sp = (-a).dot(n), sd = (d - a).dot(n);
    // Outside this face's plane (or a flat tetrahedron, where every face is tried).
    const bool flat = std::abs(sd) <= 1e-14 * (n.norm() * (d - a).norm() + 1e-300);
    if (!flat && sp * sd >= 0) continue;
    outside_any = true;
    Simplex t;
    const Vec3 p = closest_on_triangle(a, b, c, t);
    if (p.squaredNorm() < best) best = p.squaredNorm(), v = p, best_s = t;
  }
  if (!outside_any) return false;
  s = best_s;
  return true;
}

}  // namespace

// GJK distance (Gilbert, Johnson, Keerthi 1988; van den Bergen's termination tests), with an
// early exit once a separating direction proves the distance is at least `above`.
double convex_distance(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb,
                       double above) {
  Vec3 v = pa.position - pb.position;  // a point of A - B: both origins lie inside the shapes
  if (v.squaredNorm() == 0) v = Vec3::UnitX() * 1e-9;
  Simplex s;
  double best = std::numeric_limits<double>::infinity();
  for (int iter = 0; iter < 64; ++iter) {
    const Vec3 w = support(a, pa, -v) - support(b, pb, v);
    const double vv = v.squaredNorm();
    const double vw = v.dot(w);
    // v.w / |v| is a lower bound on the distance: done when it passes `above`.
    if (vw > 0 && vw * vw >= above * above * vv) return vw / std::sqrt(vv);
    // No point of A - B is much nearer the origin along v: v is the closest point.
    if (s.n > 0 && vv - vw <= 1e-10 * vv) break;
    bool repeated = false;
    for (int i = 0; i < s.n; ++i) repeated = repeated || (s.p[i] - w).squaredNorm() <= 1e-24;
    if (repeated) break;
    s.p[s.n++] = w;
    Vec3 next;
    if (!closest_on_simplex(s, next)) return 0.0;  // origin inside: overlap
    const double nn = next.squaredNorm();
    if (nn <= 1e-24) return 0.0;  // touching
    if (nn >= best) break;        // no progress (round-off): v is as close as it gets
    best = nn;
    v = next;
  }
  return v.norm();
}

double convex_distance(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb) {
  return convex_distance(a, pa, b, pb, std::numeric_limits<double>::infinity());
}

}  // namespace graspling::physics

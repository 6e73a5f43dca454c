#include "graspling/experiment/hand_gap.hpp"

#include <algorithm>
#include <cmath>

namespace graspling::experiment {

using namespace physics;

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

// m: largest distance of a shape's point from its body origin.
double bounding_radius(const Shape& s) {
  if (const auto* b = std::get_if<Box>(&s)) return b->half_extents.norm();
  if (const auto* c = std::get_if<Cylinder>(&s)) return std::hypot(c->radius, c->length / 2);
  if (const auto* p = std::get_if<Sphere>(&s)) return p->radius;
  if (const auto* p = std::get_if<Capsule>(&s)) return p->radius + p->length / 2;
  double r = 0;
  for (const Vec3& v : std::get<ConvexHull>(s).points) r = std::max(r, v.norm());
  return r;
}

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
static double gjk(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb, double above) {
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
  return gjk(a, pa, b, pb, std::numeric_limits<double>::infinity());
}

HandGap HandGap::create(const body::HandArm& arm, const body::FingerPads& pads,
                        const Shape& target_shape) {
  HandGap g;
  const auto& links = arm.model().links();
  for (std::size_t i = 0; i < links.size(); ++i)
    if (int(i) == arm.model().palm() || links[i].digit >= 0)
      g.parts_.push_back({arm.bodies()[i].index, links[i].shape, bounding_radius(links[i].shape)});
  g.arm_parts_ = g.parts_.size();
  const Shape cube = Box{Vec3::Constant(pads.spec().cube_size / 2)};
  const double cube_r = bounding_radius(cube);
  for (const body::Pad& pad : pads.pads()) {
    Group grp{pad.mount.phalanx.index, pad.centre, 0, g.parts_.size(), pad.cubes.size()};
    for (const BodyId c : pad.cubes) g.parts_.push_back({c.index, cube, cube_r});
    g.groups_.push_back(grp);
  }
  g.target_ = target_shape;
  g.target_radius_ = bounding_radius(target_shape);
  return g;
}

// The minimum over the parts, each part first offered to `skip(k, pose, best)` (true:
// it cannot beat `best`) and, when measured, reported to `done(k, lower bound, pose)`.
template <class Skip, class Done>
double HandGap::measure_all(const BodyStates& states, const Pose& target_pose, double above,
                            Skip&& skip, Done&& done) const {
  double best = above;
  auto measure = [&](std::size_t k, const Vec3& at) {
    const Part& p = parts_[k];
    // The bounding spheres' gap is a lower bound: skip a part that cannot beat `best`.
    if ((at - target_pose.position).norm() - p.radius - target_radius_ >= best) return;
    const Pose pose = states.pose_of(p.slot);
    if (skip(k, pose, best)) return;
    const double d = gjk(p.shape, pose, target_, target_pose, best);
    done(k, d, pose);
    best = std::min(best, d);
  };
  for (std::size_t i = 0; i < arm_parts_ && best > 0; ++i)
    measure(i, states.position_of(parts_[i].slot));
  for (const Group& grp : groups_) {
    if (best <= 0) break;
    // The pad's cubes as one sphere about the lattice centre, through their current places
    // (a deformed lattice included), so the skip stays a true lower bound.
    const Vec3 centre = states.pose_of(grp.phalanx).transform_point(grp.centre);
    double r = 0;
    for (std::size_t k = grp.first; k < grp.first + grp.count; ++k)
      r = std::max(r, (states.position_of(parts_[k].slot) - centre).norm() + parts_[k].radius);
    if ((centre - target_pose.position).norm() - r - target_radius_ >= best) continue;
    for (std::size_t k = grp.first; k < grp.first + grp.count && best > 0; ++k)
      measure(k, states.position_of(parts_[k].slot));
  }
  return best;
}

double HandGap::distance(const BodyStates& states, const Pose& target_pose, double above) const {
  return measure_all(
      states, target_pose, above, [](std::size_t, const Pose&, double) { return false; },
      [](std::size_t, double, const Pose&) {});
}

double HandGap::track(const BodyStates& states, const Pose& target_pose, double above) {
  const bool same_target = !bounds_.empty() && target_pose.position == tracked_target_.position &&
                           target_pose.orientation.coeffs() == tracked_target_.orientation.coeffs();
  if (!same_target) {
    // Nothing known yet: every bound 0, which skips nothing.
    bounds_.assign(parts_.size(), Bound{});
    tracked_target_ = target_pose;
  }
  auto skip = [&](std::size_t k, const Pose& pose, double best) {
    const Bound& b = bounds_[k];
    const double room = b.lower - (best + kTrackMargin);  // how far it may have moved
    if (room <= 0) return false;
    const double shift = (pose.position - b.pose.position).norm();
    if (shift >= room) return false;  // measured anyway: the rotation need not be
    // Any point x (|x| <= radius) of the part moved by |dp + (R1 - R0) x|, and
    // ||R1 - R0|| = 2 sin(theta / 2) = 2 |vec(q0^-1 q1)| for the rotation theta between.
    const double chord = 2 * (b.pose.orientation.conjugate() * pose.orientation).vec().norm();
    return shift + chord * parts_[k].radius < room;
  };
  auto done = [&](std::size_t k, double lower, const Pose& pose) {
    bounds_[k] = {lower, pose};
    ++gjk_runs_;
  };
  return measure_all(states, target_pose, above, skip, done);
}

}  // namespace graspling::experiment

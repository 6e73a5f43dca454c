// The convex distance (core/physics/src/convex_distance.cpp), engine-free: it is exact on cases
// with a closed form, 0 on overlap, and agrees with a brute-force point-sampled distance for boxes
// against the cylinder and its hull at random poses. The hand-target gap built on it (HandGap) is
// checked on a built hand on both backends (tests/backends/test_stage1.cpp).

#include <catch2/catch.hpp>

#include <cmath>

#include "graspling/common/random.hpp"
#include "graspling/physics/convex_distance.hpp"
#include "graspling/scene/target.hpp"

using namespace graspling;
using namespace graspling::physics;

namespace {

Pose at(const Vec3& p, const Quat& q = Quat::Identity()) {
  return {p, q};
}

// m: exact distance of a point (cylinder frame) from a solid cylinder along x.
double point_cylinder(const Vec3& p, double r, double length) {
  const double a = std::abs(p.x()) - length / 2;
  const double rho = std::hypot(p.y(), p.z()) - r;
  if (a <= 0 && rho <= 0) return 0;
  if (a <= 0) return rho;
  if (rho <= 0) return a;
  return std::hypot(a, rho);
}

Quat random_rotation(Rng& rng) {
  Quat q(standard_normal(rng), standard_normal(rng), standard_normal(rng), standard_normal(rng));
  return q.normalized();
}

// The smallest point-to-cylinder distance over a grid of points on a box's six faces.
double sampled_box_cylinder(const Vec3& h, const Pose& box, const Pose& cyl, double r, double len,
                            int n) {
  double best = 1e9;
  for (int face = 0; face < 6; ++face)
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const double u = -1 + 2.0 * i / n, v = -1 + 2.0 * j / n, s = face % 2 ? 1 : -1;
        Vec3 l;
        if (face / 2 == 0) l = {s * h.x(), u * h.y(), v * h.z()};
        if (face / 2 == 1) l = {u * h.x(), s * h.y(), v * h.z()};
        if (face / 2 == 2) l = {u * h.x(), v * h.y(), s * h.z()};
        const Vec3 p = cyl.inverse().transform_point(box.transform_point(l));
        best = std::min(best, point_cylinder(p, r, len));
      }
  return best;
}

}  // namespace

TEST_CASE("convex_distance is exact where the answer has a closed form", "[physics][gap]") {
  const Shape box = Box{Vec3(0.04, 0.04, 0.01)};  // the palm
  const Shape cyl = Cylinder{0.03, 0.12};         // the default target
  // Spheres: centre distance less the radii.
  CHECK(convex_distance(Sphere{0.02}, at({0, 0, 0}), Sphere{0.03}, at({0.1, 0, 0})) ==
        Approx(0.05).margin(1e-9));
  // Boxes face to face, and edge to edge.
  CHECK(convex_distance(box, at({0, 0, 0}), box, at({0, 0, 0.05})) == Approx(0.03).margin(1e-9));
  CHECK(convex_distance(box, at({0, 0, 0}), box, at({0.1, 0.1, 0})) ==
        Approx(std::sqrt(2.0) * 0.02).margin(1e-9));
  // The palm above the cylinder's curved side: centre height less radius and half-thickness.
  CHECK(convex_distance(box, at({0, 0, 0.1}), cyl, at({0, 0, 0})) == Approx(0.06).margin(1e-9));
  // Beside the cylinder's round side, along the axis' normal at 45 degrees.
  const Vec3 diag = Vec3(0, 1, 1).normalized();
  CHECK(convex_distance(Sphere{0.01}, at(0.08 * diag), cyl, at({0, 0, 0})) ==
        Approx(0.04).margin(1e-8));
  // Off the end cap, and off the rim (the circle edge) of the cap.
  CHECK(convex_distance(Sphere{0.01}, at({0.1, 0, 0}), cyl, at({0, 0, 0})) ==
        Approx(0.03).margin(1e-9));
  CHECK(convex_distance(Sphere{0.01}, at({0.08, 0.05, 0}), cyl, at({0, 0, 0})) ==
        Approx(std::hypot(0.02, 0.02) - 0.01).margin(1e-8));
  // Turned: a cylinder about z by 90 degrees lies along y; a box 10 cm along x is clear of it
  // by 10 cm less the radius and the box's half-length.
  const Quat turn = axis_angle(Vec3::UnitZ(), M_PI / 2);
  CHECK(convex_distance(box, at({0.1, 0, 0}), cyl, at({0, 0, 0}, turn)) ==
        Approx(0.1 - 0.03 - 0.04).margin(1e-8));
  // Capsules: segment distance less the radii.
  CHECK(convex_distance(Capsule{0.01, 0.1}, at({0, 0, 0}), Capsule{0.01, 0.1},
                        at({0, 0.05, 0.03}, turn)) == Approx(0.01).margin(1e-8));
}

TEST_CASE("convex_distance is 0 for touching and overlapping shapes", "[physics][gap]") {
  const Shape box = Box{Vec3(0.04, 0.04, 0.01)};
  const Shape cyl = Cylinder{0.03, 0.12};
  CHECK(convex_distance(box, at({0, 0, 0.02}), cyl, at({0, 0, 0})) == 0);    // inside
  CHECK(convex_distance(box, at({0.02, 0, 0}), cyl, at({0, 0, 0})) == 0);    // deep overlap
  CHECK(convex_distance(box, at({0, 0, 0.04}), cyl, at({0, 0, 0})) < 1e-9);  // flush
  CHECK(convex_distance(cyl, at({0, 0, 0}), cyl, at({0, 0, 0})) == 0);       // the same place
}

TEST_CASE("convex_distance matches a brute-force sampled distance at random poses",
          "[physics][gap]") {
  // Boxes the size of a phalanx and of a pad cube against the default cylinder and against
  // its convex hull (the mesh-target path), at random poses 0-6 cm apart. The sampled
  // distance is an upper bound within the grid's spacing of the true one.
  Rng rng(20261214);
  const double r = 0.03, len = 0.12;
  const Shape cyl = Cylinder{r, len};
  const scene::Target hull_target = scene::Target::create([] {
    scene::TargetSpec s;
    s.cylinder_segments = 256;
    return s;
  }());
  const Shape hull = ConvexHull{hull_target.surface().vertices};
  const double sagitta = r * (1 - std::cos(M_PI / 256));
  int overlaps = 0;
  for (int k = 0; k < 200; ++k) {
    const Vec3 h = k % 2 ? Vec3(0.015, 0.0075, 0.0075) : Vec3::Constant(0.003);
    const Pose c =
        at(Vec3(uniform(rng, -0.1, 0.1), uniform(rng, -0.1, 0.1), uniform(rng, -0.1, 0.1)),
           random_rotation(rng));
    const Pose b =
        at(Vec3(uniform(rng, -0.12, 0.12), uniform(rng, -0.08, 0.08), uniform(rng, -0.08, 0.08)),
           random_rotation(rng));
    const Pose bw = c * b;  // the box near the cylinder, in the cylinder's frame
    const double d = convex_distance(Box{h}, bw, cyl, c);
    const int n = 24;
    const double sampled = sampled_box_cylinder(h, bw, c, r, len, n);
    const double spacing = 2 * h.maxCoeff() / n;
    INFO("pose " << k << ": gjk " << d << " m, sampled " << sampled << " m");
    if (sampled == 0) {
      ++overlaps;
      CHECK(d == 0);
      continue;
    }
    CHECK(d <= sampled + 1e-9);
    CHECK(d >= sampled - spacing);
    // The hull of a fine tessellation lies inside the cylinder by at most its sagitta.
    const double dh = convex_distance(Box{h}, bw, hull, c);
    CHECK(dh >= d - 1e-9);
    CHECK(dh <= d + sagitta + 1e-9);
  }
  CHECK(overlaps < 150);  // the poses exercised the separated case
}

#include <catch2/catch.hpp>

#include <map>
#include <random>

#include "graspling/common/errors.hpp"
#include "graspling/physics/convex_hull.hpp"
#include "graspling/physics/shapes.hpp"

using namespace graspling;
using namespace graspling::physics;

TEST_CASE("mass properties of the primitive shapes match the textbook formulas") {
  auto box = mass_properties(Box{{0.1, 0.2, 0.3}});
  CHECK(box.volume == Approx(8 * 0.1 * 0.2 * 0.3));
  CHECK(box.inertia_per_mass(0, 0) == Approx((0.4 * 0.4 + 0.6 * 0.6) / 12));
  CHECK(box.inertia_per_mass(2, 2) == Approx((0.2 * 0.2 + 0.4 * 0.4) / 12));

  auto sph = mass_properties(Sphere{0.5});
  CHECK(sph.inertia_per_mass(1, 1) == Approx(0.4 * 0.25));

  auto cyl = mass_properties(Cylinder{0.03, 0.12});
  CHECK(cyl.volume == Approx(M_PI * 0.03 * 0.03 * 0.12));
  CHECK(cyl.inertia_per_mass(0, 0) == Approx(0.5 * 0.03 * 0.03));  // axis along x
  CHECK(cyl.inertia_per_mass(1, 1) == Approx((3 * 0.03 * 0.03 + 0.12 * 0.12) / 12));

  // A capsule of zero-length cylinder is a sphere; a long thin one tends to a rod.
  auto cap = mass_properties(Capsule{0.5, 1e-9});
  CHECK(cap.inertia_per_mass(1, 1) == Approx(0.4 * 0.25).epsilon(1e-6));
  auto rod = mass_properties(Capsule{1e-4, 1.0});
  CHECK(rod.inertia_per_mass(1, 1) == Approx(1.0 / 12).epsilon(1e-3));
}

TEST_CASE("the convex hull of a cube's points has the cube's mass properties") {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i)
    pts.emplace_back(i & 1 ? 0.1 : -0.1, i & 2 ? 0.2 : -0.2, i & 4 ? 0.3 : -0.3);
  pts.emplace_back(0, 0, 0);  // interior points are dropped
  pts.emplace_back(0.05, 0, 0.1);
  TriangleMesh m = convex_hull(pts);
  CHECK(m.vertices.size() == 8);
  CHECK(m.triangles.size() == 12);
  auto hull = mass_properties(ConvexHull{pts});
  auto box = mass_properties(Box{{0.1, 0.2, 0.3}});
  CHECK(hull.volume == Approx(box.volume));
  CHECK(hull.center_of_mass.norm() < 1e-12);
  CHECK((hull.inertia_per_mass - box.inertia_per_mass).norm() < 1e-12);
}

TEST_CASE("the hull of many points is closed, outward, holds every point and its volume") {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (const bool on_sphere : {true, false}) {
    std::vector<Vec3> pts;
    for (int i = 0; i < 5000; ++i)
      pts.push_back(on_sphere ? Vec3(Vec3(normal(rng), normal(rng), normal(rng)).normalized())
                              : Vec3(uniform(rng), uniform(rng), uniform(rng)));
    // A grid's coplanar points and repeats, which rounding makes hard.
    for (int i = 0; i < 200; ++i) pts.push_back(pts[std::size_t(i)]);
    const TriangleMesh m = convex_hull(pts);
    INFO((on_sphere ? "sphere" : "cube") << ": " << m.vertices.size() << " vertices");
    // Closed: every directed edge once, and its reverse once.
    std::map<std::pair<int, int>, int> edges;
    for (const auto& t : m.triangles)
      for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
    bool closed = true;
    for (const auto& [e, count] : edges)
      closed = closed && count == 1 && edges.count({e.second, e.first}) == 1;
    CHECK(closed);
    CHECK(m.triangles.size() == 2 * m.vertices.size() - 4);  // Euler, triangulated sphere
    // Every point inside or on every face's plane (outward normals).
    double worst = -1;
    for (const auto& t : m.triangles) {
      const Vec3 a = m.vertices[t[0]];
      const Vec3 n = (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a).normalized();
      for (const auto& q : pts) worst = std::max(worst, n.dot(q - a));
    }
    CHECK(worst < 1e-9);
    double volume;
    Vec3 centroid;
    Mat3 inertia;
    mesh_mass_properties(m, volume, centroid, inertia);
    if (on_sphere) {
      CHECK(m.vertices.size() == 5000);  // every point of a sphere is on its hull
      CHECK(volume == Approx(4.0 / 3.0 * 3.14159265358979).epsilon(0.01));
    } else {
      CHECK(volume == Approx(8.0).epsilon(0.05));  // 5,000 points fill most of the cube
    }
  }
}

TEST_CASE("centered_hull moves the centroid of volume to the origin") {
  std::vector<Vec3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Vec3 off;
  auto c = centered_hull(pts, &off);
  CHECK((off - Vec3(0.25, 0.25, 0.25)).norm() < 1e-12);
  CHECK(mass_properties(ConvexHull{c}).center_of_mass.norm() < 1e-12);
}

TEST_CASE("degenerate shapes are refused naming the field") {
  CHECK_THROWS_AS(validate_shape(Box{{0.1, 0.0, 0.1}}, "b"), ConfigError);
  CHECK_THROWS_WITH(validate_shape(Sphere{-1}, "target.shape"),
                    Catch::Contains("target.shape.radius"));
  std::vector<Vec3> flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  CHECK_THROWS_WITH(validate_shape(ConvexHull{flat}, "h"), Catch::Contains("coplanar"));
}

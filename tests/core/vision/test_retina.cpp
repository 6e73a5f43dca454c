#include <catch2/catch.hpp>

#include <cmath>

#include "graspling/common/errors.hpp"
#include "graspling/scene/target.hpp"
#include "graspling/vision/retina.hpp"

using namespace graspling;
using namespace graspling::vision;
using physics::Vec3;

namespace {
// A closed, thin square plate (side 2h, thickness 1 mm) lying in the body's xy plane.
physics::TriangleMesh plate(double h) {
  physics::TriangleMesh m;
  const double t = 0.0005;
  for (double z : {-t, t})
    for (double y : {-h, h})
      for (double x : {-h, h}) m.vertices.emplace_back(x, y, z);
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return m;
}
physics::Pose at(const Vec3& p) {
  physics::Pose pose;
  pose.position = p;
  return pose;
}
}  // namespace

TEST_CASE("the centroid is the analytic projection within a pixel; the depth is exact",
          "[vision][retina]") {
  const Retina r = Retina::create();
  const RetinaSpec& s = r.spec();
  RetinaFrame f;
  const Vec3 positions[] = {{0.25, 0.0, 0.0},  {0.45, 0.2, -0.2}, {0.1, -0.3, -0.4},
                            {0.5, 0.35, -0.5}, {0.2, 0.1, 0.25},  {0.3, -0.05, -0.1}};
  double worst = 0;
  for (const Vec3& p : positions) {
    INFO("target at " << p.transpose());
    r.look(plate(0.02), at(p), f);
    REQUIRE(f.seen());
    // Pinhole: u = W/2 + f x_c / z_c, v = H/2 + f y_c / z_c with the default camera looking
    // straight down from s.position: x_c = -(y - y0), y_c = -(x - x0), z_c = z0 - z.
    const double zc = s.position.z() - p.z();
    const double u = s.width / 2.0 + r.focal_length() * (-(p.y() - s.position.y())) / zc;
    const double v = s.height / 2.0 + r.focal_length() * (-(p.x() - s.position.x())) / zc;
    const double err = (f.centroid_pixels - Eigen::Vector2d(u, v)).norm();
    worst = std::max(worst, err);
    CHECK(err < 1.0);
    CHECK(f.depth == Approx(zc).margin(1e-12));
    const auto loc = f.location();
    REQUIRE(loc);
    CHECK((*loc)[0] == Approx((u - 128) / 128).margin(1.0 / 128));
    CHECK((*loc)[1] == Approx((v - 128) / 128).margin(1.0 / 128));
    CHECK((*loc)[2] == f.depth);
  }
  WARN("largest centroid error of the plate: " << worst << " px");
}

TEST_CASE("the default cylinder: centred on the axis, and within a pixel off it",
          "[vision][retina]") {
  const Retina r = Retina::create();
  const scene::Target t = scene::Target::create();
  RetinaFrame f;
  r.look(t.surface(), at({0.25, 0.0, -0.05}), f);
  REQUIRE(f.seen());
  CHECK(f.centroid_pixels.x() == Approx(128).margin(1e-9));
  CHECK(f.centroid_pixels.y() == Approx(128).margin(1e-9));
  CHECK(f.centroid.norm() < 1e-9);
  // Off axis, a solid's silhouette is not a scaled copy of one face, but its centroid stays
  // within a pixel of the projected centre over the sampled space.
  double worst = 0;
  for (const Vec3& p : {Vec3(0.45, 0.3, -0.3), Vec3(0.1, -0.35, -0.5), Vec3(0.5, 0.0, 0.2)}) {
    r.look(t.surface(), at(p), f);
    REQUIRE(f.seen());
    worst = std::max(worst, (f.centroid_pixels - *r.project(p)).norm());
  }
  WARN("largest centroid error of the cylinder: " << worst << " px");
  CHECK(worst < 1.0);
}

TEST_CASE("a target outside the field of view is not seen, never a wrong location",
          "[vision][retina]") {
  const Retina r = Retina::create();
  const scene::Target t = scene::Target::create();
  RetinaFrame f;
  r.look(t.surface(), at({3.0, 0.0, -0.3}), f);  // far ahead: outside
  CHECK(f.visibility == Visibility::outside_fov);
  CHECK_FALSE(f.location());
  CHECK(f.pixel_count == 0);
  // Straddling the image border: some pixels, but the centroid would be biased.
  const double half_width = 0.75 * std::tan(0.5 * r.spec().horizontal_fov);  // at z = 0
  r.look(t.surface(), at({0.25, half_width, 0.0}), f);
  CHECK(f.visibility == Visibility::partly_outside);
  CHECK(f.pixel_count > 0);
  CHECK_FALSE(f.location());
  // Above the camera (behind it).
  r.look(t.surface(), at({0.25, 0.0, 1.0}), f);
  CHECK(f.visibility == Visibility::behind);
  CHECK_FALSE(f.location());
  // Tiny and between pixel centres.
  r.look(plate(1e-5), at({0.25 + 0.004, 0.004, -0.4}), f);
  CHECK(f.visibility == Visibility::too_small);
  CHECK_FALSE(f.location());
}

TEST_CASE("looking_at builds the same camera as the default", "[vision][retina]") {
  const RetinaSpec a = RetinaSpec::looking_at({0.25, 0, 0.75}, {0.25, 0, 0}, Vec3::UnitX());
  CHECK(a.orientation.angularDistance(RetinaSpec::looking_down()) < 1e-12);
  const Retina r = Retina::create(RetinaSpec::looking_at({1, 0, 0}, {0, 0, 0}, Vec3::UnitZ()));
  // Looking along -x with z up: a point above the axis is in the upper half of the image.
  CHECK(r.project({0, 0, 0.1})->y() < 128);
  CHECK(r.project({0, 0.1, 0})->x() > 128);  // facing -x with z up, +y is on the right
}

TEST_CASE("bad retina specs name the field", "[vision][retina]") {
  RetinaSpec s;
  s.horizontal_fov = 0;
  CHECK_THROWS_WITH(Retina::create(s), Catch::StartsWith("RetinaSpec.horizontal_fov"));
  s = {};
  s.width = 2;
  CHECK_THROWS_WITH(Retina::create(s), Catch::StartsWith("RetinaSpec.width"));
  s = {};
  s.orientation = physics::Quat(2, 0, 0, 0);
  CHECK_THROWS_WITH(Retina::create(s), Catch::StartsWith("RetinaSpec.orientation"));
  s = {};
  s.near = -1;
  CHECK_THROWS_WITH(Retina::create(s), Catch::StartsWith("RetinaSpec.near"));
}

TEST_CASE("the rasteriser fills pixel centres inside a triangle of either winding",
          "[vision][rasteriser]") {
  Image im;
  im.reset(10, 10);
  fill_triangle(im, {0, 0}, {10, 0}, {0, 10});
  int n = 0;
  for (auto p : im.data) n += p != 0;
  CHECK(n == 55);  // centres (u + 0.5) + (v + 0.5) <= 10
  Image im2;
  im2.reset(10, 10);
  fill_triangle(im2, {0, 0}, {0, 10}, {10, 0});
  CHECK(im2.data == im.data);
}

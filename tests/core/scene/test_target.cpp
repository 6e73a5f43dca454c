#include <catch2/catch.hpp>

#include <cmath>

#include "graspling/common/errors.hpp"
#include "graspling/scene/mesh.hpp"
#include "graspling/scene/target.hpp"

using namespace graspling;
using namespace graspling::scene;

TEST_CASE("the default target is the paper's horizontal cylinder", "[scene][target]") {
  const Target t = Target::create();
  const auto& c = std::get<physics::Cylinder>(t.shape());
  CHECK(c.radius == 0.03);
  CHECK(c.length == 0.12);
  CHECK(t.mass() == 0.1);
  // Its surface for the retina is a closed tessellation along x, inscribed in the cylinder.
  CHECK(closed_mesh_problem(t.surface()).empty());
  const double n = 48;
  CHECK(signed_volume(t.surface()) ==
        Approx(0.5 * n * std::sin(2 * M_PI / n) * 0.03 * 0.03 * 0.12).epsilon(1e-9));
  double max_x = 0;
  for (const auto& v : t.surface().vertices) max_x = std::max(max_x, std::abs(v.x()));
  CHECK(max_x == Approx(0.06));
  // Bounds for the pads' wake test: the sphere through its rims, the capsule along its axis.
  CHECK(t.bounding_radius() == Approx(std::hypot(0.03, 0.06)));
  CHECK(t.capsule_half_length() == Approx(0.06));
  CHECK(t.capsule_radius() == Approx(0.03));
  const physics::BodyDesc d = t.body_desc({});
  CHECK(d.mass == 0.1);
  CHECK(d.friction == 1.0);
}

TEST_CASE("bad target specs name the field", "[scene][target]") {
  TargetSpec s;
  s.cylinder.radius = 0;
  CHECK_THROWS_WITH(Target::create(s), Catch::StartsWith("TargetSpec.cylinder.radius"));
  s = {};
  s.cylinder.mass = -1;
  CHECK_THROWS_WITH(Target::create(s), Catch::StartsWith("TargetSpec.cylinder.mass"));
  s = {};
  s.cylinder_segments = 3;
  CHECK_THROWS_WITH(Target::create(s), Catch::StartsWith("TargetSpec.cylinder_segments"));
  s = {};
  s.kind = TargetKind::mesh;
  CHECK_THROWS_WITH(Target::create(s), Catch::StartsWith("TargetSpec.mesh.path"));
}

// PadSpec validation and its explicit time-step bound; the touch configs' validation.

#include <catch2/catch.hpp>

#include <cmath>

#include "graspling/body/finger_pads.hpp"
#include "graspling/body/pad_spec.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/touch/grasp_reflex.hpp"
#include "graspling/touch/grasp_test.hpp"
#include "graspling/touch/touch_system.hpp"

using namespace graspling;
using namespace graspling::body;

namespace {
std::string error_of(const PadSpec& s) {
  try {
    validate(s);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("the default PadSpec is valid: 3 x 3 surface links, 2 layers", "[touch][pad]") {
  const PadSpec s;
  CHECK(error_of(s).empty());
  CHECK(s.surface_links() == 9);
  CHECK(s.cubes() == 18);
}

TEST_CASE("a PadSpec that cannot form a lattice is refused, naming the field", "[touch][pad]") {
  PadSpec s;
  s.cube_size = 0;
  CHECK_THAT(error_of(s), Catch::StartsWith("PadSpec.cube_size: must be > 0 m, got 0"));
  s = {};
  s.rows = 2;
  CHECK_THAT(error_of(s), Catch::StartsWith("PadSpec.rows"));
  s = {};
  s.columns = 0;
  CHECK_THAT(error_of(s), Catch::StartsWith("PadSpec.columns"));
  s = {};
  s.layers = 0;
  CHECK_THAT(error_of(s), Catch::StartsWith("PadSpec.layers"));
  s = {};
  s.pitch = 0.005;  // below the 6 mm cube: cubes would overlap
  CHECK_THAT(error_of(s), Catch::StartsWith("PadSpec.pitch"));
  s = {};
  s.cube_mass = -1;
  CHECK_THAT(error_of(s), Catch::StartsWith("PadSpec.cube_mass"));
  s = {};
  s.anchor.stiffness.y() = -50;
  CHECK_THAT(error_of(s), Catch::StartsWith("PadSpec.anchor.stiffness[1]"));  // axis y
  s = {};
  s.neighbour.damping.z() = -0.1;
  CHECK_THAT(error_of(s), Catch::StartsWith("PadSpec.neighbour.damping"));
  s = {};
  s.anchor.stiffness.x() = 0;  // a cube needs a rest position
  CHECK_THAT(error_of(s), Catch::StartsWith("PadSpec.anchor.stiffness"));
  s = {};
  s.neighbour.stiffness = Vec3::Zero();  // allowed: independent cubes
  CHECK(error_of(s).empty());
  s = {};
  s.friction = NAN;
  CHECK_THAT(error_of(s), Catch::StartsWith("PadSpec.friction"));
}

TEST_CASE("the explicit time-step bound follows the lattice's fastest mode", "[touch][pad]") {
  PadSpec s;
  // 3 x 3 x 2: the Laplacian's largest eigenvalue is 3 + 3 + 2, so omega^2 = (50 + 8 * 50) / m.
  CHECK(max_explicit_time_step(s) == Approx(2.0 / std::sqrt(450.0 / 0.0005)));
  s.anchor.stiffness = Vec3::Constant(200);
  s.neighbour.stiffness = Vec3::Constant(200);
  CHECK(max_explicit_time_step(s) == Approx(1.0 / std::sqrt(450.0 / 0.0005)));  // 4 k: half
  s = {};
  s.cube_mass *= 4;
  CHECK(max_explicit_time_step(s) == Approx(4.0 / std::sqrt(450.0 / 0.0005)));
  s = {};
  s.layers = 1;  // no vertical neighbours: 50 + 6 * 50
  CHECK(max_explicit_time_step(s) == Approx(2.0 / std::sqrt(350.0 / 0.0005)));
}

TEST_CASE("the touch configs are validated, naming the field", "[touch][config]") {
  touch::TouchConfig t;
  t.slip_threshold = 0;
  CHECK_THROWS_WITH(touch::validate(t), Catch::StartsWith("TouchConfig.slip_threshold"));
  touch::GraspReflexConfig r;
  r.closing_rate = -1;
  CHECK_THROWS_WITH(touch::validate(r), Catch::StartsWith("GraspReflexConfig.closing_rate"));
  r = {};
  r.closed = 1.5;
  CHECK_THROWS_WITH(touch::validate(r), Catch::StartsWith("GraspReflexConfig.closed"));
  touch::GraspTestConfig g;
  g.lift_time = 0;
  CHECK_THROWS_WITH(touch::validate(g), Catch::StartsWith("GraspTestConfig.lift_time"));
  PadSleepConfig p;
  p.sleep_distance = 0.01;  // below wake_distance
  CHECK_THROWS_WITH(validate(p), Catch::StartsWith("PadSleepConfig.sleep_distance"));
  CHECK_NOTHROW(validate(PadSleepConfig{}));
  WatchBounds w{0.1, 0.1, 0.02};
  CHECK_NOTHROW(validate(w));
  CHECK_NOTHROW(validate(WatchBounds{0.1}));  // a sphere alone (no capsule)
  w.capsule_half_length = -0.01;
  CHECK_THROWS_WITH(validate(w), Catch::StartsWith("WatchBounds.capsule_half_length"));
  w = {-0.1};
  CHECK_THROWS_WITH(validate(w), Catch::StartsWith("WatchBounds.radius"));
  w = {0.1, 0.1, std::nan("")};
  CHECK_THROWS_WITH(validate(w), Catch::StartsWith("WatchBounds.capsule_radius"));
  CHECK_NOTHROW(touch::validate(touch::TouchConfig{}));
}

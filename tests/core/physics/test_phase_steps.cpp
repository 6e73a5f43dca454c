// The one limit on how many steps a simulated phase may ask for (physics::require_steps), which
// the trial, the grasp test and the speed-accuracy study all check their durations against.

#include <catch2/catch.hpp>

#include <limits>

#include "graspling/common/errors.hpp"
#include "graspling/physics/world.hpp"

using namespace graspling;

TEST_CASE("a phase of more than 1e9 steps is refused naming its field and the step") {
  CHECK_NOTHROW(physics::require_steps(1e6, 0.001, "X.timeout"));  // exactly 1e9 steps
  CHECK_NOTHROW(physics::require_steps(0.0, 0.001, "X.timeout"));
  try {
    physics::require_steps(1e6 + 1, 0.001, "X.lift_time");
    FAIL("not refused");
  } catch (const ConfigError& e) {
    CHECK(e.field() == "X.lift_time");
    CHECK_THAT(e.what(), Catch::Contains("1e+09 time steps of 0.001 s"));
    CHECK_THAT(e.what(), Catch::Contains("got 1e+06 s"));
  }
  // Not a number of steps at all: refused too, never a silent huge count.
  CHECK_THROWS_AS(physics::require_steps(std::numeric_limits<double>::quiet_NaN(), 0.001, "X"),
                  ConfigError);
  CHECK_THROWS_AS(physics::require_steps(1.0, 0.0, "X"), ConfigError);
}

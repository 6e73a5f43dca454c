#include <catch2/catch.hpp>

#include "graspling/common/errors.hpp"
#include "graspling/control/pid.hpp"

using namespace graspling;
using namespace graspling::control;

TEST_CASE("the PID's terms: proportional, integral, derivative on the measurement") {
  PidGains g{2.0, 10.0, 0.5};
  double integral = 0;
  // One step: u = kp e + ki (e dt) - kd rate.
  CHECK(pid_update(g, integral, 0.1, 0.0, 0.01) == Approx(2.0 * 0.1 + 10.0 * 0.001));
  CHECK(integral == Approx(0.001));
  // The derivative acts on the measured rate only, not on a change of goal (no kick).
  integral = 0;
  const double a = pid_update(g, integral, 1.0, 0.0, 0.0);
  integral = 0;
  const double b = pid_update(g, integral, 1.0, 2.0, 0.0);
  CHECK(a - b == Approx(0.5 * 2.0));
}

TEST_CASE("the integral is clamped and the output saturated") {
  PidGains g{1.0, 1.0, 0.0, 0.05, 0.3};
  double integral = 0;
  for (int i = 0; i < 1000; ++i) pid_update(g, integral, 1.0, 0.0, 0.01);
  CHECK(integral == Approx(0.05));
  CHECK(pid_update(g, integral, 10.0, 0.0, 0.01) == Approx(0.3));
  CHECK(pid_update(g, integral, -10.0, 0.0, 0.01) == Approx(-0.3));
}

TEST_CASE("bad gains are refused naming the field") {
  CHECK_THROWS_WITH(validate(PidGains{-1, 0, 0}, "gains[elbow]"),
                    Catch::Contains("gains[elbow].kp"));
  CHECK_THROWS_WITH(validate(PidGains{1, std::nan(""), 0}, "g"), Catch::Contains("g.ki"));
}

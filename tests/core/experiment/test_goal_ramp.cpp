// The trials' minimum-jerk goal ramp (core/experiment/src/goal_ramp.hpp, private), engine-free.

#include <catch2/catch.hpp>

#include "../../../core/experiment/src/goal_ramp.hpp"
#include "graspling/body/arm_model.hpp"

using graspling::body::MotorState;
using graspling::experiment::detail::GoalRamp;

TEST_CASE("the goal ramp runs from its start to its goal along minimum jerk", "[experiment]") {
  MotorState from = MotorState::Zero(), to = MotorState::Zero();
  from[1] = -0.4256193943663534;
  to[1] = 1.6;  // the shoulder pitch's upper end
  from[2] = 2.0;
  to[2] = 0.3;
  const GoalRamp ramp{from, to, 0.5, 1.0};
  CHECK(ramp.at(0.0) == from);  // before the start
  CHECK(ramp.at(0.5) == from);
  CHECK(ramp.at(1.0)[1] == Approx(0.5 * (from[1] + to[1])));  // half way at half time
  CHECK(ramp.done(1.5));
  CHECK_FALSE(ramp.done(1.4999));
  double prev = from[1];
  for (int i = 0; i <= 2000; ++i) {
    const double t = 0.5 + i * 0.0005;
    const MotorState g = ramp.at(t);
    INFO("t = " << t);
    CHECK(g[1] >= prev);  // monotone towards the goal, never further than rounding
    CHECK(g[1] <= to[1] + 1e-12);
    CHECK(g[2] >= to[2] - 1e-12);
    prev = g[1];
  }
  const GoalRamp jump{from, to, 0.0, 0.0};  // no ramp: the goal at once
  CHECK(jump.at(0.0) == to);
}

TEST_CASE("a ramp ending on a joint's end rounds past it; clamped it is the end itself",
          "[experiment]") {
  // This ramp's end, from + 1 * (to - from), is 1.6000000000000003: past the pitch's range,
  // which ArmController::set_goal refuses. It stopped a whole ODE experiment in Stage 2 (seed 4)
  // until the trials gave ramp values to set_goal_clamped.
  MotorState from = MotorState::Zero(), to = MotorState::Zero();
  from[1] = -0.4256193943663534;
  to[1] = 1.6;
  const MotorState end = GoalRamp{from, to, 0.0, 1.0}.at(1.0);
  CHECK(end[1] > to[1]);
  const graspling::body::ArmSpec spec;
  CHECK(spec.ranges[1].upper == to[1]);
  CHECK(spec.ranges[1].clamp(end[1]) == to[1]);
  // An in-range value is kept bit for bit, so clamping changes no trial that did not fail.
  const double inside = GoalRamp{from, to, 0.0, 1.0}.at(0.7)[1];
  CHECK(spec.ranges[1].clamp(inside) == inside);
}

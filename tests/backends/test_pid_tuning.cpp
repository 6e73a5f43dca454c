// PID tuning on every backend: the search improves the measure, and the measure is the
// documented combination of speed and accuracy.

#include <catch2/catch.hpp>

#include "graspling/backends.hpp"
#include "graspling/control/pid_tuning.hpp"
#include "support/backends.hpp"

using namespace graspling;
using namespace graspling::control;

TEST_CASE("tune_pid improves a detuned controller's reach measure", "[backend][pid]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  PidTuningConfig c;
  c.goals = 3;
  c.search.max_evaluations = 24;
  // Start from gains with the shoulder's proportional gain a quarter of the default: slow.
  ArmControllerConfig start;
  start.gains[1].kp *= 0.25;
  start.gains[1].ki *= 0.25;
  PidTuningResult r = tune_pid(default_registry(), backend, body::ArmSpec{}, start, c);
  std::printf("[%s] tune_pid (3 goals, 24 evaluations): measure %.4f s -> %.4f s\n",
              backend.c_str(), r.measure_before.value, r.measure_after.value);
  CHECK(r.measure_after.value < r.measure_before.value);
  CHECK(r.measure_after.failed == 0);
  // The measure is what it says: mean(settle or timeout) + weight * mean(final error).
  CHECK(r.measure_after.value == Approx(r.measure_after.mean_settle_time +
                                        c.error_weight * r.measure_after.mean_max_joint_error));
}

TEST_CASE("the tuning goals are deterministic and inside the ranges", "[pid]") {
  PidTuningConfig c;
  body::ArmSpec spec;
  auto a = tuning_goals(spec, c), b = tuning_goals(spec, c);
  REQUIRE(a.size() == std::size_t(c.goals));
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i] == b[i]);
    for (int k = 0; k < body::kDofs; ++k) {
      CHECK(a[i][k] >= spec.ranges[k].lower + c.goal_margin);
      CHECK(a[i][k] <= spec.ranges[k].upper - c.goal_margin);
    }
  }
  c.seed = 5;
  CHECK_FALSE(tuning_goals(spec, c)[0] == a[0]);
  c.goals = 0;
  CHECK_THROWS_WITH(tuning_goals(spec, c), Catch::Contains("PidTuningConfig.goals"));
}

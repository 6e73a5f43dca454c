// The speed-against-accuracy scenes (experiment/speed_accuracy.hpp) on every backend: each
// runs at the world's time step, records what it should, repeats itself to the bit, and its
// measures tell a coarse step from a fine one.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "graspling/backends.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/experiment/speed_accuracy.hpp"
#include "support/backends.hpp"

using namespace graspling;
using namespace graspling::experiment;

namespace {
physics::WorldConfig at(double dt, int iterations) {
  physics::WorldConfig c;
  c.time_step = dt;
  c.solver_iterations = iterations;
  return c;
}
}  // namespace

TEST_CASE("the free swing keeps its energy and repeats itself", "[backend][speed_accuracy]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  FreeSwingConfig cfg;
  cfg.duration = 1.0;
  const SimTrace a = free_swing(default_registry(), backend, at(0.001, 20), cfg);
  REQUIRE(a.status.ok());
  CHECK(a.steps == 1000);
  CHECK(a.simulated == Approx(1.0));
  CHECK(a.time_step == 0.001);
  CHECK(a.solver_iterations == 20);
  REQUIRE(a.states.size() == 51);  // every 20 ms, the start included
  REQUIRE(a.energy.size() == 51);
  CHECK(a.times.back() == Approx(1.0));
  CHECK(a.wall > 0);
  CHECK(a.engine <= a.wall);
  // It swings: the arm falls from level, so it gains kinetic energy...
  double most = 0;
  for (double k : a.kinetic) most = std::max(most, k);
  CHECK(a.kinetic.front() == Approx(0.0).margin(1e-12));
  CHECK(most > 0.1);
  // ...which it took from its potential energy: the total stays within a tenth of that.
  const double drift = energy_drift(a);
  std::printf(
      "[%s] free swing 1 s at 1 ms, 20 iterations: kinetic peak %.3f J, energy drift %.4f\n",
      backend.c_str(), most, drift);
  CHECK(drift < 0.1);
  // The same run again gives the same trace, to the bit.
  const SimTrace b = free_swing(default_registry(), backend, at(0.001, 20), cfg);
  CHECK(consistency_error(b, a) == 0.0);
  CHECK(b.energy == a.energy);
}

TEST_CASE("a reach at a coarser step lies further from a fine reach than one at a finer step",
          "[backend][speed_accuracy]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  ReachTraceConfig cfg;
  cfg.duration = 0.8;
  const SimTrace fine = reach_trace(default_registry(), backend, at(0.00025, 40), cfg);
  const SimTrace mid = reach_trace(default_registry(), backend, at(0.0005, 40), cfg);
  const SimTrace coarse = reach_trace(default_registry(), backend, at(0.004, 40), cfg);
  REQUIRE(fine.status.ok());
  REQUIRE(mid.status.ok());
  REQUIRE(coarse.status.ok());
  CHECK(fine.states.size() == 41);
  CHECK(coarse.states.size() == 41);  // the same sample times, whatever the step
  for (std::size_t i = 0; i < std::min(fine.times.size(), coarse.times.size()); ++i)
    CHECK(coarse.times[i] == Approx(fine.times[i]).margin(1e-12));
  CHECK(consistency_error(fine, fine) == 0.0);
  const double e_mid = consistency_error(mid, fine), e_coarse = consistency_error(coarse, fine);
  std::printf(
      "[%s] reach 0.8 s against 0.25 ms: RMS hinge error %.2e rad at 0.5 ms, %.2e at 4 ms\n",
      backend.c_str(), e_mid, e_coarse);
  CHECK(e_mid > 0);
  CHECK(e_mid < e_coarse);
}

TEST_CASE("the grasp scene at the default step holds the cylinder and samples each phase",
          "[backend][speed_accuracy]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  const SimTrace t = grasp_trace(default_registry(), backend, physics::WorldConfig{});
  REQUIRE(t.status.ok());
  CHECK(t.outcome == "stable");
  REQUIRE(t.states.size() == 4);  // reach, present, close, test
  CHECK(t.states.front().size() == 6);
  CHECK(t.times.back() == Approx(t.simulated));
  CHECK(consistency_error(t, t) == 0.0);
}

TEST_CASE("speed-accuracy scenes refuse bad input, naming the field", "[speed_accuracy]") {
  FreeSwingConfig s;
  s.duration = 0;
  CHECK_THROWS_WITH(validate(s), Catch::Contains("FreeSwingConfig.duration"));
  s = {};
  s.sample_interval = -1;
  CHECK_THROWS_WITH(validate(s), Catch::Contains("FreeSwingConfig.sample_interval"));
  s = {};
  s.start[1] = 10;  // beyond the shoulder's range
  CHECK_THROWS_WITH(validate(s), Catch::Contains("FreeSwingConfig.start"));
  ReachTraceConfig r;
  r.sample_interval = 0.0005;  // below the 1 ms step
  CHECK_THROWS_WITH(reach_trace(default_registry(), test::backends_under_test().front(),
                                physics::WorldConfig{}, r),
                    Catch::Contains("ReachTraceConfig.sample_interval"));
  r = {};
  r.duration = std::nan("");
  CHECK_THROWS_WITH(validate(r), Catch::Contains("ReachTraceConfig.duration"));
  SimTrace empty, one;
  one.times = {0};
  one.states = {Eigen::VectorXd::Zero(3)};
  CHECK_THROWS_AS(consistency_error(empty, one), ConfigError);
  SimTrace other = one;
  other.states = {Eigen::VectorXd::Zero(4)};
  CHECK_THROWS_AS(consistency_error(one, other), ConfigError);
  CHECK(energy_drift(empty) == 0.0);
}

// The soak (soak.hpp) on every backend, small: its mix is what the config asks, every trial
// is counted once, blow-ups are collected with a seed that reruns them, the audit refuses
// what a blow-up leaves behind, and memory is sampled.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <string>

#include "support/backends.hpp"

#include "graspling/backends.hpp"
#include "graspling/experiment/soak.hpp"

using namespace graspling;
using namespace graspling::experiment;
using graspling::test::backends_under_test;

namespace {

TrialSetup soak_setup(const std::string& backend, const StateCheckConfig& check = {}) {
  auto arm = std::make_shared<const body::ArmModel>(body::ArmModel::create({}));
  TrialConfig tc;
  tc.state_check = check;
  return TrialSetup::create(default_registry(), backend, arm, {}, {}, tc);
}

int total(const std::map<std::string, int>& counts) {
  return std::accumulate(counts.begin(), counts.end(), 0,
                         [](int s, const auto& kv) { return s + kv.second; });
}

}  // namespace

TEST_CASE("a small soak counts every trial once, its mix as asked", "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  const TrialSetup setup = soak_setup(backend);
  const auto sampler = scene::TargetSampler::create(setup.arm);
  SoakConfig c;
  c.trials = 10;
  c.memory_interval = 4;
  c.fast_probability = 0.5;
  int progress_calls = 0;
  const SoakResult r =
      run_soak(setup, GraspTrialConfig{}, sampler, c, [&](const SoakResult& so_far) {
        ++progress_calls;
        CHECK(so_far.trials <= c.trials);
      });
  INFO(backend << ": " << r.detected.size() << " detected, " << r.undetected.size()
               << " undetected, " << r.fast_trials << " fast");
  CHECK(r.trials == c.trials);
  CHECK(total(r.outcomes) == c.trials);
  CHECK(total(r.failure_causes) == int(r.detected.size()));
  CHECK(r.outcomes.count("failed") == (r.detected.empty() ? 0u : 1u));
  CHECK(r.undetected.empty());
  CHECK(r.fast_trials > 0);
  CHECK(r.fast_trials < c.trials);
  CHECK(r.sim_steps > 0);
  CHECK(progress_calls == 3);     // after 4, 8 and 10 trials
  REQUIRE(r.memory.size() == 4);  // before, and after each block
  CHECK(r.memory.back().first == c.trials);
  CHECK(r.memory.back().second > 0);
  // The same soak again: the same numbers, whatever the threads.
  SoakConfig one = c;
  one.threads = 1;
  const SoakResult again = run_soak(setup, GraspTrialConfig{}, sampler, one);
  CHECK(again.outcomes == r.outcomes);
  CHECK(again.sim_steps == r.sim_steps);
}

TEST_CASE("a soak's goals go to the stops and its reaches go fast when told to",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  const TrialSetup setup = soak_setup(backend);
  const auto sampler = scene::TargetSampler::create(setup.arm);
  SoakConfig c;
  c.stop_probability = 1;
  c.fast_probability = 1;
  const auto& ranges = setup.arm->spec().ranges;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const SoakTrial t = soak_trial(setup, GraspTrialConfig{}, sampler, c, seed);
    INFO(backend << " seed " << seed << ": " << outcome(t.result));
    CHECK(t.fast);
    CHECK(t.stop_goal);
    for (int k = 0; k < 3; ++k)
      CHECK(
          (t.goal[k] == ranges[std::size_t(k)].lower || t.goal[k] == ranges[std::size_t(k)].upper));
    CHECK(t.result.reach.goal == t.goal);
    CHECK(t.result.perturbation == t.perturbation);
    // A trial is a function of its seed.
    const SoakTrial u = soak_trial(setup, GraspTrialConfig{}, sampler, c, seed);
    CHECK(u.result.reach.steps == t.result.reach.steps);
    CHECK(u.result.reach.final_joints == t.result.reach.final_joints);
  }
}

TEST_CASE("a soak collects every detected blow-up with the seed that reruns it",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  StateCheckConfig strict;
  strict.max_chain_gap = 1e-12;  // every trial's final state fails the check
  const TrialSetup setup = soak_setup(backend, strict);
  const auto sampler = scene::TargetSampler::create(setup.arm);
  SoakConfig c;
  c.trials = 4;
  const SoakResult r = run_soak(setup, GraspTrialConfig{}, sampler, c);
  REQUIRE(r.detected.size() == 4);
  CHECK(r.failure_causes.at("state_check") == 4);
  CHECK(r.outcomes.at("failed") == 4);
  for (const SoakFailure& f : r.detected) {
    CHECK_THAT(f.cause, Catch::StartsWith("state_check: link"));
    const SoakTrial t = soak_trial(setup, GraspTrialConfig{}, sampler, c, f.trial_seed);
    CHECK(t.result.reach.end == TrialEnd::failed);
    CHECK(t.goal == f.goal);
    CHECK(t.perturbation == f.perturbation);
  }
}

TEST_CASE("a soak reports a result its audit refuses as undetected, with its seed",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  const TrialSetup setup = soak_setup(backend);
  const auto sampler = scene::TargetSampler::create(setup.arm);
  SoakConfig c;
  c.trials = 3;
  c.fast_probability = 0;
  c.audit_distance = 1e-6;  // no sound trial's hand ends this close to the presented target
  const SoakResult r = run_soak(setup, GraspTrialConfig{}, sampler, c);
  INFO(backend << ": " << r.detected.size() << " detected");
  REQUIRE(int(r.undetected.size() + r.detected.size()) == c.trials);
  REQUIRE_FALSE(r.undetected.empty());
  for (const SoakFailure& f : r.undetected) {
    CHECK_THAT(f.cause, Catch::Contains("the hand ended"));
    const SoakTrial t = soak_trial(setup, GraspTrialConfig{}, sampler, c, f.trial_seed);
    CHECK(t.goal == f.goal);
    CHECK(audit(t.result, c.audit_distance) == f.cause);  // the seed reruns the same finding
  }
}

TEST_CASE("the soak's audit refuses what a blow-up leaves in a result", "[experiment]") {
  GraspTrialResult g;
  CHECK(audit(g, 5.0).empty());
  g.reach.final_hand.x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(audit(g, 5.0), Catch::Contains("non-finite"));
  g.reach.final_hand.x() = 40.0;
  CHECK_THAT(audit(g, 5.0), Catch::Contains("the hand ended"));
  g.reach.final_hand.x() = 0;
  g.reach.target_max_shift = 78.6;
  CHECK_THAT(audit(g, 5.0), Catch::Contains("the target moved"));
  g.reach.target_max_shift = 0;
  g.test.max_slip = std::numeric_limits<double>::infinity();
  CHECK_THAT(audit(g, 5.0), Catch::Contains("non-finite"));
}

TEST_CASE("a soak config out of range is refused by field", "[experiment]") {
  auto refused = [](auto change, const char* field) {
    SoakConfig c;
    change(c);
    CHECK_THROWS_WITH(validate(c), Catch::Contains(field));
  };
  refused([](SoakConfig& c) { c.trials = 0; }, "SoakConfig.trials");
  refused([](SoakConfig& c) { c.threads = 0; }, "SoakConfig.threads");
  refused([](SoakConfig& c) { c.stop_probability = 1.5; }, "SoakConfig.stop_probability");
  refused([](SoakConfig& c) { c.fast_probability = std::nan(""); }, "SoakConfig.fast_probability");
  refused([](SoakConfig& c) { c.fast_reach_time = 0; }, "SoakConfig.fast_reach_time");
  refused([](SoakConfig& c) { c.perturbation_min[1] = 2; }, "SoakConfig.perturbation_min");
  refused([](SoakConfig& c) { c.memory_interval = 0; }, "SoakConfig.memory_interval");
  refused([](SoakConfig& c) { c.audit_distance = -1; }, "SoakConfig.audit_distance");
}

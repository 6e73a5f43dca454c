// The Stage 2 trial on every backend: the perturbation is applied and removed, the reflex
// closes the hand, and the grasp test runs; a probe (hidden) prints how often grasps happen.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <iostream>

#include "support/backends.hpp"

#include "graspling/backends.hpp"
#include "graspling/experiment/grasp_trial.hpp"
#include "graspling/experiment/stage2.hpp"

using namespace graspling;
using namespace graspling::experiment;
using graspling::test::backends_under_test;

namespace {

std::shared_ptr<const body::ArmModel> default_arm() {
  return std::make_shared<const body::ArmModel>(body::ArmModel::create({}));
}

}  // namespace

TEST_CASE("probe: grasps from the target's own motor state with perturbations", "[.stage2-probe]") {
  const char* be = std::getenv("PROBE_BACKEND");
  const std::string backend = be ? be : "bullet";
  auto arm = default_arm();
  scene::TargetSpec spec;
  if (const char* r = std::getenv("PROBE_RADIUS")) spec.cylinder.radius = std::atof(r);
  const auto setup = TrialSetup::create(default_registry(), backend, arm, spec);
  const auto sampler = scene::TargetSampler::create(arm);
  auto stream = scene::TargetStream::training(5);
  const auto targets = sampler.draw(stream, 12);
  GraspTrialConfig gc;
  if (const char* v = std::getenv("PROBE_LIFT")) gc.test.lift_time = std::atof(v);
  if (const char* v = std::getenv("PROBE_SLIPTAU")) gc.test.slip_time_constant = std::atof(v);
  for (Eigen::Vector3d p :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, -0.3, 0), Eigen::Vector3d(0, -0.3, -0.3),
        Eigen::Vector3d(0, 0, -0.4), Eigen::Vector3d(0, -0.5, 0.2)}) {
    int grasped = 0, opp = 0, touched = 0, failed = 0;
    double wall = 0;
    for (const auto& where : targets) {
      const Eigen::Vector3d own = where.motor_state.head<3>();
      const auto r = run_grasp_trial(
          setup, gc, where, [&](const Eigen::Vector3d&) { return own; },
          [&](const Eigen::Vector3d&) { return p; });
      grasped += r.grasped;
      opp += r.opposition;
      touched += r.reach.touched;
      failed += r.reach.end == TrialEnd::failed;
      wall += r.reach.wall_time;
      std::cout << "  " << outcome(r) << " removal " << r.removal_time << " reflex "
                << r.reflex_time << " closest " << r.reach.closest_distance * 100 << " cm"
                << (r.tested ? " test: " + r.test.reason : std::string()) << " slip "
                << r.test.max_slip << " drift " << r.test.drift << " rise " << r.test.target_rise
                << " thumb " << r.test.min_thumb_touch << " finger " << r.test.min_finger_touch
                << " dev " << r.test.max_deviation << " best " << r.reach.best_reward << "\n";
    }
    std::cout << backend << " perturbation " << p.transpose() << ": grasped " << grasped
              << ", opposition " << opp << ", touched " << touched << ", failed " << failed
              << " of " << targets.size() << ", wall " << wall << " s\n";
  }
}

TEST_CASE("a Stage 2 trial applies its perturbation, removes it, and a grasp can follow",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  auto arm = default_arm();
  const auto setup = TrialSetup::create(default_registry(), backend, arm);
  const auto sampler = scene::TargetSampler::create(arm);
  auto stream = scene::TargetStream::training(5);
  const auto targets = sampler.draw(stream, 12);
  const GraspTrialConfig gc;
  // From above: the shoulder raised (pitch -0.5 rad) and the elbow opened (+0.2 rad) until
  // the hand is near, then the plain goal: the hand comes down onto the target.
  const Eigen::Vector3d from_above(0.0, -0.5, 0.2);
  int grasped = 0, grasped_plain = 0;
  for (const auto& where : targets) {
    const Eigen::Vector3d own = where.motor_state.head<3>();
    auto goal = [&](const Eigen::Vector3d&) { return own; };
    const auto r =
        run_grasp_trial(setup, gc, where, goal, [&](const Eigen::Vector3d&) { return from_above; });
    const auto plain = run_grasp_trial(
        setup, gc, where, goal, [](const Eigen::Vector3d&) { return Eigen::Vector3d(0, 0, 0); });
    INFO(backend << ": " << outcome(r) << " / " << outcome(plain));
    CHECK(r.perturbation.isApprox(from_above));
    CHECK(r.reach.goal.isApprox(own));  // the goal is never the perturbed one
    if (r.reach.end != TrialEnd::failed) {
      CHECK(r.removal_time > 0);
      CHECK(r.removal_time <= gc.removal_timeout + 1e-9);
    }
    if (r.grasped) {
      CHECK(r.tested);
      CHECK(r.opposition);
      CHECK(r.reward == setup.config.reward.stable_reward);
      CHECK(r.test.target_rise > 0.05);  // carried up with the hand
    }
    grasped += r.grasped;
    grasped_plain += plain.grasped;
  }
  INFO(backend << ": grasped " << grasped << " of 12 from above, " << grasped_plain << " plain");
  // Measured: Bullet 2-3 of these 12 from above, none straight in; ODE none from above, 2
  // straight in (which perturbation helps is the engine's business: Stage 2 learns it).
  CHECK(grasped + grasped_plain >= 1);
}

TEST_CASE("Stage 2 training changes both networks and its state round-trips",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  Stage1Config c1;
  c1.trials = 0;
  c1.seed = 3;
  c1.eval_targets = 1;
  c1.curve_interval = 0;
  // A small region around the untrained network's goals, so trials touch often.
  c1.sampler.motor_ranges = {{{-0.15, 0.15}, {0.55, 0.85}, {1.15, 1.45}, {0.0, 0.0}}};
  c1.sampler.min_distance = 0.05;
  c1.sampler.arm_clearance = 0.05;
  c1.sampler.mean_distance = 0.11;
  Stage1 s1 = Stage1::create(c1, default_registry(), backend);
  Stage2Config c2;
  c2.trials = 16;
  c2.min_reward = 1e-6;  // any touch trains here, so a few trials surely learn
  c2.reach_noise = 0.25;
  c2.trial.removal_timeout = 0.5;
  Stage2 s2 = Stage2::create(c2, s1);
  const std::string reach0 = s2.reach_network().to_bytes();
  const std::string perturb0 = s2.perturbation_network().to_bytes();
  while (s2.rewarded_trials() == 0 && s2.trials_done() < 12) s2.run_trial();
  const std::string state = s2.state_bytes();
  Stage2 copy = Stage2::create(c2, s1);
  copy.restore(state, "memory");
  const auto a = s2.run_trial();
  const auto b = copy.run_trial();
  INFO(backend << ": rewarded " << s2.rewarded_trials() << " of " << s2.trials_done());
  REQUIRE(s2.rewarded_trials() >= 1);
  CHECK(s2.reach_network().to_bytes() != reach0);
  CHECK(s2.perturbation_network().to_bytes() != perturb0);
  // Resumed from the state, the next trial is the same to the bit.
  CHECK(a.perturbation == b.perturbation);
  CHECK(a.reach.goal == b.reach.goal);
  CHECK(a.reach.steps == b.reach.steps);
  CHECK(s2.state_bytes() == copy.state_bytes());
}

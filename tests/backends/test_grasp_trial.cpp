// The Stage 2 trial on every backend: the perturbation is applied and removed, the reflex
// closes the hand, and the grasp test runs; a probe (hidden) prints how often grasps happen.

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>

#include "support/backends.hpp"

#include "graspling/backends.hpp"
#include "graspling/experiment/grasp_trial.hpp"
#include "graspling/experiment/stage2.hpp"

using namespace graspling;
using namespace graspling::experiment;
using graspling::test::backends_under_test;
using physics::Vec3;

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
  // Straight in, and from above (the shoulder raised 0.8 rad, the elbow closed or opened
  // 0.3 rad) until the hand is near, then the plain goal: the hand comes down onto the target.
  const std::vector<Eigen::Vector3d> perturbations = {
      {0.0, 0.0, 0.0}, {0.0, -0.8, -0.3}, {0.0, -0.8, 0.3}};
  int grasped = 0;
  for (const auto& where : targets) {
    const Eigen::Vector3d own = where.motor_state.head<3>();
    auto goal = [&](const Eigen::Vector3d&) { return own; };
    for (const Eigen::Vector3d& p : perturbations) {
      const auto r =
          run_grasp_trial(setup, gc, where, goal, [&](const Eigen::Vector3d&) { return p; });
      INFO(backend << ": perturbation " << p.transpose() << ": " << outcome(r));
      CHECK(r.perturbation.isApprox(p));
      CHECK(r.reach.goal.isApprox(own));  // the goal is never the perturbed one
      if (r.reach.end != TrialEnd::failed && !p.isZero()) {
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
    }
  }
  INFO(backend << ": grasped " << grasped << " of " << 3 * targets.size());
  // Measured with the defaults (1 s goal ramp, 2 N hold): Bullet grasps 4 of these 36, ODE 1;
  // which perturbation helps is the engine's business (Stage 2 learns it): the test asks
  // that grasping is possible at all.
  CHECK(grasped >= 1);
}

TEST_CASE("a Stage 2 trial carries its plain goal on as Stage 1 does", "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  auto arm = default_arm();
  TrialConfig tc;
  tc.goal_extension = 0.3;
  const auto setup =
      TrialSetup::create(default_registry(), backend, arm, scene::TargetSpec{}, {}, tc);
  auto stream = scene::TargetStream::training(5);
  const auto where = scene::TargetSampler::create(arm).draw(stream);
  const Eigen::Vector3d own = where.motor_state.head<3>();
  const Eigen::Vector3d rest = arm->spec().rest.head<3>();
  const Eigen::Vector3d p(0.0, -0.8, 0.3);
  const auto r = run_grasp_trial(
      setup, GraspTrialConfig{}, where, [&](const Eigen::Vector3d&) { return own; },
      [&](const Eigen::Vector3d& g) {
        CHECK(g.isApprox(own));  // the perturbation network sees the network's goal
        return p;
      });
  INFO(backend << ": " << outcome(r));
  CHECK(r.reach.goal.isApprox(own));
  Eigen::Vector3d expected = own + 0.3 * (own - rest).normalized();
  for (int k = 0; k < 3; ++k) expected[k] = arm->spec().ranges[k].clamp(expected[k]);
  CHECK(r.reach.reach_goal.isApprox(expected));
  CHECK(r.perturbation.isApprox(p));
}

TEST_CASE(
    "the palm-alone reflex fires no earlier than the paper's; a stopped arm changes the trial",
    "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  auto arm = default_arm();
  const auto setup = TrialSetup::create(default_registry(), backend, arm);
  const auto sampler = scene::TargetSampler::create(arm);
  auto stream = scene::TargetStream::training(5);
  const auto targets = sampler.draw(stream, 4);
  GraspTrialConfig paper, palm, stop;
  palm.reflex.pads_trigger = false;
  stop.arm_at_reflex = ArmAtReflex::stop;
  int pads_first = 0, palm_fired = 0, stop_differs = 0, fired = 0;
  for (const auto& where : targets) {
    const Eigen::Vector3d own = where.motor_state.head<3>();
    auto goal = [&](const Eigen::Vector3d&) { return own; };
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, -0.8, -0.3),
                                     Eigen::Vector3d(0, -0.8, 0.3)}) {
      auto perturb = [&](const Eigen::Vector3d&) { return p; };
      const auto a = run_grasp_trial(setup, paper, where, goal, perturb);
      const auto b = run_grasp_trial(setup, palm, where, goal, perturb);
      const auto c = run_grasp_trial(setup, stop, where, goal, perturb);
      INFO(backend << ": perturbation " << p.transpose());
      // The trials are the same until a reflex fires, and the paper's reflex (pads or palm)
      // fires whenever and no later than the palm alone does.
      if (b.reflex_triggered) {
        ++palm_fired;
        REQUIRE(a.reflex_triggered);
        CHECK(a.reflex_time <= b.reflex_time);
      }
      if (a.reflex_triggered && (!b.reflex_triggered || a.reflex_time < b.reflex_time))
        ++pads_first;
      // Stopping the arm changes nothing before the reflex, and where the hand ends after it.
      CHECK(c.reflex_triggered == a.reflex_triggered);
      if (a.reflex_triggered) {
        ++fired;
        CHECK(c.reflex_time == a.reflex_time);
        stop_differs += (c.reach.final_hand - a.reach.final_hand).norm() > 1e-3;
      }
    }
  }
  INFO(backend << ": reflex " << fired << ", palm alone " << palm_fired << ", pads first "
               << pads_first << ", stopped arm ends elsewhere " << stop_differs);
  CHECK(palm_fired >= 1);    // the palm does trigger it
  CHECK(pads_first >= 1);    // and the pads, in the paper's reflex, often earlier
  CHECK(stop_differs >= 1);  // the stop does hold the arm
}

namespace {

// An untrained Stage 1 whose targets lie in a small region around the untrained network's
// goals, so Stage 2 trials from it touch often, some with opposition.
Stage1 untrained_stage1_near(const std::string& backend) {
  Stage1Config c1;
  c1.trials = 0;
  c1.seed = 3;
  c1.eval_targets = 1;
  c1.curve_interval = 0;
  c1.sampler.motor_ranges = {{{-0.15, 0.15}, {0.55, 0.85}, {1.15, 1.45}, {0.0, 0.0}}};
  c1.sampler.min_distance = 0.05;
  c1.sampler.arm_clearance = 0.05;
  c1.sampler.mean_distance = 0.11;
  return Stage1::create(c1, default_registry(), backend);
}

}  // namespace

TEST_CASE("by default the reach network learns in Stage 2 from stable grasps only",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  Stage1 s1 = untrained_stage1_near(backend);
  Stage2Config c2;
  CHECK(c2.reach_min_reward == s1.setup().config.reward.stable_reward);
  c2.trials = 8;
  c2.min_reward = 1e-6;  // the perturbation network learns from every touch
  c2.reach_noise = 0.25;
  c2.trial.removal_timeout = 0.5;
  Stage2 s2 = Stage2::create(c2, s1);
  int touched = 0, grasped = 0;
  while (s2.trials_done() < c2.trials) {
    const std::string reach0 = s2.reach_network().to_bytes();
    const std::string perturb0 = s2.perturbation_network().to_bytes();
    const auto r = s2.run_trial();
    touched += r.reward > 0;
    grasped += r.grasped;
    INFO(backend << " trial " << s2.trials_done() - 1 << ": " << outcome(r) << ", reward "
                 << r.reward);
    CHECK((s2.perturbation_network().to_bytes() != perturb0) == (r.reward > 0));
    CHECK((s2.reach_network().to_bytes() != reach0) == r.grasped);
  }
  INFO(backend << ": touched " << touched << ", grasped " << grasped << " of " << c2.trials);
  // Touches that were not grasps came, and left the reach network as it was (with a lower
  // threshold, or none, they would have trained it).
  CHECK(touched - grasped >= 2);
}

TEST_CASE("Stage 2 training changes both networks and its state round-trips",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  Stage1 s1 = untrained_stage1_near(backend);
  Stage2Config c2;
  c2.trials = 16;
  c2.min_reward = 1e-6;     // any touch trains here, so a few trials surely learn
  c2.reach_min_reward = 0;  // the reach network too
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

namespace {

double env_or(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : fallback;
}

// Stage 1 with the defaults (but `reach_time`, s), trained once per backend and seed and
// cached in /tmp, for the hidden Stage 2 probes.
Stage1 cached_stage1(const std::string& backend, std::uint64_t seed, double reach_time) {
  Stage1Config c1;
  c1.seed = seed;
  c1.curve_interval = 0;
  c1.trial.reach_time = reach_time;
  // S2_TARGET_RADIUS (m), S2_TOUCH_Z (m, the touch point under the palm), S2_THUMB_FLEX (rad):
  // another target and thumb for both stages, cached apart.
  std::string variant;
  if (const char* v = std::getenv("S2_TARGET_RADIUS")) {
    c1.target.cylinder.radius = std::atof(v);
    variant += std::string("-r") + v;
  }
  if (const char* v = std::getenv("S2_TARGET_LENGTH")) {
    c1.target.cylinder.length = std::atof(v);
    variant += std::string("-l") + v;
  }
  if (const char* v = std::getenv("S2_TOUCH_Z")) {
    c1.sampler.touch_point.z() = c1.trial.hand_point.z() = std::atof(v);
    variant += std::string("-z") + v;
  }
  if (const char* v = std::getenv("S2_THUMB_FLEX")) {
    for (auto& d : c1.arm.digits)
      if (d.is_thumb) d.max_flexion = std::atof(v);
    variant += std::string("-t") + v;
  }
  Stage1 s1 = Stage1::create(c1, default_registry(), backend);
  // The cache is named after the defaults it was trained with (v2: the 4 cm x 20 cm target;
  // v3: the pads woken by the target's bounding capsule).
  const std::string cache = "/tmp/s1-v3-" + backend + "-" + std::to_string(seed) + variant + ".bin";
  if (std::FILE* f = std::fopen(cache.c_str(), "rb")) {
    std::string bytes;
    char buf[65536];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) bytes.append(buf, n);
    std::fclose(f);
    s1.restore(bytes, cache);
  } else {
    while (s1.trials_done() < c1.trials) s1.run_trial();
    const std::string bytes = s1.state_bytes();
    std::FILE* o = std::fopen(cache.c_str(), "wb");
    std::fwrite(bytes.data(), 1, bytes.size(), o);
    std::fclose(o);
  }
  return s1;
}

}  // namespace

// A study harness, hidden: Stage 1 (cached in /tmp by backend and seed), then Stage 2 with
// the S2_* overrides, then both grid evaluations. Prints the counts.
TEST_CASE("study: Stage 2 variants", "[.stage2-study]") {
  const char* be = std::getenv("S2_BACKEND");
  const std::string backend = be ? be : "bullet";
  const auto seed = std::uint64_t(env_or("S2_SEED", 1));
  Stage1 s1 = cached_stage1(backend, seed, env_or("S2_RAMP", TrialConfig{}.reach_time));
  Stage2Config c2;
  c2.trials = int(env_or("S2_TRIALS", c2.trials));
  c2.trial.reflex.palm_triggers = env_or("S2_PALM", 1) != 0;
  c2.trial.close_time = env_or("S2_CLOSE", c2.trial.close_time);
  c2.trial.reflex.pads_trigger = env_or("S2_PADS_TRIGGER", 1) != 0;
  c2.trial.test.slip_time_constant = env_or("S2_SLIPTAU", c2.trial.test.slip_time_constant);
  c2.trial.test.grace_steps = int(env_or("S2_GRACE", c2.trial.test.grace_steps));
  c2.trial.reflex.threshold = env_or("S2_THRESHOLD", c2.trial.reflex.threshold);
  c2.trial.reflex.closing_rate = env_or("S2_RATE", c2.trial.reflex.closing_rate);
  if (const char* a = std::getenv("S2_ARM"))
    c2.trial.arm_at_reflex = std::string(a) == "stop" ? ArmAtReflex::stop : ArmAtReflex::reach_on;
  c2.trial.removal_distance = env_or("S2_REMOVAL", c2.trial.removal_distance);
  c2.trial.removal_timeout = env_or("S2_REMOVAL_T", c2.trial.removal_timeout);
  c2.trial.presenter.max_force = env_or("S2_HOLD", c2.trial.presenter.max_force);
  c2.perturbation_noise.initial = env_or("S2_NOISE0", c2.perturbation_noise.initial);
  c2.perturbation_noise.time_constant = env_or("S2_TAU", c2.perturbation_noise.time_constant);
  c2.reach_noise = env_or("S2_REACHNOISE", c2.reach_noise);
  c2.min_reward = env_or("S2_MINREWARD", c2.min_reward);
  c2.reach_min_reward = env_or("S2_REACH_MIN", c2.reach_min_reward);
  c2.train.epochs = int(env_or("S2_EPOCHS", c2.train.epochs));
  c2.grid[1] = int(env_or("S2_GRID_PITCH", c2.grid[1]));
  const double pr = env_or("S2_PRANGE", 1.0);
  c2.network.perturbation_min = Eigen::Vector3d::Constant(-pr);
  c2.network.perturbation_max = Eigen::Vector3d::Constant(pr);
  Stage2 s2 = Stage2::create(c2, s1);
  std::map<std::string, int> ends;
  int window_opp = 0, window_grasp = 0;
  while (s2.trials_done() < c2.trials) {
    const auto r = s2.run_trial();
    ++ends[outcome(r)];
    if (std::getenv("S2_VERBOSE") && r.tested)
      std::cout << "    trial " << s2.trials_done() - 1 << " " << outcome(r) << ": "
                << r.test.reason << " slip " << r.test.max_slip << " drift " << r.test.drift
                << " rise " << r.test.target_rise << " thumb " << r.test.min_thumb_touch
                << " finger " << r.test.min_finger_touch << " shift " << r.target_shift_closed
                << "\n";
    if (s2.trials_done() > c2.trials - 100) window_opp += r.opposition, window_grasp += r.grasped;
  }
  std::cout << backend << " seed " << seed << " training:";
  for (const auto& [k, v] : ends) std::cout << " " << k << " " << v;
  std::cout << "; last 100: opposition " << window_opp << " grasped " << window_grasp << "\n";
  for (bool perturbed : {true, false}) {
    const auto e = s2.evaluate(s2.grid(), perturbed, 2);
    std::map<std::string, int> ee;
    for (const auto& r : e.results) {
      ++ee[outcome(r)];
      if (r.tested && !r.grasped)
        std::cout << "    dropped: " << r.test.reason << " slip " << r.test.max_slip << " drift "
                  << r.test.drift << " rise " << r.test.target_rise << " thumb "
                  << r.test.min_thumb_touch << " finger " << r.test.min_finger_touch << "\n";
    }
    std::cout << "  grid " << (perturbed ? "perturbed  " : "unperturbed") << ": grasp "
              << e.grasp_success_rate << " opposition " << e.opposition_touch_rate << " touch "
              << e.touch_rate << " |";
    for (const auto& [k, v] : ee) std::cout << " " << k << " " << v;
    std::cout << "\n";
  }
}

// Hidden: for each of 12 targets reached at their own motor state, which of a 3 x 3 set of
// perturbations (shoulder pitch x elbow) grasps it. Shows how learnable Stage 2 is.
TEST_CASE("probe: perturbations that grasp each target", "[.stage2-sweep]") {
  const char* be = std::getenv("PROBE_BACKEND");
  const std::string backend = be ? be : "bullet";
  // PROBE_THUMB_FLEX (rad): the thumb's flexion per joint at full closure.
  body::ArmSpec arm_spec;
  for (auto& d : arm_spec.digits)
    if (d.is_thumb) d.max_flexion = env_or("PROBE_THUMB_FLEX", d.max_flexion);
  auto arm = std::make_shared<const body::ArmModel>(body::ArmModel::create(arm_spec));
  scene::TargetSpec spec;
  spec.cylinder.radius = env_or("PROBE_RADIUS", spec.cylinder.radius);
  spec.cylinder.length = env_or("PROBE_LENGTH", spec.cylinder.length);
  TrialConfig tc;
  GraspTrialConfig gc;
  gc.presenter.max_force = env_or("PROBE_HOLD", 5.0);
  gc.reflex.pads_trigger = env_or("PROBE_PADS_TRIGGER", 1) != 0;
  gc.test.slip_time_constant = env_or("PROBE_SLIPTAU", gc.test.slip_time_constant);
  gc.test.grace_steps = int(env_or("PROBE_GRACE", gc.test.grace_steps));
  gc.reflex.threshold = env_or("PROBE_THRESHOLD", gc.reflex.threshold);
  gc.reflex.closing_rate = env_or("PROBE_RATE", gc.reflex.closing_rate);
  gc.close_time = env_or("PROBE_CLOSE", gc.close_time);
  gc.reflex.closed = env_or("PROBE_CLOSED", gc.reflex.closed);
  gc.removal_distance = env_or("PROBE_REMOVAL", gc.removal_distance);
  if (const char* a = std::getenv("PROBE_ARM"))
    gc.arm_at_reflex = std::string(a) == "stop" ? ArmAtReflex::stop : ArmAtReflex::reach_on;
  // PROBE_ITER: the engine's solver iterations (Bullet's pad stiffness depends on them).
  tc.world.solver_iterations = int(env_or("PROBE_ITER", tc.world.solver_iterations));
  for (auto* spring : {&tc.pads.anchor, &tc.pads.neighbour}) {
    spring->stiffness = Vec3::Constant(env_or("PROBE_K", spring->stiffness[0]));
    spring->damping = Vec3::Constant(env_or("PROBE_C", spring->damping[0]));
  }
  const auto setup =
      TrialSetup::create(default_registry(), backend, arm, spec, vision::RetinaSpec{}, tc);
  scene::TargetSamplerConfig sc;
  sc.touch_point.z() = env_or("PROBE_TOUCH_Z", sc.touch_point.z());
  const auto sampler = scene::TargetSampler::create(arm, sc);
  auto stream = scene::TargetStream::training(5);
  const auto targets = sampler.draw(stream, int(env_or("PROBE_N", 12)));
  // PROBE_NET_SEED=S: reach to a trained Stage 1 network's goals (seed S, cached) instead of
  // each target's own motor state.
  std::unique_ptr<Stage1> s1;
  if (std::getenv("PROBE_NET_SEED"))
    s1 = std::make_unique<Stage1>(
        cached_stage1(backend, std::uint64_t(env_or("PROBE_NET_SEED", 1)), tc.reach_time));
  int any = 0, total = 0;
  std::map<std::string, int> ends;
  for (const auto& where : targets) {
    // PROBE_GOAL_DP, PROBE_GOAL_DE (rad): the goal off the target's own motor state (a Stage 1
    // network's goals lie about +0.15 rad in pitch and elbow from it: where the hand touches).
    const Eigen::Vector3d own =
        where.motor_state.head<3>() +
        Eigen::Vector3d(0, env_or("PROBE_GOAL_DP", 0), env_or("PROBE_GOAL_DE", 0));
    auto goal_of = [&](const Eigen::Vector3d& loc) -> Eigen::Vector3d {
      return s1 ? s1->network().goal(loc) : own;
    };
    std::string row;
    bool some = false;
    for (double dp : {env_or("PROBE_P0", -0.6), env_or("PROBE_P1", -0.3), env_or("PROBE_P2", 0.0)})
      for (double de : {-0.3, 0.0, 0.3}) {
        const auto r = run_grasp_trial(setup, gc, where, goal_of, [&](const Eigen::Vector3d&) {
          return Eigen::Vector3d(0, dp, de);
        });
        row += r.grasped ? "G" : r.opposition ? "o" : r.reach.end == TrialEnd::failed ? "x" : ".";
        if (std::getenv("PROBE_VERBOSE"))
          std::cout << "    " << dp << "," << de << " " << outcome(r) << " thumb "
                    << r.thumb_touch_closed << " finger " << r.finger_touch_closed << " shift "
                    << r.target_shift_closed << " reflex " << r.reflex_time << " "
                    << (r.tested ? r.test.reason : "") << " status "
                    << physics::to_string(r.reach.status.code) << " intact " << r.reach.pads_intact
                    << " dev " << r.max_deviation << " step " << r.reach.failed_step << "\n";
        some = some || r.grasped;
        total += r.grasped;
        ++ends[outcome(r)];
      }
    any += some;
    std::cout << "  " << row << "\n";
  }
  std::cout << backend << ": targets with a grasping perturbation " << any << " of "
            << targets.size() << ", grasps " << total << " of " << 9 * targets.size() << " |";
  for (const auto& [k, v] : ends) std::cout << " " << k << " " << v;
  std::cout << "\n";
}

// The trial and Stage 1 (reach-to-touch) on every backend: a reach to the target's own
// motor state touches it, a reach elsewhere does not, and a short Stage 1 learns and is
// bit-for-bit reproducible.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <thread>

#include "support/backends.hpp"

#include "graspling/backends.hpp"
#include "graspling/common/random.hpp"
#include "graspling/experiment/grasp_trial.hpp"
#include "graspling/experiment/hand_gap.hpp"
#include "graspling/experiment/stage1.hpp"
#include "graspling/experiment/trial.hpp"
#include "graspling/physics/convex_distance.hpp"

using namespace graspling;
using namespace graspling::experiment;
using graspling::physics::convex_distance;
using graspling::test::backends_under_test;

namespace {

std::shared_ptr<const body::ArmModel> default_arm() {
  return std::make_shared<const body::ArmModel>(body::ArmModel::create({}));
}

// The target the single-trial tests reach for: the first of training stream 11.
scene::TargetSample first_target(const std::shared_ptr<const body::ArmModel>& arm) {
  auto stream = scene::TargetStream::training(11);
  return scene::TargetSampler::create(arm).draw(stream);
}

// A short Stage 1 that still learns in a few trials: targets from a small region of motor
// space around the untrained network's goals (shoulder yaw ±0.15, pitch 0.55-0.85, elbow
// 1.15-1.45 rad), so early noisy reaches touch now and then; short reaches.
Stage1Config short_stage1() {
  Stage1Config c;
  c.trials = 16;
  c.seed = 3;
  c.trial.timeout = 1.5;
  c.noise.initial = 0.25;
  c.curve_interval = 8;
  c.curve_targets = 3;
  c.eval_targets = 4;
  // The region and its distances are those of ArmSpec{}'s start pose (the hand lower than the
  // experiment's default start): its reaches touch there early.
  c.arm.rest = body::ArmSpec{}.rest;
  c.sampler.motor_ranges = {{{-0.15, 0.15}, {0.55, 0.85}, {1.15, 1.45}, {0.0, 0.0}}};
  c.sampler.min_distance = 0.05;
  c.sampler.arm_clearance = 0.05;
  // The region's own mean distance from the hand's start (no tilt needed).
  const auto arm = default_arm();
  const auto probe = scene::TargetSampler::create(arm);
  double sum = 0;
  int n = 0;
  for (double a : {-0.1, 0.0, 0.1})
    for (double b : {0.6, 0.7, 0.8})
      for (double e : {1.2, 1.3, 1.4}) {
        body::MotorState q = arm->spec().rest;
        q.head<3>() = Eigen::Vector3d(a, b, e);
        sum += (probe.touch_point(q) - probe.hand_start()).norm();
        ++n;
      }
  c.sampler.mean_distance = sum / n;
  return c;
}

// The default hand/arm built at rest on `backend`, with its pads and the default target: the
// hand-target gap tests' scene.
struct RestingHand {
  explicit RestingHand(const std::string& backend)
      : model(default_arm()),
        world(default_registry().create(backend, {})),
        arm(body::HandArm::build(*world, model, model->spec().rest)),
        pads(body::FingerPads::build(*world, arm)),
        target(scene::Target::create()) {}
  std::shared_ptr<const body::ArmModel> model;
  std::unique_ptr<physics::World> world;
  body::HandArm arm;
  body::FingerPads pads;
  scene::Target target;
};

}  // namespace

TEST_CASE("the hand-target gap on a built hand matches the engine-free geometry",
          "[backend][experiment]") {
  // The hand at rest, pads at rest: HandGap from the world's readout equals the minimum of
  // convex_distance over the palm, the phalanges and every pad cube placed by the core's own
  // forward kinematics (no engine), and its pruned running minimum equals the full one.
  const std::string backend = GENERATE(from_range(backends_under_test()));
  const RestingHand hand(backend);
  const auto& [arm_model, world, arm, pads, target] = hand;
  const HandGap gap = HandGap::create(arm, pads, target.shape());
  CHECK(gap.part_count() == 1 + 6 + 3 * 18);
  physics::BodyStates states;
  world->read_body_states(states);

  const auto poses = arm_model->link_poses(arm_model->spec().rest);
  const physics::Shape cube = physics::Box{physics::Vec3::Constant(pads.spec().cube_size / 2)};
  auto reference = [&](const physics::Pose& t) {
    double best = 1e9;
    const auto& links = arm_model->links();
    for (std::size_t i = 0; i < links.size(); ++i)
      if (int(i) == arm_model->palm() || links[i].digit >= 0)
        best = std::min(best, convex_distance(links[i].shape, poses[i], target.shape(), t));
    for (const body::Pad& pad : pads.pads()) {
      std::size_t link = 0;
      for (std::size_t i = 0; i < arm.bodies().size(); ++i)
        if (arm.bodies()[i].index == pad.mount.phalanx.index) link = i;
      for (const physics::Vec3& rest : pad.rest)
        best = std::min(
            best,
            convex_distance(cube, {poses[link].transform_point(rest), poses[link].orientation},
                            target.shape(), t));
    }
    return best;
  };
  const physics::Vec3 palm = poses[arm_model->palm()].position;
  const physics::Quat across = physics::axis_angle(physics::Vec3::UnitZ(), M_PI / 2);
  int exercised = 0;
  for (const physics::Vec3& off :
       {physics::Vec3(0, 0, -0.2), physics::Vec3(0.05, 0.1, -0.08), physics::Vec3(0.15, -0.02, 0.0),
        physics::Vec3(0.3, 0.2, 0.1), physics::Vec3(0.02, 0, -0.075)}) {
    const physics::Pose t{palm + off, across};
    const double want = reference(t);
    const double got = gap.distance(states, t);
    INFO(backend << ": offset " << off.transpose() << ": gap " << got << " m, reference " << want);
    CHECK(got == Approx(want).margin(2e-4));  // the engines' rest poses agree to 0.1 mm
    // A running minimum: exact below the bound, at least the bound above it.
    CHECK(gap.distance(states, t, got + 0.01) == got);
    CHECK(gap.distance(states, t, got * 0.5) >= got * 0.5);
    if (want > 0.005) ++exercised;
  }
  CHECK(exercised >= 4);
}

TEST_CASE(
    "the tracked hand-target gap equals the full running minimum at a fraction of the GJK runs",
    "[backend][experiment]") {
  // The hand's readout moved rigidly toward a target step by step (turning as it goes) with
  // every pad cube jittered on top (a lattice deforming): HandGap::track gives the running
  // minimum bit for bit as HandGap::distance does, with most parts skipped; a new target
  // pose forgets the remembered bounds and is still exact.
  const std::string backend = GENERATE(from_range(backends_under_test()));
  const RestingHand hand(backend);
  const auto& [arm_model, world, arm, pads, target] = hand;
  HandGap gap = HandGap::create(arm, pads, target.shape());
  physics::BodyStates rest;
  world->read_body_states(rest);
  const physics::Vec3 palm = rest.position_of(arm.palm_body().index);
  const physics::Quat across = physics::axis_angle(physics::Vec3::UnitZ(), M_PI / 2);
  std::vector<bool> is_cube(rest.size(), false);
  for (const body::Pad& pad : pads.pads())
    for (const physics::BodyId c : pad.cubes) is_cube[c.index] = true;

  Rng rng(20261223);
  for (const physics::Vec3& off :
       {physics::Vec3(0.02, 0.0, -0.12), physics::Vec3(0.1, 0.08, -0.05)}) {
    const physics::Pose t{palm + off, across};
    physics::BodyStates states = rest;
    double full = gap.distance(states, t), tracked = gap.track(states, t);
    REQUIRE(tracked == full);
    const std::uint64_t runs_before = gap.tracked_gjk_runs();
    const int steps = 400;
    // Toward the target by 80 % of the first gap in all (never touching: the gap shrinks by
    // no more than the hand moves), turning 0.05 degrees a step about the palm.
    const double stride = 0.8 * full / steps;
    int improved = 0;
    for (int k = 1; k <= steps; ++k) {
      const physics::Quat turn =
          physics::axis_angle(physics::Vec3(0.3, 1, 0.2).normalized(), 0.05 * M_PI / 180 * k);
      const physics::Vec3 shift = off.normalized() * stride * k;
      for (std::size_t b = 0; b < rest.size(); ++b) {
        physics::Vec3 p = palm + shift + turn * (rest.position_of(b) - palm);
        if (is_cube[b])
          p += 2e-4 * physics::Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
        states.set(b, p, turn * rest.orientation_of(b), physics::Vec3::Zero(),
                   physics::Vec3::Zero());
      }
      const double f = gap.distance(states, t, full);
      const double g = gap.track(states, t, tracked);
      INFO(backend << ": step " << k << ": tracked " << g << " m, full " << f << " m");
      REQUIRE(g == f);
      if (f < full) ++improved;
      full = f;
      tracked = g;
    }
    const double runs = double(gap.tracked_gjk_runs() - runs_before) / steps;
    INFO(backend << ": " << runs << " GJK runs a step of " << gap.part_count() << " parts; gap "
                 << full << " m, improved on " << improved << " steps");
    CHECK(improved > steps / 4);  // the hand did approach: the minimum kept moving
    CHECK(full > 0);
    // Without the remembered bounds (spheres alone) it was 21-28 runs a step; with them 1.4-1.7.
    CHECK(runs < 0.1 * double(gap.part_count()));
  }
}

TEST_CASE("a trial's world gets the backend's solver iterations unless the config sets them",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  auto arm = default_arm();
  CHECK(TrialConfig{}.world.solver_iterations == 0);  // left to the backend
  const auto setup = TrialSetup::create(default_registry(), backend, arm);
  CHECK(setup.config.world.solver_iterations ==
        default_solver_iterations(default_registry(), backend));
  CHECK(default_solver_iterations(default_registry(), backend) == (backend == "bullet" ? 30 : 20));
  TrialConfig tc;
  tc.world.solver_iterations = 7;
  const auto seven =
      TrialSetup::create(default_registry(), backend, arm, scene::TargetSpec{}, {}, tc);
  CHECK(seven.config.world.solver_iterations == 7);
  tc.world.solver_iterations = -1;
  CHECK_THROWS_WITH(
      TrialSetup::create(default_registry(), backend, arm, scene::TargetSpec{}, {}, tc),
      Catch::Contains("TrialConfig.world.solver_iterations"));
}

TEST_CASE("a trial reaching to the target's own motor state touches it", "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  auto arm = default_arm();
  const auto setup = TrialSetup::create(default_registry(), backend, arm);
  const scene::TargetSample where = first_target(arm);
  const Eigen::Vector3d own = where.motor_state.head<3>();
  const TrialResult r = run_trial(setup, where, [&](const Eigen::Vector3d&) { return own; });
  INFO(backend << ": end " << to_string(r.end) << ", best reward " << r.best_reward << " at "
               << r.best_time << " s, closest " << r.closest_distance * 100 << " cm");
  REQUIRE(r.seen);
  CHECK(r.end == TrialEnd::touched);
  CHECK(r.touched);
  CHECK(r.best_reward > 0);
  CHECK(r.best_reward < 1);  // a touch grade: no opposition bonus in Stage 1
  CHECK(r.goal.isApprox(own));
  // The logged joint angles are those of the touching frame: there the hand point lies
  // within the target's reach (its bounding radius plus the hand's half-size).
  body::MotorState q = arm->spec().rest;
  q.head<3>() = r.best_joints;
  const physics::Vec3 hand =
      arm->link_poses(q)[arm->palm()].transform_point(setup.config.hand_point);
  CHECK((hand - where.position).norm() < setup.target.bounding_radius() + 0.1);
  CHECK(r.best_time > 0);
  CHECK(r.best_time <= r.duration);
  // The target where that frame found it: pushed no further than the trial's largest shove.
  CHECK(r.best_target_position != physics::Vec3::Zero());
  CHECK((r.best_target_position - where.position).norm() <= r.target_max_shift + 1e-12);
  // And where the retina would see it there: near the presented location (a small shove).
  CHECK(r.best_retina_location != Eigen::Vector3d::Zero());
  CHECK((r.best_retina_location - r.retina_location).norm() < 0.2);
  CHECK(r.closest_distance == 0);  // the hand-target gap: touching
  CHECK(r.closest_point_distance > 0);
  CHECK(r.closest_point_distance < 0.15);
  WARN(backend << ": own-motor-state reach touched at " << r.best_time << " s, reward "
               << r.best_reward << " (" << r.best_total_touch << " N), hand point "
               << (hand - where.position).norm() * 100 << " cm from the target (closest "
               << r.closest_point_distance * 100 << " cm), target shifted "
               << r.target_max_shift * 100 << " cm, " << r.wall_time << " s wall (" << r.build_time
               << " s building the world)");
  // The trial's wall clock by phase: a Stage 1 trial has only the build and the reach.
  const TrialCost& c = r.cost;
  CHECK(c.build.steps == 0);
  CHECK(c.build.engine == 0);
  CHECK(c.reach.steps == r.steps);
  CHECK(c.reach.engine > 0);
  CHECK(c.reach.engine <= c.reach.wall);
  CHECK(c.build.wall + c.reach.wall <= r.wall_time);
  CHECK((c.close.wall == 0 && c.test.wall == 0 && c.close.steps == 0 && c.test.steps == 0));
}

TEST_CASE("a cancelled trial stops before its next step", "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  auto arm = default_arm();
  const auto setup = TrialSetup::create(default_registry(), backend, arm);
  const scene::TargetSample where = first_target(arm);
  const Eigen::Vector3d own = where.motor_state.head<3>();
  auto goal = [&](const Eigen::Vector3d&) { return own; };
  const std::atomic<bool> go{false}, stop{true};
  // Not cancelled: the reach runs (it touches, as above); cancelled from the start: no step.
  CHECK(run_trial(setup, where, goal, &go).steps > 0);
  CHECK(run_trial(setup, where, goal, &stop).steps == 0);
  CHECK(!run_trial(setup, where, goal, &stop).touched);
  const GraspTrialConfig gc;
  auto none = [](const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
  CHECK(run_grasp_trial(setup, gc, where, goal, none, &go).reach.steps > 0);
  const GraspTrialResult g = run_grasp_trial(setup, gc, where, goal, none, &stop);
  CHECK(g.reach.steps == 0);
  CHECK(!g.reflex_triggered);
  CHECK(!g.tested);
}

TEST_CASE("a reach whose goal ramp rounds past a joint's end still runs", "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  // From this rest pitch, the ramp's last value rest + 1 * (1.6 - rest) is 1.6000000000000003:
  // past the pitch's upper end, which ArmController::set_goal refuses (tests_experiment, "a
  // ramp ending on a joint's end ..."). The trials give ramp values to set_goal_clamped.
  body::ArmSpec spec;
  spec.rest[1] = -0.4256193943663534;
  REQUIRE(spec.rest[1] + 1.0 * (spec.ranges[1].upper - spec.rest[1]) > spec.ranges[1].upper);
  const auto arm = std::make_shared<const body::ArmModel>(body::ArmModel::create(spec));
  const auto setup = TrialSetup::create(default_registry(), backend, arm);
  const scene::TargetSample where = first_target(default_arm());
  const Eigen::Vector3d goal(0.0, spec.ranges[1].upper, 1.6);
  TrialResult r;
  REQUIRE_NOTHROW(r = run_trial(setup, where, [&](const Eigen::Vector3d&) { return goal; }));
  INFO(backend << ": end " << to_string(r.end));
  CHECK(r.end != TrialEnd::failed);
  CHECK(r.goal == goal);
  CHECK(r.final_joints[1] == Approx(spec.ranges[1].upper).margin(0.05));  // the ramp ran to it
}

TEST_CASE("a low-passed reward moves the best frame from the impact into the press",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  auto arm = default_arm();
  const scene::TargetSample where = first_target(arm);
  const Eigen::Vector3d own = where.motor_state.head<3>();
  TrialConfig raw;
  raw.touch_window = 0.3;
  TrialConfig slow = raw;
  slow.reward_time_constant = 1.0;
  auto run = [&](const TrialConfig& tc) {
    const auto setup =
        TrialSetup::create(default_registry(), backend, arm, scene::TargetSpec{}, {}, tc);
    return run_trial(setup, where, [&](const Eigen::Vector3d&) { return own; });
  };
  const TrialResult a = run(raw), b = run(slow);
  INFO(backend << ": best frame " << a.best_time - a.first_touch_time << " s after the first touch "
               << "(raw), " << b.best_time - b.first_touch_time << " s (low-passed)");
  REQUIRE(a.touched);
  REQUIRE(b.touched);
  // The reward does not act on the physics: the same reach, the same first touch.
  CHECK(b.first_touch_time == a.first_touch_time);
  CHECK(b.steps == a.steps);
  // The low-passed reward peaks later in the press, and never above the raw one.
  CHECK(b.best_time > a.best_time);
  CHECK(b.best_time - b.first_touch_time > 0.1);
  CHECK(b.best_reward <= a.best_reward);
  CHECK(b.best_joints != a.best_joints);
  slow.reward_time_constant = -1;
  CHECK_THROWS_WITH(run(slow), Catch::Contains("TrialConfig.reward_time_constant"));
}

TEST_CASE("a goal extension carries the reach on past a goal short of the target",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  auto arm = default_arm();
  const scene::TargetSample where = first_target(arm);
  // A goal 0.5 rad short of the target's own motor state, on the line from rest through it:
  // a reach that stops there stays clear of the target.
  const Eigen::Vector3d rest = arm->spec().rest.head<3>();
  const Eigen::Vector3d own = where.motor_state.head<3>();
  const Eigen::Vector3d dir = (own - rest).normalized();
  const Eigen::Vector3d shy = own - 0.5 * dir;
  auto run = [&](double extension) {
    TrialConfig tc;
    tc.goal_extension = extension;
    const auto setup =
        TrialSetup::create(default_registry(), backend, arm, scene::TargetSpec{}, {}, tc);
    return run_trial(setup, where, [&](const Eigen::Vector3d&) { return shy; });
  };
  const TrialResult plain = run(0.0), carried = run(0.5);
  INFO(backend << ": gap " << plain.closest_distance * 100 << " cm plain, "
               << carried.closest_distance * 100 << " cm carried on");
  WARN(backend << ": a goal 0.5 rad short: gap " << plain.closest_distance * 100
               << " cm; carried on 0.5 rad: gap " << carried.closest_distance * 100
               << " cm, touched at " << carried.first_touch_time << " s");
  // The goal logged is the provider's; the PID's goal lies 0.5 rad further on, clamped.
  CHECK(plain.goal.isApprox(shy));
  CHECK(carried.goal.isApprox(shy));
  CHECK(plain.reach_goal.isApprox(shy));
  Eigen::Vector3d expected = shy + 0.5 * dir;
  for (int k = 0; k < 3; ++k) expected[k] = arm->spec().ranges[k].clamp(expected[k]);
  CHECK(carried.reach_goal.isApprox(expected));
  CHECK((carried.reach_goal - shy).norm() > 0.1);
  // The short reach misses; carried on, it touches.
  CHECK_FALSE(plain.touched);
  CHECK(plain.closest_distance > 0.01);
  CHECK(carried.touched);
  CHECK(carried.closest_distance == 0);
  TrialConfig bad;
  bad.goal_extension = 1.5;
  CHECK_THROWS_WITH(
      TrialSetup::create(default_registry(), backend, arm, scene::TargetSpec{}, {}, bad),
      Catch::Contains("TrialConfig.goal_extension"));
}

TEST_CASE("a trial reaching away from the target does not touch and gives no training item",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  auto arm = default_arm();
  TrialConfig tc;
  tc.timeout = 1.5;
  const auto setup = TrialSetup::create(default_registry(), backend, arm, scene::TargetSpec{},
                                        vision::RetinaSpec{}, tc);
  const auto sampler = scene::TargetSampler::create(arm);
  auto stream = scene::TargetStream::training(12);
  scene::TargetSample where = sampler.draw(stream);
  while (where.motor_state[0] < 0.4) where = sampler.draw(stream);  // a target on the left
  // A goal on the far right, at the target's own height and reach.
  const Eigen::Vector3d far(-1.0, where.motor_state[1], where.motor_state[2]);
  const TrialResult r = run_trial(setup, where, [&](const Eigen::Vector3d&) { return far; });
  INFO(backend << ": end " << to_string(r.end) << ", gap " << r.closest_distance * 100
               << " cm, hand point " << r.closest_point_distance * 100 << " cm");
  WARN(backend << ": far reach: gap " << r.closest_distance * 100 << " cm, hand point "
               << r.closest_point_distance * 100 << " cm, target shifted "
               << r.target_max_shift * 100 << " cm");
  CHECK_FALSE(r.touched);
  CHECK(r.best_reward == 0);
  CHECK(r.end != TrialEnd::touched);
  CHECK(r.end != TrialEnd::failed);
  CHECK(r.closest_distance > 0.05);  // the gap: the hand stays well clear of the target
  CHECK(r.closest_point_distance > 0.1);
  CHECK(r.closest_point_distance >= r.closest_distance);

  // In Stage 1 no touch means no item: a trial is logged only when it touched.
  Stage1Config c = short_stage1();
  c.trials = 1;
  c.noise = learn::AnnealingConfig{learn::AnnealingShape::Constant, 0.0, 0.0, 60, 300};
  Stage1 s = Stage1::create(c, default_registry(), backend);
  const TrialResult t = s.run_trial();
  CHECK(s.buffer().size() == (t.touched ? 1u : 0u));
  CHECK(s.rewarded_trials() == (t.touched ? 1 : 0));
}

TEST_CASE("a short Stage 1 learns from touches and is bit-for-bit reproducible",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  const auto t0 = std::chrono::steady_clock::now();
  const Stage1Config c = short_stage1();
  Stage1 a = Stage1::create(c, default_registry(), backend);
  const std::string before = a.network().to_bytes();
  const Stage1Report ra = a.run();
  Stage1 b = Stage1::create(c, default_registry(), backend);
  const Stage1Report rb = b.run();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  INFO(backend << ": " << ra.rewarded_trials << " of " << ra.trials << " trials touched");
  CHECK(ra.trials == c.trials);
  CHECK(ra.failed_trials <= ra.trials / 2);  // torn pads on impact: counted, never learnt
  REQUIRE(ra.rewarded_trials > 0);           // the seed's early, noisy reaches touch now and then
  CHECK(a.buffer().size() == std::size_t(ra.rewarded_trials));
  CHECK(a.network().to_bytes() != before);  // learning changed the network
  {  // Items pair the presented location with the best frame's joints.
    Stage1 st = Stage1::create(c, default_registry(), backend);
    TrialResult t;
    for (int i = 0; i < c.trials && !t.touched; ++i) t = st.run_trial();
    REQUIRE(st.buffer().size() == 1);
    CHECK(Eigen::Vector3d(st.buffer()[0].input.head<3>()) == t.retina_location);
  }
  // Twice from the same (config, backend, seed): the same numbers to the last bit.
  CHECK(a.network().to_bytes() == b.network().to_bytes());
  CHECK(ra.rewarded_trials == rb.rewarded_trials);
  REQUIRE(ra.curve.size() == rb.curve.size());
  CHECK(ra.curve.size() == 3);  // before, at 8 and at 16 trials
  for (std::size_t i = 0; i < ra.curve.size(); ++i)
    CHECK(ra.curve[i].rmse_cm == rb.curve[i].rmse_cm);
  const auto& ea = ra.final_evaluation;
  const auto& eb = rb.final_evaluation;
  REQUIRE(ea.results.size() == 4);
  CHECK(ea.touched == eb.touched);
  for (std::size_t i = 0; i < ea.results.size(); ++i) {
    CHECK(ea.results[i].closest_distance == eb.results[i].closest_distance);
    CHECK(ea.results[i].goal == eb.results[i].goal);
  }
  // Evaluation on one thread gives what two threads gave.
  const Evaluation one = a.evaluate(a.held_out_targets(4), 1);
  for (std::size_t i = 0; i < ea.results.size(); ++i)
    CHECK(one.results[i].closest_distance == ea.results[i].closest_distance);
  WARN(backend << ": short Stage 1 (" << c.trials << " trials, " << ra.rewarded_trials
               << " touched) twice + a re-evaluation in " << wall << " s; final rmse " << ea.rmse_cm
               << " cm");
}

TEST_CASE("Stage 1 trials run several at a time give the numbers of one at a time",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  Stage1Config c = short_stage1();
  c.threads = 1;
  Stage1 plain = Stage1::create(c, default_registry(), backend);
  std::vector<TrialResult> want;
  while (plain.trials_done() < c.trials) want.push_back(plain.run_trial());
  REQUIRE(plain.rewarded_trials() > 0);  // some trials teach, so later ones must wait for them
  for (const int threads : {2, 3}) {
    c.threads = threads;
    Stage1 s = Stage1::create(c, default_registry(), backend);
    std::vector<TrialResult> got;
    while (s.trials_done() < c.trials) {
      const int before = s.trials_done();
      // Five per call, never past a learning-curve point (every 8 trials here).
      const int n = std::min(5, s.trials_to_curve_point());
      CHECK(n == std::min({5, 8 - before % 8, c.trials - before}));
      const auto b = s.run_batch(n);
      REQUIRE(b.size() == std::size_t(n));
      got.insert(got.end(), b.begin(), b.end());
    }
    INFO(backend << " on " << threads << " threads: " << s.speculative_trials() << " started, "
                 << s.discarded_trials() << " discarded");
    CHECK(s.state_bytes() == plain.state_bytes());
    REQUIRE(got.size() == want.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      CHECK(got[i].goal == want[i].goal);
      CHECK(got[i].steps == want[i].steps);
      CHECK(got[i].best_reward == want[i].best_reward);
      CHECK(got[i].exploration_noise == want[i].exploration_noise);
    }
    CHECK(s.speculative_trials() > c.trials);  // some ran ahead of a touch and ran again
    CHECK(s.discarded_trials() == s.speculative_trials() - c.trials);
  }
}

TEST_CASE("a curriculum presents training targets near the rest pose first, then everywhere",
          "[backend][experiment]") {
  const std::string backend = backends_under_test().front();
  Stage1Config off;
  off.curriculum_trials = 0;
  Stage1Config on = off;
  on.curriculum_trials = 100;
  on.curriculum_start = 0.6;
  Stage1 plain = Stage1::create(off, default_registry(), backend);
  Stage1 shaped = Stage1::create(on, default_registry(), backend);
  const Eigen::Vector3d rest = on.arm.rest.head<3>();
  auto from_rest = [&](const scene::TargetSample& t) {
    return (t.motor_state.head<3>() - rest).norm();
  };
  // The radius grows linearly from the start to the sampler's farthest corner, then is gone.
  double far = 0;  // the sampler box's corner farthest from the rest pose
  const auto& box = on.sampler.motor_ranges;
  for (double a : {box[0].lower, box[0].upper})
    for (double b : {box[1].lower, box[1].upper})
      for (double e : {box[2].lower, box[2].upper})
        far = std::max(far, (Eigen::Vector3d(a, b, e) - rest).norm());
  CHECK(shaped.curriculum_radius(0) == Approx(0.6));
  CHECK(shaped.curriculum_radius(50) == Approx(0.6 + 0.5 * (far - 0.6)));
  CHECK(std::isinf(shaped.curriculum_radius(100)));
  CHECK(std::isinf(plain.curriculum_radius(0)));
  double near_sum = 0, plain_sum = 0;
  for (int i = 0; i < 100; ++i) {
    const scene::TargetSample& t = shaped.training_target(i);
    INFO("trial " << i);
    CHECK(from_rest(t) <= shaped.curriculum_radius(i));
    CHECK(shaped.sampler().in_set(t.position, scene::TargetSet::training));
    if (i < 20) near_sum += from_rest(t), plain_sum += from_rest(plain.training_target(i));
  }
  CHECK(near_sum < 0.75 * plain_sum);  // the first 20 lie nearer the rest pose
  // The held-out targets do not change, and a checkpoint's redraw gives the same targets.
  const auto ha = plain.held_out_targets(10), hb = shaped.held_out_targets(10);
  for (int i = 0; i < 10; ++i) CHECK(ha[std::size_t(i)].position == hb[std::size_t(i)].position);
  Stage1 again = Stage1::create(on, default_registry(), backend);
  again.restore(shaped.state_bytes(), "test");
  for (int i : {0, 37, 99, 120})
    CHECK(again.training_target(i).position == shaped.training_target(i).position);
  // A start radius no target can meet is refused at creation, naming the field.
  Stage1Config tight = on;
  tight.curriculum_start = 1e-4;
  CHECK_THROWS_WITH(Stage1::create(tight, default_registry(), backend),
                    Catch::Contains("Stage1Config.curriculum_start"));
}

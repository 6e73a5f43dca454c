// The Stage 2 trial on every backend: the perturbation is applied and removed, the reflex
// closes the hand, and the grasp test runs. How often grasps happen is a study:
// `graspling study ceiling` (docs/experiment.md).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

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

TEST_CASE("a Stage 2 trial applies its perturbation, removes it, and a grasp can follow",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  auto arm = default_arm();
  const auto setup = TrialSetup::create(default_registry(), backend, arm);
  const auto sampler = scene::TargetSampler::create(arm);
  auto stream = scene::TargetStream::training(5);
  const auto targets = sampler.draw(stream, 12);
  const GraspTrialConfig gc;
  const double dt = setup.config.world.time_step;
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
        // The best frame is the hand closed on the target (close_time after the reflex, not
        // the end of the grasp test), which it had shoved a little: where the target then
        // was (the shift recorded when the hand had closed), and where the retina saw it there.
        CHECK(r.reach.best_time == Approx(r.reflex_time + gc.close_time).margin(1.5 * dt));
        CHECK(r.reach.best_time < double(r.reach.steps) * dt - gc.test.settle_time);
        CHECK((r.reach.best_target_position - where.position).norm() ==
              Approx(r.target_shift_closed).margin(1e-12));
        CHECK(r.target_shift_closed > 0);
        CHECK(r.target_shift_closed < 0.15);
        CHECK(r.reach.best_retina_location != r.reach.retina_location);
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
Stage1 untrained_stage1_near(const std::string& backend, double goal_extension = -1,
                             double elbow_rest_offset = 0) {
  Stage1Config c1;
  if (goal_extension >= 0) c1.trial.goal_extension = goal_extension;
  c1.trials = 0;
  c1.seed = 3;
  c1.eval_targets = 1;
  c1.curve_interval = 0;
  c1.arm.rest = body::ArmSpec{}.rest;  // the region lies around this start's reaches
  c1.arm.rest[2] += elbow_rest_offset;
  c1.sampler.motor_ranges = {{{-0.15, 0.15}, {0.55, 0.85}, {1.15, 1.45}, {0.0, 0.0}}};
  c1.sampler.min_distance = 0.05;
  c1.sampler.arm_clearance = 0.05;
  c1.sampler.mean_distance = elbow_rest_offset == 0 ? 0.11 : 0.16;  // further from that start
  return Stage1::create(c1, default_registry(), backend);
}

// A Stage 2 in which any touch trains both networks, with noisy, short reaches that touch
// often in the region above.
Stage2Config learning_stage2(int trials) {
  Stage2Config c2;
  c2.trials = trials;
  c2.reach_phase = 0;  // one part: both networks may learn in every trial
  c2.min_reward = 1e-6;
  c2.reach_min_reward = 0;
  c2.reach_noise = 0.25;
  c2.trial.removal_timeout = 0.5;
  return c2;
}

}  // namespace

TEST_CASE("by default the reach network learns in Stage 2 from stable grasps only",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  Stage1 s1 = untrained_stage1_near(backend);
  Stage2Config c2;
  CHECK(c2.reach_min_reward == s1.setup().config.reward.stable_reward);
  c2.trials = 8;
  c2.reach_phase = 0;    // one part: both networks may learn in every trial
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
  const Stage2Config c2 = learning_stage2(16);  // a few trials surely learn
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

TEST_CASE("the perturbation network learns at train.learning_rate times learning_rate_factor",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  Stage1 s1 = untrained_stage1_near(backend);
  auto run = [&](double rate, const learn::AnnealingConfig& factor) {
    Stage2Config c = learning_stage2(6);
    c.train.learning_rate = rate;
    c.learning_rate_factor = factor;
    Stage2 s = Stage2::create(c, s1);
    std::vector<int> rewarded;
    while (s.trials_done() < c.trials)
      if (s.run_trial().reward >= c.min_reward) rewarded.push_back(s.trials_done() - 1);
    return std::make_tuple(s.state_bytes(), rewarded, s);
  };
  learn::AnnealingConfig half;
  half.shape = learn::AnnealingShape::Constant;
  half.initial = 0.5;
  learn::AnnealingConfig decay;
  decay.shape = learn::AnnealingShape::Exponential;
  decay.initial = 1.0;
  decay.final_value = 0.1;
  decay.time_constant = 2.0;
  const auto [plain, plain_rewarded, plain_stage] = run(0.1, Stage2Config{}.learning_rate_factor);
  const auto [halved, halved_rewarded, halved_stage] = run(0.2, half);
  const auto [decayed, decayed_rewarded, decayed_stage] = run(0.1, decay);
  INFO(backend << ": " << plain_rewarded.size() << " of 6 trials taught the perturbation network");
  // 0.2 x 0.5 is 0.1 to the bit: the same learning.
  CHECK(halved == plain);
  CHECK(plain_stage.learning_rate_at(5) == 0.1);
  CHECK(halved_stage.learning_rate_at(5) == 0.1);
  // The decay: the factor's start at trial 0, then lower; once a later trial has taught, the
  // networks part.
  CHECK(decayed_stage.learning_rate_at(0) == 0.1);
  CHECK(decayed_stage.learning_rate_at(4) == Approx(0.1 * (0.1 + 0.9 * std::exp(-2.0))));
  REQUIRE(std::any_of(plain_rewarded.begin(), plain_rewarded.end(), [](int i) { return i > 0; }));
  CHECK(decayed != plain);
}

TEST_CASE("Stage 2 batches learn in trial order and give the same numbers on any thread count",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  Stage1 s1 = untrained_stage1_near(backend);
  const Stage2Config c2 = learning_stage2(5);  // the batch's learning shows
  auto run = [&](int batch, int threads, bool resume_after_first) {
    Stage2Config c = c2;
    c.batch = batch;
    c.threads = threads;
    Stage2 s = Stage2::create(c, s1);
    std::vector<GraspTrialResult> all;
    std::vector<std::size_t> sizes;
    while (s.trials_done() < c.trials) {
      const auto b = s.run_batch();
      sizes.push_back(b.size());
      all.insert(all.end(), b.begin(), b.end());
      if (resume_after_first && sizes.size() == 1) {
        Stage2 copy = Stage2::create(c, s1);
        copy.restore(s.state_bytes(), "memory");
        s = std::move(copy);
      }
    }
    return std::make_tuple(all, sizes, s.state_bytes());
  };
  const auto [one, one_sizes, one_state] = run(1, 1, false);
  const auto [b1, b1_sizes, b1_state] = run(2, 1, false);
  const auto [b2, b2_sizes, b2_state] = run(2, 2, true);
  INFO(backend);
  CHECK(one_sizes == std::vector<std::size_t>{1, 1, 1, 1, 1});
  CHECK(b1_sizes == std::vector<std::size_t>{2, 2, 1});
  CHECK(b2_sizes == b1_sizes);
  // Threads and a resume change nothing.
  CHECK(b1_state == b2_state);
  REQUIRE(b1.size() == 5);
  for (std::size_t i = 0; i < 5; ++i) {
    CHECK(b1[i].perturbation == b2[i].perturbation);
    CHECK(b1[i].reach.steps == b2[i].reach.steps);
  }
  // A batch's first trial is the same as learning after every trial; its second has not
  // learnt from the first, so once a trial has taught something the runs part.
  CHECK(b1[0].perturbation == one[0].perturbation);
  CHECK(b1[0].reach.steps == one[0].reach.steps);
  // Trials 0 and 2 open a batch of two; one of them touched, so its partner differs.
  REQUIRE((one[0].reward > 0 || one[2].reward > 0));
  CHECK(b1_state != one_state);
  // Batch size 1 through run_batch is run_trial.
  Stage2 s = Stage2::create(c2, s1);
  for (int i = 0; i < c2.trials; ++i) s.run_trial();
  CHECK(s.state_bytes() == one_state);
}

TEST_CASE("Stage 2 one trial at a time on several threads gives the numbers of one thread",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  Stage1 s1 = untrained_stage1_near(backend);
  Stage2Config c2 = learning_stage2(8);  // every touch teaches: some trials learn, some not
  c2.threads = 1;
  Stage2 plain = Stage2::create(c2, s1);
  std::vector<GraspTrialResult> want;
  while (plain.trials_done() < c2.trials) want.push_back(plain.run_trial());
  for (const int threads : {2, 3}) {
    for (const bool resume : {false, true}) {
      Stage2Config c = c2;
      c.threads = threads;
      Stage2 s = Stage2::create(c, s1);
      std::vector<GraspTrialResult> got;
      std::vector<std::size_t> sizes;
      int discarded = 0;
      while (s.trials_done() < c.trials) {
        const int before = s.trials_done();
        const auto b = s.run_batch(3);
        // Three trials per call, fewer at the end.
        REQUIRE(b.size() == std::size_t(std::min(3, c.trials - before)));
        sizes.push_back(b.size());
        got.insert(got.end(), b.begin(), b.end());
        if (resume && sizes.size() == 2) {
          discarded += s.discarded_trials();
          Stage2 copy = Stage2::create(c, s1);
          copy.restore(s.state_bytes(), "memory");
          CHECK(copy.discarded_trials() == 0);
          s = std::move(copy);
        }
      }
      discarded += s.discarded_trials();
      INFO(backend << " on " << threads << " threads" << (resume ? ", resumed" : "") << ": "
                   << sizes.size() << " calls, " << discarded << " trials discarded");
      CHECK(s.state_bytes() == plain.state_bytes());
      REQUIRE(got.size() == want.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        CHECK(got[i].perturbation == want[i].perturbation);
        CHECK(got[i].reach.goal == want[i].reach.goal);
        CHECK(got[i].reach.steps == want[i].reach.steps);
        CHECK(got[i].reward == want[i].reward);
      }
      // Trials that taught cancelled or discarded some that ran beside them.
      CHECK(discarded > 0);
    }
  }
}

TEST_CASE("Stage 2's reach network learns the held state, or the goal that extends to it",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  // A start 0.3 rad of elbow away, so the touches come on the way, away from rest.
  Stage1 s1 = untrained_stage1_near(backend, -1, 0.3);
  Stage2Config c2 = learning_stage2(12);  // every touch trains the reach network
  const double e = s1.setup().config.goal_extension;
  REQUIRE(e > 0);
  const Eigen::Vector3d rest = s1.setup().arm->spec().rest.head<3>();
  for (const ReachTarget target : {ReachTarget::held, ReachTarget::unextended}) {
    c2.reach_target = target;
    Stage2 s2 = Stage2::create(c2, s1);
    const std::size_t before = s2.reach_buffer().size();
    GraspTrialResult r;
    while (s2.trials_done() < c2.trials && s2.reach_buffer().size() == before) r = s2.run_trial();
    INFO(backend << ", " << to_string(target) << ": " << s2.trials_done() << " trials");
    REQUIRE(s2.reach_buffer().size() == before + 1);
    const learn::TrainingItem& item = s2.reach_buffer()[s2.reach_buffer().size() - 1];
    // Paired with where the retina saw the target in that frame (reach_location at_frame).
    CHECK(item.input == r.reach.best_retina_location);
    const Eigen::Vector3d q = r.reach.best_joints;
    INFO("held state " << (q - rest).norm() << " rad from rest");
    REQUIRE((q - rest).norm() > e);
    if (target == ReachTarget::held) {
      CHECK(item.target == q);
    } else {
      // Back along the line from rest by the extension: extended again, it is the held state.
      const Eigen::Vector3d g = item.target;
      CHECK((g - (q - e * (q - rest).normalized())).norm() < 1e-12);
      CHECK((g + e * (g - rest).normalized() - q).norm() < 1e-9);
    }
  }
}

TEST_CASE("Stage 2's reach network learns the frame it is told: held, reflex or seated",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  Stage1 s1 = untrained_stage1_near(backend, -1, 0.3);
  Stage2Config c2 = learning_stage2(16);  // every touch trains the reach network
  // The first trial is the same under every frame (the networks are as created); each frame
  // learns its own state of it.
  std::map<ReachFrame, Eigen::Vector3d> learnt;
  for (const ReachFrame frame : {ReachFrame::held, ReachFrame::reflex, ReachFrame::seated}) {
    c2.reach_frame = frame;
    Stage2 s2 = Stage2::create(c2, s1);
    const GraspTrialResult r = s2.run_trial();
    INFO(backend << ", " << to_string(frame) << ": " << outcome(r) << ", seated " << r.seated);
    REQUIRE((r.reward > 0 && r.reflex_triggered && r.seated));
    REQUIRE(s2.reach_buffer().size() == 1);
    learnt[frame] = s2.reach_buffer()[0].target;
    CHECK(r.seated_time >= 0);
    if (frame == ReachFrame::held) CHECK(learnt[frame] == r.reach.best_joints);
    if (frame == ReachFrame::reflex) CHECK(learnt[frame] == r.reflex_joints);
    if (frame == ReachFrame::seated) CHECK(learnt[frame] == r.seated_joints);
  }
  INFO(backend);
  CHECK(learnt[ReachFrame::held] != learnt[ReachFrame::reflex]);
  CHECK(learnt[ReachFrame::held] != learnt[ReachFrame::seated]);

  // With the seated frame, a touch whose palm never felt the target teaches the reach nothing.
  c2.reach_frame = ReachFrame::seated;
  Stage2 s2 = Stage2::create(c2, s1);
  int unseated = 0, seated = 0;
  while (s2.trials_done() < c2.trials) {
    const std::size_t before = s2.reach_buffer().size();
    const GraspTrialResult r = s2.run_trial();
    INFO(backend << " trial " << s2.trials_done() - 1 << ": " << outcome(r) << ", seated "
                 << r.seated);
    if (!r.reflex_triggered) CHECK(r.reflex_joints.isZero());
    if (!r.seated) CHECK((r.seated_joints.isZero() && r.seated_time == -1));
    if (r.reward <= 0) continue;
    CHECK(s2.reach_buffer().size() == before + (r.seated ? 1 : 0));
    ++(r.seated ? seated : unseated);
  }
  INFO(backend << ": " << seated << " seated touches, " << unseated << " not");
  CHECK(seated > 0);
  CHECK(unseated > 0);
}

TEST_CASE("Stage 2's reach network pairs each frame's state with where the target was then",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  Stage1 s1 = untrained_stage1_near(backend, -1, 0.3);
  Stage2Config c2 = learning_stage2(16);  // every touch trains the reach network
  c2.reach_location = ReachLocation::at_frame;
  for (const ReachFrame frame : {ReachFrame::held, ReachFrame::reflex, ReachFrame::seated}) {
    c2.reach_frame = frame;
    Stage2 s2 = Stage2::create(c2, s1);
    const GraspTrialResult r = s2.run_trial();
    INFO(backend << ", " << to_string(frame) << ": " << outcome(r));
    REQUIRE((r.reward > 0 && r.reflex_triggered && r.seated));
    REQUIRE(s2.reach_buffer().size() == 1);
    const Eigen::Vector3d& learnt = s2.reach_buffer()[0].input;
    const Eigen::Vector3d& seen = frame == ReachFrame::held     ? r.reach.best_retina_location
                                  : frame == ReachFrame::reflex ? r.reflex_location
                                                                : r.seated_location;
    CHECK(learnt == seen);
    // The hand had met (and, by the held frame, shoved) the softly held target: the retina saw
    // it elsewhere than where it was presented, but not far.
    CHECK(seen != r.reach.retina_location);
    CHECK((seen - r.reach.retina_location).norm() < 0.2);
  }
  // The presented location (as Stage 1 pairs them) whatever the frame.
  c2.reach_location = ReachLocation::presented;
  c2.reach_frame = ReachFrame::seated;
  Stage2 s2 = Stage2::create(c2, s1);
  const GraspTrialResult r = s2.run_trial();
  REQUIRE(s2.reach_buffer().size() == 1);
  CHECK(s2.reach_buffer()[0].input == r.reach.retina_location);
}

TEST_CASE("Stage 2's perturbation items follow the reach network's goals when told to",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  Stage1 s1 = untrained_stage1_near(backend, -1, 0.3);
  Stage2Config c2 = learning_stage2(6);  // every touch trains both networks
  // The same trials under both inputs: the first trial is the same (networks as created).
  Stage2 logged = Stage2::create(c2, s1);
  c2.perturbation_input = PerturbationInput::current_goal;
  Stage2 current = Stage2::create(c2, s1);
  const GraspTrialResult a = logged.run_trial();
  const GraspTrialResult b = current.run_trial();
  INFO(backend << ": " << outcome(a) << ", reward " << a.reward);
  REQUIRE(a.reward > 0);
  REQUIRE(b.reward == a.reward);
  REQUIRE(logged.perturbation_buffer().size() == 1);
  REQUIRE(current.perturbation_buffer().size() == 1);
  // By default the item is the trial's goal; with current_goal, where its target was seen...
  CHECK(logged.perturbation_buffer()[0].input == a.reach.goal);
  CHECK(current.perturbation_buffer()[0].input == b.reach.retina_location);
  CHECK(current.perturbation_buffer()[0].target == logged.perturbation_buffer()[0].target);
  // ...which the network learns for the goal the reach network, having learnt from this
  // trial too, now gives there: another goal than the trial's.
  const Eigen::Vector3d now = current.reach_network().goal(b.reach.retina_location);
  REQUIRE((now - b.reach.goal).norm() > 1e-6);
  const learn::TrainingBuffer mapped = current.perturbation_items();
  REQUIRE(mapped.size() == 1);
  CHECK(mapped[0].input == now);
  CHECK(mapped[0].target == current.perturbation_buffer()[0].target);
  CHECK(mapped[0].reward == current.perturbation_buffer()[0].reward);
  CHECK(logged.perturbation_items()[0].input == a.reach.goal);
  // Another trial that trains the reach network moves the mapped input with it.
  while (current.reach_buffer().size() == 1 + s1.buffer().size() && current.trials_done() < 6)
    current.run_trial();
  REQUIRE(current.reach_buffer().size() > 1 + s1.buffer().size());
  CHECK(current.perturbation_items()[0].input ==
        current.reach_network().goal(b.reach.retina_location));
  CHECK(current.perturbation_items()[0].input != now);
}

TEST_CASE("Stage 2's reach buffer starts with as many of Stage 1's newest items as it is told",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  Stage1 s1 = untrained_stage1_near(backend);
  // Stage 1 trials in the region touch often; each touch logs an item.
  for (int i = 0; i < 20 && s1.buffer().size() < 3; ++i) s1.run_trial();
  INFO(backend << ": Stage 1 logged " << s1.buffer().size() << " items");
  REQUIRE(s1.buffer().size() >= 3);
  const learn::TrainingBuffer& all = s1.buffer();
  Stage2Config c2;
  // By default every item carries over.
  {
    const Stage2 s2 = Stage2::create(c2, s1);
    REQUIRE(s2.reach_buffer().size() == all.size());
    for (std::size_t i = 0; i < all.size(); ++i) CHECK(s2.reach_buffer()[i].input == all[i].input);
  }
  // Two: the newest two, oldest first; the reach network is Stage 1's either way.
  c2.reach_stage1_items = 2;
  {
    const Stage2 s2 = Stage2::create(c2, s1);
    REQUIRE(s2.reach_buffer().size() == 2);
    CHECK(s2.reach_buffer().capacity() == all.capacity());
    CHECK(s2.reach_buffer()[0].input == all[all.size() - 2].input);
    CHECK(s2.reach_buffer()[1].target == all[all.size() - 1].target);
    CHECK(s2.reach_buffer()[1].reward == all[all.size() - 1].reward);
    CHECK(s2.reach_network().to_bytes() == s1.network().to_bytes());
  }
  c2.reach_stage1_items = 0;
  CHECK(Stage2::create(c2, s1).reach_buffer().empty());
  c2.reach_stage1_items = -1;
  CHECK_THROWS_WITH(Stage2::create(c2, s1), Catch::Contains("reach_stage1_items"));
  // A weight scales every carried item's reward, and nothing else.
  c2 = Stage2Config{};
  c2.reach_stage1_weight = 0.25;
  {
    const Stage2 s2 = Stage2::create(c2, s1);
    REQUIRE(s2.reach_buffer().size() == all.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
      CHECK(s2.reach_buffer()[i].reward == 0.25 * all[i].reward);
      CHECK(s2.reach_buffer()[i].target == all[i].target);
    }
  }
  c2.reach_stage1_weight = 1.5;
  CHECK_THROWS_WITH(Stage2::create(c2, s1), Catch::Contains("reach_stage1_weight"));
}

TEST_CASE("a two-part Stage 2: the reach network learns first, then the perturbation on its goals",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  Stage1 s1 = untrained_stage1_near(backend, -1, 0.3);
  Stage2Config c2 = learning_stage2(10);  // every touch would train both networks
  c2.reach_phase = 5;
  Stage2 s2 = Stage2::create(c2, s1);
  // The exploration schedule holds its start through the first part and restarts after it.
  const double start = c2.perturbation_noise.initial;
  for (int i = 0; i <= c2.reach_phase; ++i) CHECK(s2.noise_at(i) == start);
  CHECK(s2.noise_at(c2.reach_phase + 1) < start);
  const std::string perturb0 = s2.perturbation_network().to_bytes();
  const std::size_t reach_items0 = s2.reach_buffer().size();
  int touched_first = 0, touched_second = 0;
  std::string reach_after_first;
  while (s2.trials_done() < c2.trials) {
    const bool first = s2.trials_done() < c2.reach_phase;
    const GraspTrialResult r = s2.run_trial();
    INFO(backend << " trial " << s2.trials_done() - 1 << ": " << outcome(r));
    if (first) {
      touched_first += r.reward > 0;
      // Only the reach network learns: the perturbation buffer and network are untouched.
      CHECK(s2.perturbation_buffer().size() == 0);
      CHECK(s2.perturbation_network().to_bytes() == perturb0);
      if (s2.trials_done() == c2.reach_phase) reach_after_first = s2.reach_network().to_bytes();
    } else {
      touched_second += r.reward > 0;
      // Only the perturbation network learns, for the goals of the reach as the first part left it.
      CHECK(s2.reach_network().to_bytes() == reach_after_first);
    }
  }
  INFO(backend << ": touched " << touched_first << " then " << touched_second);
  REQUIRE(touched_first > 0);
  REQUIRE(touched_second > 0);
  CHECK(s2.reach_buffer().size() == reach_items0 + std::size_t(touched_first));
  CHECK(s2.perturbation_buffer().size() == std::size_t(touched_second));
  CHECK(s2.perturbation_network().to_bytes() != perturb0);
}

TEST_CASE("Stage 2 from the targets' own motor states: the reach network neither acts nor learns",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  Stage1 s1 = untrained_stage1_near(backend);
  Stage2Config c2 = learning_stage2(4);  // every touch would train the reach network
  c2.goal_source = GoalSource::own;
  c2.reach_noise = 0;
  Stage2 s2 = Stage2::create(c2, s1);
  const std::string reach0 = s2.reach_network().to_bytes();
  const std::size_t items0 = s2.reach_buffer().size();
  int touched = 0;
  for (int i = 0; i < c2.trials; ++i) {
    const scene::TargetSample where = s2.training_target(i);
    const GraspTrialResult r = s2.run_trial();
    INFO(backend << " trial " << i << ": " << outcome(r));
    // The goal is the target's own state (clamped into the arm's range as any goal is).
    CHECK((r.reach.goal - where.motor_state.head<3>()).norm() < 1e-12);
    touched += r.reward > 0;
  }
  INFO(backend << ": " << touched << " of " << c2.trials << " touched");
  CHECK(touched > 0);
  CHECK(s2.reach_network().to_bytes() == reach0);
  CHECK(s2.reach_buffer().size() == items0);
  // The grid too.
  const auto grid = s2.grid();
  const GraspEvaluation e = s2.evaluate({grid.front()}, false, 1);
  CHECK((e.results.front().reach.goal - grid.front().motor_state.head<3>()).norm() < 1e-12);
}

TEST_CASE("Stage 2 with its grasp tests stopped when decided learns what it learns without",
          "[backend][experiment]") {
  // Stopping a test once it cannot be stable (GraspTestConfig::stop_when_decided) changes no
  // stable grasp, so with the default rule (stable grasps teach) the networks are the same to
  // the bit and only the failed tests are shorter.
  const std::string backend = GENERATE(from_range(backends_under_test()));
  // The defaults' scene from the targets' own motor states: stable grasps, drops and
  // no-opposition closes all come within a few trials.
  Stage1Config c1;
  c1.trials = 0;
  c1.eval_targets = 1;
  c1.curve_interval = 0;
  Stage1 s1 = Stage1::create(c1, default_registry(), backend);
  struct Run {
    std::vector<GraspTrialResult> results;
    std::string reach, perturbation;
  };
  auto run = [&](bool stop) {
    Stage2Config c2;
    c2.trials = 10;
    c2.goal_source = GoalSource::own;  // the perturbation network learns from each grasp
    c2.reach_phase = 0;
    c2.trial.test.stop_when_decided = stop;
    Stage2 s2 = Stage2::create(c2, s1);
    Run r;
    while (s2.trials_done() < c2.trials) r.results.push_back(s2.run_trial());
    r.reach = s2.reach_network().to_bytes();
    r.perturbation = s2.perturbation_network().to_bytes();
    return r;
  };
  const Run full = run(false), early = run(true);
  REQUIRE(full.results.size() == early.results.size());
  int stopped = 0, tested = 0, grasped = 0;
  for (std::size_t i = 0; i < full.results.size(); ++i) {
    const GraspTrialResult &f = full.results[i], &e = early.results[i];
    INFO(backend << " trial " << i << ": " << outcome(f) << " / " << outcome(e));
    CHECK(e.grasped == f.grasped);
    CHECK(e.tested == f.tested);
    CHECK(e.perturbation == f.perturbation);
    CHECK_FALSE(f.test.stopped_early);
    tested += f.tested;
    grasped += f.grasped;
    // The wall clock by phase adds up: every step in one phase, the engine inside each.
    for (const GraspTrialResult* g : {&f, &e}) {
      const TrialCost& c = g->reach.cost;
      CHECK(c.build.steps + c.reach.steps + c.close.steps + c.test.steps == g->reach.steps);
      CHECK(c.build.wall + c.reach.wall + c.close.wall + c.test.wall <= g->reach.wall_time);
      for (const PhaseCost* p : {&c.build, &c.reach, &c.close, &c.test})
        CHECK(p->engine <= p->wall);
      CHECK((c.close.wall > 0) == g->reflex_triggered);
      CHECK(c.test.steps == std::uint64_t(g->test.steps));
      CHECK((c.test.wall > 0) == g->tested);
    }
    if (e.test.stopped_early) {
      ++stopped;
      CHECK_FALSE(e.grasped);
      CHECK(e.reach.steps < f.reach.steps);
    } else {
      CHECK(e.reach.steps == f.reach.steps);
    }
  }
  INFO(backend << ": " << tested << " tests, " << grasped << " grasps, " << stopped
               << " stopped early");
  CHECK(early.reach == full.reach);
  CHECK(early.perturbation == full.perturbation);
  CHECK(grasped >= 1);  // the networks learnt something, the same in both
  CHECK(stopped >= 1);  // and a test to stop came
}

// The reach loop Stage 1's run_trial and Stage 2's run_grasp_trial share: a handful of
// trials of each kind, digested field by field, must give the digests recorded before the two
// loops became one (where nothing changed on purpose), and the same digest when run twice.
// A change that moves these digests on purpose records the new ones here, saying why.

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <string>

#include "support/backends.hpp"

#include "graspling/backends.hpp"
#include "graspling/experiment/grasp_trial.hpp"
#include "graspling/experiment/trial.hpp"

using namespace graspling;
using namespace graspling::experiment;
using graspling::test::backends_under_test;

namespace {

// FNV-1a over the bytes of every value fed in.
struct Digest {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  void add(double v) { bytes(&v, sizeof v); }
  void add(std::uint64_t v) { bytes(&v, sizeof v); }
  void add(bool v) { add(std::uint64_t(v)); }
  void add(const Eigen::Vector3d& v) {
    for (int k = 0; k < 3; ++k) add(v[k]);
  }
  void add(const TrialResult& r) {
    add(std::uint64_t(r.end));
    add(r.steps);
    add(r.touched);
    add(r.goal);
    add(r.reach_goal);
    add(r.best_reward);
    add(r.best_joints);
    add(r.best_time);
    add(r.best_total_touch);
    add(r.first_touch_time);
    add(r.closest_distance);
    add(r.closest_joints);
    add(r.closest_point_distance);
    add(r.target_max_shift);
    add(r.final_joints);
    add(r.final_hand);
  }
  void add(const GraspTrialResult& r) {
    add(r.reach);
    add(r.perturbation);
    add(r.removal_time);
    add(r.reflex_triggered);
    add(r.reflex_time);
    add(r.opposition);
    add(r.tested);
    add(r.thumb_touch_closed);
    add(r.finger_touch_closed);
    add(r.target_shift_closed);
    add(r.max_deviation);
    add(r.grasped);
    add(r.reward);
    add(r.test.drift);
    add(r.test.max_slip);
  }
};

// The configuration the digests were recorded with, pinned here so that a change of a
// library default does not move them: the rest pose and slip threshold of that day.
TrialSetup pinned_setup(const std::string& backend) {
  body::ArmSpec spec;
  spec.rest = (body::MotorState() << 0.0, 1.0, 1.6, 0.0, 0.0).finished();
  auto arm = std::make_shared<const body::ArmModel>(body::ArmModel::create(spec));
  TrialConfig tc;
  tc.touch.slip_threshold = 0.01;
  tc.goal_extension = 0.2;
  return TrialSetup::create(default_registry(), backend, arm, {}, {}, tc);
}

std::uint64_t stage1_digest(const TrialSetup& setup) {
  const auto sampler = scene::TargetSampler::create(setup.arm);
  auto stream = scene::TargetStream::training(11);
  Digest d;
  int k = 0;
  for (const auto& where : sampler.draw(stream, 5)) {
    // The target's own motor state, then off it by growing amounts: touches and misses.
    const Eigen::Vector3d goal = where.motor_state.head<3>() + Eigen::Vector3d(0, 0.1, -0.1) * k++;
    d.add(run_trial(setup, where, [&](const Eigen::Vector3d&) { return goal; }));
  }
  return d.h;
}

struct Stage2Digest {
  std::uint64_t digest = 0;
  int reflexes = 0, tested = 0;
};

Stage2Digest stage2_digest(const TrialSetup& setup) {
  const auto sampler = scene::TargetSampler::create(setup.arm);
  auto stream = scene::TargetStream::training(5);
  const GraspTrialConfig gc;
  const Eigen::Vector3d perturbations[] = {{0, 0, 0}, {0, -0.8, -0.3}, {0.2, -0.4, 0.3}};
  Digest d;
  Stage2Digest out;
  int k = 0;
  for (const auto& where : sampler.draw(stream, 3)) {
    const Eigen::Vector3d own = where.motor_state.head<3>();
    const Eigen::Vector3d p = perturbations[k++];
    const GraspTrialResult r = run_grasp_trial(
        setup, gc, where, [&](const Eigen::Vector3d&) { return own; },
        [&](const Eigen::Vector3d&) { return p; });
    d.add(r);
    out.reflexes += r.reflex_triggered;
    out.tested += r.tested;
  }
  out.digest = d.h;
  return out;
}

}  // namespace

TEST_CASE("Stage 1 and Stage 2 trials give the recorded results bit for bit",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  // Recorded before run_trial and run_grasp_trial shared one reach loop. Bullet's Stage 2
  // digest since moved once on purpose: a stable grasp's best_time became the frame the hand
  // had closed in (it had been the end of the grasp test); ODE's trials here grasp nothing.
  // ODE's Stage 2 digest moved once on purpose too: its tested trial drops, and the grasp
  // test now stops at the step that decides it (GraspTestConfig::stop_when_decided; with it
  // false the digest is the one recorded before, 0x2365676ce953f435).
  const std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> recorded = {
      {"bullet", {0xcddb27d984e04df4ull, 0xc96e8e98905f3011ull}},
      {"ode", {0x8ed59bd5fc580c7eull, 0x47107c2f8f60ab03ull}},
  };
  const TrialSetup setup = pinned_setup(backend);
  const std::uint64_t s1 = stage1_digest(setup);
  const Stage2Digest two = stage2_digest(setup);
  const std::uint64_t s2 = two.digest;
  INFO(backend << ": Stage 1 digest 0x" << std::hex << s1 << ", Stage 2 digest 0x" << s2);
  CHECK(stage1_digest(setup) == s1);  // deterministic, run to run
  CHECK(stage2_digest(setup).digest == s2);
  // The Stage 2 trials cover the reflex and the grasp test, not only the reach.
  CHECK(two.reflexes >= 2);
  CHECK(two.tested >= 1);
  const auto it = recorded.find(backend);
  if (it != recorded.end()) {
    CHECK(s1 == it->second.first);
    CHECK(s2 == it->second.second);
  } else {
    WARN(backend << ": no digests recorded for this backend; only run-to-run determinism checked");
  }
}

TEST_CASE("a Stage 2 trial low-passes its frame rewards as Stage 1 does", "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  TrialSetup raw = pinned_setup(backend);
  TrialSetup smooth = raw;
  smooth.config.reward_time_constant = 0.3;
  const auto sampler = scene::TargetSampler::create(raw.arm);
  auto stream = scene::TargetStream::training(5);
  const GraspTrialConfig gc;
  int compared = 0;
  for (const auto& where : sampler.draw(stream, 6)) {
    const Eigen::Vector3d own = where.motor_state.head<3>();
    auto goal = [&](const Eigen::Vector3d&) { return own; };
    auto none = [](const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
    const GraspTrialResult a = run_grasp_trial(raw, gc, where, goal, none);
    const GraspTrialResult b = run_grasp_trial(smooth, gc, where, goal, none);
    INFO(backend << ": " << outcome(a) << ", best reward " << a.reach.best_reward << " raw, "
                 << b.reach.best_reward << " low-passed");
    // The filter only scores: the physics is the same step for step.
    CHECK(a.reach.steps == b.reach.steps);
    CHECK(a.reach.final_joints == b.reach.final_joints);
    if (a.reach.touched && !a.grasped && a.reach.end != TrialEnd::failed) {
      CHECK(b.reach.best_reward < a.reach.best_reward);  // a low-passed peak is lower
      ++compared;
    }
  }
  CHECK(compared >= 1);
}

// The Episode on every backend: finished as a trial it gives the trial's numbers exactly (Stage
// 1's run_trial, Stage 2's run_grasp_trial); stepped, its goal moves the arm and its readings
// are the frame's; calls its state does not allow are refused.

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "support/backends.hpp"

#include "graspling/backends.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/experiment/episode.hpp"
#include "graspling/scene/target_sampler.hpp"

using namespace graspling;
using namespace graspling::experiment;
using graspling::test::backends_under_test;

namespace {

struct Fixture {
  explicit Fixture(const std::string& backend)
      : arm(std::make_shared<const body::ArmModel>(body::ArmModel::create({}))),
        setup(std::make_shared<const TrialSetup>(
            TrialSetup::create(default_registry(), backend, arm))),
        targets([&] {
          const auto sampler = scene::TargetSampler::create(arm);
          auto stream = scene::TargetStream::training(11);
          return sampler.draw(stream, 3);
        }()) {}
  std::shared_ptr<const body::ArmModel> arm;
  std::shared_ptr<const TrialSetup> setup;
  std::vector<scene::TargetSample> targets;
};

void check_same(const TrialResult& a, const TrialResult& b) {
  CHECK(a.end == b.end);
  CHECK(a.seen == b.seen);
  CHECK(a.steps == b.steps);
  CHECK(a.touched == b.touched);
  CHECK(a.best_reward == b.best_reward);
  CHECK(a.best_joints == b.best_joints);
  CHECK(a.best_time == b.best_time);
  CHECK(a.goal == b.goal);
  CHECK(a.reach_goal == b.reach_goal);
  CHECK(a.final_joints == b.final_joints);
  CHECK(a.final_hand == b.final_hand);
  CHECK(a.closest_distance == b.closest_distance);
  CHECK(a.retina_location == b.retina_location);
  CHECK(a.final_state_hash == b.final_state_hash);
}

}  // namespace

TEST_CASE("an Episode finished as a trial gives the trial's numbers bit for bit",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  const Fixture f(backend);
  for (const auto& where : f.targets) {
    // Each target's own arm state, a little short: reaches that touch or settle.
    const Eigen::Vector3d goal = where.motor_state.head<3>() - Eigen::Vector3d(0, 0, 0.05);
    INFO(backend << " target at " << where.position.transpose());
    Episode e(f.setup, where);
    CHECK(e.seen());
    const TrialResult viaEpisode = e.reach_to_touch(goal);
    const TrialResult direct =
        run_trial(*f.setup, where, [&](const Eigen::Vector3d&) { return goal; });
    check_same(viaEpisode, direct);
    CHECK(e.over());

    const GraspTrialConfig gc;
    const Eigen::Vector3d p(0.0, -0.8, 0.3);  // from above, as the grasp trial's test does
    Episode g(f.setup, where, &gc.presenter);
    const GraspTrialResult a = g.reach_to_grasp(gc, goal, p);
    const GraspTrialResult b = run_grasp_trial(
        *f.setup, gc, where, [&](const Eigen::Vector3d&) { return goal; },
        [&](const Eigen::Vector3d&) { return p; });
    check_same(a.reach, b.reach);
    CHECK(std::string(outcome(a)) == outcome(b));
    CHECK(a.reward == b.reward);
    CHECK(a.removal_time == b.removal_time);
    CHECK(a.reflex_time == b.reflex_time);
    CHECK(a.grasped == b.grasped);
  }
}

TEST_CASE("a stepped Episode follows its goal and reads the frame", "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  const Fixture f(backend);
  Episode e(f.setup, f.targets[0]);
  const body::MotorState rest = e.motor_state();
  body::MotorState goal = rest;
  goal[1] += 0.3;  // shoulder pitch
  goal[4] = 0.5;   // half closed
  e.set_goal(goal);
  CHECK(e.goal() == goal);
  const double dt = e.time_step();
  const int steps = int(std::lround(0.6 / dt));
  for (int i = 0; i < steps; ++i) REQUIRE(e.step().ok());
  CHECK(e.steps() == std::uint64_t(steps));
  CHECK(e.time() == Approx(0.6));
  const body::MotorState q = e.motor_state();
  CHECK(std::abs(q[1] - goal[1]) < 0.1);
  CHECK(q[4] > 0.3);
  CHECK(e.motor_rate().allFinite());
  const auto& rd = e.touch().readings();
  CHECK(rd.meissner.size() == std::size_t(rd.pads * rd.links));
  CHECK(rd.pads > 0);
  CHECK(std::isfinite(e.reward().value));
  CHECK(e.whole_hand_reward() >= 0);
  CHECK(!e.over());

  SECTION("a goal beyond a joint's range is clamped; a non-finite one refused") {
    body::MotorState far = goal;
    far[2] = 100.0;
    e.set_goal(far);
    CHECK(e.goal()[2] < 100.0);
    far[0] = std::nan("");
    CHECK_THROWS_AS(e.set_goal(far), ConfigError);
  }
  SECTION("a stepped episode cannot be finished as a trial") {
    CHECK_THROWS_AS(e.reach_to_touch(goal.head<3>()), Error);
  }
  SECTION("after the grasp test the episode is over") {
    (void)e.test_grasp();
    CHECK(e.over());
    CHECK_THROWS_AS(e.step(), Error);
    CHECK_THROWS_AS(e.set_goal(goal), Error);
  }
}

TEST_CASE("a watched Episode sees every frame and gives the same trial", "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  const Fixture f(backend);
  const auto& where = f.targets[0];
  const Eigen::Vector3d goal = where.motor_state.head<3>();
  const GraspTrialConfig gc;
  Episode plain(f.setup, where, &gc.presenter);
  const GraspTrialResult a = plain.reach_to_grasp(gc, goal, Eigen::Vector3d::Zero());

  Episode watched(f.setup, where, &gc.presenter);
  const std::vector<Episode::Body> bodies = watched.bodies();
  REQUIRE(bodies.size() == watched.world().body_count());
  int pads = 0;
  for (const Episode::Body& b : bodies) {
    CHECK(watched.world().body_name(b.id) == b.name);
    CHECK(b.slot == b.id.index);
    if (b.name.find("_pad_") != std::string::npos) {
      ++pads;
      CHECK(std::holds_alternative<physics::Box>(b.shape));
    }
  }
  CHECK(pads == int(watched.touch().readings().pads) * f.setup->config.pads.cubes());
  std::vector<std::uint64_t> seen_at;
  std::vector<double> palm_z;
  watched.watch(
      [&] {
        seen_at.push_back(watched.steps());
        palm_z.push_back(watched.body_states().position_of(bodies[0].slot).z());
      },
      10);
  const GraspTrialResult b = watched.reach_to_grasp(gc, goal, Eigen::Vector3d::Zero());
  check_same(a.reach, b.reach);
  CHECK(std::string(outcome(a)) == outcome(b));
  // Every 10th controlled step, the grasp test's too (steps() counts only once the trial ends,
  // so the observer sees the world's step count through its frames).
  CHECK(seen_at.size() == std::size_t(b.reach.steps / 10));
  CHECK(a.reach.final_state_hash != 0);
  CHECK_THROWS_AS(watched.watch([] {}, 0), ConfigError);
}

TEST_CASE("the sampler rebuilds a target from its motor state", "[experiment]") {
  const auto arm = std::make_shared<const body::ArmModel>(body::ArmModel::create({}));
  const auto sampler = scene::TargetSampler::create(arm);
  auto stream = scene::TargetStream::training(3);
  for (const scene::TargetSample& t : sampler.draw(stream, 5)) {
    const scene::TargetSample again = sampler.sample_at(t.motor_state);
    CHECK(again.position == t.position);
    CHECK(again.orientation.coeffs() == t.orientation.coeffs());
    CHECK(again.distance == t.distance);
  }
  body::MotorState bad = body::MotorState::Zero();
  bad[0] = std::nan("");
  CHECK_THROWS_AS(sampler.sample_at(bad), ConfigError);
}

TEST_CASE("an Episode needs a setup", "[experiment]") {
  CHECK_THROWS_AS(Episode(nullptr, scene::TargetSample{}), ConfigError);
}

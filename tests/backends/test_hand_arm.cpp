// The hand/arm and its PID on every backend: FK agreement for held poses, and reaches to
// random goals.

#include <catch2/catch.hpp>

#include <cstdio>
#include <random>

#include "graspling/backends.hpp"
#include "graspling/body/hand_arm.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/control/reach.hpp"
#include "support/backends.hpp"

using namespace graspling;
using namespace graspling::body;
using namespace graspling::control;

namespace {
MotorState random_goal(const ArmSpec& s, std::mt19937_64& rng) {
  MotorState g;
  for (int k = 0; k < kDofs; ++k) {
    // Stay 0.05 rad (0.05 closure) inside each range, so a goal is not pressed into a stop.
    const double m = 0.05;
    std::uniform_real_distribution<double> u(s.ranges[k].lower + m, s.ranges[k].upper - m);
    g[k] = u(rng);
  }
  return g;
}
}  // namespace

TEST_CASE("the hand/arm builds with five DOFs and the simulated hand matches the FK",
          "[backend][arm]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  auto world = default_registry().create(backend, {});
  HandArm arm = HandArm::build(*world);
  CHECK(arm.joints().size() == 4 + 6);
  physics::JointStates js;
  world->read_joint_states(js);
  // Built at rest: the measured motor state is the rest pose.
  CHECK((arm.motor_state(js) - arm.model().spec().rest).norm() < 1e-9);
  ArmController ctl(arm);
  const std::vector<MotorState> poses = {
      (MotorState() << 0.0, 1.0, 1.6, 0.0, 0.0).finished(),
      (MotorState() << 0.5, 0.3, 1.0, 0.5, 0.3).finished(),
      (MotorState() << -0.6, 0.0, 0.4, -0.8, 0.8).finished(),
      (MotorState() << 0.9, -0.5, 2.0, 1.0, 0.5).finished(),
      (MotorState() << 0.0, 1.4, 0.2, 0.0, 1.0).finished(),
  };
  for (const auto& q : poses) {
    ReachResult r = run_reach(*world, arm, ctl, q);
    INFO("goal " << q.transpose());
    REQUIRE(r.status.ok());
    // Tolerance: the simulated palm centre is within 2 mm of the core's forward kinematics
    // of the measured joint angles (joint constraint error under gravity and PID torques).
    const double gap = (r.hand_position - r.hand_position_fk).norm();
    std::printf(
        "[%s] held pose (%.2f %.2f %.2f %.2f %.2f): palm vs FK %.3f mm, joint error %.4f rad\n",
        backend.c_str(), q[0], q[1], q[2], q[3], q[4], gap * 1e3, r.max_joint_error);
    CHECK(gap < 0.002);
  }
}

TEST_CASE("the PID drives the arm from rest to 20 random goals", "[backend][arm][pid]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  // The default gains, and the gains tune-pid found for this backend (tuned on other goals:
  // the tuning stream's seed is 4, these goals' 20261213).
  const bool tuned = GENERATE(false, true);
  INFO("backend " << backend << (tuned ? ", tuned gains" : ", default gains"));
  const ArmControllerConfig gains =
      tuned ? ArmControllerConfig::for_backend(default_registry().info(backend))
            : ArmControllerConfig{};
  std::mt19937_64 rng(20261213);
  double worst = 0, settle_sum = 0, settle_max = 0;
  std::array<double, kDofs> overshoot_max{};
  for (int i = 0; i < 20; ++i) {
    auto world = default_registry().create(backend, {});
    HandArm arm = HandArm::build(*world);
    ArmController ctl(arm, gains);
    const MotorState goal = random_goal(arm.model().spec(), rng);
    ReachResult r = run_reach(*world, arm, ctl, goal);
    INFO("goal " << i << ": " << goal.transpose());
    REQUIRE(r.status.ok());
    CHECK(r.max_joint_error < 0.01);  // every joint within 0.01 rad of its goal
    CHECK(r.settled);
    worst = std::max(worst, r.max_joint_error);
    settle_sum += r.settle_time;
    settle_max = std::max(settle_max, r.settle_time);
    for (int k = 0; k < kDofs; ++k) overshoot_max[k] = std::max(overshoot_max[k], r.overshoot[k]);
  }
  std::printf(
      "[%s, %s gains] 20 reaches: worst final joint error %.5f rad, settle time mean %.3f s max "
      "%.3f s, overshoot max (rad) yaw %.4f pitch %.4f elbow %.4f twist %.4f closure %.4f\n",
      backend.c_str(), tuned ? "tuned" : "default", worst, settle_sum / 20, settle_max,
      overshoot_max[0], overshoot_max[1], overshoot_max[2], overshoot_max[3], overshoot_max[4]);
}

TEST_CASE("a reach is reproducible to the last bit", "[backend][arm]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  auto hash_of_reach = [&] {
    auto world = default_registry().create(backend, {});
    HandArm arm = HandArm::build(*world);
    ArmController ctl(arm);
    ReachOptions o;
    o.timeout = 0.5;
    run_reach(*world, arm, ctl, (MotorState() << 0.3, 0.5, 1.2, 0.2, 0.6).finished(), o);
    return physics::state_hash(*world);
  };
  CHECK(hash_of_reach() == hash_of_reach());
}

TEST_CASE("a goal outside its range is refused", "[backend][arm]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  auto world = default_registry().create(backend, {});
  HandArm arm = HandArm::build(*world);
  ArmController ctl(arm);
  CHECK_THROWS_WITH(ctl.set_goal((MotorState() << 0, 0, -1.0, 0, 0).finished()),
                    Catch::Contains("elbow"));
}

TEST_CASE("a reach held at a joint's stop keeps the hand on the forward kinematics",
          "[backend][arm][pid]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  const bool tuned = GENERATE(false, true);  // `graspling reach`'s gains, and a trial's
  // Goals on and just inside the arm joints' stops (the yaw at +-1.2 rad, the pitch and the
  // elbow at their ends), with the tuned gains a reach uses: without anti-windup at the stops
  // the yaw integral wound up against the stop and the palm sat 14-15 mm (Bullet) / 5-6 mm
  // (ODE) off the FK of the measured angles.
  const std::vector<MotorState> goals = {
      (MotorState() << -1.2, 0.5, 1.0, 0.0, 0.0).finished(),
      (MotorState() << -1.19, 0.5, 1.0, 0.0, 0.0).finished(),
      (MotorState() << 1.2, 0.5, 1.0, 0.0, 0.0).finished(),
      (MotorState() << 1.185, 0.2, 1.6, 0.0, 0.0).finished(),
      (MotorState() << 0.3, 1.6, 0.5, 0.0, 0.0).finished(),
      (MotorState() << 0.3, -0.8, 1.0, 0.0, 0.0).finished(),
      (MotorState() << 0.0, 0.6, 2.6, 0.0, 0.0).finished(),
      (MotorState() << 0.0, 0.6, 0.0, 0.0, 0.0).finished(),
  };
  for (const auto& q : goals) {
    auto world = default_registry().create(backend, {});
    HandArm arm = HandArm::build(*world);
    ArmController ctl(arm, tuned
                               ? ArmControllerConfig::for_backend(default_registry().info(backend))
                               : ArmControllerConfig{});
    ReachOptions opt;
    opt.timeout = 4.0;
    const ReachResult r = run_reach(*world, arm, ctl, q, opt);
    REQUIRE(r.status.ok());
    const double gap = (r.hand_position - r.hand_position_fk).norm();
    INFO(backend << (tuned ? " tuned" : " default") << " gains, goal " << q.transpose()
                 << ": palm vs FK " << gap * 1e3 << " mm, motor errors "
                 << r.final_error.transpose());
    CHECK(gap < 0.002);
    // The arm got there (the raised arm at the pitch's stop holds within 0.04 rad on ODE
    // with the tuned gains: gravity against the integral clamp).
    CHECK(r.final_error.head<3>().cwiseAbs().maxCoeff() < 0.05);
  }
}

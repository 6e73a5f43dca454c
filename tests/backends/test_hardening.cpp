// Issue 18's API hardening, on every backend: a bad argument is an exception naming it, never
// a crash; a load the engine cannot take is a StepStatus, never an abort; an arm is used only
// with the world it was built in; a world is used by one thread at a time.

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "graspling/backends.hpp"
#include "graspling/body/finger_pads.hpp"
#include "graspling/body/hand_arm.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/control/reach.hpp"
#include "support/backends.hpp"
#include "support/scenes.hpp"

using namespace graspling;
using namespace graspling::body;
using namespace graspling::control;
using namespace graspling::physics;

namespace {
const MotorState kGoal = (MotorState() << 0.2, 0.8, 1.4, 0.0, 0.2).finished();

ReachOptions short_reach() {
  ReachOptions o;
  o.timeout = 0.05;
  return o;
}
}  // namespace

TEST_CASE("non-finite torques are refused, and a huge load is a StepStatus, not an abort",
          "[backend][contract][hardening]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  {
    auto w = default_registry().create(backend, {});
    HandArm arm = HandArm::build(*w);
    std::vector<double> tau(w->joint_slot_count(), 0.0);
    for (double bad : {nan, inf, -inf}) {
      tau[arm.joints()[0].index] = bad;
      CHECK_THROWS_AS(w->set_joint_torques(tau), ConfigError);
    }
    CHECK(w->step().ok());  // nothing of the refused torques arrived
    // Finite but far beyond anything the engine can integrate: ODE used to abort the process
    // here (assertion "!bSafeNormalize4Fault"). Every backend reports it, step after step.
    tau[arm.joints()[0].index] = 1e308;
    w->set_joint_torques(tau);
    for (int i = 0; i < 5; ++i) {
      const StepStatus s = w->step();
      CHECK(s.code == StepStatus::Code::non_finite);
    }
  }
  {
    // A huge force and a huge velocity (both finite, so accepted) likewise.
    auto w = default_registry().create(backend, {});
    test::add_ground(*w);
    Pose p;
    p.position = {0, 0, 0.5};
    const BodyId box = test::add_box(*w, {0.05, 0.05, 0.05}, 1.0, p);
    w->apply_force(box, {0, 0, 1e308}, p.position);
    CHECK_FALSE(w->step().ok());
    auto w2 = default_registry().create(backend, {});
    const BodyId box2 = test::add_box(*w2, {0.05, 0.05, 0.05}, 1.0, p);
    w2->set_body_velocity(box2, {0, 0, 0}, {1e308, 0, 0});
    for (int i = 0; i < 3; ++i) CHECK_FALSE(w2->step().ok());
  }
}

TEST_CASE("a world used from a second thread refuses it with ConcurrentUseError",
          "[backend][contract][hardening]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  auto w = default_registry().create(backend, {});
  HandArm arm = HandArm::build(*w);
  ArmController ctl(arm);
  Pose p;
  p.position = {0.3, 0.3, 0.3};
  {
    // This thread holds the world (as run_reach does for its whole reach): every call of
    // another thread is refused, before it touches the engine.
    const World::Claim claim(*w, "test");
    CHECK(w->step().ok());  // the holder's own calls, and nested claims, pass
    const World::Claim nested(*w, "nested");
    CHECK(w->is_valid(arm.palm_body()));
    int refused = 0;
    std::thread other([&] {
      auto refuses = [&](auto&& call) {
        try {
          call();
        } catch (const ConcurrentUseError&) {
          ++refused;
        }
      };
      refuses([&] { w->step(); });
      refuses([&] { test::add_box(*w, {0.01, 0.01, 0.01}, 0.1, p); });
      refuses([&] { w->remove_body(arm.bodies()[3]); });
      refuses([&] {
        BodyStates bs;
        w->read_body_states(bs);
      });
      refuses([&] { (void)w->is_valid(arm.palm_body()); });
      refuses([&] { run_reach(*w, arm, ctl, kGoal, short_reach()); });
    });
    other.join();
    CHECK(refused == 6);
  }
  // Released: another thread may use it now.
  bool ran = false;
  std::thread later([&] { ran = run_reach(*w, arm, ctl, kGoal, short_reach()).status.ok(); });
  later.join();
  CHECK(ran);
  CHECK(w->is_valid(arm.bodies()[3]));

  // Two threads stepping at once: each step either runs or is refused, none crashes, and the
  // world counts exactly the steps that ran.
  std::atomic<std::uint64_t> ran_steps{0}, refused_steps{0};
  const std::uint64_t before = w->step_count();
  auto stepper = [&] {
    for (int i = 0; i < 300; ++i) {
      try {
        w->step();
        ++ran_steps;
      } catch (const ConcurrentUseError&) {
        ++refused_steps;
      }
    }
  };
  std::thread t1(stepper), t2(stepper);
  t1.join();
  t2.join();
  CHECK(ran_steps + refused_steps == 600);
  CHECK(w->step_count() - before == ran_steps);
}

TEST_CASE("an arm is used only with the world it was built in, and only while it is whole",
          "[backend][arm][hardening]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  auto wa = default_registry().create(backend, {});
  auto wb = default_registry().create(backend, {});
  HandArm arm_a = HandArm::build(*wa);
  HandArm arm_b = HandArm::build(*wb);  // the same ids in another world
  ArmController ctl_a(arm_a), ctl_b(arm_b);
  CHECK(wa->serial() != wb->serial());
  CHECK(arm_a.world_serial() == wa->serial());
  // Used to drive world b's own arm quietly (or crash in motor_state with an empty world).
  CHECK_THROWS_AS(run_reach(*wb, arm_a, ctl_a, kGoal, short_reach()), StaleIdError);
  auto empty = default_registry().create(backend, {});
  CHECK_THROWS_AS(run_reach(*empty, arm_a, ctl_a, kGoal, short_reach()), StaleIdError);
  CHECK_THROWS_AS(arm_a.teleport(*wb, kGoal), StaleIdError);
  CHECK_THROWS_AS(FingerPads::build(*wb, arm_a), StaleIdError);
  CHECK_THROWS_WITH(run_reach(*wa, arm_a, ctl_b, kGoal, short_reach()),
                    Catch::Contains("another arm"));
  // A copy of the arm is the same arm.
  for (double t : {std::numeric_limits<double>::infinity(), 1e19, -1.0}) {
    ReachOptions o;
    o.timeout = t;
    CHECK_THROWS_WITH(run_reach(*wa, arm_a, ctl_a, kGoal, o), Catch::Contains("timeout"));
  }
  const HandArm copy = arm_a;
  CHECK(run_reach(*wa, copy, ctl_a, kGoal, short_reach()).status.ok());

  // Removed parts: used to report the hand at [0, 0, 0]. A removed body (with its hinges),
  // then a removed hinge alone; a reused slot (new generation) is still not the arm's.
  wb->remove_body(arm_b.bodies()[4]);
  CHECK_THROWS_WITH(run_reach(*wb, arm_b, ctl_b, kGoal, short_reach()),
                    Catch::Contains("was removed"));
  test::add_box(*wb, {0.01, 0.01, 0.01}, 0.1, Pose{});
  CHECK_THROWS_AS(run_reach(*wb, arm_b, ctl_b, kGoal, short_reach()), StaleIdError);
  wa->remove_joint(arm_a.joints()[2]);
  CHECK_THROWS_AS(run_reach(*wa, arm_a, ctl_a, kGoal, short_reach()), StaleIdError);
}

TEST_CASE("the arm's readouts and the controller refuse wrong-sized or non-finite input",
          "[backend][arm][hardening]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  auto w = default_registry().create(backend, {});
  HandArm arm = HandArm::build(*w);
  ArmController ctl(arm);
  // Empty readouts: these read past the arrays' ends before.
  CHECK_THROWS_AS(arm.motor_state(JointStates{}), ConfigError);
  CHECK_THROWS_AS(arm.hand_position(BodyStates{}), ConfigError);
  std::vector<double> angles;
  CHECK_THROWS_AS(arm.joint_angles(JointStates{}, angles), ConfigError);
  std::vector<double> tau(w->joint_slot_count(), 7.0);
  CHECK_THROWS_AS(ctl.update(JointStates{}, 0.001, tau), ConfigError);
  JointStates js;
  w->read_joint_states(js);
  // A torque array too short for the arm's slots: wrote past its end before.
  std::vector<double> two(2, 7.0);
  CHECK_THROWS_AS(ctl.update(js, 0.001, two), ConfigError);
  CHECK(two == std::vector<double>(2, 7.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double dt : {nan, 0.0, -0.001, std::numeric_limits<double>::infinity()})
    CHECK_THROWS_WITH(ctl.update(js, dt, tau), Catch::Contains("dt"));
  JointStates bad = js;
  bad.velocity[arm.joints()[1].index] = nan;
  CHECK_THROWS_AS(ctl.update(bad, 0.001, tau), ConfigError);
  CHECK(tau == std::vector<double>(w->joint_slot_count(), 7.0));  // nothing written
  ArmControllerState s;
  s.integral = {1.0};
  CHECK_THROWS_AS(ctl.set_state(s), ConfigError);
  // The good calls still work.
  CHECK_NOTHROW(ctl.update(js, 0.001, tau));
  CHECK((arm.motor_state(js) - arm.model().spec().rest).norm() < 1e-9);
}

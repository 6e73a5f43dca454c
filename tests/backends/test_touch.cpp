// The soft finger pads and the touch system on every backend: presses (Meissner, Pacinian),
// drag vs hold (slip), a cylinder closed on and lifted (stable grasp), lattice integrity
// under full closure, the time-step bound, and the pads' sleep optimisation against
// always-live pads. Numbers are printed for docs/touch.md (ctest -R backends -V).

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "graspling/body/finger_pads.hpp"
#include "graspling/body/hand_arm.hpp"
#include "graspling/body/pad_spec.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/touch/grasp_reflex.hpp"
#include "graspling/touch/grasp_scenario.hpp"
#include "graspling/touch/press_scenario.hpp"
#include "graspling/touch/tactile_reward.hpp"
#include "support/backends.hpp"
#include "support/scenes.hpp"

using namespace graspling;
using namespace graspling::touch;

namespace {
struct GraspRun {
  TouchReadings closed;  // readings at the end of the closure
  GraspTestResult test;
  int awake_after_reach = -1;
  int awake_after_close = -1;
  TactileReward reward;
};

GraspRun run_grasp(const std::string& backend, const GraspScenarioConfig& cfg,
                   const physics::WorldConfig& wc = {}) {
  GraspScenario s = GraspScenario::create(test::world_on(backend, wc), cfg);
  GraspRun r;
  REQUIRE(s.reach());
  r.awake_after_reach = s.pads->awake_count();
  REQUIRE(s.present());
  REQUIRE(s.close());
  r.awake_after_close = s.pads->awake_count();
  r.closed = s.touch->readings();
  r.reward = tactile_reward(*s.touch);
  r.test = s.test();
  return r;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / double(v.size());
}
}  // namespace

TEST_CASE("a light press registers force with small deformation; a firm press deforms the pad",
          "[backend][touch]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  PressScenario s = PressScenario::create(test::world_on(backend));
  const double contact = s.touch->config().contact_threshold;
  std::vector<PressResult> rs;
  for (double depth : {0.0002, 0.0005, 0.001, 0.002, 0.003, 0.004}) {
    rs.push_back(s.press(depth));
    const PressResult& r = rs.back();
    std::printf(
        "[%s] press %.1f mm: force %.4f N, mean Meissner %.4f N, mean Pacinian %.4f mm "
        "(max %.4f), links in contact %d, max cube deviation %.4f mm\n",
        backend.c_str(), depth * 1e3, r.force, r.mean_meissner, r.mean_pacinian * 1e3,
        r.max_pacinian * 1e3, r.links_in_contact, r.max_deviation * 1e3);
    REQUIRE(r.ok);
  }
  const PressResult& light = rs.front();
  const PressResult& firm = rs[4];
  // Light: felt (some link above the contact threshold), hardly deformed (< 0.25 mm mean).
  CHECK(*std::max_element(light.meissner.begin(), light.meissner.end()) > contact);
  CHECK(light.mean_pacinian < 0.00025);
  // Firm (1-2 N): the links deform by millimetres.
  CHECK(firm.force > 1.0);
  CHECK(firm.mean_pacinian > 0.001);
  CHECK(firm.links_in_contact == 9);
  // The mean Pacinian deviation rises monotonically with the applied force.
  for (std::size_t i = 1; i < rs.size(); ++i) {
    CHECK(rs[i].force > rs[i - 1].force);
    CHECK(rs[i].mean_pacinian > rs[i - 1].mean_pacinian);
  }
  // The Meissner array accounts for the force the presser feels (within 1 %).
  CHECK(firm.mean_meissner * 9 == Approx(firm.force).epsilon(0.01));
}

TEST_CASE("an object dragged across a pad slips; held still it does not", "[backend][touch]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  PressScenarioConfig cfg;
  cfg.presser = physics::Box{{0.015, 0.015, 0.005}};  // a flat block covering the pad
  PressScenario s = PressScenario::create(test::world_on(backend), cfg);
  const double threshold = s.touch->config().slip_threshold;
  REQUIRE(s.press(0.001).ok);
  const PressResult hold = s.drag(0.0, 0.4);
  const PressResult drag = s.drag(0.02, 0.4);
  std::printf(
      "[%s] slip: held %.3f N, max slip %.6f m/s; dragged at 0.02 m/s %.3f N, slip "
      "mean %.5f max %.5f m/s on %d links (threshold %.3f m/s)\n",
      backend.c_str(), hold.force, hold.max_slip, drag.force, drag.mean_slip, drag.max_slip,
      drag.links_in_contact, threshold);
  REQUIRE(hold.ok);
  REQUIRE(drag.ok);
  CHECK(hold.links_in_contact == 9);
  CHECK(hold.max_slip < threshold);
  CHECK(drag.links_in_contact == 9);
  CHECK(drag.mean_slip > threshold);
  // Once sliding, the links slip at the drag speed (within 10 %).
  CHECK(drag.mean_slip == Approx(0.02).epsilon(0.1));
}

TEST_CASE("a cylinder closed on by thumb and finger pads and lifted is held stably",
          "[backend][touch]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  const GraspScenarioConfig cfg;
  const GraspRun r = run_grasp(backend, cfg);
  const GraspTestResult& g = r.test;
  std::printf(
      "[%s] grasp of a cylinder r %.3f m, %.3f m long, %.3f kg, mu %.1f, at (%.3f, %.3f, "
      "%.3f) in the palm; lift %.2f rad of shoulder pitch over %.2f s, hold %.2f s: %s "
      "(contact kept %d, max slip %.4f m/s low-passed, %.4f raw, threshold %.3f; drift "
      "%.4f m; target rose %.4f m with the hand's %.4f m; weakest thumb %.3f N, finger "
      "%.3f N; max cube deviation %.2f mm; reward at closure %s %.3f)\n",
      backend.c_str(), cfg.radius, cfg.length, cfg.mass, cfg.friction, cfg.centre_in_palm.x(),
      cfg.centre_in_palm.y(), cfg.centre_in_palm.z(), cfg.test.lift_angle, cfg.test.lift_time,
      cfg.test.hold_time, g.reason.c_str(), g.contact_kept, g.max_slip, g.max_raw_slip,
      cfg.touch.slip_threshold, g.drift, g.target_rise, g.hand_rise, g.min_thumb_touch,
      g.min_finger_touch, g.max_deviation * 1e3, to_string(r.reward.grade), r.reward.value);
  REQUIRE(g.status.ok());
  CHECK(r.reward.grade == TouchGrade::opposition);
  CHECK(g.contact_kept);
  CHECK(g.stayed);
  CHECK(g.target_rise > 0.05);
  CHECK(g.stable);
  // A stable grasp is judged to the hold's end, every step of the test run.
  CHECK_FALSE(g.stopped_early);
  const double dt = physics::WorldConfig{}.time_step;
  CHECK(g.steps == std::lround(cfg.test.settle_time / dt) + std::lround(cfg.test.lift_time / dt) +
                       std::lround(cfg.test.hold_time / dt));
}

TEST_CASE("a light cylinder dropped from an open hand is no stable grasp", "[backend][touch]") {
  // The same scenario without closing: the test must fail (it is no special-purpose rule).
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  GraspScenario s = GraspScenario::create(test::world_on(backend), {});
  REQUIRE(s.reach());
  REQUIRE(s.present());
  const GraspTestResult g = s.test();
  CHECK_FALSE(g.stable);
  CHECK_FALSE(g.stayed);
}

TEST_CASE("a grasp test that cannot be stable stops at the step that decides it",
          "[backend][touch]") {
  // The open hand again, once with the test run to the hold's end and once stopped when
  // decided: the same verdict, fewer steps.
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  GraspTestResult full, early;
  for (const bool stop : {false, true}) {
    GraspScenarioConfig cfg;
    cfg.test.stop_when_decided = stop;
    GraspScenario s = GraspScenario::create(test::world_on(backend), cfg);
    REQUIRE(s.reach());
    REQUIRE(s.present());
    (stop ? early : full) = s.test();
  }
  const GraspTestConfig tc;
  const double dt = physics::WorldConfig{}.time_step;
  const int settle = int(std::lround(tc.settle_time / dt));
  const int all =
      settle + int(std::lround(tc.lift_time / dt)) + int(std::lround(tc.hold_time / dt));
  CHECK_FALSE(full.stable);
  CHECK_FALSE(full.stopped_early);
  CHECK(full.steps == all);
  CHECK_FALSE(early.stable);
  CHECK(early.stopped_early);
  CHECK_FALSE(early.contact_kept);
  // The first judged step: nothing touches the target once it has fallen.
  CHECK(early.steps == settle + std::lround(tc.grace_time / dt) + 1);
  CHECK(early.reason != "stable");
}

TEST_CASE("a grasp test's grace is a time: half the steps at twice the step", "[backend][touch]") {
  // The open hand once more, stopped when decided, at 2 ms: the first judged step comes
  // 20 ms into the lift, 10 steps, as it does 20 steps into the lift at 1 ms.
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  physics::WorldConfig wc;
  wc.time_step = 0.002;
  GraspScenario s = GraspScenario::create(test::world_on(backend, wc), {});
  REQUIRE(s.reach());
  REQUIRE(s.present());
  const GraspTestResult early = s.test();
  const GraspTestConfig tc;
  CHECK(early.stopped_early);
  CHECK(early.steps == std::lround(tc.settle_time / 0.002) + 10 + 1);
}

TEST_CASE("a grasp test counts a failed step as the world counts it",
          "[backend][touch][hardening]") {
  // The release throws the target at a speed no engine can integrate, so the first step
  // fails: once while settling, once (no settle time) in the lift. The test's step count is
  // the world's, the failed step included, so a trial's phases still add up.
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  for (const double settle : {0.3, 0.0}) {
    INFO("settle_time " << settle);
    GraspScenarioConfig cfg;
    cfg.test.settle_time = settle;
    GraspScenario s = GraspScenario::create(test::world_on(backend), cfg);
    REQUIRE(s.reach());
    REQUIRE(s.present());
    physics::World* w = s.world.get();
    const physics::BodyId t = s.target;
    auto hurl = [w, t] {
      w->set_body_motion(t, physics::MotionType::dynamic);
      w->set_body_velocity(t, {0, 0, 0}, {1e308, 0, 0});
    };
    const std::uint64_t before = w->step_count();
    const GraspTestResult g = run_grasp_test(*s.world, *s.arm, *s.controller, *s.pads, *s.touch,
                                             s.target, hurl, cfg.test);
    CHECK_FALSE(g.status.ok());
    CHECK_FALSE(g.stable);
    CHECK(g.reason == (settle > 0 ? "the simulation failed while settling"
                                  : "the simulation failed during the lift"));
    CHECK(g.steps == 1);
    CHECK(std::uint64_t(g.steps) == w->step_count() - before);
  }
}

TEST_CASE("pad links stay in their lattice under full closure on a rigid object",
          "[backend][touch]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  GraspScenario s = GraspScenario::create(test::world_on(backend), {});
  REQUIRE(s.reach());
  REQUIRE(s.present());
  // The cylinder stays kinematic (rigid and immovable); the closure goal goes to 1 and is
  // held for 1.5 s with the digit PID's full authority.
  double worst = 0;
  const double dt = s.world->config().time_step;
  for (int i = 0; i < int(3.0 / dt); ++i) {
    body::MotorState g = s.controller->goal();
    g[4] = std::min(1.0, g[4] + 2.0 * dt);
    s.controller->set_goal(g);
    REQUIRE(s.step().ok());
    const TouchReadings& t = s.touch->readings();
    REQUIRE(std::isfinite(t.max_deviation));
    REQUIRE(t.intact);
    for (double m : t.meissner) REQUIRE(std::isfinite(m));
    worst = std::max(worst, t.max_deviation);
  }
  std::printf(
      "[%s] full closure on a rigid cylinder for 3 s: largest cube deviation %.3f mm "
      "(bound %.1f mm), pad touch %.3f / %.3f / %.3f N\n",
      backend.c_str(), worst * 1e3, 1e3 * s.pads->spec().pitch, s.touch->pad_touch(0),
      s.touch->pad_touch(1), s.touch->pad_touch(2));
  // Bound: one lattice pitch (7 mm): no link is pushed past its neighbour's rest place.
  CHECK(worst < s.pads->spec().pitch);
}

TEST_CASE("sleeping pads report what always-live pads report", "[backend][touch]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  GraspScenarioConfig live_cfg;
  live_cfg.sleep.enabled = false;
  GraspScenarioConfig sleep_cfg;  // sleeping on, the cylinder watched
  const GraspRun live = run_grasp(backend, live_cfg);
  const GraspRun opt = run_grasp(backend, sleep_cfg);
  // The optimisation happened: every pad slept through the reach and woke for the contact.
  CHECK(live.awake_after_reach == 3);
  CHECK(opt.awake_after_reach == 0);
  CHECK(opt.awake_after_close == 3);
  double worst_m = 0, worst_p = 0;
  for (std::size_t k = 0; k < live.closed.meissner.size(); ++k) {
    worst_m = std::max(worst_m, std::abs(live.closed.meissner[k] - opt.closed.meissner[k]));
    worst_p = std::max(worst_p, std::abs(live.closed.pacinian[k] - opt.closed.pacinian[k]));
  }
  std::printf(
      "[%s] live vs sleeping pads at closure: total touch %.4f vs %.4f N, mean Pacinian "
      "%.4f vs %.4f mm; largest per-link difference %.4f N, %.4f mm; grasp %s vs %s, "
      "max slip %.4f vs %.4f m/s, target rise %.4f vs %.4f m\n",
      backend.c_str(), live.closed.total_touch, opt.closed.total_touch,
      mean(live.closed.pacinian) * 1e3, mean(opt.closed.pacinian) * 1e3, worst_m, worst_p * 1e3,
      live.test.reason.c_str(), opt.test.reason.c_str(), live.test.max_slip, opt.test.max_slip,
      live.test.target_rise, opt.test.target_rise);
  // Tolerances: the sleeping lattice rides rigidly on its phalanx, so before contact the
  // digits move with the pads' weight but not their springs' wobble; readings at closure
  // agree within 5 % of the total touch per link and 0.2 mm per link, and the outcome is equal.
  CHECK(std::abs(live.closed.total_touch - opt.closed.total_touch) <
        0.02 * live.closed.total_touch);
  CHECK(worst_m < 0.05 * live.closed.total_touch);
  CHECK(worst_p < 0.0002);
  CHECK(live.test.stable == opt.test.stable);
  CHECK(live.test.contact_kept == opt.test.contact_kept);
  CHECK(std::abs(live.test.target_rise - opt.test.target_rise) < 0.002);
}

TEST_CASE("the pads and the touch system refuse a world they were not built in",
          "[backend][touch]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  GraspScenario a = GraspScenario::create(test::world_on(backend), {});
  GraspScenario b = GraspScenario::create(test::world_on(backend), {});
  a.touch->read(*a.world);
  const physics::BodyStates states = a.touch->body_states();
  // World b has the same layout, so reading it as a's would quietly mix the two hands.
  CHECK_THROWS_AS(a.touch->read(*b.world), graspling::StaleIdError);
  CHECK_THROWS_AS(a.pads->update(*b.world, states, {}), graspling::StaleIdError);
  CHECK_THROWS_AS(a.pads->wake_all(*b.world), graspling::StaleIdError);
  CHECK_THROWS_AS(a.pads->set_sleep_enabled(*b.world, false), graspling::StaleIdError);
  CHECK_THROWS_AS(a.touch->step(*b.world, *a.pads), graspling::StaleIdError);
  CHECK_THROWS_AS(a.touch->step(*a.world, *b.pads), graspling::StaleIdError);
  // Their own world still works, and nothing of b's was taken in.
  CHECK(a.touch->step(*a.world, *a.pads).ok());
  CHECK_NOTHROW(a.pads->update(*a.world, a.touch->body_states(), {}));
}

TEST_CASE("a long body wakes the pads by its bounding capsule, not its bounding sphere",
          "[backend][touch]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  auto world = test::world_on(backend);
  REQUIRE(world);
  const body::HandArm arm = body::HandArm::build(*world);
  body::FingerPads pads = body::FingerPads::build(*world, arm);
  const auto pad_centre = [&](std::size_t p) {
    const auto& pad = pads.pads()[p];
    return test::states(*world).pose_of(pad.mount.phalanx.index).transform_point(pad.centre);
  };
  physics::Vec3 mean = physics::Vec3::Zero();
  for (std::size_t p = 0; p < pads.size(); ++p) mean += pad_centre(p) / double(pads.size());
  // A 60 cm rod (radius 2 cm) along x, 20 cm above the pads: inside its bounding sphere
  // (30 cm), 15 cm or more from its surface.
  const double r = 0.02, half = 0.3;
  physics::BodyDesc d;
  d.name = "rod";
  d.shape = physics::Cylinder{r, 2 * half};
  d.mass = 0.1;  // dynamic, but the world is never stepped here
  d.pose.position = mean + physics::Vec3(0, 0, 0.2);
  const physics::BodyId rod = world->add_body(d);
  const auto update = [&] { pads.update(*world, test::states(*world), {}); };
  pads.watch(rod, std::hypot(r, half));  // the sphere alone: every pad within its reach
  update();
  CHECK(pads.awake_count() == int(pads.size()));
  pads.watch(rod, body::WatchBounds{std::hypot(r, half), half, r});
  update();
  CHECK(pads.awake_count() == 0);
  // Its axis through the first pad: that pad wakes by the capsule too.
  world->set_body_pose(rod, physics::Pose{pad_centre(0), physics::Quat::Identity()});
  update();
  CHECK(pads.awake_count() >= 1);
}

TEST_CASE("the pads are stable at the default step; above the explicit bound Bullet warns",
          "[backend][touch]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  const body::PadSpec spec;
  const double bound = body::max_explicit_time_step(spec);
  CHECK(bound == Approx(2.0 / std::sqrt(450.0 / 0.0005)).epsilon(1e-9));  // 2.108 ms
  {
    PressScenario s = PressScenario::create(test::world_on(backend));
    CHECK(s.pads->warnings().empty());
    const PressResult r = s.press(0.003);
    CHECK(r.ok);
    CHECK(r.max_deviation < 0.004);
  }
  physics::WorldConfig wc;
  wc.time_step = 0.0025;
  PressScenario s = PressScenario::create(test::world_on(backend, wc));
  if (s.world->capabilities().implicit_springs) {
    CHECK(s.pads->warnings().empty());
  } else {
    REQUIRE(s.pads->warnings().size() == 1);
    CHECK_THAT(s.pads->warnings()[0], Catch::Contains("stable bound 0.00210819"));
  }
  if (!s.world->capabilities().implicit_springs) {
    // Far beyond the bound the lattice blows up, and the touch system says so.
    physics::WorldConfig bad;
    bad.time_step = 1.0 / 240;
    PressScenario b = PressScenario::create(test::world_on(backend, bad));
    b.press(0.003);
    CHECK_FALSE(b.touch->readings().intact);
  }
}

TEST_CASE("scan of the pads' largest stable time step", "[.][touch-scan]") {
  for (const std::string& backend : test::backends_under_test()) {
    for (double dt : {0.003, 0.00325, 0.0035, 0.00375, 0.004, 1.0 / 240, 0.005, 0.0075, 0.01}) {
      physics::WorldConfig wc;
      wc.time_step = dt;
      PressScenario s = PressScenario::create(test::world_on(backend, wc));
      const PressResult r = s.press(0.003);
      const PressResult d = s.drag(0.02, 0.3);
      const bool ok = r.ok && d.ok && r.max_deviation < 0.004 && d.max_deviation < 0.006;
      std::printf(
          "[%s] dt %.5f s: %s, firm press max deviation %.3f mm, force %.3f N; drag "
          "max deviation %.3f mm\n",
          backend.c_str(), dt, ok ? "stable" : "UNSTABLE", r.max_deviation * 1e3, r.force,
          d.max_deviation * 1e3);
    }
  }
}

TEST_CASE("the grasp reflex closes the fingers when the pads feel contact", "[backend][touch]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  GraspScenarioConfig cfg;
  // Presented under the open fingers' distal pads, so it touches them and nothing else.
  cfg.centre_in_palm = {0.09, 0.0, -0.043};
  GraspScenario s = GraspScenario::create(test::world_on(backend), cfg);
  GraspReflex reflex;
  // The palmar reflex alone (pads_trigger false): the same touch on the distal pads, with the
  // palm untouched, must not trigger it.
  GraspReflexConfig palm_cfg;
  palm_cfg.pads_trigger = false;
  GraspReflex palm_only(palm_cfg);
  REQUIRE(s.reach());
  CHECK(s.touch->readings().total_touch == 0);
  // Presentation with the reflex listening every step.
  const double dt = s.world->config().time_step;
  for (int i = 0; i < int(2.0 / dt); ++i) {
    const physics::Vec3 p = s.touch->body_states().position_of(s.target.index);
    const double dz = s.target_place.position.z() - p.z();
    s.world->set_body_velocity(s.target, {0, 0, dz > 0.0005 ? 0.25 : 0.0}, physics::Vec3::Zero());
    REQUIRE(s.step().ok());
    const bool before = reflex.triggered();
    reflex.update(*s.touch, dt, *s.controller);
    palm_only.update(*s.touch, dt, *s.controller);
    if (!before && reflex.triggered()) {
      double pads = 0;
      for (int p = 0; p < s.touch->pad_count(); ++p) pads = std::max(pads, s.touch->pad_touch(p));
      CHECK(pads > reflex.config().threshold);
      std::printf("[%s] reflex triggered at t = %.3f s by %.4f N on a pad\n", backend.c_str(),
                  s.world->time(), pads);
    }
  }
  REQUIRE(reflex.triggered());
  CHECK_FALSE(palm_only.triggered());
  CHECK(s.controller->goal()[4] == Approx(1.0));  // ramped at 2 /s: closed 0.5 s after the trigger
  const double closure = s.arm->motor_state(s.js)[4];
  std::printf("[%s] closure after the reflex: %.3f\n", backend.c_str(), closure);
  CHECK(closure > 0.2);
}

TEST_CASE("the whole-hand touch weighs the digits' backs by back_weight", "[backend][touch]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  GraspScenario s = GraspScenario::create(test::world_on(backend), GraspScenarioConfig{});
  const auto& names = s.touch->part_names();
  TouchReadings& rd = s.touch->mutable_readings();
  // The backs and the palm touched, the pads not (so the grade is a plain touch).
  double backs = 0, others = 0;
  int back_parts = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const bool back = names[i].size() > 5 && names[i].substr(names[i].size() - 5) == "_back";
    CHECK(s.touch->is_back_part(int(i)) == back);
    const bool pad = int(i) < s.touch->pad_count();
    rd.part_touch[i] = pad ? 0.0 : 0.1 * double(i + 1);
    (back ? backs : others) += rd.part_touch[i];
    back_parts += back;
  }
  rd.total_touch = backs + others;
  CHECK(back_parts == int(s.arm->model().spec().digits.size()));
  REQUIRE((backs > 0 && others > 0));  // the palm
  TactileRewardConfig c;
  CHECK(whole_hand_touch(*s.touch, c) == rd.total_touch);  // the paper's plain sum
  c.back_weight = 0.25;
  CHECK(whole_hand_touch(*s.touch, c) == Approx(others + 0.25 * backs));
  const double t = others + 0.25 * backs;
  const TactileReward r = tactile_reward(*s.touch, c);
  CHECK(r.grade == TouchGrade::touch);
  CHECK(r.value == Approx(t / (t + c.touch_scale)));
  c.back_weight = 0;
  CHECK(whole_hand_touch(*s.touch, c) == Approx(others));
}

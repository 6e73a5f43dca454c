// The backend contract suite: the same physical scenarios on every backend, each with its
// tolerance written next to it. Run per backend as the ctest entries backends.<name>.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "graspling/backends.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/physics/plugin.hpp"
#include "support/backends.hpp"
#include "support/scenes.hpp"

using namespace graspling;
using namespace graspling::physics;
using namespace graspling::test;

TEST_CASE("free fall follows the analytic parabola", "[backend][contract]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  auto w = default_registry().create(backend, {});
  BodyDesc d;
  d.shape = Sphere{0.05};
  d.mass = 1.0;
  d.pose.position = {0, 0, 10};
  d.linear_velocity = {1.0, -0.5, 2.0};
  BodyId b = w->add_body(d);
  const double dt = w->config().time_step;
  const int n = 1000;
  step_n(*w, n);
  const double t = n * dt;
  Vec3 expected = d.pose.position + d.linear_velocity * t + 0.5 * Vec3(0, 0, -kG) * t * t;
  Vec3 v_expected = d.linear_velocity + Vec3(0, 0, -kG) * t;
  // Tolerance: a first-order (semi-implicit Euler) integrator is off by at most g*t*dt/2 in
  // position; we allow g*t*dt. Velocity under constant gravity is exact to rounding.
  CHECK((position(*w, b) - expected).norm() <= kG * t * dt + 1e-9);
  CHECK((velocity(*w, b) - v_expected).norm() <= 1e-6);
  CHECK(w->time() == Approx(t));
}

TEST_CASE("a resting box is held up by a normal force of m*g", "[backend][contract]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  auto w = default_registry().create(backend, {});
  add_ground(*w);
  const double m = 2.0;
  Pose p;
  p.position = {0, 0, 0.05};
  BodyId box = add_box(*w, {0.05, 0.05, 0.05}, m, p);
  step_n(*w, 500);
  std::vector<Contact> contacts;
  Vec3 mean = Vec3::Zero();
  const int window = 200;
  for (int i = 0; i < window; ++i) {
    REQUIRE(w->step().ok());
    w->read_contacts(contacts);
    REQUIRE(!contacts.empty());
    for (const auto& c : contacts) {
      // Sign convention: the normal points from b to a, so it points up into whichever body
      // is the box when the box is a, and down when the box is b.
      if (c.body_a == box) CHECK(c.normal.z() > 0.99);
      if (c.body_b == box) CHECK(c.normal.z() < -0.99);
      CHECK(c.normal_force >= 0.0);
      CHECK(std::abs(c.normal.norm() - 1.0) < 1e-9);
    }
    mean += contact_force_on(contacts, box) / window;
  }
  // Tolerance: 2% of m*g on the vertical component, averaged over 0.2 s of rest; lateral
  // force below 1% of m*g.
  CHECK(mean.z() == Approx(m * kG).epsilon(0.02));
  CHECK(std::hypot(mean.x(), mean.y()) < 0.01 * m * kG);
  CHECK(std::abs(position(*w, box).z() - 0.05) < 0.002);  // rests on the ground within 2 mm
}

namespace {
struct HingeRig {
  std::unique_ptr<World> world;
  BodyId base, bar;
  JointId hinge;
};

/// A 0.2 m bar hinged at one end to a static base, axis along world -y (frames' z axis),
/// gravity off. The bar lies along +x at angle 0.
HingeRig make_hinge_rig(const std::string& backend, bool limited, double lo, double hi) {
  HingeRig r;
  WorldConfig cfg;
  cfg.gravity = Vec3::Zero();
  r.world = default_registry().create(backend, cfg);
  BodyDesc base;
  base.shape = Sphere{0.01};
  base.motion = MotionType::fixed;
  r.base = r.world->add_body(base);
  BodyDesc bar;
  bar.shape = Box{{0.1, 0.01, 0.01}};
  bar.mass = 0.5;
  bar.pose.position = {0.1, 0, 0};
  r.bar = r.world->add_body(bar);
  HingeDesc h;
  h.parent = r.base;
  h.child = r.bar;
  // Frame z axis along world -y: rotate about x by +90 deg maps z to -y.
  h.frame_in_parent.orientation = axis_angle(Vec3::UnitX(), M_PI / 2);
  h.frame_in_child.position = {-0.1, 0, 0};
  h.frame_in_child.orientation = axis_angle(Vec3::UnitX(), M_PI / 2);
  h.limited = limited;
  h.lower = lo;
  h.upper = hi;
  r.hinge = r.world->add_hinge(h);
  return r;
}
}  // namespace

TEST_CASE("hinge angle follows the documented sign convention", "[backend][contract]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  HingeRig r = make_hinge_rig(backend, false, 0, 0);
  std::vector<double> tau(r.world->joint_slot_count(), 0.0);
  tau[r.hinge.index] = 0.01;  // N m about the hinge axis (world -y)
  r.world->set_joint_torques(tau);
  step_n(*r.world, 200);
  JointStates js;
  r.world->read_joint_states(js);
  // Positive torque about -y turns +x towards +z: the bar's tip rises, angle and rate > 0.
  CHECK(js.angle[r.hinge.index] > 0.01);
  CHECK(js.velocity[r.hinge.index] > 0.0);
  BodyStates bs;
  r.world->read_body_states(bs);
  Vec3 tip = bs.pose_of(r.bar.index).transform_point({0.1, 0, 0});
  const double expected_angle = std::atan2(tip.z(), tip.x());
  // Tolerance: the reported angle equals the geometric angle of the bar within 1 mrad.
  CHECK(js.angle[r.hinge.index] == Approx(expected_angle).margin(1e-3));
  // Rate equals the bar's angular velocity about the axis, within 1e-6 rad/s.
  CHECK(js.velocity[r.hinge.index] ==
        Approx(bs.angular_velocity_of(r.bar.index).dot(-Vec3::UnitY())).margin(1e-6));
}

TEST_CASE("a hinge driven into its limit is held there", "[backend][contract]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  HingeRig r = make_hinge_rig(backend, true, -0.4, 0.6);
  std::vector<double> tau(r.world->joint_slot_count(), 0.0);
  JointStates js;
  for (double torque : {0.5, -0.5}) {
    tau[r.hinge.index] = torque;
    r.world->set_joint_torques(tau);
    step_n(*r.world, 1500);
    r.world->read_joint_states(js);
    const double limit = torque > 0 ? 0.6 : -0.4;
    // Tolerance: within 0.01 rad of the limit and at rest (|rate| < 0.01 rad/s) after 1.5 s
    // of a constant 0.5 N m push.
    CHECK(js.angle[r.hinge.index] == Approx(limit).margin(0.01));
    CHECK(std::abs(js.velocity[r.hinge.index]) < 0.01);
  }
}

TEST_CASE("a mass on a spring oscillates with period 2 pi sqrt(m/k)", "[backend][contract]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  WorldConfig cfg;
  cfg.gravity = Vec3::Zero();
  auto w = default_registry().create(backend, cfg);
  BodyId a = add_anchor(*w);
  const double m = 0.1;
  // displaced 1 cm along x and -5 mm along y
  BodyId b = add_free_box(*w, {0.01, 0.01, 0.01}, m, {0.01, -0.005, 0});
  SpringDesc s;
  s.a = a;
  s.b = b;
  // Per-axis stiffness: x and y differ by a factor 4, so their periods differ by 2.
  s.linear_stiffness = {40.0, 160.0, 100.0};
  s.linear_damping = Vec3::Zero();
  s.lock_rotation = true;
  w->add_spring(s);
  std::vector<double> xs, ys;
  BodyStates bs;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    REQUIRE(w->step().ok());
    w->read_body_states(bs);
    xs.push_back(bs.position_of(b.index).x());
    ys.push_back(bs.position_of(b.index).y());
  }
  const double dt = w->config().time_step;
  // Tolerance: 2% on each axis's period over 2 s (6+ cycles).
  CHECK(period_of(xs, dt) == Approx(2 * M_PI * std::sqrt(m / 40.0)).epsilon(0.02));
  CHECK(period_of(ys, dt) == Approx(2 * M_PI * std::sqrt(m / 160.0)).epsilon(0.02));
  // Undamped: the amplitude stays within 10% of the initial 1 cm (no hidden damping).
  double amp = 0;
  for (int i = n - 400; i < n; ++i) amp = std::max(amp, std::abs(xs[i]));
  CHECK(amp == Approx(0.01).epsilon(0.10));
}

TEST_CASE("spring damping acts per axis", "[backend][contract]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  WorldConfig cfg;
  cfg.gravity = Vec3::Zero();
  auto w = default_registry().create(backend, cfg);
  BodyId a = add_anchor(*w);
  BodyId b = add_free_box(*w, {0.01, 0.01, 0.01}, 0.1, {0.01, 0.01, 0});
  SpringDesc s;
  s.a = a;
  s.b = b;
  s.linear_stiffness = {40.0, 40.0, 40.0};
  s.linear_damping = {1.0, 0.0, 0.0};  // x damped (zeta = c / (2 sqrt(k m)) = 0.25), y not
  s.lock_rotation = true;
  w->add_spring(s);
  step_n(*w, 1500);
  Vec3 p = position(*w, b);
  // After 1.5 s the damped axis has decayed by exp(-c t / 2m) = exp(-7.5) ~ 5.5e-4; the
  // undamped one keeps its 1 cm amplitude. Tolerance: x below 0.5 mm; y's peak above 8 mm.
  CHECK(std::abs(p.x()) < 5e-4);
  double peak = 0;
  for (int i = 0; i < 400; ++i) {
    REQUIRE(w->step().ok());
    peak = std::max(peak, std::abs(position(*w, b).y()));
  }
  CHECK(peak > 0.008);
}

TEST_CASE("a box on a slope sticks below atan(mu) and slides above", "[backend][contract]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  const double mu = 0.5;               // sqrt(0.5 * 0.5): the pair's coefficient
  const double onset = std::atan(mu);  // 26.6 degrees
  // Tolerance: 5 degrees below onset, the box creeps less than 2 mm in 1 s.
  CHECK(slide_on_slope(backend, onset - 5 * M_PI / 180, 0.5, 0.5) < 0.002);
  // 5 degrees above onset it slides with a = g (sin - mu cos); after 1 s the distance is
  // within 15% of a/2 (friction-pyramid and solver effects).
  const double angle = onset + 5 * M_PI / 180;
  const double a = kG * (std::sin(angle) - mu * std::cos(angle));
  CHECK(slide_on_slope(backend, angle, 0.5, 0.5) == Approx(0.5 * a).epsilon(0.15));
}

TEST_CASE("the tangential velocity of a sliding box is its actual velocity",
          "[backend][contract]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  auto w = default_registry().create(backend, {});
  add_ground(*w, 0.3);
  Pose p;
  p.position = {0, 0, 0.05};
  BodyId box = add_box(*w, {0.05, 0.05, 0.05}, 1.0, p, 0.3);
  step_n(*w, 50);  // settle onto the ground
  w->set_body_velocity(box, {2.0, 1.0, 0.0}, Vec3::Zero());
  step_n(*w, 100);
  std::vector<Contact> contacts;
  w->read_contacts(contacts);
  REQUIRE(!contacts.empty());
  const Vec3 v = velocity(*w, box);
  REQUIRE(v.norm() > 0.5);  // still sliding
  for (const auto& c : contacts) {
    const Vec3 slip = c.body_a == box ? c.tangential_velocity : Vec3(-c.tangential_velocity);
    // Tolerance: within 2% of the box's speed (the box barely rotates while sliding flat);
    // no component along the normal.
    CHECK((slip - Vec3(v.x(), v.y(), 0)).norm() < 0.02 * v.norm());
    CHECK(std::abs(slip.dot(c.normal)) < 1e-9);
  }
  if (w->capabilities().contact_friction_force) {
    // Kinetic friction opposes the slip and has magnitude mu * m * g (10%).
    const Vec3 f = contact_force_on(contacts, box);
    const Vec3 ft(f.x(), f.y(), 0);
    CHECK(ft.dot(v) < 0);
    CHECK(ft.norm() == Approx(0.3 * 1.0 * kG).epsilon(0.10));
  }
}

TEST_CASE("stale ids are refused", "[backend][contract]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  auto w = default_registry().create(backend, {});
  BodyId ground = add_ground(*w);
  Pose p;
  p.position = {0, 0, 0.05};
  BodyId a = add_box(*w, {0.05, 0.05, 0.05}, 1.0, p);
  HingeDesc h;
  h.parent = ground;
  h.child = a;
  JointId j = w->add_hinge(h);
  w->remove_body(a);  // removes the attached hinge too
  CHECK_FALSE(w->is_valid(a));
  CHECK_FALSE(w->is_valid(j));
  CHECK_THROWS_AS(w->set_body_pose(a, p), StaleIdError);
  CHECK_THROWS_AS(w->remove_joint(j), StaleIdError);
  BodyId b = add_box(*w, {0.05, 0.05, 0.05}, 1.0, p);
  CHECK(b.index == a.index);            // the slot is reused...
  CHECK(b.generation != a.generation);  // ...under a new generation
  CHECK_THROWS_AS(w->set_body_velocity(a, Vec3::Zero(), Vec3::Zero()), StaleIdError);
  CHECK_NOTHROW(w->set_body_velocity(b, Vec3::Zero(), Vec3::Zero()));
  CHECK_THROWS_AS(w->add_hinge(h), StaleIdError);  // h.child is the removed body
  BodyId forged{99, 0};
  CHECK_THROWS_AS(w->apply_force(forged, Vec3::Zero(), Vec3::Zero()), StaleIdError);
  step_n(*w, 10);
}

TEST_CASE("set_body_states is set_body_pose then set_body_velocity per body, or nothing",
          "[backend][contract]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  // Two worlds with the same three boxes, in free fall: one moved body by body, the other in
  // one call. Their states stay bit-identical, stepped and moved again.
  auto build = [&](World& w) {
    std::vector<BodyId> ids;
    for (int i = 0; i < 3; ++i) {
      Pose p;
      p.position = {0.2 * i, 0, 0.5};
      ids.push_back(add_box(w, {0.02, 0.03, 0.04}, 0.2 + 0.1 * i, p));
    }
    return ids;
  };
  auto w1 = default_registry().create(backend, {});
  auto w2 = default_registry().create(backend, {});
  const std::vector<BodyId> a = build(*w1), b = build(*w2);
  std::vector<Pose> poses(3);
  std::vector<Vec3> linear(3), angular(3);
  for (int round = 0; round < 3; ++round) {
    for (int i = 0; i < 3; ++i) {
      poses[i].position = {0.1 * i - 0.05 * round, 0.02 * round, 0.6 + 0.01 * i};
      poses[i].orientation = axis_angle(Vec3(1, 2 - i, 0.5), 0.2 * (i + round));
      linear[i] = {0.1 * round, -0.2 * i, 0.3};
      angular[i] = {1.0 * i, 0.5, -0.25 * round};
      w1->set_body_pose(a[i], poses[i]);
      w1->set_body_velocity(a[i], linear[i], angular[i]);
    }
    w2->set_body_states(b, poses, linear, angular);
    CHECK(state_hash(*w1) == state_hash(*w2));
    step_n(*w1, 20);
    step_n(*w2, 20);
    CHECK(state_hash(*w1) == state_hash(*w2));
  }
  // A refused call moves nothing, whichever entry is wrong.
  const std::uint64_t before = state_hash(*w2);
  std::vector<Pose> bad_pose = poses;
  bad_pose[2].position.x() = std::nan("");
  CHECK_THROWS_WITH(w2->set_body_states(b, bad_pose, linear, angular),
                    Catch::Contains("set_body_states.poses[2]"));
  std::vector<Vec3> bad_velocity = angular;
  bad_velocity[1].z() = INFINITY;
  CHECK_THROWS_WITH(w2->set_body_states(b, poses, linear, bad_velocity),
                    Catch::Contains("set_body_states.angular[1]"));
  CHECK_THROWS_AS(w2->set_body_states(b, std::span<const Pose>(poses).first(2), linear, angular),
                  ConfigError);
  CHECK(state_hash(*w2) == before);
  std::vector<BodyId> stale = b;
  w2->remove_body(b[1]);
  const std::uint64_t removed = state_hash(*w2);
  CHECK_THROWS_AS(w2->set_body_states(stale, poses, linear, angular), StaleIdError);
  CHECK(state_hash(*w2) == removed);
  stale.erase(stale.begin() + 1);
  poses.pop_back();
  linear.pop_back();
  angular.pop_back();
  CHECK_NOTHROW(w2->set_body_states(stale, poses, linear, angular));
  CHECK(state_hash(*w2) != removed);
}

namespace {
std::uint64_t run_scenario(World& w, double torque, int steps) {
  BodyId ground = add_ground(w);
  for (int i = 0; i < 4; ++i) {
    Pose p;
    p.position = {0.12 * i, 0.03 * i, 0.2 + 0.15 * i};
    p.orientation = axis_angle(Vec3(1, 2, 3), 0.3 * i);
    add_box(w, {0.05, 0.04, 0.03}, 0.5 + 0.1 * i, p);
  }
  BodyDesc bar;
  bar.shape = Capsule{0.02, 0.2};
  bar.mass = 0.3;
  bar.pose.position = {-0.5, 0, 0.5};
  BodyId b = w.add_body(bar);
  HingeDesc h;
  h.parent = ground;
  h.child = b;
  h.frame_in_parent.position = {-0.62, 0, 0.6};
  h.frame_in_child.position = {-0.12, 0, 0};
  JointId j = w.add_hinge(h);
  std::vector<double> tau(w.joint_slot_count(), 0.0);
  tau[j.index] = torque;
  w.set_joint_torques(tau);
  for (int i = 0; i < steps; ++i) w.step();
  return state_hash(w);
}
}  // namespace

TEST_CASE("the same scenario run twice gives a bit-identical state", "[backend][contract]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  auto w1 = default_registry().create(backend, {});
  auto w2 = default_registry().create(backend, {});
  auto w3 = default_registry().create(backend, {});
  // Interleave a different world between the two runs: per-world state must not leak.
  const std::uint64_t h1 = run_scenario(*w1, 0.2, 600);
  const std::uint64_t h3 = run_scenario(*w3, 0.25, 600);
  const std::uint64_t h2 = run_scenario(*w2, 0.2, 600);
  CHECK(h1 == h2);
  CHECK(h1 != h3);  // the hash does see a change in the inputs
}

TEST_CASE("capabilities are reported", "[backend][contract]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  auto w = default_registry().create(backend, {});
  Capabilities c = w->capabilities();
  CHECK(c.precision == "double");
  CHECK(c.deterministic);
  CHECK(w->backend_name() == backend);
  CHECK_FALSE(default_registry().info(backend).description.empty());
}

TEST_CASE("a backend loads as a run-time plugin", "[backend][contract]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  BackendRegistry fresh;
  CHECK(fresh.names().empty());
  const std::string file =
      std::string(GRASPLING_TEST_PLUGIN_DIR) + "/libgraspling_" + backend + "_plugin.so";
  auto added = fresh.load_plugin(file);
  REQUIRE(added == std::vector<std::string>{backend});
  auto w = fresh.create(backend, {});
  BodyDesc d;
  d.shape = Sphere{0.05};
  d.mass = 1.0;
  BodyId b = w->add_body(d);
  step_n(*w, 100);
  CHECK(position(*w, b).z() < -0.04);  // it falls under gravity
  // The search path finds the plugins; a name already registered is not loaded twice.
  auto more = fresh.load_plugins(GRASPLING_TEST_PLUGIN_DIR);
  CHECK(std::find(more.begin(), more.end(), backend) == more.end());
  const auto names = fresh.names();
  CHECK(std::set<std::string>(names.begin(), names.end()).size() == names.size());
}

TEST_CASE("velocity damping is a rate per second: v = v0 exp(-rate t)", "[backend][contract]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  WorldConfig cfg;
  cfg.gravity = Vec3::Zero();
  auto w = default_registry().create(backend, cfg);
  BodyDesc d;
  d.shape = Sphere{0.05};
  d.mass = 1.0;
  d.linear_velocity = {1.0, 0, 0};
  d.angular_velocity = {0, 0, 2.0};
  d.linear_damping = 2.0;
  d.angular_damping = 1.0;
  BodyId b = w->add_body(d);
  step_n(*w, 500);
  BodyStates s;
  w->read_body_states(s);
  // Tolerance: 1% of the analytic value after 0.5 s.
  CHECK(s.linear_velocity_of(b.index).x() == Approx(std::exp(-2.0 * 0.5)).epsilon(0.01));
  CHECK(s.angular_velocity_of(b.index).z() == Approx(2.0 * std::exp(-1.0 * 0.5)).epsilon(0.01));
}

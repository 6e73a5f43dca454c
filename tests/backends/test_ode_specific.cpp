// ODE-only checks of what the contract suite does not pin down: the x-axis capsule and
// cylinder, convex hulls, the AND rule of collision filtering, kinematic bodies, hinges on
// a static child, static teleports, angular and stiff springs, and the numbers behind the
// contract tests. Tagged [ode]; they pass trivially in a build without ODE.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <thread>

#include "graspling/backends.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/physics/convex_hull.hpp"
#include "support/scenes.hpp"

using namespace graspling;
using namespace graspling::physics;
using namespace graspling::test;

TEST_CASE("ode: the backend describes itself", "[ode]") {
  auto w = world_on("ode");
  if (!w) return;
  const std::string desc = default_registry().info("ode").description;
  CHECK(desc.find("0.16") != std::string::npos);
  CHECK(desc.find("double") != std::string::npos);
  CHECK(desc.find("dWorldQuickStep") != std::string::npos);
  const Capabilities c = w->capabilities();
  CHECK(c.convex_hull);
  CHECK(c.native_cylinder);
  CHECK(c.kinematic_bodies);
  CHECK(c.motion_type_switch);
  CHECK(c.angular_springs);
  CHECK(c.implicit_springs);
  CHECK(c.contact_friction_force);
}

TEST_CASE("ode: contract numbers (resting normal force, spring periods)", "[ode]") {
  auto w = world_on("ode");
  if (!w) return;
  add_ground(*w);
  BodyDesc d;
  d.shape = Box{{0.05, 0.05, 0.05}};
  d.mass = 2.0;
  d.pose.position = {0, 0, 0.05};
  BodyId box = w->add_body(d);
  step_n(*w, 500);
  std::vector<Contact> contacts;
  double sum = 0;
  for (int i = 0; i < 200; ++i) {
    REQUIRE(w->step().ok());
    w->read_contacts(contacts);
    for (const auto& c : contacts) {
      const Vec3 on_a = c.normal * c.normal_force + c.friction_force;
      sum += (c.body_a == box ? on_a.z() : -on_a.z()) / 200;
    }
  }
  const double z = states(*w).position_of(box.index).z();
  std::printf(
      "[ode] resting box: normal force %.5f N vs m g %.5f N (error %.3f%%), sinks %.4f mm\n", sum,
      2 * kG, 100 * (sum / (2 * kG) - 1), (0.05 - z) * 1e3);
  CHECK(sum == Approx(2 * kG).epsilon(0.005));

  // The contract's spring: k = 40, 160, 100 N/m on 0.1 kg, undamped, rotation locked.
  WorldConfig cfg;
  cfg.gravity = Vec3::Zero();
  auto ws = world_on("ode", cfg);
  BodyId a = add_anchor(*ws);
  const Vec3 start(0.01, -0.005, 0.002);
  BodyId b = add_free_box(*ws, {0.01, 0.01, 0.01}, 0.1, start);
  SpringDesc s;
  s.a = a;
  s.b = b;
  s.linear_stiffness = {40.0, 160.0, 100.0};
  s.linear_damping = Vec3::Zero();
  s.lock_rotation = true;
  ws->add_spring(s);
  std::vector<double> xs[3];
  for (int i = 0; i < 4000; ++i) {
    REQUIRE(ws->step().ok());
    const Vec3 p = states(*ws).position_of(b.index);
    for (int k = 0; k < 3; ++k) xs[k].push_back(p[k]);
  }
  for (int k = 0; k < 3; ++k) {
    const double expected = 2 * M_PI * std::sqrt(0.1 / s.linear_stiffness[k]);
    const double got = period_of(xs[k], 0.001);
    double amp = 0;
    for (int i = 3600; i < 4000; ++i) amp = std::max(amp, std::abs(xs[k][std::size_t(i)]));
    const double amp0 = std::abs(start[k]);
    std::printf(
        "[ode] spring axis %d: period %.5f s vs %.5f s (error %+.3f%%), amplitude after 4 s "
        "%.2f%% of initial\n",
        k, got, expected, 100 * (got / expected - 1), 100 * amp / amp0);
    CHECK(got == Approx(expected).epsilon(0.005));
    CHECK(amp == Approx(amp0).epsilon(0.02));  // no numerical damping
  }
  // Rotation stays locked.
  CHECK(states(*ws).orientation_of(b.index).angularDistance(Quat::Identity()) < 1e-6);
}

TEST_CASE("ode: friction onset angle on a slope", "[ode]") {
  if (!world_on("ode")) return;
  auto slide = [](double angle) {
    auto w = world_on("ode");
    const Quat tilt = axis_angle(Vec3(1, 1, 0), -angle);  // diagonal to the world axes
    BodyDesc slope;
    slope.shape = Box{{1.0, 1.0, 0.05}};
    slope.motion = MotionType::fixed;
    slope.pose.orientation = tilt;
    slope.pose.position = tilt * Vec3(0, 0, -0.05);
    slope.friction = 0.5;
    w->add_body(slope);
    BodyDesc d;
    d.shape = Box{{0.05, 0.05, 0.05}};
    d.mass = 1.0;
    d.friction = 0.5;
    d.pose.orientation = tilt;
    d.pose.position = tilt * Vec3(0, 0, 0.05);
    BodyId box = w->add_body(d);
    step_n(*w, 1000);
    return (states(*w).position_of(box.index) - d.pose.position).norm();
  };
  // Find the onset to 0.25 degree: the smallest angle at which the box moves > 1 cm in 1 s.
  double onset = 0;
  for (double deg = 24.0; deg <= 30.0; deg += 0.25) {
    if (slide(deg * M_PI / 180) > 0.01) {
      onset = deg;
      break;
    }
  }
  std::printf(
      "[ode] friction onset (slope tilted diagonally to the pyramid): %.2f deg vs atan(0.5) "
      "= %.2f deg\n",
      onset, std::atan(0.5) * 180 / M_PI);
  CHECK(onset == Approx(std::atan(0.5) * 180 / M_PI).margin(1.0));
}

TEST_CASE("ode: capsules and cylinders lie along the body x axis", "[ode]") {
  auto w = world_on("ode");
  if (!w) return;
  add_ground(*w);
  BodyDesc cyl;
  cyl.shape = Cylinder{0.03, 0.12};
  cyl.mass = 0.1;
  cyl.pose.position = {0, 0, 0.031};
  BodyId c = w->add_body(cyl);
  BodyDesc cap;
  cap.shape = Capsule{0.02, 0.2};
  cap.mass = 0.3;
  cap.pose.position = {0, 0.5, 0.021};
  BodyId k = w->add_body(cap);
  step_n(*w, 500);
  const BodyStates s = states(*w);
  // Lying on their side: they rest at their radius (an upright cylinder would rest at 0.06 m).
  CHECK(s.position_of(c.index).z() == Approx(0.03).margin(5e-4));
  CHECK(s.position_of(k.index).z() == Approx(0.02).margin(5e-4));
  CHECK(s.orientation_of(c.index).angularDistance(Quat::Identity()) < 0.01);
  std::vector<Contact> contacts;
  w->read_contacts(contacts);
  double xmin = 1, xmax = -1;
  for (const auto& ct : contacts)
    if (ct.body_a == c || ct.body_b == c) {
      xmin = std::min(xmin, ct.position.x());
      xmax = std::max(xmax, ct.position.x());
    }
  // The cylinder touches along its length, x in [-0.06, 0.06].
  CHECK(xmax - xmin == Approx(0.12).margin(0.005));
}

TEST_CASE("ode: a convex hull collides as a hull", "[ode]") {
  auto w = world_on("ode");
  if (!w) return;
  add_ground(*w);
  // A tetrahedron-ish wedge: it must rest on its broad face, at the hull's height.
  std::vector<Vec3> pts = {
      {-0.05, -0.05, 0}, {0.05, -0.05, 0}, {-0.05, 0.05, 0}, {0.05, 0.05, 0}, {0, 0, 0.04}};
  Vec3 offset;
  BodyDesc d;
  d.shape = ConvexHull{centered_hull(pts, &offset)};
  d.mass = 0.2;
  d.pose.position = Vec3(0, 0, 0.001) + offset;
  BodyId h = w->add_body(d);
  step_n(*w, 1000);
  const BodyStates s = states(*w);
  std::printf("[ode] hull pyramid rests with its base at z = %.5f m, tilt %.5f rad\n",
              s.position_of(h.index).z() - offset.z(),
              s.orientation_of(h.index).angularDistance(Quat::Identity()));
  CHECK(s.position_of(h.index).z() - offset.z() == Approx(0).margin(1e-3));
  CHECK(s.orientation_of(h.index).angularDistance(Quat::Identity()) < 0.05);
}

TEST_CASE("ode: collision filtering uses the AND rule and pair switches", "[ode]") {
  auto w = world_on("ode");
  if (!w) return;
  BodyId ground = add_ground(*w);
  auto drop = [&](std::uint32_t group, std::uint32_t mask, double x) {
    BodyDesc d;
    d.shape = Sphere{0.05};
    d.mass = 1.0;
    d.pose.position = {x, 0, 0.06};
    d.collision_group = group;
    d.collision_mask = mask;
    return w->add_body(d);
  };
  // Ground: group 1, mask all. Sphere group 2 with mask ~1: ground collides with it (1 & ~1
  // fails the sphere's side) only under OR semantics; under AND it falls through.
  BodyId through = drop(2, ~1u, 0.0);
  BodyId rests = drop(2, 0xffffffffu, 0.5);
  BodyId toggled = drop(2, 0xffffffffu, -0.5);
  w->set_pair_collision(toggled, ground, false);
  step_n(*w, 300);
  BodyStates s = states(*w);
  CHECK(s.position_of(through.index).z() < -0.1);
  CHECK(s.position_of(rests.index).z() == Approx(0.05).margin(1e-3));
  CHECK(s.position_of(toggled.index).z() < -0.1);
  // Re-enabled below the ground: it is now in contact again and gets pushed.
  Pose p;
  p.position = {-0.5, 0, 0.049};
  w->set_pair_collision(toggled, ground, true);
  w->set_body_pose(toggled, p);
  w->set_body_velocity(toggled, Vec3::Zero(), Vec3::Zero());
  step_n(*w, 300);
  CHECK(states(*w).position_of(toggled.index).z() == Approx(0.05).margin(1e-3));
}

TEST_CASE("ode: kinematic bodies move by their velocity and push dynamic ones", "[ode]") {
  auto w = world_on("ode");
  if (!w) return;
  add_ground(*w);
  BodyId pusher = add_kinematic_box(*w, {0.05, 0.2, 0.05}, {-0.2, 0, 0.051}, {0.5, 0, 0});
  BodyId box = add_plain_box(*w, {0.05, 0.05, 0.05}, 1.0, {0.0, 0, 0.05});
  step_n(*w, 1000);
  BodyStates s = states(*w);
  CHECK(s.position_of(pusher.index).x() == Approx(0.3).margin(1e-9));  // unaffected, exact
  CHECK(s.position_of(box.index).x() > 0.35);                          // pushed ahead of it
  // A kinematic body ignores gravity; a dynamic one switched to kinematic stops falling, and
  // switched back (with its mass restored) falls onto the ground.
  w->set_body_velocity(pusher, Vec3::Zero(), Vec3::Zero());
  Pose up;
  up.position = {-1.0, 0, 0.5};
  w->set_body_pose(pusher, up);
  w->set_body_motion(pusher, MotionType::kinematic);  // no-op
  w->step();
  CHECK(states(*w).position_of(pusher.index).z() == Approx(0.5));
  BodyId later = add_plain_box(*w, {0.05, 0.05, 0.05}, 1.0, {1.0, 0.5, 0.5});
  w->set_body_motion(later, MotionType::kinematic);
  step_n(*w, 200);
  CHECK(states(*w).position_of(later.index).z() == Approx(0.5));
  w->set_body_motion(later, MotionType::dynamic);
  step_n(*w, 500);
  CHECK(states(*w).position_of(later.index).z() == Approx(0.05).margin(1e-3));
  CHECK_THROWS_AS(w->set_body_motion(pusher, MotionType::dynamic), ConfigError);  // no mass
}

TEST_CASE("ode: a hinge on a static child keeps the contract's signs and limits", "[ode]") {
  WorldConfig cfg;
  cfg.gravity = Vec3::Zero();
  auto w = world_on("ode", cfg);
  if (!w) return;
  // The movable bar is the parent, the static base the child (the reverse of the contract
  // test): the angle is the child (base) frame's rotation relative to the bar's.
  BodyId b0 = add_anchor(*w, 0.01);
  BodyId b1 = add_free_box(*w, {0.1, 0.01, 0.01}, 0.5, {0.1, 0, 0});
  HingeDesc h;
  h.parent = b1;
  h.child = b0;
  h.frame_in_parent.position = {-0.1, 0, 0};
  h.frame_in_parent.orientation = axis_angle(Vec3::UnitX(), M_PI / 2);  // z -> -y
  h.frame_in_child.orientation = axis_angle(Vec3::UnitX(), M_PI / 2);
  h.limited = true;
  h.lower = -0.5;
  h.upper = 0.3;
  JointId j = w->add_hinge(h);
  std::vector<double> tau(w->joint_slot_count(), 0.0);
  JointStates js;
  for (double torque : {0.5, -0.5}) {
    tau[j.index] = torque;
    w->set_joint_torques(tau);
    step_n(*w, 1500);
    w->read_joint_states(js);
    // +tau on the child (the static base) means -tau about -y on the bar: its tip goes down,
    // so the base turns positively relative to the bar, up to the upper limit.
    const double limit = torque > 0 ? 0.3 : -0.5;
    CHECK(js.angle[j.index] == Approx(limit).margin(0.01));
    const Vec3 tip = states(*w).pose_of(b1.index).transform_point({0.1, 0, 0});
    CHECK(std::atan2(-tip.z(), tip.x()) == Approx(limit).margin(0.01));
  }
}

TEST_CASE("ode: teleporting a static body carries its joints along", "[ode]") {
  WorldConfig cfg;
  cfg.gravity = Vec3::Zero();
  auto w = world_on("ode", cfg);
  if (!w) return;
  BodyId b0 = add_anchor(*w, 0.01);
  BodyId b1 = add_free_box(*w, {0.1, 0.01, 0.01}, 0.5, {0.1, 0, 0});
  FixedJointDesc f;
  f.parent = b0;
  f.child = b1;
  f.frame_in_child.position = {-0.1, 0, 0};
  w->add_fixed_joint(f);
  step_n(*w, 10);
  Pose moved;
  moved.position = {0, 0, 1};
  w->set_body_pose(b0, moved);
  Pose bar_pose;
  bar_pose.position = {0.1, 0, 1};
  w->set_body_pose(b1, bar_pose);
  step_n(*w, 200);
  CHECK((states(*w).position_of(b1.index) - Vec3(0.1, 0, 1)).norm() < 1e-6);
}

TEST_CASE("ode: angular springs oscillate with period 2 pi sqrt(I/k)", "[ode]") {
  WorldConfig cfg;
  cfg.gravity = Vec3::Zero();
  auto w = world_on("ode", cfg);
  if (!w) return;
  BodyId a = add_anchor(*w);
  BodyDesc d;
  d.shape = Box{{0.05, 0.02, 0.01}};
  d.mass = 0.2;
  d.collision_mask = 0;
  d.angular_velocity = {0, 0, 0.5};
  BodyId b = w->add_body(d);
  SpringDesc s;
  s.a = a;
  s.b = b;
  s.linear_stiffness = Vec3::Constant(1e3);
  s.linear_damping = Vec3::Constant(1.0);
  s.angular_stiffness = {0.0, 0.0, 0.02};  // x, y free; z sprung
  w->add_spring(s);
  const double Izz = 0.2 * (0.1 * 0.1 + 0.04 * 0.04) / 12;
  std::vector<double> angle;
  for (int i = 0; i < 3000; ++i) {
    REQUIRE(w->step().ok());
    const Quat q = states(*w).orientation_of(b.index);
    angle.push_back(2 * std::atan2(q.z(), q.w()));
  }
  const double expected = 2 * M_PI * std::sqrt(Izz / 0.02);
  const double got = period_of(angle, 0.001);
  std::printf("[ode] angular spring: period %.5f s vs %.5f s (error %+.3f%%)\n", got, expected,
              100 * (got / expected - 1));
  CHECK(got == Approx(expected).epsilon(0.01));
}

TEST_CASE("ode: stiff springs stay stable far beyond the explicit bound", "[ode]") {
  // A 0.5 g pad cube on k = 5000 N/m per axis at dt = 1/240 s: omega dt = 13, six times the
  // explicit limit of 2. The implicit rows keep it bounded and it rings at about its period.
  WorldConfig cfg;
  cfg.gravity = Vec3::Zero();
  cfg.time_step = 1.0 / 240;
  auto w = world_on("ode", cfg);
  if (!w) return;
  BodyId a = add_anchor(*w);
  BodyId b = add_free_box(*w, {0.003, 0.003, 0.003}, 5e-4, {0.002, 0.001, -0.001});
  SpringDesc s;
  s.a = a;
  s.b = b;
  s.linear_stiffness = Vec3::Constant(5000);
  s.linear_damping = Vec3::Constant(0.05);
  s.lock_rotation = true;
  w->add_spring(s);
  double peak = 0;
  for (int i = 0; i < 2400; ++i) {
    REQUIRE(w->step().ok());
    peak = std::max(peak, states(*w).position_of(b.index).norm());
  }
  CHECK(peak < 0.0025);                                  // never beyond its initial 2.4 mm offset
  CHECK(states(*w).position_of(b.index).norm() < 1e-4);  // and damped out in 10 s
}

TEST_CASE("ode: static friction holds a pushed box; a force lasts one step", "[ode]") {
  auto w = world_on("ode");
  if (!w) return;
  BodyId ground = add_ground(*w, 0.4);
  BodyDesc d;
  d.shape = Box{{0.05, 0.05, 0.05}};
  d.mass = 1.0;
  d.friction = 0.4;
  d.pose.position = {0, 0, 0.05};
  BodyId box = w->add_body(d);
  step_n(*w, 100);
  // A steady horizontal push of 2 N (< mu m g = 3.9 N) at the centre: static friction takes
  // it (the first steps the box rocks a little on its soft contacts).
  for (int i = 0; i < 300; ++i) {
    w->apply_force(box, {2.0, 0, 0}, {0, 0, 0.05});
    REQUIRE(w->step().ok());
  }
  std::vector<Contact> contacts;
  w->read_contacts(contacts);
  Vec3 friction = Vec3::Zero();
  for (const auto& c : contacts) {
    CHECK(((c.body_a == box && c.body_b == ground) || (c.body_a == ground && c.body_b == box)));
    friction += c.body_a == box ? c.friction_force : Vec3(-c.friction_force);
  }
  CHECK(friction.x() == Approx(-2.0).margin(0.01));
  CHECK(std::abs(states(*w).position_of(box.index).x()) < 1e-4);

  // In free space a force acts for exactly the next step: dv = F h / m, then nothing.
  WorldConfig cfg;
  cfg.gravity = Vec3::Zero();
  auto free = world_on("ode", cfg);
  BodyDesc s;
  s.shape = Sphere{0.05};
  s.mass = 2.0;
  BodyId ball = free->add_body(s);
  free->apply_force(ball, {4.0, 0, 0}, {0, 0, 0.05});  // above the centre: also a torque
  step_n(*free, 1);
  const Vec3 v = states(*free).linear_velocity_of(ball.index);
  const Vec3 wv = states(*free).angular_velocity_of(ball.index);
  CHECK(v.x() == Approx(4.0 * 0.001 / 2.0));
  CHECK(wv.y() == Approx(0.05 * 4.0 * 0.001 / (0.4 * 2.0 * 0.05 * 0.05)));
  step_n(*free, 10);
  CHECK(states(*free).linear_velocity_of(ball.index).x() == Approx(v.x()));
}

TEST_CASE("ode: removing bodies with live contacts and reusing slots", "[ode]") {
  auto w = world_on("ode");
  if (!w) return;
  add_ground(*w);
  std::vector<BodyId> boxes;
  for (int i = 0; i < 5; ++i) {
    BodyDesc d;
    d.shape = Box{{0.05, 0.05, 0.05}};
    d.mass = 1.0;
    d.pose.position = {0.2 * i, 0, 0.05};
    boxes.push_back(w->add_body(d));
  }
  SpringDesc s;
  s.a = boxes[0];
  s.b = boxes[1];
  s.frame_in_a.position = {0.1, 0, 0};
  s.frame_in_b.position = {-0.1, 0, 0};
  w->add_spring(s);
  step_n(*w, 20);
  w->remove_body(boxes[1]);
  std::vector<Contact> contacts;
  w->read_contacts(contacts);
  for (const auto& c : contacts) CHECK(w->is_valid(c.body_a));
  BodyDesc d;
  d.shape = Sphere{0.05};
  d.mass = 1.0;
  d.pose.position = {0.2, 0, 0.3};
  BodyId again = w->add_body(d);
  CHECK(again.index == boxes[1].index);
  step_n(*w, 500);
  CHECK(states(*w).position_of(again.index).z() == Approx(0.05).margin(1e-3));
}

namespace {

// A ground and `n` boxes and cylinders dropped on one another, `spacing` m apart: many
// contact rows, which quickstep reorders with ODE's dRand every 8th iteration.
void add_pile(World& w, int n, double spacing) {
  add_ground(w);
  for (int i = 0; i < n; ++i) {
    BodyDesc d;
    d.shape = i % 2 ? Shape(Box{{0.03, 0.04, 0.05}}) : Shape(Cylinder{0.03, 0.1});
    d.mass = 0.3;
    d.pose.position = {0.01 * i, 0.005 * i, 0.08 + spacing * i};
    d.pose.orientation = axis_angle(Vec3(1, 2, 3), 0.4 * i);
    w.add_body(d);
  }
}

}  // namespace

TEST_CASE("ode: worlds are deterministic when interleaved", "[ode]") {
  if (!world_on("ode")) return;
  auto build = [](World& w) { add_pile(w, 6, 0.1); };
  auto w1 = world_on("ode"), w2 = world_on("ode");
  build(*w1);
  build(*w2);
  for (int i = 0; i < 800; ++i) {
    w1->step();
    auto other = world_on("ode");  // a third world stepping in between
    build(*other);
    other->step();
    w2->step();
  }
  CHECK(state_hash(*w1) == state_hash(*w2));
}

TEST_CASE("ode: worlds on two threads step at once and give the numbers they give alone", "[ode]") {
  if (!world_on("ode")) return;
  auto pile = [] {  // a shared generator or scheduler would show in its contacts
    auto w = world_on("ode");
    add_pile(*w, 8, 0.07);
    return w;
  };
  auto alone = pile();
  CHECK(alone->capabilities().parallel_worlds);  // this build's dRand is the one ODE calls
  step_n(*alone, 600);
  const auto want = state_hash(*alone);
  auto a = pile(), b = pile();
  // Catch's assertions are not thread-safe (ThreadSanitizer reports them): the threads only
  // count failed steps, and the main thread checks.
  auto steps_failed = [](World& w) {
    int failed = 0;
    for (int i = 0; i < 600; ++i) failed += !w.step().ok();
    return failed;
  };
  int failed_a = -1, failed_b = -1;
  std::thread ta([&] { failed_a = steps_failed(*a); });
  std::thread tb([&] { failed_b = steps_failed(*b); });
  ta.join();
  tb.join();
  CHECK(failed_a == 0);
  CHECK(failed_b == 0);
  CHECK(state_hash(*a) == want);
  CHECK(state_hash(*b) == want);
}

TEST_CASE("ode: the plugin registers the backend", "[ode]") {
  if (!world_on("ode")) return;
  BackendRegistry fresh;
  auto added =
      fresh.load_plugin(std::string(GRASPLING_TEST_PLUGIN_DIR) + "/libgraspling_ode_plugin.so");
  REQUIRE(added == std::vector<std::string>{"ode"});
  auto w = fresh.create("ode", {});
  BodyDesc d;
  d.shape = Sphere{0.05};
  d.mass = 1.0;
  BodyId b = w->add_body(d);
  step_n(*w, 100);
  CHECK(states(*w).position_of(b.index).z() < -0.04);
}

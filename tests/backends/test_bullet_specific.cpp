// Bullet-only checks of what the contract suite does not pin down: margins that do not
// inflate shapes, the x-axis capsule and cylinder, hulls and non-diagonal inertias (principal
// axes), the pair rules for friction and restitution, kinematic bodies and motion switches,
// pair filtering, steady contacts of a sliding box, angular springs. Tagged [bullet]; they
// pass trivially in a build without Bullet.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "graspling/backends.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/physics/convex_hull.hpp"
#include "support/scenes.hpp"

using namespace graspling;
using namespace graspling::physics;
using namespace graspling::test;

TEST_CASE("bullet: the backend describes itself", "[bullet]") {
  auto w = world_on("bullet");
  if (!w) return;
  const std::string desc = default_registry().info("bullet").description;
  CHECK(desc.find("Bullet 3.24") != std::string::npos);
  CHECK(desc.find("double precision") != std::string::npos);
  const Capabilities c = w->capabilities();
  CHECK(c.convex_hull);
  CHECK(c.native_cylinder);
  CHECK(c.kinematic_bodies);
  CHECK(c.motion_type_switch);
  CHECK(c.angular_springs);
  CHECK_FALSE(c.implicit_springs);
  CHECK(c.contact_friction_force);
  CHECK(c.deterministic);
  CHECK(c.precision == "double");
}

TEST_CASE("bullet: shapes rest at their true size, margins do not inflate them", "[bullet]") {
  if (!world_on("bullet")) return;
  // Each shape rests on the floor with its centre at `height` (capsule and cylinder lie
  // along their local x axis, on their side).
  std::vector<Vec3> hull_points;
  for (int i = 0; i < 8; ++i)
    hull_points.push_back({i & 1 ? 0.02 : -0.02, i & 2 ? 0.015 : -0.015, i & 4 ? 0.01 : -0.01});
  hull_points.push_back({0.0, 0.0, 0.004});  // an interior point, ignored by the hull
  struct Case {
    Shape shape;
    double height;
  };
  const std::vector<Case> cases = {{Box{{0.003, 0.003, 0.003}}, 0.003},
                                   {Box{{0.05, 0.04, 0.02}}, 0.02},
                                   {Sphere{0.02}, 0.02},
                                   {Capsule{0.015, 0.08}, 0.015},
                                   {Cylinder{0.03, 0.12}, 0.03},
                                   {ConvexHull{hull_points}, 0.01}};
  for (const Case& c : cases) {
    auto w = world_on("bullet");
    add_ground(*w);
    BodyDesc d;
    d.shape = c.shape;
    d.mass = 0.1;
    d.pose.position = {0, 0, c.height};
    if (std::holds_alternative<ConvexHull>(c.shape)) {
      Vec3 offset;
      d.shape = ConvexHull{centered_hull(hull_points, &offset)};
      d.pose.position.z() += offset.z();  // centroid moved: keep the hull where it was
    }
    BodyId b = w->add_body(d);
    step_n(*w, 500);
    INFO("shape " << shape_name(c.shape));
    const BodyStates s = states(*w);
    const Vec3 lowest = std::holds_alternative<ConvexHull>(c.shape)
                            ? Vec3(s.position_of(b.index) - d.pose.position)
                            : Vec3(s.position_of(b.index) - Vec3(0, 0, c.height));
    // Tolerance: 2 um (Bullet's default 4 cm margin would float the 3 mm cube 4 cm up).
    CHECK(std::abs(lowest.z()) < 2e-6);
    // Still lying along x: the round shapes did not roll onto another axis.
    CHECK(s.orientation_of(b.index).angularDistance(Quat::Identity()) < 1e-3);
  }
}

TEST_CASE("bullet: pair friction is sqrt(fa fb), restitution max(ra, rb)", "[bullet]") {
  if (!world_on("bullet")) return;
  // sqrt(0.25 * 1.0) = 0.5: the onset is atan(0.5) = 26.57 deg (with the product, 0.25, it
  // would be 14 deg).
  const double onset = std::atan(0.5);
  CHECK(slide_on_slope("bullet", onset - 2 * M_PI / 180, 0.25, 1.0) < 0.001);
  CHECK(slide_on_slope("bullet", onset + 2 * M_PI / 180, 0.25, 1.0) > 0.05);

  auto w = world_on("bullet");
  add_ground(*w, 0.5, 0.0);
  BodyDesc ball;
  ball.shape = Sphere{0.02};
  ball.mass = 0.1;
  ball.restitution = 0.8;
  ball.pose.position = {0, 0, 0.5};
  BodyId b = w->add_body(ball);
  double impact = 0, rebound = 0;
  for (int i = 0; i < 600; ++i) {
    REQUIRE(w->step().ok());
    const double vz = states(*w).linear_velocity_of(b.index).z();
    if (rebound == 0) impact = std::min(impact, vz);
    rebound = std::max(rebound, vz);
  }
  // Tolerance: 3% on the coefficient (max(0.8, 0) = 0.8; with Bullet's default Baumgarte
  // push-out the ball came back at 0.93).
  CHECK(rebound / -impact == Approx(0.8).epsilon(0.03));
}

TEST_CASE("bullet: kinematic bodies move by their velocity and switch motion", "[bullet]") {
  auto w = world_on("bullet");
  if (!w) return;
  add_ground(*w);
  BodyId pusher = add_kinematic_box(*w, {0.05, 0.05, 0.05}, {-0.2, 0, 0.05}, {0.5, 0, 0});
  BodyId box = add_plain_box(*w, {0.05, 0.05, 0.05}, 0.5, {0.0, 0, 0.05});
  step_n(*w, 1000);
  BodyStates s = states(*w);
  // 1 s at 0.5 m/s, unaffected by the box it pushes; the velocity reads back exactly.
  CHECK(s.position_of(pusher.index).x() == Approx(0.3).margin(1e-9));
  CHECK(s.linear_velocity_of(pusher.index) == Vec3(0.5, 0, 0));
  CHECK(s.position_of(box.index).x() > 0.15);  // pushed ahead of it

  w->set_body_velocity(pusher, Vec3::Zero(), {0, 0, 1.0});
  step_n(*w, 500);
  const Quat q = states(*w).orientation_of(pusher.index);
  CHECK(2 * std::atan2(q.z(), q.w()) == Approx(0.5).margin(1e-6));  // 0.5 s at 1 rad/s

  // Dynamic -> kinematic (keeps its velocity, then the one set) -> dynamic (mass restored).
  w->set_body_motion(box, MotionType::kinematic);
  w->set_body_velocity(box, {0, 0, 0.1}, Vec3::Zero());
  const double z0 = states(*w).position_of(box.index).z();
  step_n(*w, 100);
  CHECK(states(*w).position_of(box.index).z() - z0 == Approx(0.01).margin(1e-9));
  w->set_body_motion(box, MotionType::dynamic);
  step_n(*w, 600);
  CHECK(states(*w).position_of(box.index).z() == Approx(0.05).margin(1e-3));  // fell back
  CHECK_THROWS_AS(w->set_body_motion(pusher, MotionType::dynamic), ConfigError);
}

TEST_CASE("bullet: pair filtering drops contacts, groups and masks filter", "[bullet]") {
  auto w = world_on("bullet");
  if (!w) return;
  BodyId ground = add_ground(*w);
  BodyDesc d;
  d.shape = Box{{0.05, 0.05, 0.05}};
  d.mass = 1;
  d.pose.position = {0, 0, 0.05};
  BodyId a = w->add_body(d);
  d.pose.position = {0.3, 0, 0.05};
  d.collision_group = 2;
  d.collision_mask = ~2u;
  BodyId b = w->add_body(d);
  d.pose.position = {0.3, 0, 0.15};  // on b, but in b's group, which b's mask excludes
  BodyId c = w->add_body(d);
  step_n(*w, 300);
  CHECK(states(*w).position_of(c.index).z() == Approx(0.05).margin(0.002));  // sank into b

  w->set_pair_collision(ground, a, false);
  std::vector<Contact> contacts;
  step_n(*w, 1);
  w->read_contacts(contacts);
  for (const auto& k : contacts) CHECK_FALSE((k.body_a == a || k.body_b == a));
  step_n(*w, 300);
  CHECK(states(*w).position_of(a.index).z() < -0.1);  // fell through the floor
  w->set_pair_collision(ground, a, true);
  w->set_body_pose(a, Pose{{0, 0, 0.06}, Quat::Identity()});
  w->set_body_velocity(a, Vec3::Zero(), Vec3::Zero());
  step_n(*w, 300);
  CHECK(states(*w).position_of(a.index).z() == Approx(0.05).margin(0.002));
  (void)b;
}

TEST_CASE("bullet: a non-diagonal inertia is used through its principal axes", "[bullet]") {
  WorldConfig cfg;
  cfg.gravity = Vec3::Zero();
  auto w = world_on("bullet", cfg);
  if (!w) return;
  // An irregular tetrahedron: its inertia about the centroid has off-diagonal terms.
  const std::vector<Vec3> pts = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.05, 0}, {0.02, 0.01, 0.07}};
  BodyDesc d;
  d.shape = ConvexHull{centered_hull(pts)};
  d.mass = 0.3;
  d.pose.position = {0.1, 0.2, 0.3};
  d.pose.orientation = axis_angle(Vec3(1, 1, 0), 0.4);
  d.angular_velocity = {1, 2, 3};
  BodyId b = w->add_body(d);
  const Mat3 I = mass_properties(d.shape).inertia_per_mass * d.mass;
  REQUIRE(std::abs(I(0, 1)) > 1e-3 * I.trace());
  BodyStates s = states(*w);
  // The pose reads back in the graspling body frame, not Bullet's principal frame.
  CHECK((s.position_of(b.index) - d.pose.position).norm() < 1e-12);
  CHECK(s.orientation_of(b.index).angularDistance(d.pose.orientation) < 1e-9);
  auto momentum = [&] {
    const BodyStates st = states(*w);
    const Mat3 R = st.orientation_of(b.index).toRotationMatrix();
    return Vec3(R * I * R.transpose() * st.angular_velocity_of(b.index));
  };
  const Vec3 L0 = momentum();
  step_n(*w, 1000);
  // Torque-free: the world angular momentum with the core's tensor is conserved (0.1%),
  // which holds only if Bullet integrates that tensor.
  CHECK((momentum() - L0).norm() < 1e-3 * L0.norm());
}

TEST_CASE("bullet: a sliding box keeps four contacts and a steady normal force", "[bullet]") {
  auto w = world_on("bullet");
  if (!w) return;
  add_ground(*w, 0.3);
  BodyDesc d;
  d.shape = Box{{0.05, 0.05, 0.05}};
  d.mass = 1.0;
  d.pose.position = {0, 0, 0.05};
  d.friction = 0.3;
  BodyId box = w->add_body(d);
  step_n(*w, 50);
  w->set_body_velocity(box, {2.0, 1.0, 0.0}, Vec3::Zero());
  std::vector<Contact> contacts;
  double mean_n = 0, mean_f = 0, worst_n = 0;
  int fewer = 0;
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    REQUIRE(w->step().ok());
    w->read_contacts(contacts);
    double normal = 0;
    Vec3 friction = Vec3::Zero();
    for (const auto& c : contacts) {
      const double sign = c.body_a == box ? 1 : -1;
      normal += sign * c.normal.z() * c.normal_force;
      friction += sign * c.friction_force;
    }
    if (contacts.size() < 4) ++fewer;
    mean_n += normal / n;
    mean_f += friction.norm() / n;
    worst_n = std::max(worst_n, std::abs(normal / (d.mass * kG) - 1));
  }
  std::printf(
      "[bullet] sliding box: mean N/mg %.4f, worst step %.3f, mean |F|/(mu m g) %.4f, "
      "steps with < 4 contacts %d of %d\n",
      mean_n / (d.mass * kG), worst_n, mean_f / (0.3 * d.mass * kG), fewer, n);
  // Tolerances: mean normal force within 1% of m g and no single step off by more than 5%
  // (with Bullet's box-box detector and its manifold update the box rocked on its leading
  // edge and single steps were off by 50%); kinetic friction within 3% of mu m g.
  CHECK(mean_n == Approx(d.mass * kG).epsilon(0.01));
  CHECK(worst_n < 0.05);
  CHECK(mean_f == Approx(0.3 * d.mass * kG).epsilon(0.03));
  CHECK(fewer < n / 10);
}

TEST_CASE("bullet: angular springs have the period of their stiffness", "[bullet]") {
  WorldConfig cfg;
  cfg.gravity = Vec3::Zero();
  auto w = world_on("bullet", cfg);
  if (!w) return;
  BodyId a = add_anchor(*w, 0.01);
  BodyDesc d;
  d.shape = Box{{0.02, 0.02, 0.02}};
  d.mass = 0.2;
  d.collision_mask = 0;
  d.pose.orientation = axis_angle(Vec3::UnitZ(), 0.05);
  BodyId b = w->add_body(d);
  SpringDesc s;
  s.a = a;
  s.b = b;
  s.linear_stiffness = Vec3::Constant(1000);
  s.linear_damping = Vec3::Zero();
  s.angular_stiffness = {0, 0, 0.01};
  w->add_spring(s);
  std::vector<double> theta;
  for (int i = 0; i < 3000; ++i) {
    REQUIRE(w->step().ok());
    const Quat q = states(*w).orientation_of(b.index);
    theta.push_back(2 * std::atan2(q.z(), q.w()));
  }
  std::vector<double> up;
  for (std::size_t i = 1; i < theta.size(); ++i)
    if (theta[i - 1] < 0 && theta[i] >= 0)
      up.push_back((double(i) - 1 + theta[i - 1] / (theta[i - 1] - theta[i])) * 1e-3);
  REQUIRE(up.size() >= 2);
  const double period = (up.back() - up.front()) / double(up.size() - 1);
  const double inertia = d.mass * (0.02 * 0.02 + 0.02 * 0.02) / 3;
  // Tolerance: 2% of 2 pi sqrt(I / k).
  CHECK(period == Approx(2 * M_PI * std::sqrt(inertia / 0.01)).epsilon(0.02));
}

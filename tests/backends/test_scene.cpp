// Scene on every backend: shipped meshes rest on a plane at the height their geometry
// predicts, the presenter holds a target still and releases it into free fall, a push is
// resisted softly, and the retina's depth comes from the world's body states.
#include <catch2/catch.hpp>

#include <filesystem>

#include "support/backends.hpp"
#include "support/scenes.hpp"

#include "graspling/body/hand_arm.hpp"
#include "graspling/control/arm_controller.hpp"
#include "graspling/scene/presenter.hpp"
#include "graspling/scene/target.hpp"
#include "graspling/scene/target_sampler.hpp"
#include "graspling/vision/retina.hpp"

using namespace graspling;
using namespace graspling::test;
using scene::Presenter;
using scene::Target;

namespace {
std::filesystem::path mesh_dir() {
  return std::filesystem::path(GRASPLING_TEST_DATA_DIR).parent_path().parent_path() / "data" /
         "meshes";
}
// Height of the body origin above a plane it rests on in orientation q: minus the lowest
// surface point's z.
double predicted_height(const Target& t, const Quat& q) {
  double lo = 1e9;
  for (const auto& v : std::get<ConvexHull>(t.shape()).points) lo = std::min(lo, (q * v).z());
  return -lo;
}
}  // namespace

TEST_CASE("each shipped mesh rests on a plane at the height its geometry predicts",
          "[backend][scene]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  struct Case {
    const char* file;
    double scale;
    double flat_height;  // m, half the height when resting on a flat face; 0 = any face
  };
  const Case cases[] = {{"box.obj", 1.0, 0.015},
                        {"hex_prism.stl", 0.001, 0.025},
                        {"wedge.gltf", 1.0, 0.015},
                        {"icosphere.ply", 1.0, 0.0}};
  for (const auto& c : cases) {
    auto w = world_on(backend);
    add_ground(*w, 1.0);
    const Target t = Target::from_mesh(mesh_dir() / c.file, c.scale, 500.0);
    Pose p;
    // Dropped from 5 mm above its resting height; the icosphere tilted a little, so it
    // settles on some face rather than balancing on a vertex.
    if (c.flat_height == 0) p.orientation = axis_angle(Vec3(1, 2, 3), 0.3);
    p.position = {0, 0, predicted_height(t, p.orientation) + 0.005};
    const BodyId b = w->add_body(t.body_desc(p));
    step_n(*w, 2000);
    const BodyStates s = states(*w);
    const double z = s.position_of(b.index).z();
    const double want = predicted_height(t, s.orientation_of(b.index));
    WARN(backend << " " << c.file << ": rests at " << z * 1000 << " mm, geometry predicts "
                 << want * 1000 << " mm (mass " << t.mass() * 1000 << " g)");
    CHECK(std::abs(z - want) < 0.002);
    if (c.flat_height > 0) CHECK(std::abs(z - c.flat_height) < 0.002);
    CHECK(s.linear_velocity_of(b.index).norm() < 0.01);
  }
}

TEST_CASE("the default cylinder rests on its side at its radius", "[backend][scene]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  auto w = world_on(backend);
  add_ground(*w, 1.0);
  const Target t = Target::create();
  Pose p;
  p.position = {0, 0, 0.035};
  const BodyId b = w->add_body(t.body_desc(p));
  step_n(*w, 1500);
  const double z = position(*w, b).z();
  WARN(backend << " cylinder: rests at " << z * 1000 << " mm, radius 30 mm");
  CHECK(std::abs(z - 0.03) < 0.002);
}

TEST_CASE("a presented target is held within 1 mm for 2 s, and falls freely when released",
          "[backend][scene]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  auto w = world_on(backend);
  const Target t = Target::create();
  Presenter presenter = Presenter::create();
  Pose hold;
  hold.position = {0.45, 0.1, -0.2};
  hold.orientation = axis_angle(Vec3::UnitZ(), 0.4);  // axis horizontal, turned 0.4 rad
  const BodyId b = presenter.present(*w, t, hold);
  BodyStates s;
  double drift = 0, turn = 0;
  for (int i = 0; i < 2000; ++i) {
    w->read_body_states(s);
    presenter.apply(*w, s);
    REQUIRE(w->step().ok());
    w->read_body_states(s);
    drift = std::max(drift, (s.position_of(b.index) - hold.position).norm());
    turn = std::max(turn, s.orientation_of(b.index).angularDistance(hold.orientation));
  }
  WARN(backend << ": held for 2 s, largest drift " << drift * 1000 << " mm, turn " << turn
               << " rad");
  CHECK(drift < 0.001);
  CHECK(turn < 0.01);
  CHECK_FALSE(presenter.saturated());

  // Released: a free body under gravity, z = z0 - g t^2 / 2 (within the integrator's g t dt).
  presenter.release();
  w->read_body_states(s);
  const double z0 = s.position_of(b.index).z();
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    w->read_body_states(s);
    presenter.apply(*w, s);  // does nothing once released
    REQUIRE(w->step().ok());
  }
  const double tt = n * w->config().time_step;
  const double fall = z0 - position(*w, b).z();
  CHECK(fall == Approx(0.5 * kG * tt * tt).margin(kG * tt * w->config().time_step));
  CHECK(velocity(*w, b).z() == Approx(-kG * tt).epsilon(0.01));
}

TEST_CASE("with the arm held at rest nearby, sampled targets are held within 1 mm",
          "[backend][scene]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  auto w = world_on(backend);
  const body::HandArm arm = body::HandArm::build(*w);
  control::ArmController ctl(arm);
  ctl.set_goal(arm.model().spec().rest);
  const auto sampler = scene::TargetSampler::create(arm.model_ptr());
  auto stream = scene::TargetStream::training(2);
  const Target t = Target::create();
  Presenter presenter = Presenter::create();
  // The nearest of a few sampled targets to the resting hand: the arm is "away" but close.
  scene::TargetSample near = sampler.draw(stream);
  for (int i = 0; i < 20; ++i) {
    const auto c = sampler.draw(stream);
    if (c.distance < near.distance) near = c;
  }
  const Pose hold{near.position, near.orientation};  // across the open hand
  const BodyId b = presenter.present(*w, t, hold);
  BodyStates s;
  JointStates js;
  std::vector<double> torques(w->joint_slot_count(), 0.0);
  std::vector<Contact> contacts;
  double drift = 0;
  int touching = 0;
  for (int i = 0; i < 2000; ++i) {
    w->read_body_states(s);
    w->read_joint_states(js);
    ctl.update(js, w->config().time_step, torques);
    w->set_joint_torques(torques);
    presenter.apply(*w, s);
    REQUIRE(w->step().ok());
    w->read_body_states(s);
    w->read_contacts(contacts);
    touching += !contacts.empty();
    drift = std::max(drift, (s.position_of(b.index) - hold.position).norm());
  }
  WARN(backend << ": target " << near.distance * 100 << " cm from the hand's start, drift "
               << drift * 1000 << " mm over 2 s with the arm at rest");
  CHECK(touching == 0);
  CHECK(drift < 0.001);
}

TEST_CASE("a push: below the cap the target gives a little, above it gives way and returns",
          "[backend][scene]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  auto w = world_on(backend);
  const Target t = Target::create();
  Presenter presenter = Presenter::create();
  Pose hold;
  hold.position = {0.4, 0.0, -0.1};
  const BodyId b = presenter.present(*w, t, hold);
  BodyStates s;
  auto run = [&](double push, int steps) {
    for (int i = 0; i < steps; ++i) {
      w->read_body_states(s);
      presenter.apply(*w, s);
      if (push != 0) w->apply_force(b, {push, 0, 0}, s.position_of(b.index));
      REQUIRE(w->step().ok());
    }
    return position(*w, b) - hold.position;
  };
  const double k = t.mass() * std::pow(2 * M_PI * presenter.config().frequency, 2);  // N/m
  const Vec3 gentle = run(2.0, 1000);  // 2 N, below the 5 N cap: displaced by F / k
  CHECK(gentle.x() == Approx(2.0 / k).epsilon(0.05));
  const Vec3 hard = run(8.0, 50);  // 8 N for 50 ms, above the cap: the presenter gives way
  CHECK(presenter.saturated());
  CHECK(hard.x() > 5.0 / k + 0.01);
  const Vec3 back = run(0.0, 2000);  // the push stops: back within 1 mm in 2 s
  WARN(backend << ": 2 N push moves it " << gentle.x() * 1000 << " mm (F/k = " << 2000 / k
               << " mm); 8 N for 50 ms " << hard.x() * 1000 << " mm; 2 s later "
               << back.norm() * 1000 << " mm");
  CHECK(back.norm() < 0.001);
}

TEST_CASE("the retina's depth comes from the world's body states", "[backend][scene]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  auto w = world_on(backend);
  const Target t = Target::create();
  Presenter presenter = Presenter::create();
  Pose hold;
  hold.position = {0.3, -0.1, -0.25};
  const BodyId b = presenter.present(*w, t, hold);
  BodyStates s;
  for (int i = 0; i < 100; ++i) {
    w->read_body_states(s);
    presenter.apply(*w, s);
    REQUIRE(w->step().ok());
  }
  w->read_body_states(s);
  const vision::Retina r = vision::Retina::create();
  vision::RetinaFrame f;
  r.look(t.surface(), s.pose_of(b.index), f);
  REQUIRE(f.seen());
  CHECK(f.depth == Approx(r.spec().position.z() - s.position_of(b.index).z()).margin(1e-12));
  CHECK(f.depth == Approx(0.75 + 0.25).margin(0.001));
}

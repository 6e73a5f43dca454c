// A pinned hash of a short chaotic scene per backend: the hand/arm with its pads reaches,
// a cylinder rises into the open hand, the hand closes on it and the grasp test lifts it,
// then the arm is driven hard into its joint stops (shoulder yaw and elbow) with the hand
// still closed. Every body's pose and velocity, bit for bit, after every step of the last
// part and after each earlier phase, feed one FNV-1a hash. Contacts, joints, limits, springs
// and the pads are all on the path, and the scene is chaotic (a change in the last bit of
// anything changes the hash), so any change to the physics path, intended or not, is noticed
// here. A change that moves a hash on purpose records the new one here, saying why.
//
// The hash is of exact bits: it holds from build to build on one toolchain, libm and CPU
// family (the CI machine's and this project's are the same), which is what it is for. A
// build on another (another compiler, -ffast-math, a libm whose transcendental functions
// round differently) gives other bits, and the test then says so rather than passing.

#include <catch2/catch.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "support/backends.hpp"
#include "support/scenes.hpp"

#include "graspling/touch/grasp_scenario.hpp"

using namespace graspling;
using graspling::test::backends_under_test;

namespace {

struct Hash {
  std::uint64_t h = 1469598103934665603ull;
  void add(double v) {
    const auto* b = reinterpret_cast<const unsigned char*>(&v);
    for (std::size_t i = 0; i < sizeof v; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  void add(const physics::World& w) {
    const physics::BodyStates s = test::states(w);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const physics::Pose p = s.pose_of(i);
      for (int k = 0; k < 3; ++k) add(p.position[k]);
      add(p.orientation.w());
      add(p.orientation.x());
      add(p.orientation.y());
      add(p.orientation.z());
      const physics::Vec3 v = s.linear_velocity_of(i), o = s.angular_velocity_of(i);
      for (int k = 0; k < 3; ++k) {
        add(v[k]);
        add(o[k]);
      }
    }
  }
};

struct SceneHash {
  std::uint64_t hash = 0;
  bool grasp_tested = false;
  double yaw_at_stop = 0, elbow_at_stop = 0;  ///< rad, the joints at the end
  int contacts = 0;                           ///< at the end
};

SceneHash chaotic_scene(const std::string& backend) {
  touch::GraspScenario s = touch::GraspScenario::create(test::world_on(backend));
  Hash h;
  REQUIRE(s.reach());
  h.add(*s.world);
  REQUIRE(s.present());
  h.add(*s.world);
  REQUIRE(s.close());
  h.add(*s.world);
  const touch::GraspTestResult t = s.test();
  h.add(*s.world);
  // Into the stops: yaw to its upper stop and the elbow to its lower (straight) one, the
  // hand kept closed.
  const body::ArmSpec& spec = s.arm->model().spec();
  body::MotorState goal = s.controller->goal();
  goal[0] = spec.ranges[0].upper;
  goal[2] = spec.ranges[2].lower;
  s.controller->set_goal(goal);
  for (int i = 0; i < 1000; ++i) {
    REQUIRE(s.step().ok());
    h.add(*s.world);
  }
  SceneHash out;
  out.hash = h.h;
  out.grasp_tested = t.status.ok();
  s.world->read_joint_states(s.js);
  const body::MotorState q = s.arm->motor_state(s.js);
  out.yaw_at_stop = q[0];
  out.elbow_at_stop = q[2];
  std::vector<physics::Contact> contacts;
  s.world->read_contacts(contacts);
  out.contacts = int(contacts.size());
  return out;
}

}  // namespace

TEST_CASE("a short chaotic scene gives its pinned hash on each backend", "[backend][determinism]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  const std::map<std::string, std::uint64_t> pinned = {
      {"bullet", 0x68a2ef59e10aa5deull},
      {"ode", 0xa26f468ea26766a1ull},
  };
  const SceneHash a = chaotic_scene(backend);
  INFO(backend << ": hash 0x" << std::hex << a.hash << std::dec << ", yaw " << a.yaw_at_stop
               << ", elbow " << a.elbow_at_stop << " rad, " << a.contacts << " contacts");
  // The scene does what it says: the grasp test ran, the arm reached both stops.
  CHECK(a.grasp_tested);
  const body::ArmSpec spec;
  CHECK(a.yaw_at_stop == Approx(spec.ranges[0].upper).margin(0.05));
  CHECK(a.elbow_at_stop == Approx(spec.ranges[2].lower).margin(0.05));
  // Deterministic run to run, in one process.
  CHECK(chaotic_scene(backend).hash == a.hash);
  const auto it = pinned.find(backend);
  if (it != pinned.end())
    CHECK(a.hash == it->second);
  else
    WARN(backend << ": no hash pinned for this backend; only run-to-run determinism checked");
}

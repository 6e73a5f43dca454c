// The final-state check's verdict (core/experiment/src/state_check.hpp, private) on made-up
// states: each refusal fires on the state it names and on no other, including those a real
// trial almost never reaches (a non-finite state, a joint far past its stop), which the
// backend test (tests/backends/test_state_check.cpp) cannot provoke.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../../../core/experiment/src/state_check.hpp"

using namespace graspling;
using graspling::experiment::StateCheckConfig;
using graspling::experiment::detail::state_problem;

namespace {

// An arm at the middle of every joint's range, each link's body where the forward kinematics
// puts it, and one shallow contact: a state every check accepts.
struct MadeUpState {
  body::ArmModel model = body::ArmModel::create({});
  std::vector<double> angles;
  physics::BodyStates bodies;
  std::vector<physics::BodyId> link_bodies;
  std::vector<physics::Contact> contacts;

  MadeUpState() {
    for (int l : model.jointed_links()) {
      const auto& r = model.links()[l].limits;
      angles.push_back(0.5 * (r.lower + r.upper));
    }
    const std::vector<physics::Pose> fk = model.link_poses(angles);
    bodies.resize(fk.size() + 1);  // the last row: a body that is not the arm's (the target)
    for (std::size_t l = 0; l < fk.size(); ++l) {
      bodies.set(l, fk[l].position, fk[l].orientation, physics::Vec3::Zero(),
                 physics::Vec3::Zero());
      physics::BodyId id;
      id.index = std::uint32_t(l);
      link_bodies.push_back(id);
    }
    bodies.set(fk.size(), physics::Vec3(0.3, 0, 0.1), physics::Quat::Identity(),
               physics::Vec3::Zero(), physics::Vec3::Zero());
    physics::Contact k;
    k.depth = 0.001;
    contacts.push_back(k);
  }

  std::string verdict(const StateCheckConfig& c = {}) const {
    return state_problem(model, c, bodies, angles, link_bodies, contacts);
  }
};

}  // namespace

TEST_CASE("the final-state check accepts a consistent state", "[experiment]") {
  const MadeUpState s;
  REQUIRE(s.angles.size() == s.model.jointed_links().size());
  CHECK(s.verdict().empty());
  StateCheckConfig tight;  // every threshold just above what the state has
  tight.max_chain_gap = 1e-9;
  tight.max_depth = 0.001;
  tight.joint_slack = 0;
  CHECK(s.verdict(tight).empty());
}

TEST_CASE("the final-state check refuses a state that is not finite", "[experiment]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {nan, inf, -inf}) {
    INFO("value " << bad);
    for (auto member :
         {&physics::BodyStates::position, &physics::BodyStates::orientation,
          &physics::BodyStates::linear_velocity, &physics::BodyStates::angular_velocity}) {
      MadeUpState s;
      (s.bodies.*member).back() = bad;  // the target's row: not the arm's, still checked
      CHECK(s.verdict() == "a body's state is not finite");
    }
    MadeUpState s;
    s.angles[2] = bad;
    CHECK(s.verdict() == "a joint angle is not finite");
  }
}

TEST_CASE("the final-state check refuses a joint past its range by more than the slack",
          "[experiment]") {
  for (std::size_t j : {std::size_t(0), std::size_t(2)}) {
    const MadeUpState plain;
    const auto& link = plain.model.links()[plain.model.jointed_links()[j]];
    StateCheckConfig c;
    c.max_chain_gap = 1e9;  // the moved joint moves the chain's bodies off their places
    for (double past : {+1.0, -1.0}) {
      MadeUpState s;
      const double stop = past > 0 ? link.limits.upper : link.limits.lower;
      INFO(link.name << (past > 0 ? " upper" : " lower"));
      s.angles[j] = stop + past * (c.joint_slack - 0.01);  // within the slack
      CHECK(s.verdict(c).empty());
      s.angles[j] = stop + past * (c.joint_slack + 0.01);
      const std::string v = s.verdict(c);
      CHECK_THAT(v, Catch::StartsWith("joint " + link.name + " at "));
      CHECK_THAT(v, Catch::Contains("past its range"));
    }
  }
}

TEST_CASE("the final-state check refuses a link off its forward kinematics", "[experiment]") {
  MadeUpState s;
  const std::size_t l = s.link_bodies.size() - 1;  // the chain's last link
  const physics::Vec3 p = s.bodies.position_of(l);
  StateCheckConfig c;
  s.bodies.set(l, p + physics::Vec3(0, 0, 0.9 * c.max_chain_gap), s.bodies.orientation_of(l),
               physics::Vec3::Zero(), physics::Vec3::Zero());
  CHECK(s.verdict(c).empty());
  s.bodies.set(l, p + physics::Vec3(0, 0, 1.1 * c.max_chain_gap), s.bodies.orientation_of(l),
               physics::Vec3::Zero(), physics::Vec3::Zero());
  CHECK_THAT(s.verdict(c), Catch::StartsWith("link " + s.model.links()[l].name) &&
                               Catch::Contains("from its forward kinematics"));
}

TEST_CASE("the final-state check refuses a contact deeper than allowed", "[experiment]") {
  MadeUpState s;
  StateCheckConfig c;
  s.contacts.back().depth = c.max_depth;  // at the limit: allowed
  CHECK(s.verdict(c).empty());
  s.contacts.back().depth = 1.01 * c.max_depth;
  CHECK_THAT(s.verdict(c), Catch::Contains("through another"));
  s.contacts.back().depth = std::numeric_limits<double>::quiet_NaN();  // not a depth at all
  CHECK_THAT(s.verdict(c), Catch::Contains("through another"));
}

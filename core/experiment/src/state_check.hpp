#pragma once
// Private: the verdict of a trial's final-state check (StateCheckConfig) on one world's state,
// read out by TrialRig. Engine-free, so that each of its refusals can be tested on a made-up
// state (tests/core/experiment/test_state_check_verdict.cpp): most never happen in a real
// trial.

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "graspling/body/arm_model.hpp"
#include "graspling/experiment/trial.hpp"
#include "graspling/physics/state.hpp"

namespace graspling::experiment::detail {

// What is wrong with the state, or empty: a body's state or a joint angle that is not finite,
// a joint past its range by more than joint_slack, an arm link's body further than
// max_chain_gap from the forward kinematics of the measured angles, a contact deeper than
// max_depth. `angles` are the arm's hinge angles in ArmModel::jointed_links() order and
// `link_bodies[l]` the body of the model's link l, a row of `bodies`.
inline std::string state_problem(const body::ArmModel& model, const StateCheckConfig& c,
                                 const physics::BodyStates& bodies,
                                 const std::vector<double>& angles,
                                 const std::vector<physics::BodyId>& link_bodies,
                                 const std::vector<physics::Contact>& contacts) {
  auto finite = [](const std::vector<double>& v) {
    for (double x : v)
      if (!std::isfinite(x)) return false;
    return true;
  };
  if (!finite(bodies.position) || !finite(bodies.orientation) || !finite(bodies.linear_velocity) ||
      !finite(bodies.angular_velocity))
    return "a body's state is not finite";
  if (!finite(angles)) return "a joint angle is not finite";
  const auto& links = model.links();
  const auto& jointed = model.jointed_links();
  for (std::size_t j = 0; j < jointed.size() && j < angles.size(); ++j) {
    const auto& range = links[jointed[j]].limits;
    if (angles[j] < range.lower - c.joint_slack || angles[j] > range.upper + c.joint_slack)
      return "joint " + links[jointed[j]].name + " at " + std::to_string(angles[j]) +
             " rad, past its range [" + std::to_string(range.lower) + ", " +
             std::to_string(range.upper) + "] by more than " + std::to_string(c.joint_slack);
  }
  const std::vector<physics::Pose> fk = model.link_poses(angles);
  for (std::size_t l = 0; l < fk.size() && l < link_bodies.size(); ++l) {
    const double gap = (bodies.position_of(link_bodies[l].index) - fk[l].position).norm();
    if (gap > c.max_chain_gap)
      return "link " + links[l].name + " " + std::to_string(gap) +
             " m from its forward kinematics (more than " + std::to_string(c.max_chain_gap) + ")";
  }
  for (const physics::Contact& k : contacts)
    if (!(k.depth <= c.max_depth))
      return "a contact " + std::to_string(k.depth) + " m deep (more than " +
             std::to_string(c.max_depth) + "): a body through another";
  return {};
}

}  // namespace graspling::experiment::detail

#include "graspling/control/arm_controller.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "graspling/common/errors.hpp"

namespace graspling::control {

using body::Dof;
using body::kDofs;

std::array<PidGains, kDofs> ArmControllerConfig::default_gains() {
  // Starting values from the joints' effective inertia at the rest pose (docs/control.md):
  // about critical damping, natural frequency 8-60 rad/s, integral to cancel gravity.
  std::array<PidGains, kDofs> g;
  g[0] = {40.0, 60.0, 2.0, 0.15};    // shoulder yaw
  g[1] = {60.0, 80.0, 8.0, 0.15};    // shoulder pitch
  g[2] = {30.0, 40.0, 3.0, 0.15};    // elbow
  g[3] = {1.0, 2.0, 0.03, 0.15};     // forearm twist
  g[4] = {0.05, 0.3, 0.0008, 0.15};  // every digit joint
  return g;
}

void validate(const ArmControllerConfig& c) {
  for (int k = 0; k < kDofs; ++k)
    validate(c.gains[k], std::string("ArmControllerConfig.gains[") + body::dof_name(k) + "]");
}

ArmController::ArmController(const body::HandArm& arm, const ArmControllerConfig& config)
    : arm_(&arm), config_(config) {
  validate(config_);
  const auto& links = arm.model().links();
  const auto& jl = arm.model().jointed_links();
  const auto& spec = arm.model().spec();
  state_.integral.assign(jl.size(), 0.0);
  joint_goals_.assign(jl.size(), 0.0);
  for (int i : jl) {
    PidGains g = config_.gains[links[i].dof];
    g.max_output = std::min(g.max_output, spec.max_torque[links[i].dof]);
    joint_gains_.push_back(g);
  }
  set_goal(spec.rest);
}

void ArmController::set_goal(const body::MotorState& goal) {
  arm_->model().check_in_range(goal, "goal");
  goal_ = goal;
  // In place, without allocating: the grasp reflex moves the goal every step.
  const auto& links = arm_->model().links();
  const auto& jl = arm_->model().jointed_links();
  for (std::size_t j = 0; j < jl.size(); ++j)
    joint_goals_[j] = links[jl[j]].coupling * goal_[links[jl[j]].dof];
}

void ArmController::set_goal_clamped(const body::MotorState& goal) {
  body::MotorState g = goal;
  for (int k = 0; k < kDofs; ++k) g[k] = arm_->model().spec().ranges[k].clamp(g[k]);
  set_goal(g);
}

namespace {
// rad: a joint this close to a hinge limit is at its stop (the engines' limits are soft by a
// few mrad).
constexpr double kAtStop = 0.01;
}  // namespace

void ArmController::set_state(const ArmControllerState& s) {
  if (s.integral.size() != state_.integral.size())
    throw ConfigError("ArmControllerState.integral", "needs one entry per hinge of the arm (" +
                                                         std::to_string(state_.integral.size()) +
                                                         "), got " +
                                                         std::to_string(s.integral.size()));
  for (double v : s.integral)
    if (!std::isfinite(v)) throw ConfigError("ArmControllerState.integral", "must be finite");
  state_ = s;
}

void ArmController::update(const physics::JointStates& js, double dt, std::span<double> torques) {
  const auto& joints = arm_->joints();
  const auto& links = arm_->model().links();
  const auto& jl = arm_->model().jointed_links();
  // Everything checked before anything is written: a bad input must not reach the torques.
  if (!(std::isfinite(dt) && dt > 0))
    throw ConfigError("ArmController.update.dt",
                      "must be finite and > 0 s, got " + std::to_string(dt));
  arm_->check_readout(js, "ArmController.update.joint_states");
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const std::uint32_t s = joints[j].index;
    if (s >= torques.size())
      throw ConfigError("ArmController.update.torques",
                        "has " + std::to_string(torques.size()) +
                            " entries, too few for the arm's joint slots (size it to the "
                            "world's joint_slot_count)");
    if (!std::isfinite(js.angle[s]) || !std::isfinite(js.velocity[s]))
      throw ConfigError("ArmController.update.joint_states",
                        "the angle or rate of hinge '" + links[std::size_t(jl[j])].name +
                            "' (joint slot " + std::to_string(s) + ") is not finite");
  }
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const std::uint32_t s = joints[j].index;
    const double angle = js.angle[s];
    const double err = joint_goals_[j] - angle;
    // Anti-windup at the stops: at a hinge limit an integral pushing into the stop is let go,
    // and an error pointing into it is not integrated. Otherwise the integral winds up to
    // its clamp against the stop during the approach (the shoulder yaw: about 9 N m), holds
    // the joint there, and the next hinges give, moving the hand off the forward kinematics.
    // The arm's hinges only: the digits' stops lie 0.1 rad outside their driven range, and a
    // digit blocked by an object is held by the integral clamp.
    const body::Link& link = links[std::size_t(jl[j])];
    const body::Range& lim = link.limits;
    double& integral = state_.integral[j];
    const bool arm_joint = link.dof != int(Dof::closure);
    const bool at_lower = arm_joint && angle <= lim.lower + kAtStop;
    const bool at_upper = arm_joint && angle >= lim.upper - kAtStop;
    if (at_lower) integral = std::max(integral, 0.0);
    if (at_upper) integral = std::min(integral, 0.0);
    const bool hold = (at_lower && err < 0) || (at_upper && err > 0);
    torques[s] = pid_update(joint_gains_[j], integral, err, js.velocity[s], dt, !hold);
  }
}

void ArmController::reset() {
  std::fill(state_.integral.begin(), state_.integral.end(), 0.0);
}

}  // namespace graspling::control

#include "graspling/control/reach.hpp"

#include <algorithm>
#include <cmath>

#include "graspling/common/errors.hpp"

namespace graspling::control {

using namespace physics;
using body::kDofs;

void validate(const ReachOptions& o) {
  // Finite, and few enough steps to count (a 1e19 s timeout overflowed the step count).
  if (!(o.timeout > 0 && o.timeout <= 1e9))
    throw ConfigError("ReachOptions.timeout", "must be in (0, 1e9] s");
  if (!(o.tolerance > 0 && std::isfinite(o.tolerance)))
    throw ConfigError("ReachOptions.tolerance", "must be finite and > 0 rad");
  if (!(o.velocity_tolerance > 0 && std::isfinite(o.velocity_tolerance)))
    throw ConfigError("ReachOptions.velocity_tolerance", "must be finite and > 0 rad/s");
  if (!(o.hold_time >= 0 && o.hold_time <= 1e9))
    throw ConfigError("ReachOptions.hold_time", "must be in [0, 1e9] s");
}

ReachResult run_reach(World& world, const body::HandArm& arm, ArmController& controller,
                      const body::MotorState& goal, const ReachOptions& options) {
  validate(options);
  // The whole reach holds the world: another thread's call meanwhile is refused
  // (ConcurrentUseError), and this one is refused when another thread holds it.
  const World::Claim claim(world, "run_reach");
  arm.check_world(world, "run_reach");
  if (!controller.arm().same_arm(arm))
    throw ConfigError(
        "run_reach.controller",
        "the controller drives another arm than the one given (build it on this arm)");
  controller.set_goal(goal);
  ReachResult r;
  r.goal = goal;
  const double dt = world.config().time_step;
  JointStates js;
  BodyStates bs;
  std::vector<double> torques(world.joint_slot_count(), 0.0);
  world.read_joint_states(js);
  const body::MotorState start = arm.motor_state(js);
  const auto& goals = controller.joint_goals();
  const auto& joints = arm.joints();
  const auto& links = arm.model().links();
  const auto& jl = arm.model().jointed_links();
  const std::uint64_t max_steps = std::uint64_t(std::ceil(options.timeout / dt));
  const std::uint64_t hold_steps = std::uint64_t(std::ceil(options.hold_time / dt));
  std::uint64_t inside_since = 0;
  bool inside = false;
  std::uint64_t step = 0;
  for (; step < max_steps; ++step) {
    controller.update(js, dt, torques);
    world.set_joint_torques(torques);
    StepStatus s = world.step();
    if (!s.ok()) {
      r.status = s;
      ++step;
      break;
    }
    world.read_joint_states(js);
    const body::MotorState q = arm.motor_state(js);
    for (int k = 0; k < kDofs; ++k) {
      const double dir = goal[k] - start[k];
      if (std::abs(dir) > 1e-9)
        r.overshoot[k] = std::max(r.overshoot[k], (q[k] - goal[k]) * (dir > 0 ? 1 : -1));
    }
    // Settled: every arm joint, and the closure (the mean over the digit joints, which
    // jitter individually against each other), within tolerance and nearly at rest.
    bool ok = true;
    double closure_err = 0, closure_rate = 0;
    int digit_joints = 0;
    for (std::size_t j = 0; j < joints.size() && ok; ++j) {
      const auto slot = joints[j].index;
      const double e = goals[j] - js.angle[slot], v = js.velocity[slot];
      if (links[jl[j]].dof == int(body::Dof::closure)) {
        closure_err += e;
        closure_rate += v;
        ++digit_joints;
      } else {
        ok = std::abs(e) < options.tolerance && std::abs(v) < options.velocity_tolerance;
      }
    }
    if (ok && digit_joints)
      ok = std::abs(closure_err / digit_joints) < options.tolerance &&
           std::abs(closure_rate / digit_joints) < options.velocity_tolerance;
    if (ok && !inside) inside_since = step + 1;
    inside = ok;
    if (inside && step + 1 - inside_since >= hold_steps) {
      ++step;
      r.settled = true;
      break;
    }
  }
  r.steps = step;
  r.duration = double(step) * dt;
  r.settle_time = r.settled ? double(inside_since) * dt : r.duration;
  r.final_state = arm.motor_state(js);
  r.final_error = goal - r.final_state;
  for (std::size_t j = 0; j < joints.size(); ++j)
    r.max_joint_error = std::max(r.max_joint_error, std::abs(goals[j] - js.angle[joints[j].index]));
  world.read_body_states(bs);
  r.hand_position = arm.hand_position(bs);
  std::vector<double> angles;
  arm.joint_angles(js, angles);
  r.hand_position_fk = arm.model().link_poses(angles)[arm.model().palm()].position;
  // Keep holding the goal: leave the last torques applied.
  return r;
}

}  // namespace graspling::control

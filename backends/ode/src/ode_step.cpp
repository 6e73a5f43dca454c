// One step: joint torques, spring targets, collision, dWorldQuickStep, state check.

#include "ode_runtime.hpp"
#include "ode_world.hpp"

namespace graspling::ode {

namespace {
// m, m/s, rad/s. ODE aborts the whole process (assertion "!bSafeNormalize4Fault" in
// dxNormalize4) when a body's orientation turns non-finite inside a step, and offers no way
// to report it instead. So the step is only taken when no body can overflow in it: every
// body's position and speed, plus the speed its applied loads (joint torques, forces,
// gravity) alone could add in one step, must stay below this. Far beyond anything the
// runaway check (WorldConfig's max speeds) lets pass, and far below where ODE's products
// overflow.
constexpr double kOverflowGuard = 1e30;
}  // namespace

physics::StepStatus OdeWorld::overflow_guard() {
  const double h = config().time_step;
  const double g = config().gravity.norm();
  for (std::uint32_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    if (!b.alive || !b.body) continue;
    double v = to_vec(dBodyGetLinearVel(b.body)).norm();
    double w = to_vec(dBodyGetAngularVel(b.body)).norm();
    if (b.motion == physics::MotionType::dynamic) {
      v += h * (to_vec(dBodyGetForce(b.body)).norm() / b.mass + g);
      w += h * to_vec(dBodyGetTorque(b.body)).norm() * b.inverse_inertia_bound;
    }
    // Written so that a NaN fails too.
    if (to_vec(dBodyGetPosition(b.body)).norm() <= kOverflowGuard && v <= kOverflowGuard &&
        w <= kOverflowGuard)
      continue;
    // The step is not taken: drop this step's loads (ODE would have cleared them).
    for (const Body& o : bodies_)
      if (o.alive && o.body) {
        dBodySetForce(o.body, 0, 0, 0);
        dBodySetTorque(o.body, 0, 0, 0);
      }
    physics::StepStatus s;
    s.code = physics::StepStatus::Code::non_finite;
    s.body = body_at(i);
    return s;
  }
  return {};
}

physics::StepStatus OdeWorld::do_step() {
  ensure_thread_data();
  // The previous step's contacts were kept for read_contacts until now.
  dJointGroupEmpty(contact_group_);
  pending_.clear();
  contacts_.clear();

  for (const Joint& j : joints_)
    if (j.alive && j.hinge && j.joint && j.torque != 0) dJointAddHingeTorque(j.joint, j.torque);
  if (const physics::StepStatus s = overflow_guard(); !s.ok()) return s;
  update_joint_limits();
  update_springs();
  collide();  // after the forces, so friction directions see them

  {
    // ODE 0.16's quickstep shuffles constraint rows with the global dRand every 8th
    // iteration (REORDERING_METHOD__RANDOMLY): give it this world's seed and keep the
    // seed it leaves, so a world's result does not depend on other worlds.
    step_with_seed(seed_, [&] { dWorldQuickStep(world_, config().time_step); });
  }

  for (std::uint32_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    if (!b.alive || b.motion != physics::MotionType::dynamic) continue;
    physics::StepStatus s =
        check_body_state(i, to_vec(dBodyGetPosition(b.body)), to_vec(dBodyGetLinearVel(b.body)),
                         to_vec(dBodyGetAngularVel(b.body)));
    if (!s.ok()) return s;
  }
  return {};
}

}  // namespace graspling::ode

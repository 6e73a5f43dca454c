// One step: joint torques, spring targets, collision, dWorldQuickStep, state check.

#include "ode_runtime.hpp"
#include "ode_world.hpp"

namespace graspling::ode {

physics::StepStatus OdeWorld::do_step() {
  ensure_thread_data();
  // The previous step's contacts were kept for read_contacts until now.
  dJointGroupEmpty(contact_group_);
  pending_.clear();
  contacts_.clear();

  for (const Joint& j : joints_)
    if (j.alive && j.hinge && j.joint && j.torque != 0) dJointAddHingeTorque(j.joint, j.torque);
  update_joint_limits();
  update_springs();
  collide();  // after the forces, so friction directions see them

  {
    // ODE 0.16's quickstep shuffles constraint rows with the global dRand every 8th
    // iteration (REORDERING_METHOD__RANDOMLY): give it this world's seed and keep the
    // seed it leaves, so a world's result does not depend on other worlds.
    std::lock_guard<std::mutex> lock(rand_mutex());
    dRandSetSeed(seed_);
    dWorldQuickStep(world_, config().time_step);
    seed_ = dRandGetSeed();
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

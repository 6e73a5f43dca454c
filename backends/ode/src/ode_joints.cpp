// Hinges and fixed joints, their torques and their measured angles.

#include <cmath>

#include "ode_settings.hpp"
#include "ode_world.hpp"

namespace graspling::ode {

void OdeWorld::do_add_hinge(std::uint32_t slot, const physics::HingeDesc& d) {
  if (slot >= joints_.size()) joints_.resize(slot + 1);
  Joint& j = joints_[slot];
  j = Joint{};
  j.hinge = true;
  j.parent = d.parent.index;
  j.child = d.child.index;
  j.frame_in_parent = d.frame_in_parent;
  j.frame_in_child = d.frame_in_child;
  j.limited = d.limited;
  j.lower = d.lower;
  j.upper = d.upper;
  j.collide_connected = d.collide_connected;
  if (!j.collide_connected) add_connection(j.parent, j.child, +1);
  build_joint(slot);
  j.alive = true;
}

void OdeWorld::do_add_fixed_joint(std::uint32_t slot, const physics::FixedJointDesc& d) {
  if (slot >= joints_.size()) joints_.resize(slot + 1);
  Joint& j = joints_[slot];
  j = Joint{};
  j.hinge = false;
  j.parent = d.parent.index;
  j.child = d.child.index;
  j.frame_in_parent = d.frame_in_parent;
  j.frame_in_child = d.frame_in_child;
  j.collide_connected = d.collide_connected;
  if (!j.collide_connected) add_connection(j.parent, j.child, +1);
  build_joint(slot);
  j.alive = true;
}

void OdeWorld::build_joint(std::uint32_t slot) {
  Joint& j = joints_[slot];
  dBodyID parent = bodies_[j.parent].body;
  dBodyID child = bodies_[j.child].body;
  if (!parent && !child) return;  // two static bodies: nothing can move

  // ODE zeroes a hinge's own angle at the bodies' orientation when its axis is set, and a
  // fixed joint holds the relative pose it is set in. So the joint is set up with the
  // movable body placed where the two frames coincide (the contract's zero), then that body
  // goes back to where it was. (The reported angle and the stops do not use ODE's angle,
  // see hinge_state and the limits below; this keeps ODE's own state consistent with them.)
  const Pose parent_pose = pose_of(j.parent);
  const Pose child_pose = pose_of(j.child);
  Pose joint_frame;  // the joint frame in the world, in the coincident pose
  dBodyID moved;
  Pose moved_from;
  if (child) {
    joint_frame = parent_pose * j.frame_in_parent;
    moved = child;
    moved_from = child_pose;
    place_body(child, joint_frame * j.frame_in_child.inverse());
  } else {
    joint_frame = child_pose * j.frame_in_child;
    moved = parent;
    moved_from = parent_pose;
    place_body(parent, joint_frame * j.frame_in_parent.inverse());
  }

  if (j.hinge) {
    j.joint = dJointCreateHinge(world_, nullptr);
    // ODE's hinge angle is body1's rotation relative to body2 about the axis, its rate
    // (w1 - w2).axis, and dJointAddHingeTorque puts +tau.axis on body1: with body1 = child
    // that is the contract. A static child cannot be body1 (ODE would reverse the joint),
    // so the parent becomes body1 about the negated axis, which keeps every sign.
    j.parent_is_body1 = child == nullptr;
    Vec3 axis = joint_frame.orientation * Vec3::UnitZ();
    if (j.parent_is_body1) {
      dJointAttach(j.joint, parent, nullptr);
      axis = -axis;
    } else {
      dJointAttach(j.joint, child, parent);
    }
    const Vec3& anchor = joint_frame.position;
    dJointSetHingeAnchor(j.joint, anchor.x(), anchor.y(), anchor.z());
    dJointSetHingeAxis(j.joint, axis.x(), axis.y(), axis.z());
    if (j.limited) {
      // Not the hinge's own stops: ODE measures their angle from the size of the whole
      // relative rotation, so near zero a hinge's off-axis error enters it to first order
      // and a joint resting on a stop at 0 (the open fingers) was kicked by it, chattering
      // at up to 1 rad/s. An angular motor about the same axis, fed the twist angle that
      // read_joint_states reports, gives the same one-sided stop rows on a clean angle.
      j.limit = dJointCreateAMotor(world_, nullptr);
      if (j.parent_is_body1)
        dJointAttach(j.limit, parent, nullptr);
      else
        dJointAttach(j.limit, child, parent);
      dJointSetAMotorMode(j.limit, dAMotorUser);
      dJointSetAMotorNumAxes(j.limit, 1);
      dJointSetAMotorAxis(j.limit, 0, 1, axis.x(), axis.y(), axis.z());  // fixed in body1
      dJointSetAMotorParam(j.limit, dParamLoStop, j.lower);
      dJointSetAMotorParam(j.limit, dParamHiStop, j.upper);
      dJointSetAMotorParam(j.limit, dParamStopERP, settings::kStopErp);
      dJointSetAMotorParam(j.limit, dParamStopCFM, settings::kStopCfm);
    }
  } else {
    j.joint = dJointCreateFixed(world_, nullptr);
    if (child)
      dJointAttach(j.joint, child, parent);
    else
      dJointAttach(j.joint, parent, nullptr);
    dJointSetFixed(j.joint);
  }
  place_body(moved, moved_from);
}

void OdeWorld::destroy_joint_objects(Joint& j) {
  if (j.joint) dJointDestroy(j.joint);
  if (j.limit) dJointDestroy(j.limit);
  j.joint = nullptr;
  j.limit = nullptr;
}

void OdeWorld::do_remove_joint(std::uint32_t slot) {
  Joint& j = joints_[slot];
  destroy_joint_objects(j);
  if (!j.collide_connected) add_connection(j.parent, j.child, -1);
  j = Joint{};
}

void OdeWorld::do_set_joint_torques(std::span<const double> torques) {
  for (std::uint32_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].alive && joints_[i].hinge) joints_[i].torque = torques[i];
}

void OdeWorld::hinge_state(const Joint& j, double& angle, double& rate) const {
  // Measured from the bodies, not from ODE: the child frame's rotation relative to the
  // parent frame, its twist about their z axis (exact for a pure hinge rotation, and off-axis
  // error enters it only to second order).
  const Quat qp = pose_of(j.parent).orientation * j.frame_in_parent.orientation;
  const Quat qc = pose_of(j.child).orientation * j.frame_in_child.orientation;
  const Quat rel = qp.conjugate() * qc;
  angle = 2.0 * std::atan2(rel.z(), rel.w());
  if (angle > M_PI) angle -= 2 * M_PI;
  if (angle <= -M_PI) angle += 2 * M_PI;
  const Vec3 axis = qp * Vec3::UnitZ();
  Vec3 wp = Vec3::Zero(), wc = Vec3::Zero();
  if (dBodyID b = bodies_[j.parent].body) wp = to_vec(dBodyGetAngularVel(b));
  if (dBodyID b = bodies_[j.child].body) wc = to_vec(dBodyGetAngularVel(b));
  rate = (wc - wp).dot(axis);
}

void OdeWorld::update_joint_limits() {
  for (const Joint& j : joints_) {
    if (!j.alive || !j.limit) continue;
    double angle, rate;
    hinge_state(j, angle, rate);
    dJointSetAMotorAngle(j.limit, 0, angle);
  }
}

void OdeWorld::do_read_joint_states(physics::JointStates& out) const {
  for (std::uint32_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    out.angle[i] = 0;
    out.velocity[i] = 0;
    if (j.alive && j.hinge) hinge_state(j, out.angle[i], out.velocity[i]);
  }
}

void OdeWorld::rebuild_constraints_of(std::uint32_t slot) {
  for (std::uint32_t i = 0; i < joints_.size(); ++i) {
    Joint& j = joints_[i];
    if (j.alive && (j.parent == slot || j.child == slot)) {
      destroy_joint_objects(j);
      build_joint(i);
    }
  }
  for (std::uint32_t i = 0; i < springs_.size(); ++i) {
    Spring& s = springs_[i];
    if (s.alive && (s.a == slot || s.b == slot)) {
      destroy_spring_objects(s);
      build_spring(i);
    }
  }
}

}  // namespace graspling::ode

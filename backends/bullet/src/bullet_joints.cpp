// Hinges, fixed joints and springs of the Bullet backend, their torques and their readout.

#include <algorithm>
#include <cmath>

#include "bullet_convert.hpp"
#include "bullet_world.hpp"

namespace graspling::bullet {

namespace {

// Hinge limits as hard stops. Bullet's btAngularLimit ignores the softness; the bias factor
// scales the stop's error correction (1 = the full stop ERP, Bullet's default 0.3 would let
// a torque push the joint through the stop) and the relaxation factor is a restitution of
// the incoming joint velocity (0 = no bounce).
constexpr double kLimitSoftness = 1.0;
constexpr double kLimitBias = 1.0;
constexpr double kLimitRelaxation = 0.0;

// The rotation angle about z of a relative rotation (the twist part of `rel`), in (-pi, pi].
double twist_about_z(const btMatrix3x3& rel) {
  // For a rotation by q = (w, x, y, z): rel[1][0] - rel[0][1] = 4wz and
  // rel[0][0] + rel[1][1] = 2(w^2 - z^2), so this is 2 atan2(z, w).
  return std::atan2(rel[1][0] - rel[0][1], rel[0][0] + rel[1][1]);
}

}  // namespace

void BulletWorld::do_add_hinge(std::uint32_t slot, const physics::HingeDesc& desc) {
  ensure_slot(joints_, slot);
  if (torques_.size() < joints_.size()) torques_.resize(joints_.size(), 0.0);
  Joint& j = joints_[slot];
  j = Joint{};
  j.hinge = true;
  j.parent = desc.parent.index;
  j.child = desc.child.index;
  j.frame_parent = to_body_frame(j.parent, desc.frame_in_parent);
  j.frame_child = to_body_frame(j.child, desc.frame_in_child);
  btRigidBody& parent = *bodies_[j.parent].rigid;
  btRigidBody& child = *bodies_[j.child].rigid;
  // useReferenceFrameA = true makes Bullet's hinge angle, and so its limits, the rotation
  // of the child frame relative to the parent frame about the parent frame's z axis,
  // right-handed: graspling's joint angle. (With false, Bullet measures the opposite sign.)
  auto hinge =
      std::make_unique<btHingeConstraint>(parent, child, j.frame_parent, j.frame_child, true);
  if (desc.limited)
    hinge->setLimit(desc.lower, desc.upper, kLimitSoftness, kLimitBias, kLimitRelaxation);
  world_->addConstraint(hinge.get(), !desc.collide_connected);
  j.constraint = std::move(hinge);
  if (!desc.collide_connected) drop_pair(j.parent, j.child);
  torques_[slot] = 0.0;
}

void BulletWorld::do_add_fixed_joint(std::uint32_t slot, const physics::FixedJointDesc& desc) {
  ensure_slot(joints_, slot);
  if (torques_.size() < joints_.size()) torques_.resize(joints_.size(), 0.0);
  Joint& j = joints_[slot];
  j = Joint{};
  j.hinge = false;
  j.parent = desc.parent.index;
  j.child = desc.child.index;
  j.frame_parent = to_body_frame(j.parent, desc.frame_in_parent);
  j.frame_child = to_body_frame(j.child, desc.frame_in_child);
  // A btGeneric6DofSpring2Constraint with all six axes locked.
  auto weld = std::make_unique<btFixedConstraint>(*bodies_[j.parent].rigid, *bodies_[j.child].rigid,
                                                  j.frame_parent, j.frame_child);
  world_->addConstraint(weld.get(), !desc.collide_connected);
  j.constraint = std::move(weld);
  if (!desc.collide_connected) drop_pair(j.parent, j.child);
  torques_[slot] = 0.0;
}

void BulletWorld::do_add_spring(std::uint32_t slot, const physics::SpringDesc& desc) {
  ensure_slot(springs_, slot);
  Spring& s = springs_[slot];
  s = Spring{};
  s.a = desc.a.index;
  s.b = desc.b.index;
  auto c = std::make_unique<btGeneric6DofSpring2Constraint>(
      *bodies_[s.a].rigid, *bodies_[s.b].rigid, to_body_frame(s.a, desc.frame_in_a),
      to_body_frame(s.b, desc.frame_in_b), RO_XYZ);
  // lower > upper leaves an axis free; lower == upper locks it.
  c->setLinearLowerLimit(btVector3(1, 1, 1));
  c->setLinearUpperLimit(btVector3(-1, -1, -1));
  if (desc.lock_rotation) {
    c->setAngularLowerLimit(btVector3(0, 0, 0));
    c->setAngularUpperLimit(btVector3(0, 0, 0));
  } else {
    c->setAngularLowerLimit(btVector3(1, 1, 1));
    c->setAngularUpperLimit(btVector3(-1, -1, -1));
  }
  // Bullet's springs are explicit: a spring of stiffness k on a mass m is stable only for
  // omega * dt below about 1, omega = sqrt(k / m) (docs/engine_notes.md #1); for a pad lattice
  // the fastest mode is about sqrt(9 k / m). `false` turns off Bullet's silent cap on k and
  // c (docs/engine_notes.md #2): the pad gets the stiffness it asked for, and must respect the
  // bound itself. Equilibrium 0 = at rest when the two frames coincide.
  auto sprung = [&](int axis, double k, double damping) {
    if (!(k > 0) && !(damping > 0)) return;
    c->enableSpring(axis, true);
    c->setStiffness(axis, k, false);
    c->setDamping(axis, damping, false);
    c->setEquilibriumPoint(axis, 0.0);
  };
  for (int i = 0; i < 3; ++i) sprung(i, desc.linear_stiffness[i], desc.linear_damping[i]);
  if (!desc.lock_rotation)
    for (int i = 0; i < 3; ++i) sprung(3 + i, desc.angular_stiffness[i], desc.angular_damping[i]);
  world_->addConstraint(c.get(), !desc.collide_connected);
  s.constraint = std::move(c);
  if (!desc.collide_connected) drop_pair(s.a, s.b);
}

void BulletWorld::do_remove_joint(std::uint32_t slot) {
  Joint& j = joints_[slot];
  world_->removeConstraint(j.constraint.get());  // also lifts its collision filter
  j = Joint{};
  torques_[slot] = 0.0;
}

void BulletWorld::do_remove_spring(std::uint32_t slot) {
  Spring& s = springs_[slot];
  world_->removeConstraint(s.constraint.get());
  s = Spring{};
}

void BulletWorld::do_set_joint_torques(std::span<const double> torques) {
  torques_.assign(torques.begin(), torques.end());
}

void BulletWorld::do_read_joint_states(physics::JointStates& out) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    if (!j.constraint || !j.hinge) {
      out.angle[i] = 0.0;
      out.velocity[i] = 0.0;
      continue;
    }
    const btRigidBody& p = *bodies_[j.parent].rigid;
    const btRigidBody& c = *bodies_[j.child].rigid;
    // Computed from the bodies and frames, not btHingeConstraint::getHingeAngle, so the
    // definition is the contract's (and the ODE backend's) whatever Bullet's convention.
    const btMatrix3x3 fp = p.getWorldTransform().getBasis() * j.frame_parent.getBasis();
    const btMatrix3x3 fc = c.getWorldTransform().getBasis() * j.frame_child.getBasis();
    out.angle[i] = twist_about_z(fp.transposeTimes(fc));
    out.velocity[i] = (c.getAngularVelocity() - p.getAngularVelocity()).dot(fp.getColumn(2));
  }
}

}  // namespace graspling::bullet

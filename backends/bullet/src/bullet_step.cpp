// One step of the Bullet backend, and the batched body and contact readouts.

#include <algorithm>

#include <LinearMath/btTransformUtil.h>

#include "bullet_convert.hpp"
#include "bullet_world.hpp"

namespace graspling::bullet {

using physics::MotionType;

namespace {

// A manifold point is reported as a contact when it carried a normal impulse in the last
// step or its gap is at most this (m). Bullet keeps points up to its contact-breaking
// threshold apart (about 2% of a shape's size), which are not touches; a resting body's
// points sit at a gap of about 0 and some carry no impulse in a given step, so a strict
// "distance <= 0" would make its contact count flicker. 10 um is far below a pad's 6 mm.
constexpr double kTouchGap = 1e-5;

}  // namespace

physics::StepStatus BulletWorld::do_step() {
  const double dt = config().time_step;

  // Joint motor torques, re-applied every step: stepSimulation clears the forces after use.
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    const double tau = torques_[i];
    if (tau == 0.0 || !j.hinge || !j.constraint) continue;
    btRigidBody& p = *bodies_[j.parent].rigid;
    btRigidBody& c = *bodies_[j.child].rigid;
    const btVector3 t =
        (p.getWorldTransform().getBasis() * j.frame_parent.getBasis().getColumn(2)) * tau;
    if (!c.isStaticOrKinematicObject()) c.applyTorque(t);
    if (!p.isStaticOrKinematicObject()) p.applyTorque(-t);
  }

  // Kinematic bodies move by the velocity set on them: Bullet derives their velocity from
  // the jump of their transform (saveKinematicState), so advance the transform here.
  for (std::uint32_t s : kinematic_) {
    Body& b = bodies_[s];
    if (b.command_linear.isZero() && b.command_angular.isZero()) continue;
    btTransform next;
    btTransformUtil::integrateTransform(b.rigid->getWorldTransform(), b.command_linear,
                                        b.command_angular, dt, next);
    b.rigid->setWorldTransform(next);
  }

  // maxSubSteps = 0: exactly one internal step of dt, no interpolation.
  world_->stepSimulation(dt, 0, dt);

  // Keep the set velocity exact rather than the one recovered from the transforms.
  for (std::uint32_t s : kinematic_) {
    Body& b = bodies_[s];
    b.rigid->setLinearVelocity(b.command_linear);
    b.rigid->setAngularVelocity(b.command_angular);
  }

  for (std::uint32_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    if (!b.rigid || b.motion != MotionType::dynamic) continue;
    const physics::StepStatus s = check_body_state(i, from_bt(b.rigid->getCenterOfMassPosition()),
                                                   from_bt(b.rigid->getLinearVelocity()),
                                                   from_bt(b.rigid->getAngularVelocity()));
    if (!s.ok()) return s;
  }
  return {};
}

void BulletWorld::do_read_body_states(physics::BodyStates& out) const {
  const physics::Vec3 zero = physics::Vec3::Zero();
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    if (!b.rigid) {
      out.set(i, zero, physics::Quat(0, 0, 0, 0), zero, zero);
      continue;
    }
    const btTransform& t = b.rigid->getWorldTransform();
    btQuaternion q = t.getRotation();
    if (b.shape.rotated) q = q * b.shape.principal.inverse();
    // The body origin is the centre of mass (the core centres every dynamic shape).
    out.set(i, from_bt(t.getOrigin()), from_bt(q), from_bt(b.rigid->getLinearVelocity()),
            from_bt(b.rigid->getAngularVelocity()));
  }
}

void BulletWorld::do_read_contacts(std::vector<physics::Contact>& out) const {
  const double inv_dt = 1.0 / config().time_step;
  const int cap = config().max_contacts_per_pair;
  const int manifolds = dispatcher_->getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* pm = dispatcher_->getInternalManifoldPointer()[m];
    const int n = pm->getNumContacts();
    if (n == 0) continue;
    const btRigidBody* a = btRigidBody::upcast(pm->getBody0());
    const btRigidBody* b = btRigidBody::upcast(pm->getBody1());

    // The touching points, those that carried the most normal impulse first.
    int pick[MANIFOLD_CACHE_SIZE];
    int k = 0;
    for (int j = 0; j < n; ++j) {
      const btManifoldPoint& p = pm->getContactPoint(j);
      if (!(p.getDistance() <= kTouchGap || p.m_appliedImpulse > 0)) continue;
      int at = k++;
      while (at > 0 && pm->getContactPoint(pick[at - 1]).m_appliedImpulse < p.m_appliedImpulse) {
        pick[at] = pick[at - 1];
        --at;
      }
      pick[at] = j;
    }
    if (k == 0) continue;

    const physics::BodyId id_a = body_at(std::uint32_t(a->getUserIndex()));
    const physics::BodyId id_b = body_at(std::uint32_t(b->getUserIndex()));
    const std::size_t first = out.size();
    const int kept = std::min(k, cap);
    for (int q = 0; q < k; ++q) {
      const btManifoldPoint& p = pm->getContactPoint(pick[q]);
      const btVector3 pos = 0.5 * (p.getPositionWorldOnA() + p.getPositionWorldOnB());
      const double normal_force = p.m_appliedImpulse * inv_dt;
      // Bullet's normal on B points from B towards A, and the normal and the lateral
      // impulses act positively on body 0 (A): the contract's "force of b on a".
      const btVector3 friction = (p.m_appliedImpulseLateral1 * p.m_lateralFrictionDir1 +
                                  p.m_appliedImpulseLateral2 * p.m_lateralFrictionDir2) *
                                 inv_dt;
      if (q >= kept) {
        // Bullet solves with up to MANIFOLD_CACHE_SIZE (4) points whatever the config says;
        // a point beyond max_contacts_per_pair hands its force to the nearest reported
        // point, so that the pair's total force is still reported.
        std::size_t nearest = first;
        double best = 1e300;
        for (std::size_t c = first; c < out.size(); ++c) {
          const double d2 = (out[c].position - from_bt(pos)).squaredNorm();
          if (d2 < best) {
            best = d2;
            nearest = c;
          }
        }
        out[nearest].normal_force += normal_force;
        out[nearest].friction_force += from_bt(friction);
        continue;
      }
      physics::Contact c;
      c.body_a = id_a;
      c.body_b = id_b;
      const btVector3& normal = p.m_normalWorldOnB;
      c.position = from_bt(pos);
      c.normal = from_bt(normal);
      c.depth = p.getDistance() < 0 ? -p.getDistance() : 0.0;
      c.normal_force = normal_force;
      c.friction_force = from_bt(friction);
      const btVector3 slip = a->getVelocityInLocalPoint(pos - a->getCenterOfMassPosition()) -
                             b->getVelocityInLocalPoint(pos - b->getCenterOfMassPosition());
      c.tangential_velocity = from_bt(slip - normal * normal.dot(slip));
      out.push_back(c);
    }
  }
}

}  // namespace graspling::bullet

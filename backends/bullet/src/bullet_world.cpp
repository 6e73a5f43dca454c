#include "bullet_world.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "bullet_convert.hpp"

namespace graspling::bullet {

using physics::MotionType;

namespace {

// graspling's damping is a rate c (1/s): v decays as exp(-c t). Bullet multiplies the
// velocity by (1 - d)^dt each step, so d = 1 - exp(-c) gives exactly that for any step.
double bullet_damping(double rate) {
  return 1.0 - std::exp(-rate);
}

}  // namespace

BulletWorld::BulletWorld(const physics::WorldConfig& cfg, std::string_view name)
    : World(cfg), name_(name) {
  collision_config_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(collision_config_.get());
  // Box-box pairs through the general convex algorithm (polyhedral clipping, the boxes carry
  // polyhedral features) instead of btBoxBoxDetector, which reports only penetrating
  // points: with it a box sliding on a box rocks on its leading edge, its rear points
  // dropping out whenever they lift by a micrometre, and the normal force swings by 50%.
  dispatcher_->registerCollisionCreateFunc(
      BOX_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE,
      collision_config_->getCollisionAlgorithmCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE,
                                                         CONVEX_HULL_SHAPE_PROXYTYPE));
  dispatcher_->setNearCallback(&refreshing_near_callback);
  // Determinism: btDbvt rebalances its tree by comparing node addresses, so with Bullet's
  // default hashed pair cache the order in which pairs are found, and hence the order of
  // manifolds, island ids and solver rows, can differ between two identical worlds in one
  // process. The sorted pair cache sorts its pairs by proxy id every step, which makes that
  // order a function of the scene alone.
  pair_cache_ = std::make_unique<btSortedOverlappingPairCache>();
  broadphase_ = std::make_unique<btDbvtBroadphase>(pair_cache_.get());
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  world_ = std::make_unique<DynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                           collision_config_.get());
  world_->setGravity(to_bt(config().gravity));
  // Static bodies' bounds are refreshed when they are moved (do_set_body_pose), not every step.
  world_->setForceUpdateAllAabbs(false);

  btContactSolverInfo& info = world_->getSolverInfo();
  info.m_numIterations = config().solver_iterations;
  info.m_timeStep = config().time_step;
  // Two friction directions per contact: a resting cylinder creeps with one
  // (docs/engine_notes.md #3). No SOLVER_RANDMIZE_ORDER: the row order is deterministic. The
  // rest stays at Bullet's defaults (ERP 0.2, split impulse, warm starting 0.85).
  info.m_solverMode = SOLVER_USE_WARMSTARTING | SOLVER_SIMD | SOLVER_USE_2_FRICTION_DIRECTIONS;
  // Split impulse for every penetration, not only those deeper than Bullet's default 4 cm:
  // otherwise penetration is pushed out by adding velocity (Baumgarte), which adds energy
  // (a ball with restitution 0.8 came back at 0.93 of its impact speed) and puts the
  // correction into the reported normal forces.
  info.m_splitImpulsePenetrationThreshold = 0;
}

BulletWorld::~BulletWorld() {
  for (Spring& s : springs_)
    if (s.constraint) world_->removeConstraint(s.constraint.get());
  for (Joint& j : joints_)
    if (j.constraint) world_->removeConstraint(j.constraint.get());
  for (Body& b : bodies_)
    if (b.rigid) world_->removeRigidBody(b.rigid.get());
}

physics::Capabilities BulletWorld::capabilities() const {
  physics::Capabilities c;
  c.convex_hull = true;
  c.native_cylinder = true;
  c.kinematic_bodies = true;
  c.motion_type_switch = true;
  c.angular_springs = true;
  c.parallel_worlds = true;    // a world shares nothing with another
  c.implicit_springs = false;  // btGeneric6DofSpring2Constraint springs are explicit
  c.contact_friction_force = true;
  c.deterministic = true;
  c.precision = "double";
  return c;
}

btTransform BulletWorld::to_body_frame(std::uint32_t slot, const physics::Pose& frame) const {
  const BodyShape& s = bodies_[slot].shape;
  if (!s.rotated) return to_bt(frame);
  return btTransform(s.principal.inverse()) * to_bt(frame);
}

btTransform BulletWorld::to_bullet_pose(std::uint32_t slot, const physics::Pose& pose) const {
  const BodyShape& s = bodies_[slot].shape;
  if (!s.rotated) return to_bt(pose);
  return to_bt(pose) * btTransform(s.principal);
}

void BulletWorld::add_to_world(Body& b) {
  world_->addRigidBody(b.rigid.get(), b.group, b.mask);
  // No sleeping: a resting body must keep reporting its contacts, and a sleeping island
  // would make results depend on activation history. Static bodies stay as Bullet keeps
  // them (never simulated).
  if (b.motion != MotionType::fixed) b.rigid->forceActivationState(DISABLE_DEACTIVATION);
}

void BulletWorld::rebuild_kinematic_list() {
  kinematic_.clear();
  for (std::uint32_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].rigid && bodies_[i].motion == MotionType::kinematic) kinematic_.push_back(i);
}

void BulletWorld::do_add_body(std::uint32_t slot, const physics::BodyDesc& desc,
                              const BodyBuild& build) {
  ensure_slot(bodies_, slot);
  Body& b = bodies_[slot];
  b = Body{};
  b.motion = desc.motion;
  b.mass = build.mass;
  // The core's inertia (never Bullet's calculateLocalInertia), in principal axes.
  b.shape = make_body_shape(desc.shape, build.inertia);
  b.group = int(desc.collision_group);
  b.mask = int(desc.collision_mask);

  const bool dynamic = desc.motion == MotionType::dynamic;
  // A fixed or kinematic body gets mass 0 and inertia 0 (Bullet: zero inverse mass and
  // inertia). Written out: btVector3() is not zero but uninitialised (Bullet's default
  // constructor is empty), and btRigidBody::setMassProps inverts each nonzero component even
  // at mass 0. With stack garbage there (denormals in the sanitizer build) a static body had
  // an infinite inverse inertia, every constraint row to it an effective mass of 0, and its
  // joints no effect at all (docs/testing.md, the sanitizer build).
  const btVector3 inertia = dynamic ? b.shape.principal_inertia : btVector3(0, 0, 0);
  btRigidBody::btRigidBodyConstructionInfo info(dynamic ? build.mass : 0.0, nullptr,
                                                b.shape.shape.get(), inertia);
  info.m_startWorldTransform = to_bullet_pose(slot, desc.pose);
  info.m_friction = desc.friction;
  info.m_restitution = desc.restitution;
  info.m_rollingFriction = 0;
  info.m_spinningFriction = 0;
  info.m_linearDamping = bullet_damping(desc.linear_damping);
  info.m_angularDamping = bullet_damping(desc.angular_damping);
  b.rigid = std::make_unique<btRigidBody>(info);
  assert(dynamic || (b.rigid->getInvMass() == 0 && b.rigid->getInvInertiaDiagLocal().isZero()));
  b.rigid->setUserIndex(int(slot));

  if (desc.motion == MotionType::kinematic) {
    // Kinematic in Bullet's sense only (not also static), so the world treats it as moving.
    b.rigid->setCollisionFlags(
        (b.rigid->getCollisionFlags() & ~btCollisionObject::CF_STATIC_OBJECT) |
        btCollisionObject::CF_KINEMATIC_OBJECT);
    b.command_linear = to_bt(desc.linear_velocity);
    b.command_angular = to_bt(desc.angular_velocity);
  }
  if (desc.motion != MotionType::fixed) {
    b.rigid->setLinearVelocity(to_bt(desc.linear_velocity));
    b.rigid->setAngularVelocity(to_bt(desc.angular_velocity));
  }
  add_to_world(b);
  if (desc.motion == MotionType::kinematic) kinematic_.push_back(slot);
}

void BulletWorld::do_remove_body(std::uint32_t slot) {
  Body& b = bodies_[slot];
  for (std::uint32_t other : b.ignored) {
    Body& o = bodies_[other];
    o.rigid->setIgnoreCollisionCheck(b.rigid.get(), false);
    o.ignored.erase(std::find(o.ignored.begin(), o.ignored.end(), slot));
  }
  world_->removeRigidBody(b.rigid.get());  // also frees its pairs and manifolds
  const bool was_kinematic = b.motion == MotionType::kinematic;
  b = Body{};
  if (was_kinematic) rebuild_kinematic_list();
}

void BulletWorld::do_set_body_pose(std::uint32_t slot, const physics::Pose& pose) {
  Body& b = bodies_[slot];
  const btTransform t = to_bullet_pose(slot, pose);
  btRigidBody& r = *b.rigid;
  if (b.motion == MotionType::kinematic) {
    // What setCenterOfMassTransform does but the world-frame inverse inertia, which is zero
    // for a body without mass whatever its rotation: a sleeping pad's cubes are placed so
    // every step (FingerPads::carry).
    r.setInterpolationLinearVelocity(r.getLinearVelocity());
    r.setInterpolationAngularVelocity(r.getAngularVelocity());
    r.setWorldTransform(t);
  } else {
    // Also refreshes the world-frame inertia; velocities are kept.
    r.setCenterOfMassTransform(t);
  }
  // A kinematic body's velocity is not derived from this jump: it starts here.
  r.setInterpolationWorldTransform(t);
  // The step refreshes a moving body's bounds again before it looks for pairs, but leaving
  // this one out changes how the broadphase tree grows, and with it the order of the pairs:
  // not the same results bit for bit.
  world_->updateSingleAabb(&r);
}

void BulletWorld::do_set_body_velocity(std::uint32_t slot, const physics::Vec3& linear,
                                       const physics::Vec3& angular) {
  Body& b = bodies_[slot];
  if (b.motion == MotionType::fixed) return;  // static bodies never move
  if (b.motion == MotionType::kinematic) {
    b.command_linear = to_bt(linear);
    b.command_angular = to_bt(angular);
  }
  b.rigid->setLinearVelocity(to_bt(linear));
  b.rigid->setAngularVelocity(to_bt(angular));
}

void BulletWorld::do_apply_force(std::uint32_t slot, const physics::Vec3& force,
                                 const physics::Vec3& point) {
  Body& b = bodies_[slot];
  if (b.motion != MotionType::dynamic) return;
  // Accumulated until the end of the next stepSimulation, which clears it.
  b.rigid->applyForce(to_bt(force), to_bt(point) - b.rigid->getCenterOfMassPosition());
}

void BulletWorld::do_set_body_motion(std::uint32_t slot, MotionType motion) {
  Body& b = bodies_[slot];
  btRigidBody* r = b.rigid.get();
  // Bullet wants a body out of the world while its mass and flags change.
  world_->removeRigidBody(r);
  if (motion == MotionType::kinematic) {
    // It goes on at the velocity it had.
    b.command_linear = r->getLinearVelocity();
    b.command_angular = r->getAngularVelocity();
    r->setMassProps(0, btVector3(0, 0, 0));
    r->setCollisionFlags((r->getCollisionFlags() & ~btCollisionObject::CF_STATIC_OBJECT) |
                         btCollisionObject::CF_KINEMATIC_OBJECT);
  } else {
    r->setCollisionFlags(r->getCollisionFlags() & ~btCollisionObject::CF_KINEMATIC_OBJECT);
    r->setMassProps(b.mass, b.shape.principal_inertia);
  }
  r->updateInertiaTensor();
  r->setInterpolationWorldTransform(r->getWorldTransform());
  b.motion = motion;
  add_to_world(b);  // sets gravity on a dynamic body
  rebuild_kinematic_list();
}

void BulletWorld::drop_pair(std::uint32_t a, std::uint32_t b) {
  btBroadphaseProxy* pa = bodies_[a].rigid->getBroadphaseHandle();
  btBroadphaseProxy* pb = bodies_[b].rigid->getBroadphaseHandle();
  if (!pa || !pb) return;
  if (btBroadphasePair* pair = pair_cache_->findPair(pa, pb))
    pair_cache_->cleanOverlappingPair(*pair, dispatcher_.get());
}

void BulletWorld::do_set_pair_collision(std::uint32_t a, std::uint32_t b, bool enabled) {
  Body& A = bodies_[a];
  Body& B = bodies_[b];
  auto it = std::find(A.ignored.begin(), A.ignored.end(), b);
  const bool ignored = it != A.ignored.end();
  if (enabled == !ignored) return;
  if (!enabled) {
    A.ignored.push_back(b);
    B.ignored.push_back(a);
  } else {
    A.ignored.erase(it);
    B.ignored.erase(std::find(B.ignored.begin(), B.ignored.end(), a));
  }
  // Bullet keeps a multiset of ignored objects per body (joints add to it too), so this
  // undoes only what set_pair_collision did: a joint's own filter stays.
  A.rigid->setIgnoreCollisionCheck(B.rigid.get(), !enabled);
  B.rigid->setIgnoreCollisionCheck(A.rigid.get(), !enabled);
  if (!enabled) drop_pair(a, b);
}

}  // namespace graspling::bullet

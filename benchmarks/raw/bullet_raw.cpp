// The raw Bullet reference scene: the bodies, hinges and springs of a RawSceneDesc built and
// stepped with plain Bullet calls, no graspling World in between. It makes every choice the
// Bullet backend makes (backends/bullet/src), so that the two differ only by graspling's
// layer: double precision, Dbvt broadphase with a sorted pair cache, box-box pairs through
// the convex algorithm with exact box polyhedra, stale contact points dropped before new ones
// are added, friction sqrt(fa fb) and restitution max, two friction directions, split
// impulse for every penetration, the same margins, the core's mass and inertia, hinge
// limits as hard stops, motor torques applied to child and parent every step, kinematic
// bodies moved by their velocity, springs as btGeneric6DofSpring2Constraint (linear axes
// free and sprung with Bullet's cap on stiffness off, angular axes locked or free and
// sprung), no collision across a joint or spring. Bullet integrates the springs inside its
// solver, so a step needs no spring work of its own. For the same description it gives
// bit-identical hinge angles to the backend. Convex hulls and non-diagonal inertias are
// refused (the arm scenes it is for have neither); the backend handles both.

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>
#include <LinearMath/btTransformUtil.h>
#include <btBulletDynamicsCommon.h>

#include "raw/raw_scene.hpp"

namespace graspling::bench {

namespace {

using physics::MotionType;

btVector3 bt(const physics::Vec3& v) {
  return btVector3(v.x(), v.y(), v.z());
}
btTransform bt(const physics::Pose& p) {
  const physics::Quat& q = p.orientation;
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), bt(p.position));
}

double margin_for(double half_size) {
  return std::min(1e-3, 0.1 * half_size);
}

btConvexPolyhedron box_polyhedron(const btVector3& h) {
  btConvexPolyhedron p;
  for (int i = 0; i < 8; ++i)
    p.m_vertices.push_back(
        btVector3(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z()));
  const int faces[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3},
                           {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
  const btVector3 normals[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    btFace face;
    for (int v : faces[f]) face.m_indices.push_back(v);
    const btVector3& n = normals[f];
    for (int k = 0; k < 3; ++k) face.m_plane[k] = n[k];
    face.m_plane[3] = -std::abs(n.dot(h));
    p.m_faces.push_back(face);
  }
  p.initialize();
  return p;
}

std::unique_ptr<btCollisionShape> make_shape(const physics::Shape& shape) {
  if (const auto* b = std::get_if<physics::Box>(&shape)) {
    auto box = std::make_unique<btBoxShape>(bt(b->half_extents));
    box->setMargin(margin_for(b->half_extents.minCoeff()));
    btConvexPolyhedron poly = box_polyhedron(bt(b->half_extents));
    box->setPolyhedralFeatures(poly);
    return box;
  }
  if (const auto* s = std::get_if<physics::Sphere>(&shape))
    return std::make_unique<btSphereShape>(s->radius);
  if (const auto* c = std::get_if<physics::Capsule>(&shape))
    return std::make_unique<btCapsuleShapeX>(c->radius, c->length);
  if (const auto* y = std::get_if<physics::Cylinder>(&shape)) {
    auto cyl = std::make_unique<btCylinderShapeX>(btVector3(0.5 * y->length, y->radius, y->radius));
    cyl->setMargin(margin_for(std::min(y->radius, 0.5 * y->length)));
    return cyl;
  }
  throw std::runtime_error("raw Bullet scene: convex hull shapes are not supported");
}

void near_callback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                   const btDispatcherInfo& info) {
  if (pair.m_algorithm) {
    thread_local btManifoldArray manifolds;
    manifolds.resize(0);
    pair.m_algorithm->getAllContactManifolds(manifolds);
    for (int i = 0; i < manifolds.size(); ++i)
      if (manifolds[i]->getNumContacts() > 0)
        manifolds[i]->refreshContactPoints(manifolds[i]->getBody0()->getWorldTransform(),
                                           manifolds[i]->getBody1()->getWorldTransform());
  }
  btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
}

struct CombiningWorld : btDiscreteDynamicsWorld {
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
  void performDiscreteCollisionDetection() override {
    btDiscreteDynamicsWorld::performDiscreteCollisionDetection();
    btDispatcher* d = getDispatcher();
    for (int i = 0; i < d->getNumManifolds(); ++i) {
      btPersistentManifold* m = d->getManifoldByIndexInternal(i);
      const btScalar f = btSqrt(m->getBody0()->getFriction() * m->getBody1()->getFriction());
      const btScalar r = std::max(m->getBody0()->getRestitution(), m->getBody1()->getRestitution());
      for (int j = 0; j < m->getNumContacts(); ++j) {
        m->getContactPoint(j).m_combinedFriction = f;
        m->getContactPoint(j).m_combinedRestitution = r;
      }
    }
  }
};

class BulletRawScene final : public RawScene {
 public:
  explicit BulletRawScene(const RawSceneDesc& desc) : dt_(desc.config.time_step) {
    dispatcher_.registerCollisionCreateFunc(
        BOX_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE,
        config_.getCollisionAlgorithmCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE,
                                                CONVEX_HULL_SHAPE_PROXYTYPE));
    dispatcher_.setNearCallback(&near_callback);
    world_ = std::make_unique<CombiningWorld>(&dispatcher_, &broadphase_, &solver_, &config_);
    world_->setGravity(bt(desc.config.gravity));
    world_->setForceUpdateAllAabbs(false);
    btContactSolverInfo& info = world_->getSolverInfo();
    info.m_numIterations = desc.config.solver_iterations;
    info.m_timeStep = dt_;
    info.m_solverMode = SOLVER_USE_WARMSTARTING | SOLVER_SIMD | SOLVER_USE_2_FRICTION_DIRECTIONS;
    info.m_splitImpulsePenetrationThreshold = 0;

    for (const RawBody& rb : desc.bodies) {
      const physics::BodyDesc& d = rb.desc;
      const physics::Mat3& I = rb.inertia;
      const bool dynamic = d.motion == MotionType::dynamic;
      if (dynamic &&
          (std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2)) > 1e-12 * std::abs(I.trace())))
        throw std::runtime_error("raw Bullet scene: only diagonal inertias are supported");
      shapes_.push_back(make_shape(d.shape));
      btRigidBody::btRigidBodyConstructionInfo ci(
          dynamic ? rb.mass : 0.0, nullptr, shapes_.back().get(),
          dynamic ? btVector3(I(0, 0), I(1, 1), I(2, 2)) : btVector3(0, 0, 0));
      ci.m_startWorldTransform = bt(d.pose);
      ci.m_friction = d.friction;
      ci.m_restitution = d.restitution;
      ci.m_rollingFriction = 0;
      ci.m_spinningFriction = 0;
      ci.m_linearDamping = 1.0 - std::exp(-d.linear_damping);
      ci.m_angularDamping = 1.0 - std::exp(-d.angular_damping);
      auto body = std::make_unique<btRigidBody>(ci);
      if (d.motion == MotionType::kinematic) {
        body->setCollisionFlags((body->getCollisionFlags() & ~btCollisionObject::CF_STATIC_OBJECT) |
                                btCollisionObject::CF_KINEMATIC_OBJECT);
        kinematic_.push_back({body.get(), bt(d.linear_velocity), bt(d.angular_velocity)});
      }
      if (d.motion != MotionType::fixed) {
        body->setLinearVelocity(bt(d.linear_velocity));
        body->setAngularVelocity(bt(d.angular_velocity));
      }
      world_->addRigidBody(body.get(), int(d.collision_group), int(d.collision_mask));
      if (d.motion != MotionType::fixed) body->forceActivationState(DISABLE_DEACTIVATION);
      bodies_.push_back(std::move(body));
    }
    for (const physics::HingeDesc& h : desc.hinges) {
      Hinge j;
      j.parent = bodies_.at(h.parent.index).get();
      j.child = bodies_.at(h.child.index).get();
      j.frame_parent = bt(h.frame_in_parent);
      j.frame_child = bt(h.frame_in_child);
      j.constraint = std::make_unique<btHingeConstraint>(*j.parent, *j.child, j.frame_parent,
                                                         j.frame_child, true);
      if (h.limited) j.constraint->setLimit(h.lower, h.upper, 1.0, 1.0, 0.0);
      world_->addConstraint(j.constraint.get(), !h.collide_connected);
      if (!h.collide_connected) drop_pair(j.parent, j.child);
      hinges_.push_back(std::move(j));
    }
    for (const physics::SpringDesc& sd : desc.springs) add_spring(sd);
    for (const auto& [ia, ib] : desc.disabled_pairs) {
      btRigidBody* a = bodies_.at(ia).get();
      btRigidBody* b = bodies_.at(ib).get();
      a->setIgnoreCollisionCheck(b, true);
      b->setIgnoreCollisionCheck(a, true);
      drop_pair(a, b);
    }
  }

  ~BulletRawScene() override {
    for (auto& s : springs_) world_->removeConstraint(s.get());
    for (Hinge& h : hinges_) world_->removeConstraint(h.constraint.get());
    for (auto& b : bodies_) world_->removeRigidBody(b.get());
  }

  void step(std::span<const double> torques) override {
    for (std::size_t i = 0; i < hinges_.size(); ++i) {
      const double tau = torques[i];
      if (tau == 0.0) continue;
      Hinge& h = hinges_[i];
      const btVector3 t =
          (h.parent->getWorldTransform().getBasis() * h.frame_parent.getBasis().getColumn(2)) * tau;
      if (!h.child->isStaticOrKinematicObject()) h.child->applyTorque(t);
      if (!h.parent->isStaticOrKinematicObject()) h.parent->applyTorque(-t);
    }
    for (Kinematic& k : kinematic_) {
      if (k.linear.isZero() && k.angular.isZero()) continue;
      btTransform next;
      btTransformUtil::integrateTransform(k.body->getWorldTransform(), k.linear, k.angular, dt_,
                                          next);
      k.body->setWorldTransform(next);
    }
    world_->stepSimulation(dt_, 0, dt_);
    for (Kinematic& k : kinematic_) {
      k.body->setLinearVelocity(k.linear);
      k.body->setAngularVelocity(k.angular);
    }
  }

  void read_poses(std::vector<physics::Pose>& poses) const override {
    poses.resize(bodies_.size());
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const btTransform& t = bodies_[i]->getWorldTransform();
      const btVector3& o = t.getOrigin();
      const btQuaternion q = t.getRotation();
      poses[i] = {physics::Vec3(o.x(), o.y(), o.z()), physics::Quat(q.w(), q.x(), q.y(), q.z())};
    }
  }

  void read(std::vector<double>& angles, std::vector<double>& rates) const override {
    angles.resize(hinges_.size());
    rates.resize(hinges_.size());
    for (std::size_t i = 0; i < hinges_.size(); ++i) {
      const Hinge& h = hinges_[i];
      const btMatrix3x3 fp = h.parent->getWorldTransform().getBasis() * h.frame_parent.getBasis();
      const btMatrix3x3 fc = h.child->getWorldTransform().getBasis() * h.frame_child.getBasis();
      const btMatrix3x3 rel = fp.transposeTimes(fc);
      angles[i] = std::atan2(rel[1][0] - rel[0][1], rel[0][0] + rel[1][1]);
      rates[i] =
          (h.child->getAngularVelocity() - h.parent->getAngularVelocity()).dot(fp.getColumn(2));
    }
  }

 private:
  // Frees the pair's collision algorithm and manifold, as the backend does when a joint or
  // filter turns a pair off: contacts found before would linger otherwise.
  void drop_pair(btRigidBody* a, btRigidBody* b) {
    if (btBroadphasePair* p =
            pair_cache_.findPair(a->getBroadphaseHandle(), b->getBroadphaseHandle()))
      pair_cache_.cleanOverlappingPair(*p, &dispatcher_);
  }

  void add_spring(const physics::SpringDesc& sd) {
    btRigidBody* a = bodies_.at(sd.a.index).get();
    btRigidBody* b = bodies_.at(sd.b.index).get();
    auto c = std::make_unique<btGeneric6DofSpring2Constraint>(*a, *b, bt(sd.frame_in_a),
                                                              bt(sd.frame_in_b), RO_XYZ);
    // lower > upper leaves an axis free, lower == upper locks it.
    c->setLinearLowerLimit(btVector3(1, 1, 1));
    c->setLinearUpperLimit(btVector3(-1, -1, -1));
    const double lo = sd.lock_rotation ? 0.0 : 1.0;
    c->setAngularLowerLimit(btVector3(lo, lo, lo));
    c->setAngularUpperLimit(btVector3(-lo, -lo, -lo));
    // The stiffness and damping asked for (false: no cap), at rest where the frames coincide.
    auto sprung = [&](int axis, double k, double damping) {
      if (!(k > 0) && !(damping > 0)) return;
      c->enableSpring(axis, true);
      c->setStiffness(axis, k, false);
      c->setDamping(axis, damping, false);
      c->setEquilibriumPoint(axis, 0.0);
    };
    for (int i = 0; i < 3; ++i) sprung(i, sd.linear_stiffness[i], sd.linear_damping[i]);
    if (!sd.lock_rotation)
      for (int i = 0; i < 3; ++i) sprung(3 + i, sd.angular_stiffness[i], sd.angular_damping[i]);
    world_->addConstraint(c.get(), !sd.collide_connected);
    if (!sd.collide_connected) drop_pair(a, b);
    springs_.push_back(std::move(c));
  }

  struct Hinge {
    btRigidBody* parent = nullptr;
    btRigidBody* child = nullptr;
    btTransform frame_parent, frame_child;
    std::unique_ptr<btHingeConstraint> constraint;
  };
  struct Kinematic {
    btRigidBody* body;
    btVector3 linear, angular;
  };

  double dt_;
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_{&config_};
  btSortedOverlappingPairCache pair_cache_;
  btDbvtBroadphase broadphase_{&pair_cache_};
  btSequentialImpulseConstraintSolver solver_;
  std::unique_ptr<CombiningWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<Hinge> hinges_;
  std::vector<std::unique_ptr<btGeneric6DofSpring2Constraint>> springs_;
  std::vector<Kinematic> kinematic_;
};

}  // namespace

std::unique_ptr<RawScene> make_raw_bullet_scene(const RawSceneDesc& desc) {
  return std::make_unique<BulletRawScene>(desc);
}

}  // namespace graspling::bench

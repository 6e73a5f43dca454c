#include "bullet_dynamics_world.hpp"

#include <algorithm>

namespace graspling::bullet {

void combine_contact_materials(btDispatcher& dispatcher) {
  const int n = dispatcher.getNumManifolds();
  for (int i = 0; i < n; ++i) {
    btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    const int points = m->getNumContacts();
    if (points == 0) continue;
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    const btScalar friction = btSqrt(a->getFriction() * b->getFriction());
    const btScalar restitution = std::max(a->getRestitution(), b->getRestitution());
    for (int j = 0; j < points; ++j) {
      btManifoldPoint& p = m->getContactPoint(j);
      p.m_combinedFriction = friction;
      p.m_combinedRestitution = restitution;
    }
  }
}

void refreshing_near_callback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                              const btDispatcherInfo& info) {
  if (pair.m_algorithm) {
    // Reused per thread, so that no step allocates once the largest pair has been seen.
    thread_local btManifoldArray manifolds;
    manifolds.resize(0);
    pair.m_algorithm->getAllContactManifolds(manifolds);
    for (int i = 0; i < manifolds.size(); ++i) {
      btPersistentManifold* m = manifolds[i];
      if (m->getNumContacts() > 0)
        m->refreshContactPoints(m->getBody0()->getWorldTransform(),
                                m->getBody1()->getWorldTransform());
    }
  }
  btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
}

void DynamicsWorld::performDiscreteCollisionDetection() {
  btDiscreteDynamicsWorld::performDiscreteCollisionDetection();
  combine_contact_materials(*getDispatcher());
}

}  // namespace graspling::bullet

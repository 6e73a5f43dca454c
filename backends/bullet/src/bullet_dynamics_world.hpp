#pragma once
// The Bullet dynamics world used by the backend: a btDiscreteDynamicsWorld whose contact
// points get graspling's material rules after collision detection, before the solver.

#include <btBulletDynamicsCommon.h>

namespace graspling::bullet {

/// btDiscreteDynamicsWorld with graspling's pair rules: friction sqrt(fa * fb) and
/// restitution max(ra, rb), written into every contact point of every manifold after
/// collision detection (Bullet itself uses the products). Doing it here, per world, avoids
/// Bullet's process-wide gContactAddedCallback, which other Bullet users may own.
class DynamicsWorld : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
  void performDiscreteCollisionDetection() override;
};

/// The dispatcher's near callback: Bullet's default one, after dropping the pair's stale
/// contact points. Bullet drops points that slid apart by more than the breaking threshold
/// only after adding the new ones, so a full manifold of stale points makes the new points
/// of a sliding box replace each other: 2-3 points instead of 4, and the box rocks.
void refreshing_near_callback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                              const btDispatcherInfo& info);

/// Writes graspling's combined friction and restitution into every point of every manifold
/// of `dispatcher`.
void combine_contact_materials(btDispatcher& dispatcher);

}  // namespace graspling::bullet

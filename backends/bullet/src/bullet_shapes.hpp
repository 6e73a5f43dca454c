#pragma once
// Collision shapes for the Bullet backend: graspling shapes turned into Bullet shapes with
// deliberate collision margins, expressed in the body's principal-axes frame.

#include <memory>

#include <btBulletDynamicsCommon.h>

#include "graspling/physics/shapes.hpp"

namespace graspling::bullet {

/// A Bullet shape for one body, and how the Bullet body frame sits in the graspling body frame.
///
/// Bullet needs a diagonal inertia tensor, so the Bullet body frame P is the principal-axes
/// frame of the core's inertia: P = B * principal, with B the graspling body frame (both
/// centred on the centre of mass, which the core puts at the body origin). For the diagonal
/// inertias of boxes, spheres, capsules and cylinders `principal` is the identity and
/// `rotated` is false.
struct BodyShape {
  std::unique_ptr<btCollisionShape> shape;  ///< the shape given to the rigid body (frame P)
  std::unique_ptr<btCollisionShape> child;  ///< the child of a compound `shape`, or null
  btVector3 principal_inertia{0, 0, 0};     ///< kg m^2, diagonal of the inertia in P
  btQuaternion principal = btQuaternion::getIdentity();  ///< orientation of P in B
  bool rotated = false;                                  ///< principal is not the identity
};

/// The collision margin (m) for a shape whose smallest half-dimension is `half_size` (m).
double collision_margin(double half_size);

/// Builds the Bullet shape of `shape`. `inertia` is the tensor about the centre of mass in
/// the graspling body frame (kg m^2); zero for static and kinematic bodies.
BodyShape make_body_shape(const physics::Shape& shape, const physics::Mat3& inertia);

}  // namespace graspling::bullet

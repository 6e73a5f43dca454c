#pragma once
// Conversions between graspling's Eigen geometry and Bullet's. Private to the Bullet backend.

#include <btBulletDynamicsCommon.h>

#include "graspling/physics/math.hpp"

// The backend is built against bullet-float64 on purpose (docs/engine_notes.md #3): a resting
// cylinder rolls off its support in single precision. A single-precision Bullet would also
// break the ABI of every btScalar in these files, so refuse it at compile time.
static_assert(sizeof(btScalar) == sizeof(double),
              "graspling's Bullet backend needs the double-precision Bullet (pkg-config "
              "bullet-float64, BT_USE_DOUBLE_PRECISION)");

namespace graspling::bullet {

inline btVector3 to_bt(const physics::Vec3& v) {
  return btVector3(v.x(), v.y(), v.z());
}
inline physics::Vec3 from_bt(const btVector3& v) {
  return physics::Vec3(v.x(), v.y(), v.z());
}
inline btQuaternion to_bt(const physics::Quat& q) {
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
inline physics::Quat from_bt(const btQuaternion& q) {
  return physics::Quat(q.w(), q.x(), q.y(), q.z());
}
inline btTransform to_bt(const physics::Pose& p) {
  return btTransform(to_bt(p.orientation), to_bt(p.position));
}

}  // namespace graspling::bullet

#pragma once
// Conversions between graspling's Eigen types and ODE's arrays. ODE's quaternions are
// (w, x, y, z) and its 3x3 matrices are stored as rows padded to four entries.

#include <ode/ode.h>

#include "graspling/physics/math.hpp"

namespace graspling::ode {

using physics::Mat3;
using physics::Pose;
using physics::Quat;
using physics::Vec3;

inline Vec3 to_vec(const dReal* v) {
  return {v[0], v[1], v[2]};
}
inline Quat to_quat(const dReal* q) {
  return {q[0], q[1], q[2], q[3]};
}
inline void to_ode(const Quat& q, dQuaternion out) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}
inline void to_ode(const Mat3& m, dMatrix3 out) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[4 * r + c] = m(r, c);
    out[4 * r + 3] = 0;
  }
}

/// Pose of a dynamic or kinematic ODE body (its origin is its centre of mass).
inline Pose body_pose(dBodyID b) {
  return {to_vec(dBodyGetPosition(b)), to_quat(dBodyGetQuaternion(b))};
}
inline void place_body(dBodyID b, const Pose& p) {
  dQuaternion q;
  to_ode(p.orientation, q);
  dBodySetPosition(b, p.position.x(), p.position.y(), p.position.z());
  dBodySetQuaternion(b, q);
}

/// The rotation vector (axis times angle, rad) of a unit quaternion, angle in [0, pi].
inline Vec3 rotation_vector(Quat q) {
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;  // small-angle limit, exact to rounding
  return v * (2.0 * std::atan2(s, q.w()) / s);
}

}  // namespace graspling::ode

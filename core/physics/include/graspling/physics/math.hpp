#pragma once
/// Geometry types shared by the core and the backends. Units: metres, radians.

#include <Eigen/Geometry>

namespace graspling::physics {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Mat3 = Eigen::Matrix3d;

/// A rigid transform: where a frame's origin is and how it is turned, in its parent frame.
struct Pose {
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();

  /// Maps a point given in this frame into the parent frame.
  Vec3 transform_point(const Vec3& p) const { return position + orientation * p; }
  /// Maps a direction given in this frame into the parent frame.
  Vec3 transform_vector(const Vec3& v) const { return orientation * v; }
  /// The inverse transform (parent frame expressed in this frame).
  Pose inverse() const {
    Quat qi = orientation.conjugate();
    return {qi * (-position), qi};
  }
  /// Composition: `a * b` is frame b (given in a) expressed in a's parent.
  friend Pose operator*(const Pose& a, const Pose& b) {
    return {a.position + a.orientation * b.position, (a.orientation * b.orientation).normalized()};
  }
};

/// A rotation of `angle` radians about the unit `axis`.
inline Quat axis_angle(const Vec3& axis, double angle) {
  return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

}  // namespace graspling::physics

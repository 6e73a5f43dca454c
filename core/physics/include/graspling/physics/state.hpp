#pragma once
/// Batched readouts of a world's state into caller-owned, contiguous arrays (one call per
/// step, never one per body). Arrays are indexed by slot (`Id::index`); slots of removed
/// objects read as zeros.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "graspling/physics/ids.hpp"
#include "graspling/physics/math.hpp"

namespace graspling::physics {

/// Angle and rate of every joint slot (hinges; fixed joints and dead slots read 0).
struct JointStates {
  std::vector<double> angle;     ///< rad, child relative to parent about the hinge axis
  std::vector<double> velocity;  ///< rad/s
  void resize(std::size_t n) {
    angle.assign(n, 0.0);
    velocity.assign(n, 0.0);
  }
};

/// Pose and velocity of every body slot, as flat row-major arrays.
struct BodyStates {
  std::vector<double> position;          ///< n x 3, m, world frame, body origin
  std::vector<double> orientation;       ///< n x 4, unit quaternion (w, x, y, z)
  std::vector<double> linear_velocity;   ///< n x 3, m/s, of the body origin
  std::vector<double> angular_velocity;  ///< n x 3, rad/s, world frame

  std::size_t size() const { return position.size() / 3; }
  void resize(std::size_t n) {
    position.assign(3 * n, 0.0);
    orientation.assign(4 * n, 0.0);
    linear_velocity.assign(3 * n, 0.0);
    angular_velocity.assign(3 * n, 0.0);
  }
  Vec3 position_of(std::size_t i) const { return Vec3(&position[3 * i]); }
  Quat orientation_of(std::size_t i) const {
    const double* q = &orientation[4 * i];
    return Quat(q[0], q[1], q[2], q[3]);
  }
  Pose pose_of(std::size_t i) const { return {position_of(i), orientation_of(i)}; }
  Vec3 linear_velocity_of(std::size_t i) const { return Vec3(&linear_velocity[3 * i]); }
  Vec3 angular_velocity_of(std::size_t i) const { return Vec3(&angular_velocity[3 * i]); }
  /// Writes one row; used by backends.
  void set(std::size_t i, const Vec3& p, const Quat& q, const Vec3& v, const Vec3& w) {
    for (int k = 0; k < 3; ++k) {
      position[3 * i + k] = p[k];
      linear_velocity[3 * i + k] = v[k];
      angular_velocity[3 * i + k] = w[k];
    }
    orientation[4 * i + 0] = q.w();
    orientation[4 * i + 1] = q.x();
    orientation[4 * i + 2] = q.y();
    orientation[4 * i + 3] = q.z();
  }
};

/// One contact point after a step, in one engine-neutral form.
///
/// Sign convention: `normal` is a unit vector pointing from body_b towards body_a, i.e. the
/// direction of the normal force that b exerts on a. `normal_force` >= 0 is that force's
/// magnitude (N) at this point, averaged over the last step. `friction_force` is the
/// tangential force b exerts on a (N, world frame). `tangential_velocity` is the velocity of
/// a's material point relative to b's material point at `position`, with its component
/// along `normal` removed (m/s): the slip velocity of a over b.
struct Contact {
  BodyId body_a;
  BodyId body_b;
  Vec3 position = Vec3::Zero();  ///< m, world frame, on the contact manifold
  Vec3 normal = Vec3::UnitZ();
  double depth = 0.0;  ///< penetration, m (>= 0)
  double normal_force = 0.0;
  Vec3 friction_force = Vec3::Zero();
  Vec3 tangential_velocity = Vec3::Zero();
};

/// The result of one step; the hot path reports trouble here instead of throwing.
struct StepStatus {
  enum class Code : std::uint8_t {
    ok,
    non_finite,        ///< a position or velocity became NaN or infinite
    runaway_velocity,  ///< a body exceeded WorldConfig's speed limits
  };
  Code code = Code::ok;
  BodyId body;  ///< the first offending body, when code != ok
  bool ok() const { return code == Code::ok; }
};

const char* to_string(StepStatus::Code code);

}  // namespace graspling::physics

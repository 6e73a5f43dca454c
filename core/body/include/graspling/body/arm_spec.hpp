#pragma once
/// ArmSpec: the immutable description of the 5-DOF hand/arm (paper §4.1). Units: metres,
/// kilograms, radians, newton-metres. Every default is explained in docs/body.md.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "graspling/common/schema.hpp"
#include "graspling/physics/math.hpp"

namespace graspling::body {

using physics::Vec3;

/// The paper's five degrees of freedom, in motor-state order.
enum class Dof : int {
  shoulder_yaw = 0,
  shoulder_pitch = 1,
  elbow = 2,
  forearm_twist = 3,
  closure = 4
};
inline constexpr int kDofs = 5;

/// A motor state: shoulder yaw, shoulder pitch, elbow flexion, forearm twist (rad), and the
/// finger-closure parameter (0 = open and straight, 1 = fully curled).
using MotorState = Eigen::Matrix<double, kDofs, 1>;

/// Name of a degree of freedom, for messages ("shoulder_yaw", ...).
const char* dof_name(int dof);

/// An allowed interval [lower, upper].
struct Range {
  double lower = 0;
  double upper = 0;
  bool contains(double v) const { return v >= lower && v <= upper; }
  double clamp(double v) const { return v < lower ? lower : (v > upper ? upper : v); }
};

/// A capsule-shaped arm segment lying along its link's x axis.
struct SegmentSpec {
  double length = 0.28;  ///< m, joint to joint
  double radius = 0.03;  ///< m
  double mass = 1.5;     ///< kg
};

/// A finger or the thumb: a chain of box phalanges on hinges, all driven by the closure.
struct DigitSpec {
  std::string name = "finger";
  /// Where the digit's first joint sits, in the palm frame (m).
  Vec3 mount_position{0.04, 0.0, 0.0};
  /// Rotation (rad) about the palm's y axis of the digit's open direction from the palm's
  /// +x axis: 0 points the digit straight ahead, pi/2 straight down (palmar side).
  double mount_pitch = 0.0;
  /// +1 curls the digit about the mount's +y axis (ahead-pointing fingers curl towards the
  /// palm's -z side), -1 about -y (the down-pointing thumb curls forward, under the palm).
  int curl_direction = 1;
  int phalanges = 2;
  double phalanx_length = 0.03;      ///< m, along the digit
  double phalanx_width = 0.015;      ///< m, across the digit (palm y)
  double phalanx_thickness = 0.015;  ///< m, palmar-dorsal
  double phalanx_mass = 0.02;        ///< kg
  /// Flexion (rad) of every joint of this digit at closure 1; at closure c each joint's goal
  /// is c times this.
  double max_flexion = 1.4;
  bool is_thumb = false;
};

/// DigitSpec's config-file fields (its shape is ArmSpec's check's).
template <class V>
void fields(V& v, schema::Tag<DigitSpec>) {
  v.field("max_flexion", &DigitSpec::max_flexion,
          {"rad",
           {0, 0.75 * 3.14159265358979323846, true, false},
           "every joint's flexion at closure 1 (at most 3 pi / 4)"});
}

/// Collision groups of the hand/arm: its parts never collide with each other (self-collision
/// is not modelled), only with the world's other bodies.
inline constexpr std::uint32_t kArmCollisionGroup = 1u << 1;

/// The whole hand/arm description. `ArmSpec{}` is the documented default arm.
struct ArmSpec {
  /// World position of the shoulder joint centre (m); the base is fixed there.
  Vec3 shoulder_position{0.0, 0.0, 0.0};
  double shoulder_link_radius = 0.03;  ///< m, the small link between the two shoulder hinges
  double shoulder_link_mass = 0.2;     ///< kg
  SegmentSpec upper_arm{0.28, 0.03, 1.5};
  SegmentSpec forearm{0.25, 0.025, 1.0};
  Vec3 palm_half_extents{0.04, 0.04, 0.01};  ///< m: along the hand, across, thickness
  double palm_mass = 0.3;                    ///< kg
  std::vector<DigitSpec> digits = default_digits();
  /// Joint ranges: shoulder yaw/pitch, elbow, twist (rad); closure in [0, 1].
  std::array<Range, kDofs> ranges{{{-1.2, 1.2}, {-0.8, 1.6}, {0.0, 2.6}, {-1.5, 1.5}, {0.0, 1.0}}};
  /// The start pose of every trial: upper arm down and forward, elbow bent, hand open.
  MotorState rest = (MotorState() << 0.0, 1.0, 1.6, 0.0, 0.0).finished();
  /// Largest torque each actuator can produce (N m); digit joints share the closure's.
  std::array<double, kDofs> max_torque{{20.0, 20.0, 12.0, 3.0, 0.3}};
  double friction = 1.0;  ///< Coulomb friction coefficient of the hand/arm surfaces

  /// A thumb and two fingers of two phalanges each (docs/body.md).
  static std::vector<DigitSpec> default_digits();
};

/// ArmSpec's config-file fields (its segments and joint ranges are its check's).
template <class V>
void fields(V& v, schema::Tag<ArmSpec>) {
  v.field("rest", &ArmSpec::rest,
          {"rad", schema::between(-3.2, 3.2),
           "the start pose: shoulder yaw, pitch, elbow, forearm twist, closure (0-1)"});
  v.field("max_torque", &ArmSpec::max_torque,
          {"N m", schema::above(0), "largest torque of each actuator, in the same order"});
  v.field("friction", &ArmSpec::friction,
          {"", schema::at_least(0), "Coulomb friction coefficient of the hand/arm surfaces"});
  v.named_sections("digits", &ArmSpec::digits, &DigitSpec::name, "each digit, by name");
}

/// Checks every field; throws graspling::ConfigError naming the first bad one
/// (e.g. "ArmSpec.upper_arm.length").
void validate(const ArmSpec& spec);

}  // namespace graspling::body

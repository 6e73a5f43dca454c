#pragma once
/// What a backend supports. The core refuses, with UnsupportedError, a request that needs a
/// capability the backend lacks, instead of silently degrading.

#include <string>

namespace graspling::physics {

struct Capabilities {
  bool convex_hull = false;       ///< ConvexHull shapes collide as hulls
  bool native_cylinder = false;   ///< cylinders collide as true cylinders (not hull approximations)
  bool kinematic_bodies = false;  ///< MotionType::kinematic bodies
  bool motion_type_switch = false;  ///< set_body_motion after creation
  bool angular_springs = false;     ///< SpringDesc angular stiffness/damping
  /// Springs are integrated implicitly (stable for stiffness far above the explicit bound
  /// k < m (2/dt)^2); explicit backends need small steps for stiff pads.
  bool implicit_springs = false;
  bool contact_friction_force = false;  ///< Contact::friction_force is filled
  bool deterministic = false;  ///< same inputs give bit-identical results on the same build
  /// Worlds on different threads step at the same time; false: the engine keeps state shared
  /// between worlds, and their steps take turns under a process-wide lock.
  bool parallel_worlds = false;
  std::string precision;  ///< "double" or "single": the engine's scalar type
};

}  // namespace graspling::physics

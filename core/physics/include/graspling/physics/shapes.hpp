#pragma once
/// Collision shapes and their mass properties, computed in the core so every engine uses
/// the same inertia (engines' own approximations differ; see docs/engine_notes.md #6).

#include <variant>
#include <vector>

#include "graspling/physics/math.hpp"

namespace graspling::physics {

/// An axis-aligned box centred on the body origin; `half_extents` in m.
struct Box {
  Vec3 half_extents{0.05, 0.05, 0.05};
};
/// A sphere centred on the body origin; `radius` in m.
struct Sphere {
  double radius = 0.05;
};
/// A capsule along the body's local x axis: a cylinder of `length` (m, between the cap
/// centres) with hemispherical caps of `radius` (m).
struct Capsule {
  double radius = 0.02;
  double length = 0.1;
};
/// A solid cylinder along the body's local x axis, `length` m long in total.
struct Cylinder {
  double radius = 0.03;
  double length = 0.12;
};
/// The convex hull of `points` (body frame, m). The points' centroid of volume should be at
/// the body origin for the inertia to be about the centre of mass; `convex_hull_centroid`
/// helps with that.
struct ConvexHull {
  std::vector<Vec3> points;
};

using Shape = std::variant<Box, Sphere, Capsule, Cylinder, ConvexHull>;

/// Mass properties of a solid of uniform density.
struct MassProperties {
  double volume = 0;                   ///< m^3
  Vec3 center_of_mass = Vec3::Zero();  ///< m, body frame
  Mat3 inertia_per_mass =
      Mat3::Zero();  ///< m^2, about the centre of mass; times the mass gives kg m^2
};

/// Volume, centroid and unit-mass inertia tensor (about the centroid) of a shape.
MassProperties mass_properties(const Shape& shape);

/// Checks a shape's dimensions; throws ConfigError naming `field` when one is not positive
/// or a hull has fewer than four non-coplanar points.
void validate_shape(const Shape& shape, const std::string& field);

/// A short name for a shape kind ("box", "sphere", ...), for messages.
const char* shape_name(const Shape& shape);

}  // namespace graspling::physics

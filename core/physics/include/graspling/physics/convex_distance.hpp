#pragma once
/// The distance between two convex shapes in the world, computed in the core from their poses
/// (GJK on the shapes' support functions): no engine query, so the same numbers on every
/// backend for the same poses. Every physics::Shape is convex. Units: metres.

#include "graspling/physics/shapes.hpp"
#include "graspling/physics/state.hpp"

namespace graspling::physics {

/// m: the distance between convex shape `a` at pose `pa` and convex shape `b` at `pb` (world
/// frame), 0 when they touch or overlap. Exact to about 1e-9 m for every Shape.
double convex_distance(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb);

/// The same, stopping as soon as the distance is proven to be at least `above`: then it
/// returns a lower bound that is >= `above`; below `above` the result is the exact distance.
double convex_distance(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb,
                       double above);

/// m: the largest distance of a point of `s` from its body origin.
double bounding_radius(const Shape& s);

}  // namespace graspling::physics

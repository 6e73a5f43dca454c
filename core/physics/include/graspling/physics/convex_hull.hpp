#pragma once
/// The convex hull of a point set, computed in the core so mass properties (and later the
/// retina's rasteriser) do not depend on an engine.

#include <array>
#include <span>
#include <vector>

#include "graspling/physics/math.hpp"

namespace graspling::physics {

/// A closed triangle mesh; triangles wind counter-clockwise seen from outside.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// The hull of `points` as a triangle mesh holding only the hull's vertices. Throws
/// ConfigError (field "points") when fewer than four points span a volume.
TriangleMesh convex_hull(std::span<const Vec3> points);

/// Volume (m^3), centroid (m) and inertia per unit mass about the origin (m^2) of the solid
/// bounded by a closed, outward-wound mesh.
void mesh_mass_properties(const TriangleMesh& mesh, double& volume, Vec3& centroid,
                          Mat3& inertia_per_mass_about_centroid);

/// The points shifted so that the centroid of their hull's volume is at the origin; the
/// shift that was subtracted is written to `offset` when given.
std::vector<Vec3> centered_hull(std::span<const Vec3> points, Vec3* offset = nullptr);

}  // namespace graspling::physics

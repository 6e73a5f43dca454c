#pragma once
// Collision geoms for graspling's shapes.

#include <ode/ode.h>

#include <memory>
#include <vector>

#include "graspling/physics/shapes.hpp"

namespace graspling::ode {

/// Arrays a convex geom points into: ODE does not copy them, so they live as long as it.
struct GeomData {
  std::vector<dReal> planes;       // 4 per face: outward unit normal n and offset d, n.x = d
  std::vector<dReal> points;       // 3 per hull vertex
  std::vector<unsigned> polygons;  // per face: vertex count, then indices (counter-clockwise)
};

/// A geom in `space` for `shape`. ODE's capsules and cylinders lie along their local z axis
/// and graspling's along the body x axis, so `shape_rotation` receives the rotation from the
/// geom's frame to the body frame (identity for the other shapes); `data` receives the arrays
/// of a convex hull (else stays empty).
dGeomID create_geom(dSpaceID space, const physics::Shape& shape, physics::Mat3& shape_rotation,
                    std::unique_ptr<GeomData>& data);

/// A second, bodiless geom of the same shape in no space, or null for shapes whose ODE
/// colliders already return whole manifolds (box, sphere). Placed at will to probe a
/// contact (see ode_contacts.cpp); a hull twin shares `data`'s arrays.
dGeomID create_probe(const physics::Shape& shape, const GeomData* data);

}  // namespace graspling::ode

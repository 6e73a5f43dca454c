#include "ode_geoms.hpp"

#include <cmath>
#include <variant>

#include "graspling/physics/convex_hull.hpp"

namespace graspling::ode {

using physics::Mat3;
using physics::Vec3;

namespace {

/// Geom z -> body x, exactly (a quarter turn about y written out, no rounding of cos/sin).
Mat3 z_to_x() {
  Mat3 r;
  r << 0, 0, 1,  //
      0, 1, 0,   //
      -1, 0, 0;
  return r;
}

dGeomID create_hull(dSpaceID space, const physics::ConvexHull& hull, GeomData& d) {
  const physics::TriangleMesh mesh = physics::convex_hull(hull.points);
  d.points.reserve(3 * mesh.vertices.size());
  for (const Vec3& p : mesh.vertices)
    for (int k = 0; k < 3; ++k) d.points.push_back(p[k]);
  // One face per hull triangle (wound counter-clockwise seen from outside, as ODE expects);
  // coplanar triangles are not merged, which only adds redundant separating planes.
  d.planes.reserve(4 * mesh.triangles.size());
  d.polygons.reserve(4 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3 n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).normalized();
    d.planes.insert(d.planes.end(), {n.x(), n.y(), n.z(), n.dot(a)});
    d.polygons.insert(d.polygons.end(), {3u, unsigned(t[0]), unsigned(t[1]), unsigned(t[2])});
  }
  return dCreateConvex(space, d.planes.data(), unsigned(mesh.triangles.size()), d.points.data(),
                       unsigned(mesh.vertices.size()), d.polygons.data());
}

template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;

}  // namespace

dGeomID create_geom(dSpaceID space, const physics::Shape& shape, Mat3& shape_rotation,
                    std::unique_ptr<GeomData>& data) {
  shape_rotation = Mat3::Identity();
  return std::visit(
      Overload{[&](const physics::Box& b) {
                 const Vec3 full = 2.0 * b.half_extents;
                 return dCreateBox(space, full.x(), full.y(), full.z());
               },
               [&](const physics::Sphere& s) { return dCreateSphere(space, s.radius); },
               [&](const physics::Capsule& c) {
                 shape_rotation = z_to_x();
                 return dCreateCapsule(space, c.radius, c.length);
               },
               [&](const physics::Cylinder& c) {
                 shape_rotation = z_to_x();
                 return dCreateCylinder(space, c.radius, c.length);
               },
               [&](const physics::ConvexHull& h) {
                 data = std::make_unique<GeomData>();
                 return create_hull(space, h, *data);
               }},
      shape);
}

dGeomID create_probe(const physics::Shape& shape, const GeomData* data) {
  if (const auto* c = std::get_if<physics::Capsule>(&shape))
    return dCreateCapsule(nullptr, c->radius, c->length);
  if (const auto* c = std::get_if<physics::Cylinder>(&shape))
    return dCreateCylinder(nullptr, c->radius, c->length);
  if (std::holds_alternative<physics::ConvexHull>(shape) && data)
    return dCreateConvex(nullptr, data->planes.data(), unsigned(data->planes.size() / 4),
                         data->points.data(), unsigned(data->points.size() / 3),
                         data->polygons.data());
  return nullptr;
}

}  // namespace graspling::ode

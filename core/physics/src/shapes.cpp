#include "graspling/physics/shapes.hpp"

#include <cmath>

#include "graspling/common/errors.hpp"
#include "graspling/physics/convex_hull.hpp"

namespace graspling::physics {

namespace {
template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;

void positive(double v, const std::string& field) {
  if (!(v > 0 && std::isfinite(v)))
    throw ConfigError(field, "must be a positive length in m, got " + std::to_string(v));
}
}  // namespace

const char* shape_name(const Shape& shape) {
  return std::visit(
      Overload{[](const Box&) { return "box"; }, [](const Sphere&) { return "sphere"; },
               [](const Capsule&) { return "capsule"; }, [](const Cylinder&) { return "cylinder"; },
               [](const ConvexHull&) { return "convex hull"; }},
      shape);
}

void validate_shape(const Shape& shape, const std::string& field) {
  std::visit(Overload{[&](const Box& b) {
                        for (int i = 0; i < 3; ++i)
                          positive(b.half_extents[i], field + ".half_extents");
                      },
                      [&](const Sphere& s) { positive(s.radius, field + ".radius"); },
                      [&](const Capsule& c) {
                        positive(c.radius, field + ".radius");
                        positive(c.length, field + ".length");
                      },
                      [&](const Cylinder& c) {
                        positive(c.radius, field + ".radius");
                        positive(c.length, field + ".length");
                      },
                      [&](const ConvexHull& h) {
                        try {
                          (void)convex_hull(h.points);
                        } catch (const ConfigError& e) {
                          throw ConfigError(field + ".points", e.what());
                        }
                      }},
             shape);
}

MassProperties mass_properties(const Shape& shape) {
  MassProperties mp;
  std::visit(Overload{[&](const Box& b) {
                        const Vec3 h = b.half_extents;
                        mp.volume = 8 * h.x() * h.y() * h.z();
                        mp.inertia_per_mass =
                            Vec3(h.y() * h.y() + h.z() * h.z(), h.x() * h.x() + h.z() * h.z(),
                                 h.x() * h.x() + h.y() * h.y())
                                .asDiagonal();
                        mp.inertia_per_mass /= 3.0;
                      },
                      [&](const Sphere& s) {
                        mp.volume = 4.0 / 3.0 * M_PI * std::pow(s.radius, 3);
                        mp.inertia_per_mass = Mat3::Identity() * (0.4 * s.radius * s.radius);
                      },
                      [&](const Cylinder& c) {
                        const double r = c.radius, L = c.length;
                        mp.volume = M_PI * r * r * L;
                        const double axial = 0.5 * r * r;
                        const double trans = (3 * r * r + L * L) / 12.0;
                        mp.inertia_per_mass = Vec3(axial, trans, trans).asDiagonal();
                      },
                      [&](const Capsule& c) {
                        // Cylinder of length L plus two hemispheres (a sphere) of radius r, with
                        // the hemispheres' parallel-axis terms about the capsule centre.
                        const double r = c.radius, L = c.length;
                        const double vc = M_PI * r * r * L;
                        const double vs = 4.0 / 3.0 * M_PI * r * r * r;
                        mp.volume = vc + vs;
                        const double axial = vc * 0.5 * r * r + vs * 0.4 * r * r;
                        const double trans = vc * (L * L / 12.0 + r * r / 4.0) +
                                             vs * (0.4 * r * r + L * L / 4.0 + 3.0 * L * r / 8.0);
                        mp.inertia_per_mass = Vec3(axial, trans, trans).asDiagonal();
                        mp.inertia_per_mass /= mp.volume;
                      },
                      [&](const ConvexHull& h) {
                        TriangleMesh m = convex_hull(h.points);
                        Mat3 I;
                        mesh_mass_properties(m, mp.volume, mp.center_of_mass, I);
                        mp.inertia_per_mass = I;
                      }},
             shape);
  return mp;
}

}  // namespace graspling::physics

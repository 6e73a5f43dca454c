#include "graspling/scene/target.hpp"

#include <cmath>
#include <string>

#include "graspling/common/errors.hpp"
#include "graspling/physics/shapes.hpp"
#include "graspling/scene/mesh.hpp"

namespace graspling::scene {

using physics::Vec3;

namespace {
void positive(double v, const std::string& field, const char* unit) {
  if (!(v > 0) || !std::isfinite(v))
    throw ConfigError(field, std::string("must be > 0 ") + unit + ", got " + std::to_string(v));
}
}  // namespace

void validate(const TargetSpec& s) {
  schema::check(s, "TargetSpec");  // the cylinder's sizes and the friction
  if (s.kind != TargetKind::cylinder) {
    if (s.mesh.path.empty()) throw ConfigError("TargetSpec.mesh.path", "must name a mesh file");
    positive(s.mesh.scale, "TargetSpec.mesh.scale", "m per unit");
    positive(s.mesh.density, "TargetSpec.mesh.density", "kg/m^3");
  }
  if (!(s.restitution >= 0 && s.restitution <= 1))
    throw ConfigError("TargetSpec.restitution",
                      "must be in [0, 1], got " + std::to_string(s.restitution));
  if (s.cylinder_segments < 8 || s.cylinder_segments > 1024)
    throw ConfigError("TargetSpec.cylinder_segments",
                      "must be in [8, 1024], got " + std::to_string(s.cylinder_segments));
}

physics::TriangleMesh tessellate_cylinder(double radius, double length, int segments) {
  physics::TriangleMesh m;
  const double h = length / 2;
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * M_PI * i / segments;
    m.vertices.emplace_back(-h, radius * std::cos(a), radius * std::sin(a));
    m.vertices.emplace_back(h, radius * std::cos(a), radius * std::sin(a));
  }
  const int c0 = int(m.vertices.size());
  m.vertices.emplace_back(-h, 0, 0);
  m.vertices.emplace_back(h, 0, 0);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int a0 = 2 * i, a1 = 2 * i + 1, b0 = 2 * j, b1 = 2 * j + 1;
    // The angle grows from y towards z, i.e. counter-clockwise seen from +x.
    m.triangles.push_back({a0, b0, b1});
    m.triangles.push_back({a0, b1, a1});
    m.triangles.push_back({c0, b0, a0});      // the -x cap faces -x
    m.triangles.push_back({c0 + 1, a1, b1});  // the +x cap faces +x
  }
  return m;
}

Target Target::create(const TargetSpec& spec) {
  validate(spec);
  Target t;
  t.spec_ = spec;
  if (spec.kind == TargetKind::cylinder) {
    const auto& c = spec.cylinder;
    t.shape_ = physics::Cylinder{c.radius, c.length};
    t.mass_ = c.mass;
    t.volume_ = M_PI * c.radius * c.radius * c.length;
    t.surface_ = tessellate_cylinder(c.radius, c.length, spec.cylinder_segments);
  } else {
    physics::TriangleMesh mesh = load_mesh(spec.mesh.path, spec.mesh.scale);
    const Vec3& rpy = spec.mesh.orientation;
    if (!rpy.isZero()) {
      const Eigen::Matrix3d turn =
          (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
           Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
              .toRotationMatrix();
      for (auto& v : mesh.vertices) v = turn * v;
    }
    Vec3 offset = Vec3::Zero();
    std::vector<Vec3> hull = physics::centered_hull(mesh.vertices, &offset);
    t.shape_ = physics::ConvexHull{std::move(hull)};
    for (auto& v : mesh.vertices) v -= offset;
    t.surface_ = std::move(mesh);
    t.file_origin_ = -offset;
    t.volume_ = signed_volume(t.surface_);
    t.mass_ = spec.mesh.density * t.volume_;
    if (!(t.mass_ > 0)) throw MeshError(spec.mesh.path, "gives no mass");
  }
  t.inertia_ = physics::mass_properties(t.shape_).inertia_per_mass * t.mass_;
  for (const auto& v : t.surface_.vertices) {
    t.bounding_radius_ = std::max(t.bounding_radius_, v.norm());
    t.capsule_half_length_ = std::max(t.capsule_half_length_, std::abs(v.x()));
    t.capsule_radius_ = std::max(t.capsule_radius_, std::hypot(v.y(), v.z()));
  }
  return t;
}

Target Target::cylinder(double radius, double length, double mass) {
  TargetSpec s;
  s.cylinder = {radius, length, mass};
  return create(s);
}

Target Target::from_mesh(const std::filesystem::path& path, double scale, double density) {
  TargetSpec s;
  s.kind = TargetKind::mesh;
  s.mesh = {path, scale, density};
  s.name = path.stem().string();
  return create(s);
}

physics::BodyDesc Target::body_desc(const physics::Pose& pose) const {
  physics::BodyDesc d;
  d.name = spec_.name;
  d.shape = shape_;
  d.mass = mass_;
  d.inertia = inertia_;
  d.pose = pose;
  d.friction = spec_.friction;
  d.restitution = spec_.restitution;
  return d;
}

}  // namespace graspling::scene

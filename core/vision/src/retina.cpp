#include "graspling/vision/retina.hpp"

#include <cmath>
#include <string>

#include "graspling/common/errors.hpp"

namespace graspling::vision {

Quat RetinaSpec::looking_down() {
  physics::Mat3 r;
  // columns: camera x (image right) = world -y, camera y (image down) = world -x,
  // camera z (optical axis) = world -z
  r << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  return Quat(r);
}

RetinaSpec RetinaSpec::looking_at(const Vec3& eye, const Vec3& centre, const Vec3& up) {
  const Vec3 z = (centre - eye).normalized();
  Vec3 y = -(up - z * up.dot(z));
  if (y.norm() < 1e-9) throw ConfigError("RetinaSpec.looking_at.up", "must not be along the view");
  y.normalize();
  const Vec3 x = y.cross(z);
  physics::Mat3 r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = z;
  RetinaSpec s;
  s.position = eye;
  s.orientation = Quat(r);
  return s;
}

void validate(const RetinaSpec& s) {
  if (!s.position.allFinite()) throw ConfigError("RetinaSpec.position", "must be finite");
  if (!std::isfinite(s.orientation.norm()) || std::abs(s.orientation.norm() - 1) > 1e-6)
    throw ConfigError("RetinaSpec.orientation", "must be a unit quaternion");
  if (!(s.horizontal_fov > 0.01 && s.horizontal_fov < 3.0))
    throw ConfigError("RetinaSpec.horizontal_fov",
                      "must be in (0.01, 3.0) rad, got " + std::to_string(s.horizontal_fov));
  if (s.width < 8 || s.width > 4096)
    throw ConfigError("RetinaSpec.width",
                      "must be in [8, 4096] px, got " + std::to_string(s.width));
  if (s.height < 8 || s.height > 4096)
    throw ConfigError("RetinaSpec.height",
                      "must be in [8, 4096] px, got " + std::to_string(s.height));
  if (!(s.near > 0) || !std::isfinite(s.near))
    throw ConfigError("RetinaSpec.near", "must be > 0 m, got " + std::to_string(s.near));
}

const char* to_string(Visibility v) {
  switch (v) {
    case Visibility::seen:
      return "seen";
    case Visibility::outside_fov:
      return "outside_fov";
    case Visibility::partly_outside:
      return "partly_outside";
    case Visibility::behind:
      return "behind";
    case Visibility::too_small:
      return "too_small";
  }
  return "?";
}

Retina Retina::create(const RetinaSpec& spec) {
  validate(spec);
  Retina r;
  r.spec_ = spec;
  r.world_to_camera_ = spec.orientation.normalized().toRotationMatrix().transpose();
  r.focal_ = 0.5 * spec.width / std::tan(0.5 * spec.horizontal_fov);
  return r;
}

Vec3 Retina::to_camera(const Vec3& world) const {
  return world_to_camera_ * (world - spec_.position);
}

std::optional<Eigen::Vector2d> Retina::project(const Vec3& world) const {
  const Vec3 c = to_camera(world);
  if (!(c.z() >= spec_.near)) return std::nullopt;
  return Eigen::Vector2d(0.5 * spec_.width + focal_ * c.x() / c.z(),
                         0.5 * spec_.height + focal_ * c.y() / c.z());
}

Eigen::Vector2d Retina::normalise(const Eigen::Vector2d& p) const {
  const double hw = 0.5 * spec_.width, hh = 0.5 * spec_.height;
  return {(p.x() - hw) / hw, (p.y() - hh) / hh};
}

void Retina::look(const physics::TriangleMesh& surface, const Pose& pose,
                  RetinaFrame& frame) const {
  const int W = spec_.width, H = spec_.height;
  frame.image.reset(W, H);
  frame.pixel_count = 0;
  frame.centroid_pixels.setZero();
  frame.centroid.setZero();
  // The depth comes from the physics state: the body's centre along the optical axis.
  frame.depth = to_camera(pose.position).z();

  std::vector<Eigen::Vector2d> px(surface.vertices.size());
  bool behind = false, outside = false;
  for (std::size_t i = 0; i < surface.vertices.size(); ++i) {
    auto p = project(pose.transform_point(surface.vertices[i]));
    if (!p) {
      behind = true;
      break;
    }
    px[i] = *p;
    if (p->x() < 0 || p->x() > W || p->y() < 0 || p->y() > H) outside = true;
  }
  if (behind) {
    frame.visibility = Visibility::behind;
    return;
  }
  for (const auto& t : surface.triangles) fill_triangle(frame.image, px[t[0]], px[t[1]], px[t[2]]);
  double su = 0, sv = 0;
  long n = 0;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u)
      if (frame.image.data[std::size_t(v) * W + u]) {
        su += u + 0.5;
        sv += v + 0.5;
        ++n;
      }
  frame.pixel_count = int(n);
  if (n > 0) {
    frame.centroid_pixels = {su / n, sv / n};
    frame.centroid = normalise(frame.centroid_pixels);
  }
  if (outside)
    frame.visibility = n > 0 ? Visibility::partly_outside : Visibility::outside_fov;
  else
    frame.visibility = n > 0 ? Visibility::seen : Visibility::too_small;
}

}  // namespace graspling::vision

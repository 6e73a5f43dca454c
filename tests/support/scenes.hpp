#pragma once
// Small scenes and measurements shared by the backend tests (the contract suite and each
// engine's own tests), so every file builds its ground, boxes and slopes the same way.

#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

#include "graspling/backends.hpp"
#include "graspling/physics/world.hpp"

namespace graspling::test {

using namespace graspling::physics;

inline constexpr double kG = 9.81;  ///< m/s^2, WorldConfig's default gravity

/// A world on `backend`, or nullptr when this build lacks it.
inline std::unique_ptr<World> world_on(const std::string& backend, const WorldConfig& cfg = {}) {
  if (!default_registry().has(backend)) return nullptr;
  return default_registry().create(backend, cfg);
}

/// A static 4 x 4 m slab whose top face is the plane z = 0.
inline BodyId add_ground(World& w, double friction = 0.5, double restitution = 0.0) {
  BodyDesc d;
  d.name = "ground";
  d.shape = Box{{2.0, 2.0, 0.1}};
  d.motion = MotionType::fixed;
  d.pose.position = {0, 0, -0.1};
  d.friction = friction;
  d.restitution = restitution;
  return w.add_body(d);
}

/// A dynamic box of half extents `half` (m) and `mass` (kg).
inline BodyId add_box(World& w, const Vec3& half, double mass, const Pose& pose,
                      double friction = 0.5) {
  BodyDesc d;
  d.name = "box";
  d.shape = Box{half};
  d.mass = mass;
  d.pose = pose;
  d.friction = friction;
  return w.add_body(d);
}

/// A kinematic box of half extents `half` (m) at `position`, moving at `velocity` (m/s).
inline BodyId add_kinematic_box(World& w, const Vec3& half, const Vec3& position,
                                const Vec3& velocity) {
  BodyDesc d;
  d.shape = Box{half};
  d.motion = MotionType::kinematic;
  d.pose.position = position;
  d.linear_velocity = velocity;
  return w.add_body(d);
}

/// A dynamic box of half extents `half` (m) and `mass` (kg) at `position`, the body
/// description's other defaults (friction 0.8).
inline BodyId add_plain_box(World& w, const Vec3& half, double mass, const Vec3& position) {
  BodyDesc d;
  d.shape = Box{half};
  d.mass = mass;
  d.pose.position = position;
  return w.add_body(d);
}

/// A static sphere of `radius` (m) at the origin that collides with nothing: what a spring or
/// a joint hangs from.
inline BodyId add_anchor(World& w, double radius = 0.005) {
  BodyDesc d;
  d.shape = Sphere{radius};
  d.motion = MotionType::fixed;
  d.collision_mask = 0;
  return w.add_body(d);
}

/// A dynamic box of half extents `half` (m) and `mass` (kg) at `position` that collides with
/// nothing: a mass on a spring, a hinged bar.
inline BodyId add_free_box(World& w, const Vec3& half, double mass, const Vec3& position) {
  BodyDesc d;
  d.shape = Box{half};
  d.mass = mass;
  d.collision_mask = 0;
  d.pose.position = position;
  return w.add_body(d);
}

inline BodyStates states(const World& w) {
  BodyStates s;
  w.read_body_states(s);
  return s;
}
inline Vec3 position(const World& w, BodyId id) {
  return states(w).position_of(id.index);
}
inline Vec3 velocity(const World& w, BodyId id) {
  return states(w).linear_velocity_of(id.index);
}

inline void step_n(World& w, int n) {
  for (int i = 0; i < n; ++i) REQUIRE(w.step().ok());
}

/// Net contact force (N, world frame) that every other body exerts on `body`.
inline Vec3 contact_force_on(const std::vector<Contact>& contacts, BodyId body) {
  Vec3 f = Vec3::Zero();
  for (const auto& c : contacts) {
    Vec3 on_a = c.normal * c.normal_force + c.friction_force;
    if (c.body_a == body) f += on_a;
    if (c.body_b == body) f -= on_a;
  }
  return f;
}

/// Period (s) of x(t) sampled every dt, from its upward zero crossings (interpolated).
inline double period_of(const std::vector<double>& x, double dt) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i - 1] < 0 && x[i] >= 0) crossings.push_back((i - 1 + x[i - 1] / (x[i - 1] - x[i])) * dt);
  if (crossings.size() < 2) return 0;
  return (crossings.back() - crossings.front()) / double(crossings.size() - 1);
}

/// Distance (m) a 10 cm, 1 kg box slides in `seconds` on a static slope of `angle` rad.
inline double slide_on_slope(const std::string& backend, double angle, double slope_friction,
                             double box_friction, double seconds = 1.0) {
  auto w = default_registry().create(backend, {});
  const Quat tilt = axis_angle(Vec3::UnitY(), -angle);  // the surface rises towards +x
  BodyDesc slope;
  slope.shape = Box{{1.0, 0.5, 0.05}};
  slope.motion = MotionType::fixed;
  slope.pose.orientation = tilt;
  slope.pose.position = tilt * Vec3(0, 0, -0.05);  // top face through the origin
  slope.friction = slope_friction;
  w->add_body(slope);
  Pose p;
  p.orientation = tilt;
  p.position = tilt * Vec3(0, 0, 0.05);
  BodyId box = add_box(*w, {0.05, 0.05, 0.05}, 1.0, p, box_friction);
  step_n(*w, int(seconds / w->config().time_step));
  return (position(*w, box) - p.position).norm();
}

}  // namespace graspling::test

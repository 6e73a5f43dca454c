#include "graspling/scene/presenter.hpp"

#include <cmath>
#include <string>

#include "graspling/common/errors.hpp"

namespace graspling::scene {

using physics::Vec3;

void validate(const PresenterConfig& c) {
  schema::check(c, "PresenterConfig");
}

Presenter Presenter::create(const PresenterConfig& config) {
  validate(config);
  Presenter p;
  p.config_ = config;
  return p;
}

physics::BodyId Presenter::present(physics::World& world, const Target& target,
                                   const physics::Pose& pose) {
  body_ = world.add_body(target.body_desc(pose));
  mass_ = target.mass();
  inertia_ = target.inertia();
  pose_ = pose;
  held_ = true;
  return body_;
}

void Presenter::re_present(physics::World& world, const physics::Pose& pose) {
  if (body_.is_null()) throw ConfigError("Presenter", "nothing presented yet");
  world.set_body_pose(body_, pose);
  world.set_body_velocity(body_, Vec3::Zero(), Vec3::Zero());
  pose_ = pose;
  held_ = true;
}

namespace {
Vec3 cap(const Vec3& v, double limit, bool& hit) {
  const double n = v.norm();
  if (n <= limit) return v;
  hit = true;
  return v * (limit / n);
}
}  // namespace

void Presenter::apply(physics::World& world, const physics::BodyStates& states) {
  saturated_ = false;
  force_.setZero();
  torque_.setZero();
  if (!held_ || !world.is_valid(body_)) return;
  const std::size_t i = body_.index;
  const double w = 2 * M_PI * config_.frequency, z = config_.damping_ratio;
  const physics::Pose now = states.pose_of(i);
  const Vec3 v = states.linear_velocity_of(i), omega = states.angular_velocity_of(i);

  // Translation: m (w^2 e - 2 z w v), capped.
  const Vec3 e = pose_.position - now.position;
  force_ = cap(mass_ * (w * w * e - 2 * z * w * v), config_.max_force, saturated_);
  // Rotation: the rotation vector from the current to the held orientation, through the
  // world-frame inertia so every axis has the same frequency.
  Eigen::AngleAxisd err(pose_.orientation * now.orientation.conjugate());
  double angle = err.angle();
  Vec3 axis = err.axis();
  if (angle > M_PI) angle -= 2 * M_PI;
  const Vec3 rot = angle * axis;
  const physics::Mat3 R = now.orientation.toRotationMatrix();
  const physics::Mat3 I = R * inertia_ * R.transpose();
  torque_ = cap(I * (w * w * rot - 2 * z * w * omega), config_.max_torque, saturated_);

  Vec3 total = force_;
  if (config_.compensate_gravity) total -= mass_ * world.config().gravity;
  world.apply_force(body_, total, now.position);
  // A torque as a couple: +F at c + a u and -F at c - a u give 2 a u x F = torque for u
  // perpendicular to it, with no net force.
  const double tn = torque_.norm();
  if (tn > 0) {
    Vec3 u = torque_.unitOrthogonal();
    const double a = 0.05;
    const Vec3 f = torque_.cross(u) / (2 * a);
    world.apply_force(body_, f, now.position + a * u);
    world.apply_force(body_, -f, now.position - a * u);
  }
}

}  // namespace graspling::scene

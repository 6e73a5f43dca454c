#pragma once
/// The presenter: a caregiver who holds a target up to the infant at a given pose until it is
/// released. It holds softly: a critically damped spring towards the hold pose, computed in
/// the core and applied as a force and a torque each step, on top of gravity compensation,
/// with both capped. A hand pushing harder than the cap displaces the target (the caregiver
/// gives way) and the presenter brings it back when the push stops; a push below the cap
/// moves it by push / stiffness. Released, the target is an ordinary free body.

#include "graspling/common/schema.hpp"
#include "graspling/physics/state.hpp"
#include "graspling/physics/world.hpp"
#include "graspling/scene/target.hpp"

namespace graspling::scene {

/// How firmly the presenter holds. Gains scale with the target's mass and inertia, so any
/// target is held with the same natural frequency.
struct PresenterConfig {
  double frequency = 10.0;     ///< Hz, natural frequency of the hold (translation and rotation)
  double damping_ratio = 1.0;  ///< 1 = critically damped
  /// Largest corrective force (N) beyond gravity compensation: a gentle hand's grip.
  double max_force = 5.0;
  double max_torque = 0.2;         ///< N m, largest corrective torque
  bool compensate_gravity = true;  ///< carry the target's weight m g exactly
};

template <class V>
void fields(V& v, schema::Tag<PresenterConfig>) {
  v.field("frequency", &PresenterConfig::frequency,
          {"Hz", schema::above(0), "natural frequency of the caregiver's hold"});
  v.field("damping_ratio", &PresenterConfig::damping_ratio,
          {"", schema::above(0), "of the hold (1: critically damped)"});
  v.field("max_force", &PresenterConfig::max_force,
          {"N", schema::above(0), "largest corrective force beyond gravity compensation"});
  v.field("max_torque", &PresenterConfig::max_torque,
          {"N m", schema::above(0), "largest corrective torque"});
}

/// Checks every field; throws ConfigError naming it ("PresenterConfig.frequency", ...).
void validate(const PresenterConfig& config);

/// The presenter's state: which body it holds, where, and the last force it applied.
class Presenter {
 public:
  /// Validates the config.
  static Presenter create(const PresenterConfig& config = {});

  /// Adds `target` to `world` at `pose` (at rest) and holds it there; returns its body.
  physics::BodyId present(physics::World& world, const Target& target, const physics::Pose& pose);
  /// Moves the body already presented to a new pose (teleport, at rest) and holds it there.
  void re_present(physics::World& world, const physics::Pose& pose);
  /// Stops holding: from the next step the target is free under gravity.
  void release() { held_ = false; }
  /// Applies this step's holding force and torque (call once before every World::step while
  /// held; does nothing once released). `states` is the world's latest body readout.
  void apply(physics::World& world, const physics::BodyStates& states);

  bool held() const { return held_; }
  physics::BodyId body() const { return body_; }
  const physics::Pose& hold_pose() const { return pose_; }
  const PresenterConfig& config() const { return config_; }
  /// The corrective force (N) and torque (N m) of the last apply, gravity compensation excluded.
  const physics::Vec3& last_force() const { return force_; }
  const physics::Vec3& last_torque() const { return torque_; }
  /// Whether the last apply hit max_force or max_torque (the hand was pushing harder).
  bool saturated() const { return saturated_; }

 private:
  PresenterConfig config_;
  physics::BodyId body_;
  physics::Pose pose_;
  double mass_ = 0;
  physics::Mat3 inertia_ = physics::Mat3::Zero();  // body frame, kg m^2
  bool held_ = false;
  bool saturated_ = false;
  physics::Vec3 force_ = physics::Vec3::Zero();
  physics::Vec3 torque_ = physics::Vec3::Zero();
};

}  // namespace graspling::scene

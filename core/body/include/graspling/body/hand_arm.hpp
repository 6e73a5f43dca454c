#pragma once
/// HandArm: an ArmModel built into a physics world — the body and joint ids of every link,
/// and the readouts that turn the world's batched states into the arm's motor state.

#include <cstdint>
#include <memory>
#include <vector>

#include "graspling/body/arm_model.hpp"
#include "graspling/physics/world.hpp"

namespace graspling::body {

class HandArm {
 public:
  /// Builds every link and joint of `model` in `world`, posed at the motor state `start`
  /// (ConfigError if out of range). The arm's parts do not collide with each other.
  static HandArm build(physics::World& world, std::shared_ptr<const ArmModel> model,
                       const MotorState& start);
  /// As above, at the spec's rest pose.
  static HandArm build(physics::World& world, const ArmSpec& spec = {});

  const ArmModel& model() const { return *model_; }
  std::shared_ptr<const ArmModel> model_ptr() const { return model_; }
  /// Body of each link (ArmModel::links() order; the base is a static body).
  const std::vector<physics::BodyId>& bodies() const { return bodies_; }
  /// Hinge of each jointed link (ArmModel::jointed_links() order).
  const std::vector<physics::JointId>& joints() const { return joints_; }
  physics::BodyId palm_body() const { return bodies_[model_->palm()]; }
  /// World::serial() of the world this arm was built in.
  std::uint64_t world_serial() const { return world_serial_; }
  /// Whether `other` names the same bodies and joints of the same world (a copy of this arm).
  bool same_arm(const HandArm& other) const {
    return world_serial_ == other.world_serial_ && bodies_ == other.bodies_ &&
           joints_ == other.joints_;
  }

  /// Throws StaleIdError, naming `what`, unless `world` is the world this arm was built in
  /// and every body and joint of the arm is still alive there.
  void check_world(const physics::World& world, const char* what) const;

  // The readouts index the world's arrays by the arm's slots; ConfigError (naming `what` was
  // wrong) when the readout has too few slots for them (an empty or a foreign readout).
  /// This arm's joint angles (rad), in jointed-link order, from a world readout.
  void joint_angles(const physics::JointStates& js, std::vector<double>& out) const;
  /// The motor state: the four arm angles, and the closure as the mean over digit joints of
  /// angle / max_flexion.
  MotorState motor_state(const physics::JointStates& js) const;
  /// The motor state's rate (rad/s; the closure's in 1/s), mapped from the joint velocities as
  /// motor_state maps the angles.
  MotorState motor_rate(const physics::JointStates& js) const;
  /// Palm centre (m, world) from a world readout.
  Vec3 hand_position(const physics::BodyStates& bs) const;
  /// Moves every link to the pose of motor state `q` at rest (zero velocity); for resets.
  /// StaleIdError for another world (check_world).
  void teleport(physics::World& world, const MotorState& q) const;
  /// ConfigError unless `js` covers every joint slot of this arm.
  void check_readout(const physics::JointStates& js, const char* what) const;
  /// ConfigError unless `bs`'s positions cover every body slot of this arm.
  void check_readout(const physics::BodyStates& bs, const char* what) const;

 private:
  // motor_state's mapping applied to one per-slot array of the readout (angle or velocity).
  MotorState to_motor(const std::vector<double>& per_slot) const;
  std::shared_ptr<const ArmModel> model_;
  std::vector<physics::BodyId> bodies_;
  std::vector<physics::JointId> joints_;
  std::uint64_t world_serial_ = 0;
  std::uint32_t joint_slots_needed_ = 0;  // 1 + the largest joint slot of the arm
  std::uint32_t body_slots_needed_ = 0;   // 1 + the largest body slot of the arm
};

}  // namespace graspling::body

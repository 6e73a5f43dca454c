#include "graspling/body/hand_arm.hpp"

#include <algorithm>
#include <string>

#include "graspling/common/errors.hpp"

namespace graspling::body {

using namespace physics;

HandArm HandArm::build(World& world, std::shared_ptr<const ArmModel> model,
                       const MotorState& start) {
  model->check_in_range(start, "start");
  HandArm arm;
  arm.world_serial_ = world.serial();
  arm.model_ = std::move(model);
  const ArmModel& m = *arm.model_;
  const ArmSpec& s = m.spec();
  const std::vector<Pose> poses = m.link_poses(start);
  for (std::size_t i = 0; i < m.links().size(); ++i) {
    const Link& l = m.links()[i];
    BodyDesc d;
    d.name = l.name;
    d.shape = l.shape;
    d.pose = poses[i];
    d.friction = s.friction;
    d.collision_group = kArmCollisionGroup;
    d.collision_mask = ~kArmCollisionGroup;  // no self-collision
    if (l.parent < 0) {
      d.motion = MotionType::fixed;
      d.collision_mask = 0;
    } else {
      d.mass = l.mass;
    }
    arm.bodies_.push_back(world.add_body(d));
  }
  for (int i : m.jointed_links()) {
    const Link& l = m.links()[i];
    HingeDesc h;
    h.name = l.name;
    h.parent = arm.bodies_[l.parent];
    h.child = arm.bodies_[i];
    h.frame_in_parent = l.joint_in_parent;
    h.frame_in_child = l.joint_in_child;
    h.limited = true;
    h.lower = l.limits.lower;
    h.upper = l.limits.upper;
    arm.joints_.push_back(world.add_hinge(h));
  }
  for (const BodyId& b : arm.bodies_)
    arm.body_slots_needed_ = std::max(arm.body_slots_needed_, b.index + 1);
  for (const JointId& j : arm.joints_)
    arm.joint_slots_needed_ = std::max(arm.joint_slots_needed_, j.index + 1);
  return arm;
}

HandArm HandArm::build(World& world, const ArmSpec& spec) {
  auto model = std::make_shared<const ArmModel>(ArmModel::create(spec));
  return build(world, model, spec.rest);
}

void HandArm::check_world(const World& world, const char* what) const {
  if (world.serial() != world_serial_)
    throw StaleIdError(std::string(what) + ": the arm was built in another world (world #" +
                       std::to_string(world_serial_) + "), not in this one (world #" +
                       std::to_string(world.serial()) + ")");
  const auto& links = model_->links();
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    if (!world.is_valid(bodies_[i]))
      throw StaleIdError(std::string(what) + ": the arm's link '" + links[i].name +
                         "' (body slot " + std::to_string(bodies_[i].index) +
                         ") was removed from the world");
  const auto& jl = model_->jointed_links();
  for (std::size_t j = 0; j < joints_.size(); ++j)
    if (!world.is_valid(joints_[j]))
      throw StaleIdError(std::string(what) + ": the arm's hinge '" + links[jl[j]].name +
                         "' (joint slot " + std::to_string(joints_[j].index) +
                         ") was removed from the world");
}

void HandArm::check_readout(const JointStates& js, const char* what) const {
  if (js.angle.size() < joint_slots_needed_ || js.velocity.size() < joint_slots_needed_)
    throw ConfigError(what, "the joint readout has " + std::to_string(js.angle.size()) +
                                " angles and " + std::to_string(js.velocity.size()) +
                                " rates, the arm's joints need " +
                                std::to_string(joint_slots_needed_) +
                                " (read it from the arm's world with read_joint_states)");
}

void HandArm::check_readout(const BodyStates& bs, const char* what) const {
  if (bs.size() < body_slots_needed_)
    throw ConfigError(what, "the body readout has " + std::to_string(bs.size()) +
                                " body slots, the arm's bodies need " +
                                std::to_string(body_slots_needed_) +
                                " (read it from the arm's world with read_body_states)");
}

void HandArm::joint_angles(const JointStates& js, std::vector<double>& out) const {
  check_readout(js, "HandArm.joint_angles");
  out.resize(joints_.size());
  for (std::size_t j = 0; j < joints_.size(); ++j) out[j] = js.angle[joints_[j].index];
}

MotorState HandArm::motor_state(const JointStates& js) const {
  check_readout(js, "HandArm.motor_state");
  return to_motor(js.angle);
}

MotorState HandArm::motor_rate(const JointStates& js) const {
  check_readout(js, "HandArm.motor_rate");
  return to_motor(js.velocity);
}

MotorState HandArm::to_motor(const std::vector<double>& per_slot) const {
  MotorState q = MotorState::Zero();
  double closure = 0;
  int digit_joints = 0;
  const auto& links = model_->links();
  const auto& jl = model_->jointed_links();
  for (std::size_t j = 0; j < jl.size(); ++j) {
    const Link& l = links[jl[j]];
    const double a = per_slot[joints_[j].index];
    if (l.dof == int(Dof::closure)) {
      closure += a / l.coupling;
      ++digit_joints;
    } else {
      q[l.dof] = a;
    }
  }
  q[int(Dof::closure)] = digit_joints ? closure / digit_joints : 0.0;
  return q;
}

Vec3 HandArm::hand_position(const BodyStates& bs) const {
  check_readout(bs, "HandArm.hand_position");
  return bs.position_of(palm_body().index);
}

void HandArm::teleport(World& world, const MotorState& q) const {
  check_world(world, "HandArm.teleport");
  model_->check_in_range(q, "teleport");
  const std::vector<Pose> poses = model_->link_poses(q);
  for (std::size_t i = 1; i < bodies_.size(); ++i) {
    world.set_body_pose(bodies_[i], poses[i]);
    world.set_body_velocity(bodies_[i], Vec3::Zero(), Vec3::Zero());
  }
}

}  // namespace graspling::body

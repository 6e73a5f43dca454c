#include "graspling/body/hand_arm.hpp"

namespace graspling::body {

using namespace physics;

HandArm HandArm::build(World& world, std::shared_ptr<const ArmModel> model,
                       const MotorState& start) {
  model->check_in_range(start, "start");
  HandArm arm;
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
  return arm;
}

HandArm HandArm::build(World& world, const ArmSpec& spec) {
  auto model = std::make_shared<const ArmModel>(ArmModel::create(spec));
  return build(world, model, spec.rest);
}

void HandArm::joint_angles(const JointStates& js, std::vector<double>& out) const {
  out.resize(joints_.size());
  for (std::size_t j = 0; j < joints_.size(); ++j) out[j] = js.angle[joints_[j].index];
}

MotorState HandArm::motor_state(const JointStates& js) const {
  MotorState q = MotorState::Zero();
  double closure = 0;
  int digit_joints = 0;
  const auto& links = model_->links();
  const auto& jl = model_->jointed_links();
  for (std::size_t j = 0; j < jl.size(); ++j) {
    const Link& l = links[jl[j]];
    const double a = js.angle[joints_[j].index];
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
  return bs.position_of(palm_body().index);
}

void HandArm::teleport(World& world, const MotorState& q) const {
  model_->check_in_range(q, "teleport");
  const std::vector<Pose> poses = model_->link_poses(q);
  for (std::size_t i = 1; i < bodies_.size(); ++i) {
    world.set_body_pose(bodies_[i], poses[i]);
    world.set_body_velocity(bodies_[i], Vec3::Zero(), Vec3::Zero());
  }
}

}  // namespace graspling::body

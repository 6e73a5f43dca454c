#include "graspling/touch/grasp_scenario.hpp"

#include <cmath>

#include <algorithm>

namespace graspling::touch {

using namespace physics;

GraspScenario GraspScenario::create(std::unique_ptr<World> world, const GraspScenarioConfig& cfg) {
  GraspScenario s;
  s.config = cfg;
  s.world = std::move(world);
  auto model = std::make_shared<const body::ArmModel>(body::ArmModel::create(body::ArmSpec{}));
  s.arm = std::make_unique<body::HandArm>(body::HandArm::build(*s.world, model, cfg.start));
  s.controller = std::make_unique<control::ArmController>(*s.arm);
  s.controller->set_goal(cfg.start);
  if (cfg.with_pads)
    s.pads = std::make_unique<body::FingerPads>(
        body::FingerPads::build(*s.world, *s.arm, cfg.pads, cfg.sleep));
  else
    s.pads = std::make_unique<body::FingerPads>(
        body::FingerPads::build(*s.world, std::vector<body::PadMount>{}, cfg.pads));
  const Pose palm = model->link_poses(cfg.approach)[model->palm()];
  BodyDesc d;
  d.name = "cylinder";
  d.shape = Cylinder{cfg.radius, cfg.length};
  d.mass = cfg.mass;
  d.friction = cfg.friction;
  // Cylinders lie along their local x; turn it onto the palm's y.
  s.target_place = palm * Pose{cfg.centre_in_palm, axis_angle(Vec3::UnitZ(), M_PI / 2)};
  d.pose = s.target_place;
  d.pose.position.z() -= cfg.present_distance;
  s.target = s.world->add_body(d);
  // Held in place (kinematic) until the test lets it go; created dynamic so it has its mass.
  s.world->set_body_motion(s.target, MotionType::kinematic);
  if (cfg.watch_target)
    s.pads->watch(s.target, {std::hypot(cfg.radius, cfg.length / 2), cfg.length / 2, cfg.radius});
  s.touch = std::make_unique<TouchSystem>(s.arm.get(), *s.pads, cfg.touch);
  s.torques.assign(s.world->joint_slot_count(), 0.0);
  s.world->read_joint_states(s.js);
  s.touch->read(*s.world);
  return s;
}

StepStatus GraspScenario::step() {
  controller->update(js, world->config().time_step, torques);
  world->set_joint_torques(torques);
  const StepStatus st = touch->step(*world, *pads);
  world->read_joint_states(js);
  last_status = st;
  return st;
}

bool GraspScenario::reach() {
  controller->set_goal(config.approach);
  const int n = int(std::lround(config.reach_time / world->config().time_step));
  for (int i = 0; i < n; ++i)
    if (!step().ok()) return false;
  return true;
}

bool GraspScenario::present() {
  const double dt = world->config().time_step;
  for (;;) {
    const Vec3 p = touch->body_states().position_of(target.index);
    const double dz = target_place.position.z() - p.z();
    if (dz <= config.present_speed * dt) {
      world->set_body_pose(target, target_place);
      world->set_body_velocity(target, Vec3::Zero(), Vec3::Zero());
      break;
    }
    world->set_body_velocity(target, {0, 0, config.present_speed}, Vec3::Zero());
    if (!step().ok()) return false;
  }
  const int n = int(std::lround(config.present_hold / dt));
  for (int i = 0; i < n; ++i)
    if (!step().ok()) return false;
  return true;
}

bool GraspScenario::close() {
  const double dt = world->config().time_step;
  const int n = int(std::lround(config.close_time / dt));
  for (int i = 0; i < n; ++i) {
    body::MotorState g = controller->goal();
    g[int(body::Dof::closure)] =
        std::min(1.0, g[int(body::Dof::closure)] + config.closing_rate * dt);
    controller->set_goal(g);
    if (!step().ok()) return false;
  }
  return true;
}

GraspTestResult GraspScenario::test() {
  // The controller's integrators carry over: run_grasp_test keeps using the same controller.
  World* w = world.get();
  const BodyId t = target;
  auto release = [w, t] {
    w->set_body_velocity(t, Vec3::Zero(), Vec3::Zero());
    w->set_body_motion(t, MotionType::dynamic);
  };
  return run_grasp_test(*world, *arm, *controller, *pads, *touch, target, release, config.test);
}

}  // namespace graspling::touch

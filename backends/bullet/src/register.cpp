#include "graspling/bullet/register.hpp"

#include <memory>
#include <string>

#include "bullet_world.hpp"

namespace graspling::bullet {

void register_bullet_backend(physics::BackendRegistry& registry) {
  physics::BackendInfo info;
  info.name = "bullet";
  info.description = "Bullet " + std::to_string(BT_BULLET_VERSION / 100) + "." +
                     std::to_string(BT_BULLET_VERSION % 100) +
                     " (btDiscreteDynamicsWorld, sequential impulse solver), double precision";
  info.create = [](const physics::WorldConfig& config) -> std::unique_ptr<physics::World> {
    return std::make_unique<BulletWorld>(config);
  };
  // 30 iterations: the sequential-impulse solver needs more than ODE's QuickStep for the pads'
  // springs and contacts to converge as far (docs/engine_notes.md #2; Stage 2's stable grasps
  // in docs/experiment.md); the speed-accuracy sweep kept it (docs/speed_accuracy.md).
  info.defaults.solver_iterations = 30;
  // graspling tune-pid --backend bullet --evaluations 150: measure 2.8506 s -> 2.4461 s (the
  // same numbers as config/pid/bullet.json, which the command writes; rerun it to refresh
  // both). {kp, ki, kd, integral_limit} per motor DOF.
  info.defaults.tuned = {
      {"pid.shoulder_yaw", {32.913958532006475, 49.37093779800971, 2.489346763738115, 0.15}},
      {"pid.shoulder_pitch", {109.06092573697035, 145.4145676492938, 5.362896183036435, 0.15}},
      {"pid.elbow", {216.3765130569599, 288.5020174092799, 3.5077302718112957, 0.15}},
      {"pid.forearm_twist", {0.7701802906355557, 1.5403605812711114, 0.004831861383883602, 0.15}},
      {"pid.closure", {0.05429096421640413, 0.32574578529842474, 0.0007463110668173544, 0.15}},
  };
  registry.add(std::move(info));
}

}  // namespace graspling::bullet

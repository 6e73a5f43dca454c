#include "graspling/bullet_precise/register.hpp"

#include <memory>

#include "bullet_world.hpp"  // the Bullet backend's (EXTENDS bullet)

namespace graspling::bullet_precise {

void register_bullet_precise_backend(physics::BackendRegistry& registry) {
  physics::BackendInfo info;
  info.name = "bullet_precise";
  info.description = "Bullet, registered a second time with 60 solver iterations (a test)";
  info.create = [](const physics::WorldConfig& config) -> std::unique_ptr<physics::World> {
    return std::make_unique<bullet::BulletWorld>(config, "bullet_precise");
  };
  info.defaults.solver_iterations = 60;
  registry.add(std::move(info));
}

}  // namespace graspling::bullet_precise

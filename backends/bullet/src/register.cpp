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
  registry.add(std::move(info));
}

}  // namespace graspling::bullet

#include <memory>

#include "graspling/ode/register.hpp"
#include "ode_world.hpp"

namespace graspling::ode {

void register_ode_backend(physics::BackendRegistry& registry) {
  physics::BackendInfo info;
  info.name = "ode";
  info.description =
      "ODE " dODE_VERSION " (Open Dynamics Engine), double precision, dWorldQuickStep";
  info.create = [](const physics::WorldConfig& config) -> std::unique_ptr<physics::World> {
    return std::make_unique<OdeWorld>(config);
  };
  registry.add(std::move(info));
}

}  // namespace graspling::ode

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
  // QuickStep converges as far as Bullet's solver does at 30 with 20 iterations
  // (docs/engine_notes.md #2); the speed-accuracy sweep kept it (docs/speed_accuracy.md).
  info.defaults.solver_iterations = 20;
  // graspling tune-pid --backend ode --evaluations 150: measure 2.8371 s -> 2.5003 s (the same
  // numbers as config/pid/ode.json, which the command writes; rerun it to refresh both).
  // {kp, ki, kd, integral_limit} per motor DOF.
  info.defaults.tuned = {
      {"pid.shoulder_yaw", {39.86462637703807, 59.7969395655571, 3.085857392931905, 0.15}},
      {"pid.shoulder_pitch", {73.99764743353975, 98.66352991138633, 5.198880299519828, 0.15}},
      {"pid.elbow", {148.19884279632595, 197.59845706176793, 1.3078500642308497, 0.15}},
      {"pid.forearm_twist", {0.4874721475307776, 0.9749442950615552, 0.03968881254539166, 0.15}},
      {"pid.closure", {0.04115168115736681, 0.2469100869442008, 0.0009151269018056829, 0.15}},
  };
  registry.add(std::move(info));
}

}  // namespace graspling::ode

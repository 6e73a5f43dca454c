// The gains a backend declares for the arm (BackendDefaults::tuned, "pid.<dof>"): the core
// names no backend; each backend's registration carries what `graspling tune-pid` found on it.
#include "graspling/common/errors.hpp"
#include "graspling/control/arm_controller.hpp"

namespace graspling::control {

ArmControllerConfig ArmControllerConfig::for_backend(const physics::BackendInfo& backend) {
  ArmControllerConfig c;
  for (int d = 0; d < body::kDofs; ++d) {
    const std::string key = std::string("pid.") + body::dof_name(d);
    const auto it = backend.defaults.tuned.find(key);
    if (it == backend.defaults.tuned.end()) continue;
    const std::string field = backend.name + ".defaults.tuned[\"" + key + "\"]";
    if (it->second.size() != 4)
      throw ConfigError(field, "must hold 4 numbers (kp, ki, kd, integral_limit), got " +
                                   std::to_string(it->second.size()));
    PidGains& g = c.gains[std::size_t(d)];
    g.kp = it->second[0];
    g.ki = it->second[1];
    g.kd = it->second[2];
    g.integral_limit = it->second[3];
    validate(g, field);
  }
  return c;
}

}  // namespace graspling::control

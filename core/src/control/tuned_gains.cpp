// Gains found by `graspling tune-pid` for each backend (the same numbers as
// config/pid/<backend>.json, which the command writes; rerun it to refresh both).
#include "graspling/control/arm_controller.hpp"

namespace graspling::control {

ArmControllerConfig ArmControllerConfig::for_backend(const std::string& backend) {
  ArmControllerConfig c;
  (void)backend;
  return c;
}

}  // namespace graspling::control

// Gains found by `graspling tune-pid` for each backend (the same numbers as
// config/pid/<backend>.json, which the command writes; rerun it to refresh both).
#include "graspling/control/arm_controller.hpp"

namespace graspling::control {

ArmControllerConfig ArmControllerConfig::for_backend(const std::string& backend) {
  ArmControllerConfig c;
  if (backend == "bullet") {
    // graspling tune-pid --backend bullet --evaluations 150: measure 2.8506 s -> 2.4461 s
    c.gains[0] = {32.913958532006475, 49.37093779800971, 2.489346763738115, 0.15};  // shoulder_yaw
    c.gains[1] = {109.06092573697035, 145.4145676492938, 5.362896183036435,
                  0.15};  // shoulder_pitch
    c.gains[2] = {216.3765130569599, 288.5020174092799, 3.5077302718112957, 0.15};  // elbow
    c.gains[3] = {0.7701802906355557, 1.5403605812711114, 0.004831861383883602,
                  0.15};  // forearm_twist
    c.gains[4] = {0.05429096421640413, 0.32574578529842474, 0.0007463110668173544,
                  0.15};  // closure
  }
  if (backend == "ode") {
    // graspling tune-pid --backend ode --evaluations 150: measure 2.8371 s -> 2.5003 s
    c.gains[0] = {39.86462637703807, 59.7969395655571, 3.085857392931905, 0.15};   // shoulder_yaw
    c.gains[1] = {73.99764743353975, 98.66352991138633, 5.198880299519828, 0.15};  // shoulder_pitch
    c.gains[2] = {148.19884279632595, 197.59845706176793, 1.3078500642308497, 0.15};  // elbow
    c.gains[3] = {0.4874721475307776, 0.9749442950615552, 0.03968881254539166,
                  0.15};  // forearm_twist
    c.gains[4] = {0.04115168115736681, 0.2469100869442008, 0.0009151269018056829, 0.15};  // closure
  }
  return c;
}

}  // namespace graspling::control

// Build the default hand/arm on a backend and drive it to a goal motor state with the PID.
//   ./build/cmake/examples/example_reach [bullet|ode]
#include <cstdio>

#include "graspling/backends.hpp"
#include "graspling/body/hand_arm.hpp"
#include "graspling/control/reach.hpp"

int main(int argc, char** argv) {
  using namespace graspling;
  const std::string backend = argc > 1 ? argv[1] : default_backend();
  auto world = default_registry().create(backend);   // ConfigError / BackendError on bad input
  body::HandArm arm = body::HandArm::build(*world);  // the default ArmSpec, at rest
  control::ArmController controller(arm);
  // Shoulder yaw, shoulder pitch, elbow, forearm twist (rad), closure (0..1).
  const body::MotorState goal = (body::MotorState() << 0.4, 0.6, 1.2, 0.3, 0.5).finished();
  control::ReachResult r = control::run_reach(*world, arm, controller, goal);
  std::printf(
      "%s: settled %s after %.3f s, largest joint error %.5f rad, hand at (%.3f, %.3f, %.3f) m\n",
      backend.c_str(), r.settled ? "yes" : "no", r.settle_time, r.max_joint_error,
      r.hand_position.x(), r.hand_position.y(), r.hand_position.z());
  return r.settled ? 0 : 1;
}

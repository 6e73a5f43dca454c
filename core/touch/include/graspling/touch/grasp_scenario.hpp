#pragma once
/// A shared grasp scenario for tests, benchmarks and the CLI: the hand/arm with pads reaches
/// from a start pose to an approach pose, a horizontal cylinder (axis along the palm's y,
/// held kinematic) is presented: it rises from far below into the open hand; thumb and
/// fingers close on it, and then the stable-grasp test lets it go and lifts. Not the experiments'
/// scene (scene/): a fixed, reproducible setting for measuring the pads.

#include <memory>
#include <string>

#include "graspling/body/finger_pads.hpp"
#include "graspling/control/arm_controller.hpp"
#include "graspling/touch/grasp_reflex.hpp"
#include "graspling/touch/grasp_test.hpp"
#include "graspling/touch/touch_system.hpp"

namespace graspling::touch {

struct GraspScenarioConfig {
  /// Start and approach motor states (rad, closure): the palm level, facing down, above
  /// the cylinder at the approach.
  body::MotorState start = (body::MotorState() << 0.0, 1.0, 1.6, 0.0, 0.0).finished();
  body::MotorState approach = (body::MotorState() << 0.0, 1.2, 1.2, 0.0, 0.0).finished();
  /// The cylinder: radius, length (m), mass (kg), friction, and its centre in the palm frame
  /// at the approach pose (m).
  double radius = 0.02;
  double length = 0.12;
  double mass = 0.1;
  double friction = 1.0;
  physics::Vec3 centre_in_palm{0.022, 0.0, -0.04};
  double reach_time = 1.5;  ///< s allowed for the reach
  /// The presentation: the cylinder starts this far (m) below its place and rises at
  /// present_speed (m/s), then is held for present_hold (s).
  double present_distance = 0.25;
  double present_speed = 0.25;
  double present_hold = 0.1;
  double close_time = 1.5;    ///< s of closing (the closure goal ramps to 1 at closing_rate)
  double closing_rate = 2.0;  ///< closure per s
  body::PadSpec pads{};
  body::PadSleepConfig sleep{};
  bool with_pads = true;
  bool watch_target = true;  ///< register the cylinder with the pads (enables sleeping)
  TouchConfig touch{};
  GraspTestConfig test{};
};

/// Everything the scenario builds, kept alive together.
struct GraspScenario {
  std::unique_ptr<physics::World> world;
  std::unique_ptr<body::HandArm> arm;
  std::unique_ptr<control::ArmController> controller;
  std::unique_ptr<body::FingerPads> pads;
  std::unique_ptr<TouchSystem> touch;
  physics::BodyId target;
  physics::Pose target_place;  ///< where the cylinder is presented (world)
  GraspScenarioConfig config;
  physics::JointStates js;
  std::vector<double> torques;
  /// The status of the last step() (the failed one when a phase returned false).
  physics::StepStatus last_status;

  /// Builds the scenario in a fresh, empty `world`.
  static GraspScenario create(std::unique_ptr<physics::World> world,
                              const GraspScenarioConfig& config = {});
  /// One controlled step (PID, pads, step, touch readout).
  physics::StepStatus step();
  /// Reaches to the approach pose; false if a step failed.
  bool reach();
  /// Brings the cylinder up into the hand; false if a step failed.
  bool present();
  /// Ramps the closure goal to 1 over close_time; false if a step failed.
  bool close();
  /// Lets the cylinder go (dynamic) and runs the lift test.
  GraspTestResult test();
};

}  // namespace graspling::touch

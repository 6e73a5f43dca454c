#pragma once
/// A shared press scenario (tests, benchmarks, `graspling touch-demo`, the paper's Fig. 2):
/// one pad on a static phalanx-sized box, its skin facing up, and a kinematic presser that is
/// lowered onto it to a given depth, held, or dragged across it.

#include <memory>

#include "graspling/body/finger_pads.hpp"
#include "graspling/touch/touch_system.hpp"

namespace graspling::touch {

struct PressScenarioConfig {
  body::PadSpec pad{};
  /// The presser's shape: a 2 cm sphere by default (a fingertip-sized indenter that loads
  /// the centre links most, as in Fig. 2). Its friction coefficient.
  physics::Shape presser = physics::Sphere{0.02};
  double presser_friction = 1.0;
  double speed = 0.01;        ///< m/s at which the presser moves between depths
  double settle_time = 0.3;   ///< s held at a depth before averaging
  double average_time = 0.1;  ///< s over which the readings are averaged
  TouchConfig touch{};
};

/// The readings averaged over `average_time` at one depth or drag.
struct PressResult {
  double depth = 0;          ///< m, presser below the pad's rest surface
  double force = 0;          ///< N, total normal force the presser feels
  double mean_meissner = 0;  ///< N, mean over surface links
  double mean_pacinian = 0;  ///< m, mean over surface links
  double max_pacinian = 0;   ///< m
  double max_slip = 0;       ///< m/s, over contacting links
  double mean_slip = 0;      ///< m/s, over contacting links
  int links_in_contact = 0;
  double max_deviation = 0;                      ///< m, any cube
  std::vector<double> meissner, pacinian, slip;  ///< per surface link, averaged
  bool ok = true;                                ///< every step ok and finite
};

struct PressScenario {
  std::unique_ptr<physics::World> world;
  std::unique_ptr<body::FingerPads> pads;
  std::unique_ptr<TouchSystem> touch;
  physics::BodyId base, presser;
  PressScenarioConfig config;
  double surface_z = 0;       ///< m, top of the pad's surface layer at rest
  double presser_bottom = 0;  ///< m, offset from presser origin down to its lowest point

  /// Builds the scenario in a fresh, empty `world`.
  static PressScenario create(std::unique_ptr<physics::World> world,
                              const PressScenarioConfig& config = {});
  /// Moves the presser (at config.speed) until its lowest point is `depth` m below the rest
  /// surface, holds, and averages the readings.
  PressResult press(double depth);
  /// At the current depth, moves the presser along the pad's x at `speed` m/s for
  /// `seconds` (speed 0: holds still), averaging the readings over the second half.
  PressResult drag(double speed, double seconds);

 private:
  PressResult average(int steps, const physics::Vec3& velocity);
  bool move_to(double z);
};

}  // namespace graspling::touch

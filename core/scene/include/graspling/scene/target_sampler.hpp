#pragma once
/// Where targets are presented: random locations in the arm's reachable space, derived from
/// the arm's own forward kinematics, on average `mean_distance` from the hand's start
/// (paper §5: "on average 40cm away from the hand"); separate seeded streams for training and
/// test targets in disjoint cells of space; and a regular grid for coverage maps.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "graspling/body/arm_model.hpp"
#include "graspling/common/random.hpp"
#include "graspling/common/schema.hpp"

namespace graspling::scene {

using physics::Vec3;

/// The sampler's description. Units: m, rad.
struct TargetSamplerConfig {
  /// Motor sub-ranges sampled uniformly (shoulder yaw, pitch, elbow, forearm twist; rad): the
  /// comfortable middle of ArmSpec::ranges, with the palm kept facing down (twist 0).
  std::array<body::Range, 4> motor_ranges{{{-0.9, 0.9}, {0.0, 1.4}, {0.3, 2.3}, {0.0, 0.0}}};
  /// The point the hand touches, in the palm frame (m): 4 cm below the palm on its palmar
  /// side and 1 cm towards the fingers, where the axis of the default 3 cm cylinder lies when
  /// it rests in the open hand, across it, clear of the thumb (palm half-thickness 1 cm +
  /// radius 3 cm below the centre; the thumb's inner face is at x = -2.25 cm).
  Vec3 touch_point{0.01, 0.0, -0.04};
  double mean_distance = 0.40;  ///< m, mean distance of a target from the hand's start
  double min_distance = 0.10;   ///< m, no target closer than this to the hand's start
  /// m, no target closer than this to the axis of the upper arm or forearm at rest, so a
  /// presented target never overlaps the resting arm (3 cm arm radius + 6.7 cm, the default
  /// cylinder's bounding radius).
  double arm_clearance = 0.10;
  /// Training and test locations live in alternate cubic cells of this size (m), a 3-D
  /// checkerboard; neither set takes a point within `split_margin` (m) of a cell face, so
  /// every test location is at least 2 x split_margin from every training location.
  double split_cell = 0.04;
  double split_margin = 0.005;
  /// Motor states drawn once at creation to tune the distance distribution.
  int calibration_samples = 20000;
};

template <class V>
void fields(V& v, schema::Tag<TargetSamplerConfig>) {
  v.field("motor_ranges", &TargetSamplerConfig::motor_ranges,
          {"rad", schema::between(-3.2, 3.2),
           "[lower, upper] sampled for shoulder yaw, pitch, elbow, forearm twist"});
  v.field("mean_distance", &TargetSamplerConfig::mean_distance,
          {"m", schema::above(0), "mean distance of a target from the hand's start"});
  v.field("min_distance", &TargetSamplerConfig::min_distance,
          {"m", schema::at_least(0), "no target closer than this to the hand's start"});
  v.field("arm_clearance", &TargetSamplerConfig::arm_clearance,
          {"m", schema::at_least(0), "no target closer than this to the resting arm's axis"});
  v.field("split_cell", &TargetSamplerConfig::split_cell,
          {"m", schema::above(0), "training and test locations lie in alternate cells this big"});
  v.field("split_margin", &TargetSamplerConfig::split_margin,
          {"m", schema::at_least(0), "no location within this of a cell face"});
  v.field("touch_point", &TargetSamplerConfig::touch_point,
          {"m", schema::between(-0.5, 0.5), "the point the hand touches, in the palm frame"});
}

/// Checks every field against the arm; throws ConfigError naming it.
void validate(const TargetSamplerConfig& config, const body::ArmSpec& arm);

/// Which set a stream draws for.
enum class TargetSet { training, test };

/// One target location and the arm state that brings the touch point there.
struct TargetSample {
  Vec3 position = Vec3::Zero();                             ///< m, world frame
  body::MotorState motor_state = body::MotorState::Zero();  ///< rad (closure 0)
  double distance = 0;                                      ///< m, from the hand's start position
  /// How to present the target: its body x axis horizontal and along the palm's y axis at
  /// `motor_state`, i.e. a horizontal cylinder lying across the open hand.
  physics::Quat orientation = physics::Quat::Identity();
};

/// A stream of targets of one set: the random state, owned by the caller.
struct TargetStream {
  TargetSet set = TargetSet::training;
  Rng rng;
  /// A training stream from `seed`.
  static TargetStream training(std::uint64_t seed);
  /// A test stream from `seed`; its generator is seeded apart from any training stream's.
  static TargetStream test(std::uint64_t seed);
};

/// The sampler: a description (arm, config, the tuned distribution), no random state.
class TargetSampler {
 public:
  /// Validates the config and tunes the distance distribution to its mean (ConfigError
  /// "TargetSamplerConfig.mean_distance" when the reachable space cannot give that mean).
  static TargetSampler create(std::shared_ptr<const body::ArmModel> arm,
                              const TargetSamplerConfig& config = {});

  const TargetSamplerConfig& config() const { return config_; }
  const body::ArmModel& arm() const { return *arm_; }
  /// The hand's start position: the palm centre at ArmSpec::rest (m).
  const Vec3& hand_start() const { return hand_start_; }
  /// World position (m) of the touch point for a motor state (forward kinematics).
  Vec3 touch_point(const body::MotorState& q) const;
  /// The exponential tilt (1/m) on distance that gives the configured mean.
  double tilt() const { return tilt_; }
  /// Whether a location belongs to a set's cells (outside the margins).
  bool in_set(const Vec3& p, TargetSet set) const;

  /// The next target of the stream's set.
  TargetSample draw(TargetStream& stream) const;
  /// `n` targets from the stream.
  std::vector<TargetSample> draw(TargetStream& stream, int n) const;
  /// A regular grid in motor space over the sub-ranges: counts per DOF (yaw, pitch, elbow),
  /// at cell centres (a count of 1 takes the middle); e.g. {7, 1, 7} is 49 points spread
  /// left-right and near-far.
  std::vector<TargetSample> grid(std::array<int, 3> counts = {7, 1, 7}) const;
  /// The target the sampler presents for the arm state `q` (rad; closure ignored): at its
  /// touch point, lying across the open hand. What draw() and grid() give for that state, so
  /// a logged trial's target is rebuilt from its motor state.
  TargetSample sample_at(const body::MotorState& q) const;

 private:
  bool admissible(const Vec3& p) const;
  body::MotorState motor(double yaw, double pitch, double elbow, double twist) const;
  TargetSample make_sample(const body::MotorState& q) const;

  std::shared_ptr<const body::ArmModel> arm_;
  TargetSamplerConfig config_;
  std::vector<std::pair<Vec3, Vec3>> rest_segments_;  // upper arm and forearm axes at rest
  Vec3 hand_start_ = Vec3::Zero();
  double tilt_ = 0;
  double ref_distance_ = 0;  // the distance at which acceptance is 1
};

/// The result of solving for an arm state that brings the touch point to a location.
struct TouchIkResult {
  body::MotorState motor_state = body::MotorState::Zero();
  double error = 0;  ///< m, remaining distance of the touch point from the location
  int iterations = 0;
};

/// Damped least squares on the four arm DOFs (within ArmSpec::ranges), restarted from a few
/// fixed starting states; returns the best. `touch_point` is in the palm frame (m).
TouchIkResult solve_touch_ik(const body::ArmModel& arm, const Vec3& touch_point,
                             const Vec3& location, int max_iterations = 200);

}  // namespace graspling::scene

#pragma once
/// PID gain tuning (paper §4.4: the gains "were optimised for a combined measure of reach
/// speed and accuracy on a range of randomly selected target locations"): a Nelder–Mead
/// search over the gains of every motor DOF, scored by reaching a fixed set of random goals.

#include <cstdint>
#include <string>
#include <vector>

#include "graspling/body/arm_spec.hpp"
#include "graspling/control/arm_controller.hpp"
#include "graspling/control/nelder_mead.hpp"
#include "graspling/control/reach.hpp"
#include "graspling/physics/registry.hpp"

namespace graspling::control {

struct PidTuningConfig {
  int goals = 10;             ///< random goal motor states per evaluation of the measure
  std::uint64_t seed = 4;     ///< of the goal stream (the same goals for every evaluation)
  double goal_margin = 0.05;  ///< rad (closure: fraction) kept inside each range for goals
  /// s per rad: the measure's price of accuracy. 100 makes a 0.01 rad final error cost as
  /// much as a reach that is 1 s slower.
  double error_weight = 100.0;
  ReachOptions reach{3.0, 0.005, 0.05, 0.2};  ///< each reach (timeout 3 s)
  NelderMeadOptions search{80, 0.3, 1e-3};    ///< the search's budget and simplex size
  physics::WorldConfig world;                 ///< the worlds the reaches run in
};

/// Throws ConfigError naming the field.
void validate(const PidTuningConfig& config);

/// The measure on one set of gains.
struct ReachMeasure {
  /// mean over goals of: settle time (the timeout when it never settles) + error_weight ×
  /// the largest final joint error (s). A failed step (NaN, runaway) counts as the timeout
  /// plus error_weight × 1 rad. Lower is better.
  double value = 0;
  double mean_settle_time = 0;      ///< s
  double mean_max_joint_error = 0;  ///< rad
  double mean_overshoot = 0;        ///< rad, over goals and DOFs
  int settled = 0;                  ///< goals that settled
  int failed = 0;                   ///< goals whose simulation failed
  int goals = 0;
};

/// The fixed goals a tuning run scores against (deterministic in the seed).
std::vector<body::MotorState> tuning_goals(const body::ArmSpec& spec, const PidTuningConfig& c);

/// Scores one set of gains on `backend`.
ReachMeasure reach_measure(const physics::BackendRegistry& registry, const std::string& backend,
                           const body::ArmSpec& spec, const ArmControllerConfig& gains,
                           const PidTuningConfig& config);

struct PidTuningResult {
  ArmControllerConfig before, after;
  ReachMeasure measure_before, measure_after;
  int evaluations = 0;
  std::vector<double> best_by_evaluation;  ///< the search's progress
};

/// Searches the log-scales of Kp and Kd of each motor DOF (Ki follows Kp, keeping the
/// starting ratio; integral limits are kept) from `start`; returns the best gains found.
PidTuningResult tune_pid(const physics::BackendRegistry& registry, const std::string& backend,
                         const body::ArmSpec& spec, const ArmControllerConfig& start,
                         const PidTuningConfig& config = {});

}  // namespace graspling::control

#pragma once
/// A soak of the Stage 2 trial: many grasp trials with random targets, goals (near each
/// target, anywhere in the joints' ranges, at the joint stops), random perturbations and fast
/// reaches that strike the target at speed. It counts how each trial ended, collects every
/// blow-up a trial detected (a failed step, torn pads, or the final-state check of
/// TrialConfig::state_check) with its trial seed, audits every other trial's result for what
/// a blow-up would leave behind (non-finite numbers, a hand or target far from where any
/// trial can put it), and samples the process's memory, so that a long run shows whether
/// anything escapes the checks or leaks. `graspling study soak` runs it.

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "graspling/experiment/grasp_trial.hpp"

namespace graspling::experiment {

/// The mix of a soak's trials. Probabilities are per trial unless said otherwise.
struct SoakConfig {
  int trials = 10000;
  std::uint64_t seed = 1;  ///< every trial's seed derives from it (SoakFailure::trial_seed)
  int threads = 2;
  /// A goal drawn uniformly over the arm's joint ranges (else: the target's own motor state
  /// plus goal_noise rad sd per DOF).
  double wild_goal_probability = 0.25;
  double goal_noise = 0.25;  ///< rad sd
  /// Per arm DOF: its goal set to one of its two stops (either kind of goal).
  double stop_probability = 0.15;
  /// A fast reach: the goal ramp takes fast_reach_time (s) instead of TrialConfig::reach_time,
  /// so the hand arrives at metres per second.
  double fast_probability = 0.2;
  double fast_reach_time = 0.05;
  /// rad: each trial's perturbation is drawn uniformly in [min, max] per DOF (yaw, pitch,
  /// elbow); the Stage 2 network's range by default.
  std::array<double, 3> perturbation_min{{-0.3, -1.0, -1.0}};
  std::array<double, 3> perturbation_max{{0.3, 1.0, 1.0}};
  /// m: the result audit's bound on how far the hand and the target may end from the
  /// target's presented place (a reach spans under 1 m; a dropped target falls for at most
  /// the grasp test's hold).
  double audit_distance = 5.0;
  int memory_interval = 500;  ///< trials between memory samples (and progress calls)
};

/// Checks every field; ConfigError naming it ("SoakConfig.trials", ...).
void validate(const SoakConfig& config);

/// One trial the soak singles out: a blow-up it detected, or a result the audit refused.
struct SoakFailure {
  int trial = 0;
  std::uint64_t trial_seed = 0;  ///< soak_trial(..., trial_seed) reruns it
  /// "non_finite", "runaway_velocity", "pads_torn", "state_check: ..." for a detected
  /// blow-up; the audit's finding for an undetected one.
  std::string cause;
  bool fast = false;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  Eigen::Vector3d perturbation = Eigen::Vector3d::Zero();
};

struct SoakResult {
  int trials = 0;
  std::map<std::string, int> outcomes;        ///< outcome(GraspTrialResult) -> count
  std::map<std::string, int> failure_causes;  ///< the detected blow-ups by cause
  std::vector<SoakFailure> detected;          ///< every detected blow-up
  std::vector<SoakFailure> undetected;        ///< results the audit refused (should be none)
  int fast_trials = 0;
  int stop_goals = 0;  ///< trials with at least one DOF's goal at a stop
  int wild_goals = 0;
  int grasp_tests = 0;
  std::uint64_t sim_steps = 0;
  double wall_time = 0;  ///< s
  /// (trials done, resident memory in MiB) every memory_interval trials, from the first.
  std::vector<std::pair<int, double>> memory;
};

/// One soak trial from its seed: what run_soak runs as trial `trial_seed`'s.
struct SoakTrial {
  scene::TargetSample where;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  Eigen::Vector3d perturbation = Eigen::Vector3d::Zero();
  bool fast = false;
  bool stop_goal = false;
  bool wild_goal = false;
  GraspTrialResult result;
};
SoakTrial soak_trial(const TrialSetup& setup, const GraspTrialConfig& trial,
                     const scene::TargetSampler& sampler, const SoakConfig& config,
                     std::uint64_t trial_seed);

/// The audit of a result that did not fail: empty, or what in it no sound trial gives.
std::string audit(const GraspTrialResult& r, double max_distance);

/// Called every memory_interval trials with the result so far.
using SoakProgress = std::function<void(const SoakResult&)>;

/// Runs the soak (config.threads trials at once); never throws for engine trouble.
SoakResult run_soak(const TrialSetup& setup, const GraspTrialConfig& trial,
                    const scene::TargetSampler& sampler, const SoakConfig& config,
                    const SoakProgress& progress = {});

/// Resident memory of this process in MiB (Linux /proc/self/statm; 0 elsewhere).
double resident_mib();

}  // namespace graspling::experiment

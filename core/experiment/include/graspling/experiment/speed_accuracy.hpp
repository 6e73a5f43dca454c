#pragma once
/// Speed against accuracy per engine (after Erez, Tassa and Todorov, "Simulation tools for
/// model-based robotics", ICRA 2015): the same scene run at several time steps and solver
/// iteration counts, each run recording its wall time and a trace of its state, so that a
/// study can plot wall time per simulated second against
///   - consistency: how far the trace lies from the same scene run at a much finer step;
///   - energy drift: how far the total energy of a passive, undamped arm swinging under
///     gravity wanders from where it started (an exact integrator keeps it);
///   - the outcome of a grasp (stable or why not), which a coarse step must not change.
/// The scenes are built exactly as elsewhere in graspling; only the WorldConfig differs.
/// `graspling study speed-accuracy` runs them (docs/speed_accuracy.md).

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "graspling/body/arm_spec.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/control/arm_controller.hpp"
#include "graspling/physics/descriptions.hpp"
#include "graspling/physics/registry.hpp"
#include "graspling/touch/grasp_scenario.hpp"

namespace graspling::experiment {

/// One run of a scene at one setting: what it cost and what it did.
struct SimTrace {
  double time_step = 0;       ///< s, the world's
  int solver_iterations = 0;  ///< the world's (after 0 became the backend's default)
  std::uint64_t steps = 0;    ///< steps run
  double simulated = 0;       ///< s of simulated time (steps x time_step)
  double wall = 0;            ///< s of wall time over the steps (building excluded)
  double engine = 0;          ///< s of it inside the backend's step (World::engine_time)
  std::vector<double> times;  ///< s, simulated time of each sample
  /// One vector per sample, what is compared between settings: hinge angles (rad) for the
  /// arm scenes; for the grasp scene the target's centre in the palm's frame and the palm's
  /// position (m) at the end of each phase.
  std::vector<Eigen::VectorXd> states;
  std::vector<double> energy;   ///< J per sample, kinetic + potential (the free swing only)
  std::vector<double> kinetic;  ///< J per sample, the kinetic part (the free swing only)
  physics::StepStatus status;   ///< the first step that failed, if any
  /// The grasp scene: "stable" or GraspTestResult::reason; "failed" when a phase's step
  /// failed. Empty for the arm scenes.
  std::string outcome;
  /// s of wall time per simulated second (0 when nothing was simulated).
  double wall_per_simulated_second() const { return simulated > 0 ? wall / simulated : 0.0; }
};

/// The passive arm: the hand/arm's links (ArmModel), its four arm hinges without limits,
/// motors, damping or self-collision and its digits welded to the palm as they are at
/// `start`, let go from there under the world's gravity. A four-link pendulum: over a second
/// its paths at two fine steps stay close; with free digits they did not (3-5 rad apart).
struct FreeSwingConfig {
  body::ArmSpec arm;
  /// The motor state it is let go from (rad): the upper arm level and the elbow a little
  /// bent, so that every arm joint swings through a wide arc.
  body::MotorState start = (body::MotorState() << 0.3, 1.5, 0.6, 0.4, 0.3).finished();
  double duration = 1.0;  ///< s simulated
  /// s between samples (each at the step nearest its time; at least the time step): 20 ms,
  /// a whole number of every step from 0.25 to 4 ms.
  double sample_interval = 0.02;
};

/// The PID reach of the hand/arm (no pads, nothing to touch) from the arm's rest to `goal`.
struct ReachTraceConfig {
  body::ArmSpec arm;
  /// rad: a reach that moves every DOF, the hand closing on the way.
  body::MotorState goal = (body::MotorState() << 0.4, 0.5, 1.1, 0.3, 0.6).finished();
  double duration = 1.5;          ///< s simulated
  double sample_interval = 0.02;  ///< s between samples, as FreeSwingConfig's
};

/// ConfigError naming e.g. "FreeSwingConfig.duration".
void validate(const FreeSwingConfig& config);
void validate(const ReachTraceConfig& config);

/// The free swing on `backend` with `world` (its time step and solver iterations are the
/// setting). Samples every hinge's angle and the arm's total energy: the links' kinetic energy
/// (translation and rotation) plus their potential energy in the world's gravity.
SimTrace free_swing(const physics::BackendRegistry& registry, const std::string& backend,
                    const physics::WorldConfig& world, const FreeSwingConfig& config = {});

/// The PID reach on `backend` with `world`, the PID gains `pid` (for_backend's by default).
/// Samples every hinge's angle.
SimTrace reach_trace(const physics::BackendRegistry& registry, const std::string& backend,
                     const physics::WorldConfig& world, const ReachTraceConfig& config = {},
                     const control::ArmControllerConfig* pid = nullptr);

/// The grasp scene (touch::GraspScenario: reach, present the cylinder, close on it, release,
/// lift and hold) on `backend` with `world`. Samples at the end of each phase; the outcome is
/// the grasp test's.
SimTrace grasp_trace(const physics::BackendRegistry& registry, const std::string& backend,
                     const physics::WorldConfig& world,
                     const touch::GraspScenarioConfig& config = {});

/// Consistency error of `trace` against `reference` (the same scene at a finer setting): the
/// root mean square over the samples of the state difference's norm, pairing each sample
/// with the reference sample nearest in simulated time. Units those of the states (rad or m).
/// ConfigError when either has no samples or their state sizes differ.
double consistency_error(const SimTrace& trace, const SimTrace& reference);

/// The energy drift of a free swing: the largest |E(t) - E(0)| over its samples, divided by
/// the swing's energy scale, the largest kinetic energy it reached (equal to the potential
/// energy it gave up); 0 for a trace without energy samples.
double energy_drift(const SimTrace& trace);

}  // namespace graspling::experiment

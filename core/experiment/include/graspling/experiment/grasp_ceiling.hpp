#pragma once
/// The grasp ceiling: for each point of a set of target locations (the evaluation grid), is
/// there SOME perturbation of the goal arm state that ends in a stable grasp? Stage 2 can
/// only learn perturbations that exist; the fraction of points that have one bounds what the
/// perturbation network can reach, so the learnt rate is judged against it. The search is a
/// dense grid over the three arm DOFs' perturbations, tried in order of size (none first) and
/// stopped at a point's first stable grasp; every failed trial is counted by its cause.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "graspling/experiment/grasp_trial.hpp"
#include "graspling/experiment/stage1.hpp"
#include "graspling/experiment/stage2.hpp"
#include "graspling/learn/reach_network.hpp"

namespace graspling::experiment {

/// How the search runs. Units: rad.
struct GraspCeilingConfig {
  /// Candidates per arm DOF (shoulder yaw, shoulder pitch, elbow), spread evenly over
  /// [-span, span]; an odd count includes 0. 1 tries 0 only in that DOF. 1 x 5 x 5 by
  /// default: the measured grasping perturbations move the pitch and the elbow (raising the
  /// shoulder, opening the elbow), yaw moves the hand along the cylinder's axis.
  std::array<int, 3> points{{1, 5, 5}};
  /// rad, the largest perturbation tried per DOF (the network's range is +-1 rad; the
  /// grasping perturbations measured lie within +-0.6).
  std::array<double, 3> span{{0.4, 0.6, 0.6}};
  /// rad, the perturbation the candidates are spread around (yaw, pitch, elbow): 0 searches
  /// around the plain goal; a learnt or suspected perturbation with a small span measures how
  /// much its outcome changes when it is a little off.
  std::array<double, 3> center{{0.0, 0.0, 0.0}};
  /// Stop searching a point at its first stable grasp (the ceiling needs one); false tries
  /// every candidate, for the map of which perturbations grasp.
  bool stop_at_first = true;
  int threads = 2;  ///< points searched at once
};

/// ConfigError naming e.g. "GraspCeilingConfig.points".
void validate(const GraspCeilingConfig& config);

/// The candidate perturbations of a search, in the order they are tried: by distance from
/// `center`, the center first (ties in grid order), so the nearest grasping perturbation is
/// the one found.
std::vector<Eigen::Vector3d> ceiling_candidates(const GraspCeilingConfig& config);

/// Why a grasp trial did not end in a stable grasp. The order is the trial's own: the first
/// thing that went wrong.
enum class GraspFailure {
  none,            ///< a stable grasp
  missed,          ///< the reflex never triggered and the hand never touched the target
  pushed_off,      ///< no reflex, but touched by parts that do not trigger it: digit backs, arm
  shoved_away,     ///< the reflex closed without opposition on a target > 3 cm out of the hand
  no_opposition,   ///< the reflex closed without the thumb and a finger pad on the target
  dropped,         ///< the target left the hand once the presenter let go (or in the lift)
  lost_contact,    ///< it stayed, but the thumb or finger pad lost contact in the lift
  slipped,         ///< it stayed, but a pad link slipped over the threshold in the lift
  pad_torn,        ///< a pad lattice tore (cube too far from rest): never learnt from
  engine_failure,  ///< the engine reported a non-finite or runaway state
};
inline constexpr int kGraspFailures = 10;
const char* to_string(GraspFailure failure);
/// The cause of `result` (none for a stable grasp).
GraspFailure grasp_failure(const GraspTrialResult& result);

/// One searched point.
struct CeilingPoint {
  scene::TargetSample where;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();  ///< rad, the goal the search perturbs
  bool graspable = false;                          ///< some candidate grasped
  /// rad: the first (smallest) grasping perturbation; 0 when none did.
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  int tried = 0;                             ///< candidates run
  int grasps = 0;                            ///< of them, stable grasps
  std::array<int, kGraspFailures> causes{};  ///< tried trials by GraspFailure
  std::vector<GraspFailure> outcomes;        ///< per tried candidate, in order
  std::vector<GraspTrialResult> trials;      ///< per tried candidate, in order
};

struct CeilingReport {
  std::vector<Eigen::Vector3d> candidates;  ///< in the order tried
  std::vector<CeilingPoint> points;         ///< one per location, in order
  int graspable = 0;                        ///< points with a grasping perturbation
  double ceiling = 0;                       ///< graspable / points
  int trials = 0;                           ///< grasp trials run
  /// Points whose unperturbed goal (candidate 0, when 0 is a candidate) grasped.
  int unperturbed_grasps = 0;
  std::array<int, kGraspFailures> causes{};  ///< every trial by cause
  double wall_time = 0;                      ///< s
};

/// Searches every location: at location k the goal is `goals[k]` (e.g. the target's own
/// motor state) and each candidate perturbation is a noise-free grasp trial
/// (run_grasp_trial). ConfigError when the sizes differ. Never throws for engine trouble: it
/// is a cause.
CeilingReport grasp_ceiling(const TrialSetup& setup, const GraspTrialConfig& trial,
                            const std::vector<scene::TargetSample>& locations,
                            const std::vector<Eigen::Vector3d>& goals,
                            const GraspCeilingConfig& config = {});
/// The same with a trained reach network's noise-free goal for what the retina sees of each
/// location (as Stage 2's grid evaluation aims).
CeilingReport grasp_ceiling(const TrialSetup& setup, const GraspTrialConfig& trial,
                            const std::vector<scene::TargetSample>& locations,
                            const learn::ReachNetwork& network,
                            const GraspCeilingConfig& config = {});

}  // namespace graspling::experiment

namespace graspling::experiment {

/// Where the search starts at each grid point.
enum class CeilingStart {
  own,      ///< the target's own motor state (where the sampler put it: in the open hand)
  network,  ///< the Stage 1 reach network's goal for what the retina sees
};
const char* to_string(CeilingStart start);

/// The ceiling of an experiment: Stage 2's evaluation grid (`stage2.grid`) and grasp trial
/// (`stage2.trial`) on `stage1`'s setup, from the targets' own motor states or from
/// `stage1`'s (trained) reach network.
CeilingReport grasp_ceiling(const Stage1& stage1, const Stage2Config& stage2, CeilingStart from,
                            const GraspCeilingConfig& config = {});
/// The ceiling of given goals on the same grid and trial: `goals[k]` is the goal at the grid's
/// point k (TargetSampler::grid order), e.g. the final reach network's goals of a finished run
/// (report.json's stage2.eval.points), which Stage 1's network alone cannot give. ConfigError
/// "grasp_ceiling.goals" when there is not one goal per grid point.
CeilingReport grasp_ceiling(const Stage1& stage1, const Stage2Config& stage2,
                            const std::vector<Eigen::Vector3d>& goals,
                            const GraspCeilingConfig& config = {});

}  // namespace graspling::experiment

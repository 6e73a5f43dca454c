#pragma once
// Private: the two trial kinds from the moment the retina has seen the target on a rig that has
// begun (TrialRig::begin): run_trial and run_grasp_trial build their rig and call these, and so
// does an Episode told to finish as a trial would.

#include <atomic>
#include <chrono>

#include "graspling/experiment/grasp_trial.hpp"
#include "trial_rig.hpp"

namespace graspling::experiment::detail {

// Stage 1's reach to `goal_of`'s goal, scored by the whole hand's touch, to its end; `r` has
// begun. Returns early, leaving a result to throw away, when `cancel` becomes true.
void reach_to_touch(TrialRig& rig, TrialResult& r, const GoalProvider& goal_of, CostClock& clock,
                    std::chrono::steady_clock::time_point t0, const std::atomic<bool>* cancel);

// Stage 2's perturbed reach, the grasp reflex and the stable-grasp test, to the end; `out.reach`
// has begun. `cancel` as reach_to_touch's.
void reach_to_grasp(TrialRig& rig, GraspTrialResult& out, const GraspTrialConfig& gc,
                    const GoalProvider& goal_of, const PerturbationProvider& perturb_of,
                    CostClock& clock, std::chrono::steady_clock::time_point t0,
                    const std::atomic<bool>* cancel);

}  // namespace graspling::experiment::detail

#pragma once
/// One Stage 2 trial (paper §6): like a Stage 1 trial (trial.hpp), a target is presented, the
/// retina reads it and the reach network gives a goal arm state; but the PID is first given
/// the goal PLUS a perturbation (from the arm perturbation network), which is removed when the
/// hand comes within a threshold distance of the target, so the hand's path bends while it
/// still ends at the goal. The grasp reflex closes the fingers when a pad feels the target;
/// once they have closed, the stable-grasp test (touch/grasp_test.hpp) lets the target go and
/// lifts the arm. Rewards are graded touch < opposition touch < stable grasp
/// (touch/tactile_reward.hpp). A fresh world per trial, as in Stage 1.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include <Eigen/Core>

#include "graspling/common/schema.hpp"
#include "graspling/experiment/trial.hpp"
#include "graspling/touch/grasp_reflex.hpp"
#include "graspling/touch/grasp_test.hpp"

namespace graspling::experiment {

/// What a Stage 2 trial adds to a TrialConfig. Units: m, s. docs/experiment.md gives reasons.
/// What the arm does once the grasp reflex has triggered (the hand has touched).
enum class ArmAtReflex {
  /// the reach goes on to the plain goal (the perturbation is removed) while the hand closes
  reach_on,
  /// the arm holds where it is (its goal becomes its current state) while the hand closes
  stop,
  /// the reach goes on until the palm touches the target (over the reflex threshold), then
  /// the arm holds where it is: the target is seated in the hand, not pushed through
  until_palm,
};
const char* to_string(ArmAtReflex mode);

struct GraspTrialConfig {
  /// m: the perturbation is removed when the hand point (TrialConfig::hand_point) comes this
  /// close to the target's centre (paper §6: "removed when the hand reaches a certain
  /// threshold distance from the target").
  double removal_distance = 0.12;
  /// s: ...or at this time into the reach at the latest, so a perturbation that takes the
  /// hand away from the target still ends in a reach to the goal.
  double removal_timeout = 1.5;
  /// s after the reflex triggered at which the grasp is tested: the reflex closes fully in
  /// 1 / closing_rate = 0.5 s, plus 0.2 s for the digits to settle on the object.
  double close_time = 0.7;
  /// What the arm does while the reflex closes the hand: reach on to the goal, or stop.
  ArmAtReflex arm_at_reflex = ArmAtReflex::reach_on;
  /// The caregiver's hold in Stage 2 (its own, so a study can hold firmer for grasping than
  /// for touching): by default Stage 1's (TrialConfig::default_presenter()). A 15 N cap
  /// doubled the grasps from fixed perturbations at the targets' own motor states (Bullet,
  /// 20 against 10 of 108) but, with the network's goals, doubled the torn pads and grasped
  /// no more (a probe of December 2026 whose log was not kept).
  scene::PresenterConfig presenter = TrialConfig::default_presenter();
  touch::GraspReflexConfig reflex;  ///< the hard-wired closing (paper §6)
  touch::GraspTestConfig test;      ///< release, lift, hold: stable when nothing slips
};

inline constexpr schema::Choice<ArmAtReflex> kArmAtReflexNames[] = {
    {"reach_on", ArmAtReflex::reach_on},
    {"stop", ArmAtReflex::stop},
    {"until_palm", ArmAtReflex::until_palm}};

template <class V>
void fields(V& v, schema::Tag<GraspTrialConfig>) {
  v.field(
      "removal_distance", &GraspTrialConfig::removal_distance,
      {"m", schema::above(0), "the perturbation goes when the hand point is this near the target"});
  v.field("removal_timeout", &GraspTrialConfig::removal_timeout,
          {"s", schema::above(0), "...or at this time into the reach at the latest"});
  v.field("close_time", &GraspTrialConfig::close_time,
          {"s", schema::above(0), "the grasp is tested this long after the reflex triggers"});
  v.choice("arm_at_reflex", &GraspTrialConfig::arm_at_reflex, kArmAtReflexNames,
           "what the arm does once the reflex triggers");
  v.section("presenter", &GraspTrialConfig::presenter, "the caregiver's hold of the target");
  v.section("reflex", &GraspTrialConfig::reflex, "the hard-wired grasp reflex");
  v.section("test", &GraspTrialConfig::test, "the stable-grasp test");
}

/// ConfigError naming e.g. "GraspTrialConfig.removal_distance".
void validate(const GraspTrialConfig& config);

/// How a Stage 2 trial went (on top of the Stage 1 fields in `reach`).
struct GraspTrialResult {
  /// The reach part: target, retina, goal (the unperturbed goal, clamped), end, the best
  /// frame (highest graded reward: its joints are the reach network's training item; for a
  /// stable grasp the frame in which the hand had closed on the target, with where the target
  /// then was and where the retina saw it), the closest approach, steps (all of the trial,
  /// grasp test included), failure.
  TrialResult reach;
  Eigen::Vector3d perturbation = Eigen::Vector3d::Zero();  ///< rad, as applied
  double removal_time = -1;  ///< s, when the perturbation was removed (-1: never applied)
  bool reflex_triggered = false;
  double reflex_time = -1;  ///< s, when the reflex triggered (-1: never)
  /// The hand part that pressed hardest when the reflex triggered (TouchSystem::part_names():
  /// a pad, "palm", a phalanx's back...); empty when it never triggered.
  std::string reflex_part;
  /// rad, the arm's three DOFs when the reflex triggered (the hand had just arrived); zero
  /// when it never triggered.
  Eigen::Vector3d reflex_joints = Eigen::Vector3d::Zero();
  /// Where the retina saw the target in that frame (retina x, y and depth in m; the presented
  /// location when the retina did not see it then); zero when the reflex never triggered.
  Eigen::Vector3d reflex_location = Eigen::Vector3d::Zero();
  /// The palm felt the target (its touch above the reflex threshold) at some frame of the
  /// reach or the closing: the target was seated in the hand.
  bool seated = false;
  double seated_time = -1;  ///< s, the first such frame (-1: never)
  /// rad, the arm's three DOFs at that first frame: where the arm was with the target, still
  /// near where it was presented, against the palm. Zero when never seated.
  Eigen::Vector3d seated_joints = Eigen::Vector3d::Zero();
  /// Where the retina saw the target in that frame (as reflex_location); zero when never
  /// seated.
  Eigen::Vector3d seated_location = Eigen::Vector3d::Zero();
  bool opposition = false;  ///< some frame had an opposition touch
  bool tested = false;      ///< the stable-grasp test ran (opposition held after closing)
  /// N, when the hand had closed (close_time after the reflex): the thumb pad's touch and
  /// the strongest finger pad's, and m, how far the target then was from where it was
  /// presented (a shove by the arriving hand). 0 when the reflex never triggered.
  double thumb_touch_closed = 0;
  double finger_touch_closed = 0;
  double target_shift_closed = 0;
  /// m, when the hand had closed: from the hand point (TrialConfig::hand_point) to the
  /// target's axis (its bounding capsule's), 0 when the reflex never triggered. The target
  /// lies in the hand when this is near 0 (the hand point is where its axis lies in the open
  /// hand), wherever the arm has carried it.
  double hand_to_axis_closed = 0;
  double max_deviation = 0;     ///< m, the largest pad-cube deviation from rest in the reach
  bool grasped = false;         ///< the test found a stable grasp
  touch::GraspTestResult test;  ///< its details, when tested
  /// The trial's reward: the best frame's graded reward, or TactileRewardConfig::
  /// stable_reward for a stable grasp.
  double reward = 0;
  touch::TouchGrade grade = touch::TouchGrade::none;
};

/// One word for how it ended: "grasped", "dropped" (tested, not stable), "no_opposition"
/// (the reflex closed without thumb and finger on the target), "touched", "settled",
/// "timeout", "failed", "unseen".
const char* outcome(const GraspTrialResult& result);

/// Turns the (clamped) goal arm state into the perturbation to apply (rad). Must not throw.
using PerturbationProvider = std::function<Eigen::Vector3d(const Eigen::Vector3d& goal)>;

/// Runs one Stage 2 trial on a fresh world: present at `where`, retina, `goal_of` for the
/// arm goal, `perturb_of` for its perturbation (of that goal), the PID at goal + perturbation
/// until the hand comes within removal_distance (or removal_timeout), then at the goal; the goal
/// carried on by TrialConfig::goal_extension in both (TrialResult::reach_goal); the grasp reflex;
/// after close_time from its trigger, the stable-grasp test if the thumb and a finger pad both
/// touch (opposition). Without a trigger the trial ends as in Stage 1 (settled or timeout). Never
/// throws for engine trouble; `goal_of` must not throw. When `cancel` is given and becomes true
/// the trial stops at its next step and returns what it has: a result to throw away.
GraspTrialResult run_grasp_trial(const TrialSetup& setup, const GraspTrialConfig& config,
                                 const scene::TargetSample& where, const GoalProvider& goal_of,
                                 const PerturbationProvider& perturb_of,
                                 const std::atomic<bool>* cancel = nullptr);

}  // namespace graspling::experiment

#pragma once
/// The stable-grasp test (paper §4.3: "a stable grasp is one where no slippage is detected at
/// the points the hand is contacting the object, even when the arm is moved"). The target is
/// let go by the caller's `release` (its support removed), the hand holds it for a moment,
/// then the arm makes a LIFT — the shoulder pitch goal ramps up so the hand rises — and
/// holds. The grasp is stable when, through the lift and the hold, the thumb pad and a
/// finger pad stay in contact, no contacting pad link slips faster than
/// TouchConfig::slip_threshold, and the target stays in the hand. Everything comes from the
/// engine's contacts and friction; nothing holds the target but them.

#include <atomic>
#include <functional>
#include <string>

#include "graspling/common/schema.hpp"
#include "graspling/control/arm_controller.hpp"
#include "graspling/touch/grasp_reflex.hpp"
#include "graspling/touch/touch_system.hpp"

namespace graspling::touch {

/// docs/touch.md gives the reasons for each default.
struct GraspTestConfig {
  /// s held after the release before the lift: 0.3 s, for the target to settle into the
  /// hand (its sag into the pads); slip is not judged here.
  double settle_time = 0.3;
  /// rad by which the shoulder pitch goal rises (pitch decreases) during the lift: 0.25 rad,
  /// about 7 cm of hand travel at the arm's reach.
  double lift_angle = 0.25;
  /// s over which the lift goal ramps: 0.5 s, a hand speed near 0.15 m/s.
  double lift_time = 0.5;
  /// s held at the top: 0.5 s.
  double hold_time = 0.5;
  /// m: the target's centre may move by at most this relative to the palm (palm frame)
  /// between the start of the lift and the end: 1 cm, a third of the cylinder's radius.
  double max_drift = 0.01;
  /// s at the start of the lift whose steps are not judged: the pads' response to the arm's
  /// jerk into motion lasts a few milliseconds. 20 ms (20 steps at 1 ms, 10 at 2 ms: the
  /// nearest whole number of steps); 0 judges every step.
  double grace_time = 0.02;
  /// s: slip is judged after a first-order low-pass of this time constant per link, as the
  /// skin's slip receptors integrate motion over time: 50 ms lets a sustained 1 cm/s slip
  /// (0.5 mm of travel) through and filters the pad cubes' jitter. 20 ms judged grasps of the
  /// experiment's 3 cm cylinder that carried it 9-13 cm up with 1.2-2.5 mm of drift as
  /// slipping (filtered peaks 1.2-3.3 cm/s); 50 ms passed 3 of 12 of them (docs/touch.md).
  double slip_time_constant = 0.05;
  /// Whether the test ends at the first judged step that makes the grasp not stable (the
  /// thumb's or every finger's pads out of contact, or a link's filtered slip over the
  /// threshold) instead of running the rest of the lift and hold, which cannot change that:
  /// `stable` is the same, the trial shorter. The result's drift, rises and max_deviation are
  /// then those of the steps run, and `reason` what was true at that step. false runs every
  /// test to its end (for the drift and the failure cause at the end of the hold).
  bool stop_when_decided = true;
};

template <class V>
void fields(V& v, schema::Tag<GraspTestConfig>) {
  v.field("settle_time", &GraspTestConfig::settle_time,
          {"s", schema::at_least(0), "held still after the caregiver lets go"});
  v.field("lift_angle", &GraspTestConfig::lift_angle,
          {"rad", schema::at_least(0), "the shoulder's lift during the test (0: held still)"});
  v.field("lift_time", &GraspTestConfig::lift_time, {"s", schema::above(0), "the lift's duration"});
  v.field("hold_time", &GraspTestConfig::hold_time,
          {"s", schema::at_least(0), "held still after the lift"});
  v.field("max_drift", &GraspTestConfig::max_drift,
          {"m", schema::above(0), "most the target may move in the hand"});
  v.field("grace_time", &GraspTestConfig::grace_time,
          {"s", schema::between(0, 1e3), "slip ignored this long after each phase starts"});
  v.field("slip_time_constant", &GraspTestConfig::slip_time_constant,
          {"s", schema::at_least(0), "slip is low-passed with this time constant (0: raw)"});
  v.field("stop_when_decided", &GraspTestConfig::stop_when_decided,
          {"", {}, "the test ends as soon as its outcome is known"});
}

/// ConfigError naming e.g. "GraspTestConfig.lift_time".
void validate(const GraspTestConfig& config);

struct GraspTestResult {
  bool stable = false;
  bool contact_kept = false;    ///< thumb pad and a finger pad in contact at every judged step
  bool no_slip = false;         ///< max_slip <= slip threshold
  bool stayed = false;          ///< drift <= max_drift and the target rose with the hand
  double max_slip = 0;          ///< m/s, largest low-passed link slip over the judged steps
  double max_raw_slip = 0;      ///< m/s, largest unfiltered link slip, for reference
  double drift = 0;             ///< m, target displacement relative to the palm
  double target_rise = 0;       ///< m, how far the target rose during lift + hold
  double hand_rise = 0;         ///< m, how far the palm rose
  double min_thumb_touch = 0;   ///< N, weakest thumb-pad touch over the judged steps
  double min_finger_touch = 0;  ///< N, weakest best-finger-pad touch
  double max_deviation = 0;     ///< m, largest cube deviation from rest
  int steps = 0;                ///< steps the test ran (settle, lift, hold)
  bool stopped_early = false;   ///< decided before the hold's end (stop_when_decided)
  physics::StepStatus status;   ///< first non-ok step, if any
  std::string reason;           ///< "stable", or why not
};

/// Runs the test: release(), settle, lift, hold. `reflex`, when given, keeps being updated.
/// When `cancel` is given and becomes true the test stops at its next step, its result not
/// stable ("cancelled").
GraspTestResult run_grasp_test(physics::World& world, const body::HandArm& arm,
                               control::ArmController& controller, body::FingerPads& pads,
                               TouchSystem& touch, physics::BodyId target,
                               const std::function<void()>& release,
                               const GraspTestConfig& config = {}, GraspReflex* reflex = nullptr,
                               const std::atomic<bool>* cancel = nullptr);

}  // namespace graspling::touch

#pragma once
/// The grasp reflex (paper §6: "the fingers of the hand are hardwired to close when contact
/// is felt on the fingerpads"): once any pad's touch exceeds a threshold, the closure goal
/// of the arm controller rises at a fixed rate to its closed value. It lives in touch/
/// because it is driven by touch; control/ stays unaware of sensors.

#include "graspling/common/schema.hpp"
#include "graspling/control/arm_controller.hpp"
#include "graspling/touch/touch_system.hpp"

namespace graspling::touch {

/// docs/touch.md gives the reasons for each default.
struct GraspReflexConfig {
  /// N on one pad (the sum of its links' Meissner force) that triggers the reflex: 0.02 N,
  /// four times TouchConfig::contact_threshold, so a graze that the pad barely feels does
  /// not close the hand.
  double threshold = 0.02;
  /// Closure units per second at which the goal closes: 2 /s, fully closed in 0.5 s from
  /// open, about an infant's palmar grasp reflex and slow enough for the digit PID to follow.
  double closing_rate = 2.0;
  /// Closure goal at the end of the reflex (0..1): 1, fully curled; the object stops the
  /// digits before that, and the PID's integral clamp bounds the squeeze.
  double closed = 1.0;
  /// Whether the finger pads trigger it (false: only the palm, if palm_triggers, does).
  bool pads_trigger = true;
  /// Whether pads on the thumb alone trigger it (true: any pad counts; with pads_trigger).
  bool thumb_triggers = true;
  /// Whether touch on the palm (over `threshold`) triggers it too: true, as the infant's
  /// palmar grasp reflex is elicited by touching the palm; an object that lands in the open
  /// hand touches the palm before any fingertip pad.
  bool palm_triggers = true;
};

template <class V>
void fields(V& v, schema::Tag<GraspReflexConfig>) {
  v.field("threshold", &GraspReflexConfig::threshold,
          {"N", schema::at_least(0), "touch force that triggers the closing"});
  v.field("closing_rate", &GraspReflexConfig::closing_rate,
          {"1/s", schema::above(0), "closure per second once triggered"});
  v.field("closed", &GraspReflexConfig::closed,
          {"", schema::between(0, 1), "the closure the reflex closes to"});
  v.field("pads_trigger", &GraspReflexConfig::pads_trigger,
          {"", {}, "a finger pad's touch triggers"});
  v.field("thumb_triggers", &GraspReflexConfig::thumb_triggers,
          {"", {}, "the thumb pad's touch triggers"});
  v.field("palm_triggers", &GraspReflexConfig::palm_triggers,
          {"", {}, "the palm's touch triggers"});
}

/// ConfigError naming e.g. "GraspReflexConfig.closing_rate".
void validate(const GraspReflexConfig& config);

class GraspReflex {
 public:
  explicit GraspReflex(const GraspReflexConfig& config = {});
  const GraspReflexConfig& config() const { return config_; }
  /// Per step, after the touch readout: triggers on pad touch, then moves the controller's
  /// closure goal towards `closed`. Never throws.
  void update(const TouchSystem& touch, double dt, control::ArmController& controller);
  bool triggered() const { return triggered_; }
  /// Simulated time (s) since the reflex triggered.
  double time_since_trigger() const { return since_; }
  void reset();

 private:
  GraspReflexConfig config_;
  bool triggered_ = false;
  double since_ = 0;
  int palm_part_ = -2;  // index of "palm" in TouchSystem::part_names(), -1 if none, -2 unknown
};

}  // namespace graspling::touch

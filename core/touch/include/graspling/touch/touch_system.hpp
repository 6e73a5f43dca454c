#pragma once
/// The touch system (paper §4.3): read every physics step from the backend's engine-neutral
/// contacts and body states only, into preallocated arrays (pads x surface links):
/// Meissner (contact force on each link, N), Pacinian (each link's deviation from its rest
/// position in the phalanx frame, m), slip (tangential speed of each contacting link
/// relative to the object it touches, m/s), and one touch value per hand part (each pad,
/// the rest of each digit — its backs and sides — and the palm, N).

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "graspling/body/finger_pads.hpp"
#include "graspling/body/hand_arm.hpp"
#include "graspling/common/schema.hpp"
#include "graspling/physics/world.hpp"

namespace graspling::touch {

/// Thresholds of the sensors. docs/touch.md gives the reasons.
struct TouchConfig {
  /// N: a link, or a hand part, counts as touching when its force exceeds this: 5 mN, the
  /// weight of half a gram, far above contact-solver noise and below a light press.
  double contact_threshold = 0.005;
  /// m/s: slip above this at a contacting link counts as slipping (stable-grasp test):
  /// 1 cm/s, a tenth of the hand's speed in the lift test, well above the pads' jitter.
  double slip_threshold = 0.01;
  /// m: a cube further than this from its rest position means the lattice is torn (a blown-up
  /// simulation, never fed to learning): two pitches of the default pad, twice the worst
  /// deviation measured under full closure.
  double tear_deviation = 0.014;
  /// Whether contacts of the hand with itself (a finger pad on the thumb's, a fingertip on
  /// the palm) are sensed: false, so touch, opposition and slip are about what the hand
  /// holds; closing an empty hand then earns nothing.
  bool sense_self_contact = false;
};

template <class V>
void fields(V& v, schema::Tag<TouchConfig>) {
  v.field("contact_threshold", &TouchConfig::contact_threshold,
          {"N", schema::at_least(0), "a link or hand part touches when its force exceeds this"});
  v.field("slip_threshold", &TouchConfig::slip_threshold,
          {"m/s", schema::above(0), "slip above this at a contacting link counts as slipping"});
  v.field("tear_deviation", &TouchConfig::tear_deviation,
          {"m", schema::above(0), "a cube this far from its rest position means a torn lattice"});
  v.field("sense_self_contact", &TouchConfig::sense_self_contact,
          {"", {}, "whether the hand's contacts with itself are sensed"});
}

/// ConfigError naming e.g. "TouchConfig.slip_threshold".
void validate(const TouchConfig& config);

/// One step's readings. Per-link arrays are row-major pads x links (links = surface links of
/// the PadSpec, index row * columns + column, row 0 proximal).
struct TouchReadings {
  int pads = 0;
  int links = 0;
  /// N: normal contact force on each surface link (contacts on the deeper cubes under it
  /// added in); friction not included.
  std::vector<double> meissner;
  /// m: |position of each surface link in the phalanx frame - its rest position|.
  std::vector<double> pacinian;
  /// m/s: force-weighted mean |tangential velocity| of the link relative to what it touches,
  /// for links touching (meissner > contact_threshold); 0 elsewhere.
  std::vector<double> slip;
  /// N: total normal force on each hand part (TouchSystem::part_names()).
  std::vector<double> part_touch;
  /// m: the largest deviation of any cube (every layer) from its rest position.
  double max_deviation = 0;
  /// false when max_deviation > TouchConfig::tear_deviation or a reading is not finite.
  bool intact = true;
  /// m/s: the largest slip over all links in contact.
  double max_slip = 0;
  /// N: the sum of part_touch (the Stage 1 touch of the whole hand).
  double total_touch = 0;
};

class TouchSystem {
 public:
  /// ConfigError for a bad config.
  TouchSystem(const body::HandArm* arm, const body::FingerPads& pads,
              const TouchConfig& config = {});

  const TouchConfig& config() const { return config_; }
  /// Reads the world's body states and contacts (one batched call each) into the readings.
  /// Allocation-free after the first call; throws only StaleIdError, for another world than
  /// the pads' (FingerPads::check_world).
  void read(const physics::World& world);
  /// pads.update(...), world.step(), read(world): one step of a hand with pads.
  physics::StepStatus step(physics::World& world, body::FingerPads& pads);
  /// Called at the end of every step() once the readings are fresh (none: empty): how a
  /// viewer or a recorder sees each frame of a trial that runs inside the library. It must
  /// not change the world; an exception it throws leaves step() after the readout.
  void set_step_hook(std::function<void()> hook) { step_hook_ = std::move(hook); }

  const TouchReadings& readings() const { return readings_; }
  TouchReadings& mutable_readings() { return readings_; }
  /// The last readouts, for callers that need them too (the pads' update, the controller).
  const physics::BodyStates& body_states() const { return states_; }
  const std::vector<physics::Contact>& contacts() const { return contacts_; }

  /// Names of the hand parts: "<digit>_pad" per pad, "<digit>_back" per digit, "palm".
  const std::vector<std::string>& part_names() const { return part_names_; }
  /// Whether hand part i is the back (and sides) of a digit, hairy skin rather than glabrous.
  bool is_back_part(int i) const { return back_part_[std::size_t(i)] != 0; }
  /// Touch (N) of pad p (the sum of its links' Meissner force).
  double pad_touch(int p) const { return readings_.part_touch[p]; }
  /// Whether pad p is on the thumb.
  bool is_thumb_pad(int p) const { return pad_thumb_[p]; }
  int pad_count() const { return readings_.pads; }

 private:
  const body::FingerPads* pads_;
  TouchConfig config_;
  TouchReadings readings_;
  std::vector<std::string> part_names_;
  std::vector<char> pad_thumb_;
  std::vector<char> back_part_;    // per hand part: a digit's back
  std::vector<int> part_of_slot_;  // hand part of a non-pad body slot, -1 for none
  std::vector<double> slip_weight_, slip_sum_, slip_plain_;
  std::vector<int> slip_count_;
  physics::BodyStates states_;
  std::vector<physics::Contact> contacts_;
  std::function<void()> step_hook_;
};

}  // namespace graspling::touch

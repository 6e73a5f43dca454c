#pragma once
/// FingerPads: the soft pads of a hand (paper §4.2) built into a world — on the inner
/// (palmar) face of each distal phalanx, a PadSpec lattice of small cubes sprung to the
/// phalanx and to each other — and the sleep manager that keeps a pad's lattice kinematic,
/// riding rigidly on its phalanx, while no watched body is near, so the springs' cost is
/// paid only around contact.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "graspling/body/hand_arm.hpp"
#include "graspling/body/pad_spec.hpp"
#include "graspling/common/schema.hpp"
#include "graspling/physics/world.hpp"

namespace graspling::body {

/// When a pad sleeps. A sleeping pad's cubes are kinematic and follow the rest pose on the
/// phalanx (springs removed, the pad's weight applied to the phalanx); it wakes, at rest on
/// its phalanx, before a watched body can reach it, or at once if anything touches it.
struct PadSleepConfig {
  /// Pads sleep only when this is on and at least one body is watched (FingerPads::watch);
  /// with nothing watched they stay live, so an unwatched body is never missed.
  bool enabled = true;
  /// m: a pad wakes when the gap between its bounding sphere and a watched body's bounding
  /// sphere is below this: 3 cm, 30 steps at 1 m/s closing speed (the arm's fastest).
  double wake_distance = 0.03;
  /// m: an awake pad may sleep only beyond this gap (hysteresis against flicker)...
  double sleep_distance = 0.05;
  /// m: ...and when no cube is further than this from its rest position (no contact left,
  /// the lattice settled: its own gravity sag is about 0.07 mm).
  double sleep_deviation = 0.0003;
};

template <class V>
void fields(V& v, schema::Tag<PadSleepConfig>) {
  v.field("enabled", &PadSleepConfig::enabled,
          {"", {}, "pads far from every watched body sleep (carried rigidly, unsimulated)"});
  v.field(
      "wake_distance", &PadSleepConfig::wake_distance,
      {"m", schema::at_least(0), "a pad wakes when a watched body's bounding sphere is this near"});
  v.field("sleep_distance", &PadSleepConfig::sleep_distance,
          {"m", schema::at_least(0), "an awake pad may sleep only beyond this gap (hysteresis)"});
}

/// Checks the fields; ConfigError naming e.g. "PadSleepConfig.wake_distance".
void validate(const PadSleepConfig& config);

/// Where a watched body can be, for the wake test: every point of it lies within `radius`
/// of its origin and, when `capsule_radius` >= 0, within `capsule_radius` of the segment from
/// -capsule_half_length to +capsule_half_length along its local x axis. The pads take the
/// larger of the two gaps (both are lower bounds on the true one), so a long thin body (a
/// cylinder along x: half its length, its radius) wakes them only when they come near its
/// surface, not its bounding sphere.
struct WatchBounds {
  double radius = 0;               ///< m, bounding sphere about the body origin
  double capsule_half_length = 0;  ///< m, along the body's local x
  double capsule_radius = -1;      ///< m; < 0: no capsule, the sphere alone
};

/// Checks the fields; ConfigError naming e.g. "WatchBounds.capsule_radius".
void validate(const WatchBounds& bounds);

/// Where one pad sits: the phalanx body it rides on and that phalanx's box geometry.
struct PadMount {
  physics::BodyId phalanx;
  Vec3 phalanx_half_extents{0.015, 0.0075, 0.0075};  ///< m, the phalanx box
  /// The inner face is the phalanx's local +z face (+1, the thumb) or -z face (-1, fingers):
  /// -curl_direction of the digit.
  int inner_side = -1;
  int digit = -1;  ///< index into ArmSpec::digits, -1 when not on an arm
  bool thumb = false;
  std::string name = "pad";
};

/// One pad as built.
struct Pad {
  PadMount mount;
  /// Cube bodies, index (layer * rows + row) * columns + column; layer 0 is the surface,
  /// row 0 the proximal row, column 0 the phalanx's -y side.
  std::vector<physics::BodyId> cubes;
  std::vector<Vec3> rest;  ///< m, each cube's rest position in the phalanx frame
  std::vector<physics::SpringDesc> spring_descs;  ///< anchors first, then neighbours
  std::vector<physics::SpringId> springs;         ///< live springs (empty while asleep)
  Vec3 centre = Vec3::Zero();                     ///< m, the lattice centre in the phalanx frame
  double radius = 0;  ///< m, bounding sphere of the lattice about `centre`
  bool awake = true;
};

class FingerPads {
 public:
  /// Builds a pad on the distal phalanx of every digit of `arm`. ConfigError for a bad
  /// spec; a time step above the stable bound for explicit springs adds a warning naming
  /// the bound (warnings(), also printed to stderr).
  static FingerPads build(physics::World& world, const HandArm& arm, const PadSpec& spec = {},
                          const PadSleepConfig& sleep = {});
  /// Builds pads on arbitrary phalanx-like boxes (tests, the touch demo).
  static FingerPads build(physics::World& world, const std::vector<PadMount>& mounts,
                          const PadSpec& spec = {}, const PadSleepConfig& sleep = {});

  const PadSpec& spec() const { return spec_; }
  const PadSleepConfig& sleep_config() const { return sleep_; }
  const std::vector<Pad>& pads() const { return pads_; }
  std::size_t size() const { return pads_.size(); }
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// Declares a body the hand may touch, with a bounding-sphere radius (m) about its origin;
  /// pads sleep only while every watched body is far. Watching again updates the bounds.
  void watch(physics::BodyId body, double radius);
  /// The same with a bounding capsule as well (WatchBounds).
  void watch(physics::BodyId body, const WatchBounds& bounds);
  void unwatch(physics::BodyId body);
  /// World::serial() of the world the pads were built in.
  std::uint64_t world_serial() const { return world_serial_; }
  /// StaleIdError naming `what` unless `world` is the world the pads were built in. Every
  /// call below that takes a world checks it.
  void check_world(const physics::World& world, const char* what) const;

  /// Turns sleeping on or off; off wakes every pad now.
  void set_sleep_enabled(physics::World& world, bool enabled);
  bool sleep_enabled() const { return sleep_.enabled; }
  void wake_all(physics::World& world);

  /// Per step, before World::step: wakes pads that a watched body approaches or that have a
  /// contact in `contacts` (the last step's), puts far, settled pads to sleep, and carries
  /// sleeping lattices with their phalanx. `states` is the last readout. Throws only
  /// StaleIdError, for another world than the pads'.
  void update(physics::World& world, const physics::BodyStates& states,
              std::span<const physics::Contact> contacts);
  /// Number of pads awake now.
  int awake_count() const;
  /// Pad and cube of a body slot, or -1 (pad) for a body that is no pad cube.
  int pad_of_slot(std::uint32_t slot) const {
    return slot < slot_pad_.size() ? slot_pad_[slot] : -1;
  }
  int cube_of_slot(std::uint32_t slot) const {
    return slot < slot_cube_.size() ? slot_cube_[slot] : -1;
  }

 private:
  void sleep(physics::World& world, Pad& pad, const physics::BodyStates& states);
  void wake(physics::World& world, Pad& pad, const physics::BodyStates& states);
  void carry(physics::World& world, const Pad& pad, const physics::BodyStates& states);

  std::uint64_t world_serial_ = 0;
  PadSpec spec_;
  PadSleepConfig sleep_;
  std::vector<Pad> pads_;
  std::vector<std::string> warnings_;
  struct Watched {
    physics::BodyId body;
    WatchBounds bounds;
  };
  std::vector<Watched> watched_;
  std::vector<int> slot_pad_, slot_cube_;
  std::vector<char> touched_;  // per pad, scratch for update()
  // Scratch for carry(): the cubes' poses and velocities, kept to avoid allocating each step.
  std::vector<physics::Pose> carry_poses_;
  std::vector<Vec3> carry_linear_, carry_angular_;
};

}  // namespace graspling::body

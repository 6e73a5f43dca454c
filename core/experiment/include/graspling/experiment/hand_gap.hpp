#pragma once
/// The hand–target gap: the smallest distance between the hand's collision surface (palm,
/// phalanges, finger-pad cubes) and the target's collision surface, computed in the core
/// from the body poses the touch system already reads — no engine query, the same numbers on
/// every backend for the same poses. Every shape involved is convex (boxes, and the target's
/// cylinder or convex hull), so the distance of each hand part to the target is exact
/// (physics::convex_distance); the gap is their minimum. Units: metres.

#include <cstdint>
#include <limits>
#include <vector>

#include "graspling/body/finger_pads.hpp"
#include "graspling/body/hand_arm.hpp"
#include "graspling/physics/shapes.hpp"
#include "graspling/physics/state.hpp"

namespace graspling::experiment {

/// The hand's parts as (body, shape, bounding radius), taken once from a built arm and its
/// pads; `distance` then measures the gap to a target for one body readout.
class HandGap {
 public:
  /// The palm, every phalanx and every pad cube (all layers) of `arm` and `pads`, against
  /// `target_shape` (a body-frame shape: the target's collision shape).
  static HandGap create(const body::HandArm& arm, const body::FingerPads& pads,
                        const physics::Shape& target_shape);

  /// m: min over the hand's parts of the distance to the target at `target_pose`, with the
  /// parts at their poses in `states` (a World::read_body_states readout); 0 when any part
  /// touches or overlaps the target. Parts whose bounding spheres are already `above` or
  /// further away are skipped (a pad's cubes as a group), so passing the smallest gap seen so
  /// far makes a running minimum cheap; the result is exact whenever it is below `above`,
  /// and >= `above` otherwise. Never throws.
  double distance(const physics::BodyStates& states, const physics::Pose& target_pose,
                  double above = std::numeric_limits<double>::infinity()) const;

  /// m: `distance(states, target_pose, above)` for a running minimum over a trial's steps,
  /// with a memory that skips most of the GJK work. Each part keeps the last lower bound
  /// found for its distance and its pose then; a part whose bound, less the furthest any
  /// point of it can have moved since (its displacement plus its bounding radius times the
  /// chord of its rotation), is still `kTrackMargin` beyond `above` cannot come nearer than
  /// `above` and is skipped. So the result equals `distance`'s for the same arguments (a
  /// skipped part's exact distance is further than GJK's 1e-9 m error can reach), at a
  /// fraction of the cost while the hand approaches. A different `target_pose` than the
  /// last call's forgets every bound. Never throws.
  double track(const physics::BodyStates& states, const physics::Pose& target_pose,
               double above = std::numeric_limits<double>::infinity());

  /// m: how far beyond `above` a remembered bound must stay for `track` to skip its part.
  static constexpr double kTrackMargin = 1e-6;

  /// Number of hand parts measured.
  std::size_t part_count() const { return parts_.size(); }

  /// How many part distances (GJK runs) `track` has computed so far: what its skips save,
  /// for the tests and benchmarks.
  std::uint64_t tracked_gjk_runs() const { return gjk_runs_; }

 private:
  struct Part {
    std::uint32_t slot;  // body index in the readout
    physics::Shape shape;
    double radius;  // m, bounding sphere about the body origin
  };
  struct Group {  // a pad: its cubes, bounded by one sphere about a point on its phalanx
    std::uint32_t phalanx;
    physics::Vec3 centre;  // m, phalanx frame
    double radius;         // m, covers every cube's bounding sphere at rest plus tear slack
    std::size_t first, count;
  };
  struct Bound {       // track's memory of one part
    double lower = 0;  // m, a lower bound on its distance when it was at `pose`
    physics::Pose pose;
  };
  template <class Skip, class Done>
  double measure_all(const physics::BodyStates& states, const physics::Pose& target_pose,
                     double above, Skip&& skip, Done&& done) const;

  std::vector<Part> parts_;    // arm parts first, then each group's cubes
  std::vector<Bound> bounds_;  // track's, one per part once it has run
  physics::Pose tracked_target_;
  std::uint64_t gjk_runs_ = 0;
  std::size_t arm_parts_ = 0;
  std::vector<Group> groups_;
  physics::Shape target_;
  double target_radius_ = 0;
};

}  // namespace graspling::experiment

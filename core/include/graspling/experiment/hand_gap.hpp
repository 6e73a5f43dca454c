#pragma once
/// The hand–target gap: the smallest distance between the hand's collision surface (palm,
/// phalanges, finger-pad cubes) and the target's collision surface, computed in the core
/// from the body poses the touch system already reads — no engine query, the same numbers on
/// every backend for the same poses. Every shape involved is convex (boxes, and the target's
/// cylinder or convex hull), so the distance of each hand part to the target is exact (GJK on
/// the shapes' support functions); the gap is their minimum. Units: metres.

#include <limits>
#include <vector>

#include "graspling/body/finger_pads.hpp"
#include "graspling/body/hand_arm.hpp"
#include "graspling/physics/shapes.hpp"
#include "graspling/physics/state.hpp"

namespace graspling::experiment {

/// m: the distance between convex shape `a` at pose `pa` and convex shape `b` at `pb` (world
/// frame), 0 when they touch or overlap. Exact to about 1e-9 m for every physics::Shape.
double convex_distance(const physics::Shape& a, const physics::Pose& pa, const physics::Shape& b,
                       const physics::Pose& pb);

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

  /// Number of hand parts measured.
  std::size_t part_count() const { return parts_.size(); }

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
  std::vector<Part> parts_;  // arm parts first, then each group's cubes
  std::size_t arm_parts_ = 0;
  std::vector<Group> groups_;
  physics::Shape target_;
  double target_radius_ = 0;
};

}  // namespace graspling::experiment

#include "graspling/experiment/hand_gap.hpp"

#include <algorithm>
#include <cmath>

#include "graspling/physics/convex_distance.hpp"

namespace graspling::experiment {

using namespace physics;

HandGap HandGap::create(const body::HandArm& arm, const body::FingerPads& pads,
                        const Shape& target_shape) {
  HandGap g;
  const auto& links = arm.model().links();
  for (std::size_t i = 0; i < links.size(); ++i)
    if (int(i) == arm.model().palm() || links[i].digit >= 0)
      g.parts_.push_back({arm.bodies()[i].index, links[i].shape, bounding_radius(links[i].shape)});
  g.arm_parts_ = g.parts_.size();
  const Shape cube = Box{Vec3::Constant(pads.spec().cube_size / 2)};
  const double cube_r = bounding_radius(cube);
  for (const body::Pad& pad : pads.pads()) {
    Group grp{pad.mount.phalanx.index, pad.centre, 0, g.parts_.size(), pad.cubes.size()};
    for (const BodyId c : pad.cubes) g.parts_.push_back({c.index, cube, cube_r});
    g.groups_.push_back(grp);
  }
  g.target_ = target_shape;
  g.target_radius_ = bounding_radius(target_shape);
  return g;
}

// The minimum over the parts, each part first offered to `skip(k, pose, best)` (true:
// it cannot beat `best`) and, when measured, reported to `done(k, lower bound, pose)`.
template <class Skip, class Done>
double HandGap::measure_all(const BodyStates& states, const Pose& target_pose, double above,
                            Skip&& skip, Done&& done) const {
  double best = above;
  auto measure = [&](std::size_t k, const Vec3& at) {
    const Part& p = parts_[k];
    // The bounding spheres' gap is a lower bound: skip a part that cannot beat `best`.
    if ((at - target_pose.position).norm() - p.radius - target_radius_ >= best) return;
    const Pose pose = states.pose_of(p.slot);
    if (skip(k, pose, best)) return;
    const double d = convex_distance(p.shape, pose, target_, target_pose, best);
    done(k, d, pose);
    best = std::min(best, d);
  };
  for (std::size_t i = 0; i < arm_parts_ && best > 0; ++i)
    measure(i, states.position_of(parts_[i].slot));
  for (const Group& grp : groups_) {
    if (best <= 0) break;
    // The pad's cubes as one sphere about the lattice centre, through their current places
    // (a deformed lattice included), so the skip stays a true lower bound.
    const Vec3 centre = states.pose_of(grp.phalanx).transform_point(grp.centre);
    double r = 0;
    for (std::size_t k = grp.first; k < grp.first + grp.count; ++k)
      r = std::max(r, (states.position_of(parts_[k].slot) - centre).norm() + parts_[k].radius);
    if ((centre - target_pose.position).norm() - r - target_radius_ >= best) continue;
    for (std::size_t k = grp.first; k < grp.first + grp.count && best > 0; ++k)
      measure(k, states.position_of(parts_[k].slot));
  }
  return best;
}

double HandGap::distance(const BodyStates& states, const Pose& target_pose, double above) const {
  return measure_all(
      states, target_pose, above, [](std::size_t, const Pose&, double) { return false; },
      [](std::size_t, double, const Pose&) {});
}

double HandGap::track(const BodyStates& states, const Pose& target_pose, double above) {
  const bool same_target = !bounds_.empty() && target_pose.position == tracked_target_.position &&
                           target_pose.orientation.coeffs() == tracked_target_.orientation.coeffs();
  if (!same_target) {
    // Nothing known yet: every bound 0, which skips nothing.
    bounds_.assign(parts_.size(), Bound{});
    tracked_target_ = target_pose;
  }
  auto skip = [&](std::size_t k, const Pose& pose, double best) {
    const Bound& b = bounds_[k];
    const double room = b.lower - (best + kTrackMargin);  // how far it may have moved
    if (room <= 0) return false;
    const double shift = (pose.position - b.pose.position).norm();
    if (shift >= room) return false;  // measured anyway: the rotation need not be
    // Any point x (|x| <= radius) of the part moved by |dp + (R1 - R0) x|, and
    // ||R1 - R0|| = 2 sin(theta / 2) = 2 |vec(q0^-1 q1)| for the rotation theta between.
    const double chord = 2 * (b.pose.orientation.conjugate() * pose.orientation).vec().norm();
    return shift + chord * parts_[k].radius < room;
  };
  auto done = [&](std::size_t k, double lower, const Pose& pose) {
    bounds_[k] = {lower, pose};
    ++gjk_runs_;
  };
  return measure_all(states, target_pose, above, skip, done);
}

}  // namespace graspling::experiment

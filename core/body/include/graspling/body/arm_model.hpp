#pragma once
/// ArmModel: the kinematic tree derived once from an ArmSpec — links with shapes and masses,
/// joints with frames — and the forward kinematics on it, with no engine involved. HandArm
/// builds exactly this tree in a world, so the engine and the core agree by construction.

#include <string>
#include <vector>

#include "graspling/body/arm_spec.hpp"
#include "graspling/physics/descriptions.hpp"

namespace graspling::body {

using physics::Pose;

/// One link of the tree and the joint that attaches it to its parent.
struct Link {
  std::string name;
  int parent = -1;  ///< index of the parent link; -1 for the fixed base
  physics::Shape shape;
  double mass = 0;  ///< kg (0 for the fixed base)
  /// The joint frames (hinge axis = z), in the parent's and this link's body frames; the
  /// joint angle is the rotation of the child frame about the parent frame's z.
  Pose joint_in_parent;
  Pose joint_in_child;
  int dof = -1;  ///< which motor DOF drives this link's hinge; -1 for the base
  /// Goal of this joint = coupling * motor value (1 for the arm joints, max_flexion for digits).
  double coupling = 1.0;
  Range limits;      ///< hinge limits (rad)
  int digit = -1;    ///< index into ArmSpec::digits, -1 for arm links
  int phalanx = -1;  ///< 0 = proximal, within the digit
};

/// The derived, validated tree of an ArmSpec.
class ArmModel {
 public:
  /// Validates the spec (ConfigError naming the field) and derives the tree.
  static ArmModel create(const ArmSpec& spec);

  const ArmSpec& spec() const { return spec_; }
  const std::vector<Link>& links() const { return links_; }
  /// Index of the palm link (its centre is "the hand position").
  int palm() const { return palm_; }
  /// Indices of the links with hinges (every link but the base), in joint order.
  const std::vector<int>& jointed_links() const { return jointed_; }
  /// Indices of the distal phalanx of each digit, in ArmSpec::digits order.
  const std::vector<int>& distal_phalanges() const { return distal_; }

  /// Joint angles (rad, one per jointed link) that realise a motor state.
  std::vector<double> joint_angles(const MotorState& q) const;
  /// World pose of every link for the given joint angles (one per jointed link).
  std::vector<Pose> link_poses(const std::vector<double>& joint_angles) const;
  /// World pose of every link for a motor state.
  std::vector<Pose> link_poses(const MotorState& q) const { return link_poses(joint_angles(q)); }
  /// World pose of one link for a motor state, from its own chain of joints only: the same
  /// value as link_poses(q)[link], to the bit, at a fraction of the cost for the palm.
  Pose link_pose(const MotorState& q, int link) const;
  /// World position of the palm centre (m) for a motor state.
  Vec3 hand_position(const MotorState& q) const;
  /// Throws ConfigError naming the DOF when a motor value is outside its range.
  void check_in_range(const MotorState& q, const char* what = "goal") const;

 private:
  ArmSpec spec_;
  std::vector<Link> links_;
  std::vector<int> jointed_;
  std::vector<int> distal_;
  int palm_ = -1;
};

}  // namespace graspling::body

#include "graspling/body/arm_model.hpp"

#include <cmath>
#include <sstream>

#include "graspling/common/errors.hpp"

namespace graspling::body {

using physics::axis_angle;
using physics::Quat;

namespace {
// Frame orientations whose z axis points along a link's +y, -y or +x axis.
const Quat kZtoY = axis_angle(Vec3::UnitX(), -M_PI / 2);
const Quat kZtoMinusY = axis_angle(Vec3::UnitX(), M_PI / 2);
const Quat kZtoX = axis_angle(Vec3::UnitY(), M_PI / 2);

Pose frame(const Vec3& p, const Quat& q) {
  return {p, q};
}

// rad beyond each end of a digit joint's driven range before its hard stop.
constexpr double kDigitStopMargin = 0.1;

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

ArmModel ArmModel::create(const ArmSpec& spec) {
  validate(spec);
  ArmModel m;
  m.spec_ = spec;
  auto& L = m.links_;
  const ArmSpec& s = spec;

  Link base;
  base.name = "base";
  base.shape = physics::Sphere{s.shoulder_link_radius};
  L.push_back(base);

  // Shoulder yaw: about the world z axis through the shoulder.
  Link shoulder;
  shoulder.name = "shoulder";
  shoulder.parent = 0;
  shoulder.shape = physics::Sphere{s.shoulder_link_radius};
  shoulder.mass = s.shoulder_link_mass;
  shoulder.dof = int(Dof::shoulder_yaw);
  shoulder.limits = s.ranges[0];
  L.push_back(shoulder);

  // Shoulder pitch: about the shoulder link's y; positive pitches the arm down.
  const double l1 = s.upper_arm.length, l2 = s.forearm.length;
  Link upper;
  upper.name = "upper_arm";
  upper.parent = 1;
  upper.shape = physics::Capsule{s.upper_arm.radius, l1};
  upper.mass = s.upper_arm.mass;
  upper.joint_in_parent = frame(Vec3::Zero(), kZtoY);
  upper.joint_in_child = frame({-l1 / 2, 0, 0}, kZtoY);
  upper.dof = int(Dof::shoulder_pitch);
  upper.limits = s.ranges[1];
  L.push_back(upper);

  // Elbow: about -y, so positive flexion raises the forearm relative to the upper arm.
  Link fore;
  fore.name = "forearm";
  fore.parent = 2;
  fore.shape = physics::Capsule{s.forearm.radius, l2};
  fore.mass = s.forearm.mass;
  fore.joint_in_parent = frame({l1 / 2, 0, 0}, kZtoMinusY);
  fore.joint_in_child = frame({-l2 / 2, 0, 0}, kZtoMinusY);
  fore.dof = int(Dof::elbow);
  fore.limits = s.ranges[2];
  L.push_back(fore);

  // Forearm twist: about the forearm's long axis, at the wrist.
  const Vec3 ph = s.palm_half_extents;
  Link palm;
  palm.name = "palm";
  palm.parent = 3;
  palm.shape = physics::Box{ph};
  palm.mass = s.palm_mass;
  palm.joint_in_parent = frame({l2 / 2, 0, 0}, kZtoX);
  palm.joint_in_child = frame({-ph.x(), 0, 0}, kZtoX);
  palm.dof = int(Dof::forearm_twist);
  palm.limits = s.ranges[3];
  L.push_back(palm);
  m.palm_ = 4;

  for (std::size_t d = 0; d < s.digits.size(); ++d) {
    const DigitSpec& g = s.digits[d];
    const double pl = g.phalanx_length;
    const Quat mount = axis_angle(Vec3::UnitY(), g.mount_pitch);
    const Quat curl = g.curl_direction > 0 ? kZtoY : kZtoMinusY;
    int parent = m.palm_;
    for (int k = 0; k < g.phalanges; ++k) {
      Link ph_link;
      ph_link.name = g.name + "_" + std::to_string(k);
      ph_link.parent = parent;
      ph_link.shape = physics::Box{Vec3(pl / 2, g.phalanx_width / 2, g.phalanx_thickness / 2)};
      ph_link.mass = g.phalanx_mass;
      if (k == 0)
        ph_link.joint_in_parent = frame(g.mount_position, mount * curl);
      else
        ph_link.joint_in_parent = frame({pl / 2, 0, 0}, curl);
      ph_link.joint_in_child = frame({-pl / 2, 0, 0}, curl);
      ph_link.dof = int(Dof::closure);
      ph_link.coupling = g.max_flexion;
      // The stops sit a little outside the closure's range, so that an open (0) or fully
      // closed (1) goal is reached without pressing a digit into its stop.
      ph_link.limits = {-kDigitStopMargin, g.max_flexion + kDigitStopMargin};
      ph_link.digit = int(d);
      ph_link.phalanx = k;
      L.push_back(ph_link);
      parent = int(L.size()) - 1;
    }
    m.distal_.push_back(parent);
  }
  for (int i = 1; i < int(L.size()); ++i) m.jointed_.push_back(i);
  return m;
}

std::vector<double> ArmModel::joint_angles(const MotorState& q) const {
  std::vector<double> a;
  a.reserve(jointed_.size());
  for (int i : jointed_) a.push_back(links_[i].coupling * q[links_[i].dof]);
  return a;
}

std::vector<Pose> ArmModel::link_poses(const std::vector<double>& angles) const {
  if (angles.size() != jointed_.size())
    throw ConfigError("joint_angles", "expected " + std::to_string(jointed_.size()) + " angles");
  std::vector<Pose> poses(links_.size());
  poses[0] = {spec_.shoulder_position, Quat::Identity()};
  for (std::size_t j = 0; j < jointed_.size(); ++j) {
    const Link& l = links_[jointed_[j]];
    const Pose rot{Vec3::Zero(), axis_angle(Vec3::UnitZ(), angles[j])};
    poses[jointed_[j]] = poses[l.parent] * l.joint_in_parent * rot * l.joint_in_child.inverse();
  }
  return poses;
}

Pose ArmModel::link_pose(const MotorState& q, int link) const {
  if (link < 0 || link >= int(links_.size()))
    throw ConfigError("link", "must be in [0, " + std::to_string(links_.size()) + "), got " +
                                  std::to_string(link));
  int chain[64];  // the link and its ancestors, up to the base's child
  int n = 0;
  for (int i = link; i > 0; i = links_[i].parent) {
    if (n == 64) throw ConfigError("link", "lies more than 64 joints from the base");
    chain[n++] = i;
  }
  Pose pose{spec_.shoulder_position, Quat::Identity()};
  for (int k = n - 1; k >= 0; --k) {  // as link_poses: parent * joint frame * rotation * ...
    const Link& l = links_[chain[k]];
    const Pose rot{Vec3::Zero(), axis_angle(Vec3::UnitZ(), l.coupling * q[l.dof])};
    pose = pose * l.joint_in_parent * rot * l.joint_in_child.inverse();
  }
  return pose;
}

Vec3 ArmModel::hand_position(const MotorState& q) const {
  return link_pose(q, palm_).position;
}

void ArmModel::check_in_range(const MotorState& q, const char* what) const {
  for (int k = 0; k < kDofs; ++k) {
    const Range& r = spec_.ranges[k];
    if (!std::isfinite(q[k]) || !r.contains(q[k]))
      throw ConfigError(std::string(what) + "[" + std::to_string(k) + "] (" + dof_name(k) + ")",
                        "must be in [" + num(r.lower) + ", " + num(r.upper) + "]" +
                            (k < 4 ? " rad" : "") + ", got " + num(q[k]));
  }
}

}  // namespace graspling::body

// 6-DOF spring-dampers as soft ODE constraint rows, integrated implicitly by the solver.
//
// A soft row with ERP and CFM is an implicit spring-damper (docs/engine_notes.md #1): the solver
// finds the row force lambda = (rhs - J v')/CFM together with the new velocity v', and ODE
// then moves the bodies by h v'. ODE's own recipe, ERP = h k/(h k + c) and
// CFM = 1/(h k + c), makes that lambda = -k (x + h v') - c v': backward Euler, stable for
// any stiffness and step, but it damps what has no damping (a 20 rad/s oscillation at 1 ms
// loses 30% of its amplitude in 2 s). Each row here gets instead
//   lambda = -k (x + h (theta v' - (theta - eps) v)) - c v',   theta = (1 + eps)^2 / 4,
// where v is the row's rate at the start of the step. eps = 0 is the average-acceleration
// (Newmark beta = 1/4) form, which conserves an undamped oscillation's energy; eps = 1 is
// ODE's backward Euler. Every eps in [0, 1] is unconditionally stable; the smaller it is,
// the larger the transient overshoot of modes with omega h >> 1 (up to omega h / 2 times the
// start at eps = 0). So eps is set per row from the row's own omega h = h sqrt(k / m_eff)
// (m_eff: the pair's effective mass along the row), eps = min(1, 2 (omega h)^2): the
// numerical damping ratio is then (omega h)^3, so the contract's 40 rad/s spring at 1 ms
// keeps 99% of its amplitude over 4 s, while a fast row (omega h >= 0.7: pad cubes at large
// steps) is backward Euler, and modes up to 3x faster than a row's estimate (a lattice of
// pads) overshoot their start by at most 0.2%. c stays implicit.
// In ODE terms: CFM = 1/K, ERP = h k/K with K = theta h k + c, and the position error fed
// to the row is x - (theta - eps) h v, refreshed before every step.
//
// Linear axes: ODE's linear motor cannot hold a position (it has no measured position, so
// its stops never engage) and applies its force between the bodies' centres, so each sprung
// axis is a dJointTypeDBall distance row instead: from b's frame origin to a point kLever
// along the axis of a's frame. Its force acts along the axis (to within displacement/kLever,
// kLever = 100 m) through b's frame origin, with the right lever arms on both bodies; its target
// distance is refreshed each step so the row sees the exact displacement along the axis (a distance
// alone would add a second-order term that couples axes).
// Angular axes: one dJointTypeAMotor in user mode with three axes along a's frame, fed the
// rotation vector of b's frame relative to a's each step, with stops lo = hi = 0: hard
// rows for lock_rotation, soft rows (as above) for angular stiffness/damping, none for free
// axes.

#include <algorithm>
#include <cmath>

#include "ode_settings.hpp"
#include "ode_world.hpp"

namespace graspling::ode {

namespace {

/// Distance (m) from b's anchor to the far anchor on a's axis. The row's direction tilts by
/// displacement/kLever, which leaks a fraction d/kLever of one axis's force into the others
/// (at 1 m that made the contract's 40 and 160 N/m axes, a 1:2 frequency ratio, trade 10% of
/// their amplitude in 4 s). At 100 m the leak is 1e-4 at 1 cm, and double precision still
/// resolves the 100 m row to 1e-14 m.
constexpr double kLever = 100.0;

struct SoftRow {
  double erp = 0, cfm = 0;
  double lag = 0;  // (theta - eps) h: the position error fed to ODE is x - lag * rate
};

/// The row of a spring k (N/m or N m/rad), damper c, on a pair whose effective inverse mass
/// (or inertia) along the row is `inv_mass`, at step h (see the top of this file).
SoftRow soft_row(double k, double c, double inv_mass, double h) {
  const double omega_h = h * std::sqrt(k * inv_mass);
  const double eps = std::min(1.0, 2 * omega_h * omega_h);
  const double theta = (1 + eps) * (1 + eps) / 4;
  const double K = theta * h * k + c;
  return {h * k / K, 1.0 / K, (theta - eps) * h};
}

}  // namespace

double OdeWorld::inverse_mass(std::uint32_t slot, const Vec3& point, const Vec3& dir,
                              bool angular) const {
  const Body& b = bodies_[slot];
  if (!b.body || b.motion != physics::MotionType::dynamic) return 0;
  const Pose p = body_pose(b.body);
  const Mat3 R = p.orientation.toRotationMatrix();
  const Mat3 inv_I = R * b.inertia.inverse() * R.transpose();
  const Vec3 u = angular ? dir : Vec3((point - p.position).cross(dir));
  return (angular ? 0.0 : 1.0 / b.mass) + u.dot(inv_I * u);
}

void OdeWorld::do_add_spring(std::uint32_t slot, const physics::SpringDesc& d) {
  if (slot >= springs_.size()) springs_.resize(slot + 1);
  Spring& s = springs_[slot];
  s = Spring{};
  s.a = d.a.index;
  s.b = d.b.index;
  s.desc = d;
  if (!d.collide_connected) add_connection(s.a, s.b, +1);
  build_spring(slot);
  s.alive = true;
}

void OdeWorld::build_spring(std::uint32_t slot) {
  Spring& s = springs_[slot];
  const physics::SpringDesc& d = s.desc;
  dBodyID a = bodies_[s.a].body;
  dBodyID b = bodies_[s.b].body;
  if (!a && !b) return;
  const double h = config().time_step;
  const Pose frame_a = pose_of(s.a) * d.frame_in_a;
  const Vec3 anchor_b = pose_of(s.b).transform_point(d.frame_in_b.position);
  const Mat3 axes = frame_a.orientation.toRotationMatrix();

  for (int i = 0; i < 3; ++i) {
    const double k = d.linear_stiffness[i], c = d.linear_damping[i];
    s.linear_sprung[i] = k > 0;
    if (!(k > 0 || c > 0)) continue;
    dJointID j = dJointCreateDBall(world_, nullptr);
    const Vec3 far = frame_a.position + kLever * axes.col(i);
    // ODE's body1 must exist; the row is symmetric, so either order is the same spring.
    const Vec3& p1 = b ? anchor_b : far;
    const Vec3& p2 = b ? far : anchor_b;
    if (b)
      dJointAttach(j, b, a);
    else
      dJointAttach(j, a, nullptr);
    dJointSetDBallAnchor1(j, p1.x(), p1.y(), p1.z());
    dJointSetDBallAnchor2(j, p2.x(), p2.y(), p2.z());
    dJointSetDBallDistance(j, kLever);
    const Vec3 u = axes.col(i);
    const double inv_m =
        inverse_mass(s.a, frame_a.position, u, false) + inverse_mass(s.b, anchor_b, u, false);
    const SoftRow row = soft_row(k, c, inv_m, h);
    dJointSetDBallParam(j, dParamERP, row.erp);
    dJointSetDBallParam(j, dParamCFM, row.cfm);
    s.linear[i] = j;
    s.linear_lag[i] = row.lag;
  }

  const bool sprung =
      (d.angular_stiffness.array() > 0).any() || (d.angular_damping.array() > 0).any();
  if (!d.lock_rotation && !sprung) return;
  dJointID j = dJointCreateAMotor(world_, nullptr);
  s.angular_node0_is_b = b != nullptr;
  if (b)
    dJointAttach(j, b, a);
  else
    dJointAttach(j, a, nullptr);
  dJointSetAMotorMode(j, dAMotorUser);
  dJointSetAMotorNumAxes(j, 3);
  for (int i = 0; i < 3; ++i) {
    const int group = dParamGroup * i;
    const Vec3 ax = axes.col(i);
    dJointSetAMotorAxis(j, i, 0, ax.x(), ax.y(), ax.z());
    s.angular_lag[i] = 0;
    SoftRow row;
    if (d.lock_rotation) {
      row = {settings::kWorldErp, settings::kWorldCfm, 0.0};
    } else if (d.angular_stiffness[i] > 0 || d.angular_damping[i] > 0) {
      const double inv_I =
          inverse_mass(s.a, Vec3::Zero(), ax, true) + inverse_mass(s.b, Vec3::Zero(), ax, true);
      row = soft_row(d.angular_stiffness[i], d.angular_damping[i], inv_I, h);
      if (d.angular_stiffness[i] > 0) s.angular_lag[i] = row.lag;
    } else {
      continue;  // a free axis: stops stay at -inf..inf, so ODE adds no row
    }
    dJointSetAMotorParam(j, group + dParamLoStop, 0);
    dJointSetAMotorParam(j, group + dParamHiStop, 0);
    dJointSetAMotorParam(j, group + dParamStopERP, row.erp);
    dJointSetAMotorParam(j, group + dParamStopCFM, row.cfm);
  }
  s.angular = j;
}

void OdeWorld::destroy_spring_objects(Spring& s) {
  for (dJointID& j : s.linear) {
    if (j) dJointDestroy(j);
    j = nullptr;
  }
  if (s.angular) dJointDestroy(s.angular);
  s.angular = nullptr;
}

void OdeWorld::do_remove_spring(std::uint32_t slot) {
  Spring& s = springs_[slot];
  destroy_spring_objects(s);
  if (!s.desc.collide_connected) add_connection(s.a, s.b, -1);
  s = Spring{};
}

void OdeWorld::update_springs() {
  for (Spring& s : springs_) {
    if (!s.alive || (!s.angular && !s.linear[0] && !s.linear[1] && !s.linear[2])) continue;
    const Pose frame_a = pose_of(s.a) * s.desc.frame_in_a;
    const Pose frame_b = pose_of(s.b) * s.desc.frame_in_b;
    const Mat3 axes = frame_a.orientation.toRotationMatrix();

    for (int i = 0; i < 3; ++i) {
      if (!s.linear[i] || !s.linear_sprung[i]) continue;  // pure dampers need no target
      // The row's coordinate is its length: it grows as b moves away from the far anchor,
      // i.e. along -axis. ODE feeds erp/h (target - length) to the row; the target makes
      // that the exact displacement along the axis, minus the lag term.
      const Vec3 far = frame_a.position + kLever * axes.col(i);
      const Vec3 r = frame_b.position - far;
      const double length = r.norm();
      const double x = -(frame_b.position - frame_a.position).dot(axes.col(i));
      const double rate =
          r.dot(point_velocity(s.b, frame_b.position) - point_velocity(s.a, far)) / length;
      dJointSetDBallDistance(s.linear[i], length - x + s.linear_lag[i] * rate);
    }

    if (!s.angular) continue;
    // Rotation of b's frame relative to a's, in a's axes; ODE's row i constrains
    // (w1 - w2).axis_i, where body1 is b (sign +1) or, when b is static, a (sign -1).
    const Vec3 theta = rotation_vector(frame_a.orientation.conjugate() * frame_b.orientation);
    const double sign = s.angular_node0_is_b ? 1.0 : -1.0;
    Vec3 wa = Vec3::Zero(), wb = Vec3::Zero();
    if (dBodyID a = bodies_[s.a].body) wa = to_vec(dBodyGetAngularVel(a));
    if (dBodyID b = bodies_[s.b].body) wb = to_vec(dBodyGetAngularVel(b));
    for (int i = 0; i < 3; ++i) {
      const Vec3 ax = axes.col(i);
      dJointSetAMotorAxis(s.angular, i, 0, ax.x(), ax.y(), ax.z());
      const double angle = sign * (theta[i] - s.angular_lag[i] * (wb - wa).dot(ax));
      dJointSetAMotorAngle(s.angular, i, angle);
    }
  }
}

}  // namespace graspling::ode

// The raw ODE reference scene: the bodies, hinges and springs of a RawSceneDesc built and
// stepped with plain ODE calls (dBody, dGeom, dJointHinge, dJointDBall, dJointAMotor,
// dWorldQuickStep), no graspling World in between. It uses the ODE backend's settings
// (backends/ode/src/ode_settings.hpp, included so the two cannot drift apart): the same
// iterations, SOR factor, world and stop ERP/CFM, soft contact ERP/CFM, surface layer and
// correcting velocity, the collision space, the core's mass and full inertia through
// dMassSetParameters, capsules and cylinders turned onto the body x axis, damping as a
// per-step scale, friction sqrt(fa fb), restitution max, contacts with feedback, the AND rule
// of collision filtering and no collision across a hinge or spring. Torques go through
// dJointAddHingeTorque every step, as in the backend.
//
// Springs are the backend's rows (backends/ode/src/ode_springs.cpp): per sprung linear axis a
// DBall distance row to a far anchor along the axis, per spring with locked or sprung rotation
// one user-mode AMotor, each row's ERP/CFM from the same implicit-Newmark recipe. ODE cannot
// hold such a row at a displacement by itself: the DBall distance and the AMotor's axes and
// angles must be fed each step, so this scene does that work too (the engine-necessary part
// of a spring on ODE), straight from the ODE bodies.
//
// What a plain ODE program does not do, and this scene does not either unless
// RawSceneDesc::match_backend asks for it: measure hinge angles from the body orientations
// (here dJointGetHingeAngle/Rate, zeroed where the joint frames coincide as in the backend),
// put the stops on an angular motor fed that measured angle (here the hinge's own stops, same
// limits and stop ERP/CFM), and turn each contact's first friction direction along the
// predicted slip (here ODE's own directions). Nor does it, ever: lock around the dRand seed
// (the per-world seed itself is swapped in, so both shuffle rows alike), probe points for
// single-point colliders, and the overflow and runaway checks. Away from the stops and
// contacts it steps the arm and pads bit-identically to the backend; ODE's angle differs from
// the backend's twist angle by a hinge's off-axis error, to first order near zero angle (4e-4
// rad on the open fingers in the first steps), and at a stop that difference changes the
// step. In closed loop with the same PID both reach the same pose to 1e-4 rad (in contact,
// where the friction directions differ, to 1e-3 rad). With match_backend, the padded hand
// steps bit-identically to the backend, in contact too (its box-cylinder contacts have two
// points per pair, so no probes).

#include <ode/ode.h>

#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <unordered_set>
#include <vector>

#include "../../backends/ode/src/ode_settings.hpp"
#include "raw/raw_scene.hpp"

namespace graspling::bench {

namespace {

namespace settings = ode::settings;
using physics::Mat3;
using physics::MotionType;
using physics::Pose;
using physics::Vec3;

void place(dBodyID b, const Pose& p) {
  const physics::Quat& q = p.orientation;
  const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
  dBodySetPosition(b, p.position.x(), p.position.y(), p.position.z());
  dBodySetQuaternion(b, dq);
}

Pose pose_of(dBodyID b) {
  const dReal* p = dBodyGetPosition(b);
  const dReal* q = dBodyGetQuaternion(b);
  return {Vec3(p[0], p[1], p[2]), physics::Quat(q[0], q[1], q[2], q[3])};
}

void to_ode(const Mat3& m, dMatrix3 out) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[4 * r + c] = m(r, c);
    out[4 * r + 3] = 0;
  }
}

// As the backend's (ode_math.hpp): axis times angle of a unit quaternion, angle in [0, pi].
Vec3 rotation_vector(physics::Quat q) {
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;
  return v * (2.0 * std::atan2(s, q.w()) / s);
}

// The backend's spring rows (ode_springs.cpp): the far anchor of a DBall row sits kLever m
// along the axis, and a row of stiffness k, damping c on a pair of effective inverse mass
// `inv_mass` gets ERP h k/K, CFM 1/K, K = theta h k + c, and a position lag (theta - eps) h,
// eps = min(1, 2 (omega h)^2), theta = (1 + eps)^2 / 4.
constexpr double kLever = 100.0;

struct SoftRow {
  double erp = 0, cfm = 0, lag = 0;
};

SoftRow soft_row(double k, double c, double inv_mass, double h) {
  const double omega_h = h * std::sqrt(k * inv_mass);
  const double eps = std::min(1.0, 2 * omega_h * omega_h);
  const double theta = (1 + eps) * (1 + eps) / 4;
  const double K = theta * h * k + c;
  return {h * k / K, 1.0 / K, (theta - eps) * h};
}

dGeomID make_geom(dSpaceID space, const physics::Shape& shape, bool& along_x) {
  along_x = false;
  if (const auto* b = std::get_if<physics::Box>(&shape))
    return dCreateBox(space, 2 * b->half_extents.x(), 2 * b->half_extents.y(),
                      2 * b->half_extents.z());
  if (const auto* s = std::get_if<physics::Sphere>(&shape)) return dCreateSphere(space, s->radius);
  along_x = true;
  if (const auto* c = std::get_if<physics::Capsule>(&shape))
    return dCreateCapsule(space, c->radius, c->length);
  if (const auto* y = std::get_if<physics::Cylinder>(&shape))
    return dCreateCylinder(space, y->radius, y->length);
  throw std::runtime_error("raw ODE scene: convex hull shapes are not supported");
}

class OdeRawScene final : public RawScene {
 public:
  explicit OdeRawScene(const RawSceneDesc& desc)
      : config_(desc.config), match_backend_(desc.match_backend) {
    static std::once_flag once;
    std::call_once(once, [] { dInitODE2(0); });
    dAllocateODEDataForThread(dAllocateMaskAll);
    world_ = dWorldCreate();
    const Vec3& g = config_.gravity;
    dWorldSetGravity(world_, g.x(), g.y(), g.z());
    dWorldSetERP(world_, settings::kWorldErp);
    dWorldSetCFM(world_, settings::kWorldCfm);
    dWorldSetQuickStepNumIterations(world_, config_.solver_iterations);
    dWorldSetQuickStepW(world_, settings::kQuickStepW);
    dWorldSetAutoDisableFlag(world_, 0);
    dWorldSetContactSurfaceLayer(world_, settings::kContactSurfaceLayer);
    dWorldSetContactMaxCorrectingVel(world_, settings::kContactMaxCorrectingVel);
    space_ = settings::create_space();
    contacts_ = dJointGroupCreate(0);
    const double h = config_.time_step, hk = h * settings::kContactStiffness;
    contact_erp_ = hk / (hk + settings::kContactDamping);
    contact_cfm_ = 1.0 / (hk + settings::kContactDamping);

    Mat3 z_to_x;
    z_to_x << 0, 0, 1, 0, 1, 0, -1, 0, 0;
    for (std::size_t i = 0; i < desc.bodies.size(); ++i) {
      const RawBody& rb = desc.bodies[i];
      const physics::BodyDesc& d = rb.desc;
      Body b;
      bool along_x;
      b.geom = make_geom(space_, d.shape, along_x);
      dGeomSetData(b.geom, reinterpret_cast<void*>(std::uintptr_t(i)));
      dGeomSetCategoryBits(b.geom, d.collision_group);
      dGeomSetCollideBits(b.geom, d.collision_mask);
      b.group = d.collision_group;
      b.mask = d.collision_mask;
      b.friction = d.friction;
      b.restitution = d.restitution;
      b.mass = rb.mass;
      b.inertia = rb.inertia;
      const Mat3 shape_rot = along_x ? z_to_x : Mat3::Identity();
      if (d.motion == MotionType::fixed) {
        dMatrix3 R;
        to_ode(Mat3(d.pose.orientation.toRotationMatrix() * shape_rot), R);
        dGeomSetPosition(b.geom, d.pose.position.x(), d.pose.position.y(), d.pose.position.z());
        dGeomSetRotation(b.geom, R);
        static_poses_.push_back(d.pose);
      } else {
        b.body = dBodyCreate(world_);
        place(b.body, d.pose);
        b.dynamic = d.motion == MotionType::dynamic;
        if (b.dynamic) {
          const Mat3& I = rb.inertia;
          dMass m;
          dMassSetParameters(&m, rb.mass, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2),
                             I(1, 2));
          dBodySetMass(b.body, &m);
        } else {
          dBodySetKinematic(b.body);
        }
        dBodySetLinearVel(b.body, d.linear_velocity.x(), d.linear_velocity.y(),
                          d.linear_velocity.z());
        dBodySetAngularVel(b.body, d.angular_velocity.x(), d.angular_velocity.y(),
                           d.angular_velocity.z());
        dBodySetLinearDampingThreshold(b.body, 0);
        dBodySetAngularDampingThreshold(b.body, 0);
        dBodySetLinearDamping(b.body, 1 - std::exp(-d.linear_damping * h));
        dBodySetAngularDamping(b.body, 1 - std::exp(-d.angular_damping * h));
        dBodySetAutoDisableFlag(b.body, 0);
        dGeomSetBody(b.geom, b.body);
        if (along_x) {
          dMatrix3 R;
          to_ode(shape_rot, R);
          dGeomSetOffsetRotation(b.geom, R);
        }
        static_poses_.push_back(Pose{});
      }
      bodies_.push_back(b);
    }

    for (const physics::HingeDesc& hd : desc.hinges) {
      const std::uint32_t p = hd.parent.index, c = hd.child.index;
      if (!hd.collide_connected) no_collide_.insert(key(p, c));
      dBodyID parent = bodies_[p].body, child = bodies_[c].body;
      if (!parent && !child) {  // two static bodies: nothing to join
        hinges_.push_back(nullptr);
        twist_hinges_.push_back({nullptr, nullptr, p, c, hd.frame_in_parent, hd.frame_in_child});
        continue;
      }
      // ODE's angle is zero where the axis is set: set it with the movable body where the
      // two joint frames coincide, then put that body back.
      const Pose parent_pose = parent ? pose_of(parent) : static_poses_[p];
      const Pose child_pose = child ? pose_of(child) : static_poses_[c];
      dJointID j = dJointCreateHinge(world_, nullptr);
      Pose frame;
      Vec3 axis;
      if (child) {
        frame = parent_pose * hd.frame_in_parent;
        place(child, frame * hd.frame_in_child.inverse());
        dJointAttach(j, child, parent);
        axis = frame.orientation * Vec3::UnitZ();
      } else {
        frame = child_pose * hd.frame_in_child;
        place(parent, frame * hd.frame_in_parent.inverse());
        dJointAttach(j, parent, nullptr);
        axis = -(frame.orientation * Vec3::UnitZ());
      }
      dJointSetHingeAnchor(j, frame.position.x(), frame.position.y(), frame.position.z());
      dJointSetHingeAxis(j, axis.x(), axis.y(), axis.z());
      Hinge hinge{j, nullptr, p, c, hd.frame_in_parent, hd.frame_in_child};
      if (hd.limited && match_backend_) {
        // The backend's stops (ode_joints.cpp): a one-axis user-mode angular motor about the
        // hinge axis, fixed in body1, made while the frames coincide, fed the twist angle.
        hinge.limit = dJointCreateAMotor(world_, nullptr);
        if (child)
          dJointAttach(hinge.limit, child, parent);
        else
          dJointAttach(hinge.limit, parent, nullptr);
        dJointSetAMotorMode(hinge.limit, dAMotorUser);
        dJointSetAMotorNumAxes(hinge.limit, 1);
        dJointSetAMotorAxis(hinge.limit, 0, 1, axis.x(), axis.y(), axis.z());
        dJointSetAMotorParam(hinge.limit, dParamLoStop, hd.lower);
        dJointSetAMotorParam(hinge.limit, dParamHiStop, hd.upper);
        dJointSetAMotorParam(hinge.limit, dParamStopERP, settings::kStopErp);
        dJointSetAMotorParam(hinge.limit, dParamStopCFM, settings::kStopCfm);
      } else if (hd.limited) {
        dJointSetHingeParam(j, dParamLoStop, hd.lower);
        dJointSetHingeParam(j, dParamHiStop, hd.upper);
        dJointSetHingeParam(j, dParamStopERP, settings::kStopErp);
        dJointSetHingeParam(j, dParamStopCFM, settings::kStopCfm);
      }
      if (child)
        place(child, child_pose);
      else
        place(parent, parent_pose);
      hinges_.push_back(j);
      twist_hinges_.push_back(hinge);
    }
    for (const physics::SpringDesc& sd : desc.springs) add_spring(sd);
    for (const auto& [a, b] : desc.disabled_pairs) no_collide_.insert(key(a, b));
    geoms_.resize(std::size_t(config_.max_contacts_per_pair));
  }

  ~OdeRawScene() override {
    dJointGroupDestroy(contacts_);
    dSpaceDestroy(space_);
    dWorldDestroy(world_);
  }

  void step(std::span<const double> torques) override {
    dJointGroupEmpty(contacts_);
    feedback_.clear();
    for (std::size_t i = 0; i < hinges_.size(); ++i)
      if (hinges_[i] && torques[i] != 0) dJointAddHingeTorque(hinges_[i], torques[i]);
    if (match_backend_)
      for (const Hinge& h : twist_hinges_)
        if (h.limit) {
          double angle, rate;
          twist_state(h, angle, rate);
          dJointSetAMotorAngle(h.limit, 0, angle);
        }
    update_springs();
    pending_.clear();
    dSpaceCollide(space_, this, &OdeRawScene::near_callback);
    feedback_.resize(pending_.size());
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      dJointID c = dJointCreateContact(world_, contacts_, &pending_[i].contact);
      dJointAttach(c, pending_[i].b1, pending_[i].b2);
      dJointSetFeedback(c, &feedback_[i]);
    }
    // The backend's per-world seed for quickstep's row shuffling, so both shuffle alike.
    dRandSetSeed(seed_);
    dWorldQuickStep(world_, config_.time_step);
    seed_ = dRandGetSeed();
  }

  void read_poses(std::vector<Pose>& poses) const override {
    poses.resize(bodies_.size());
    for (std::size_t i = 0; i < bodies_.size(); ++i) poses[i] = pose(std::uint32_t(i));
  }

  void read(std::vector<double>& angles, std::vector<double>& rates) const override {
    angles.resize(hinges_.size());
    rates.resize(hinges_.size());
    for (std::size_t i = 0; i < hinges_.size(); ++i) {
      if (match_backend_) {
        twist_state(twist_hinges_[i], angles[i], rates[i]);
        continue;
      }
      angles[i] = hinges_[i] ? dJointGetHingeAngle(hinges_[i]) : 0.0;
      rates[i] = hinges_[i] ? dJointGetHingeAngleRate(hinges_[i]) : 0.0;
    }
  }

 private:
  struct Body {
    dBodyID body = nullptr;
    dGeomID geom = nullptr;
    bool dynamic = false;
    std::uint32_t group = 0, mask = 0;
    double friction = 0, restitution = 0;
    double mass = 0;
    Mat3 inertia = Mat3::Zero();
  };
  struct Spring {
    std::uint32_t a = 0, b = 0;
    Pose frame_in_a, frame_in_b;
    std::array<dJointID, 3> linear{nullptr, nullptr, nullptr};  // DBall row per damped axis
    std::array<bool, 3> linear_sprung{false, false, false};     // k > 0: fed a target
    std::array<double, 3> linear_lag{0, 0, 0};
    dJointID angular = nullptr;  // AMotor of a locked or sprung rotation
    std::array<double, 3> angular_lag{0, 0, 0};
    bool angular_node0_is_b = true;
  };

  struct Hinge {
    dJointID joint = nullptr;  // null between two static bodies
    dJointID limit = nullptr;  // the stop motor (match_backend)
    std::uint32_t parent = 0, child = 0;
    Pose frame_in_parent, frame_in_child;
  };

  // The contract's angle and rate of a hinge from the bodies, as the backend's hinge_state:
  // the twist of the child frame about the parent frame's z.
  void twist_state(const Hinge& h, double& angle, double& rate) const {
    const physics::Quat qp = pose(h.parent).orientation * h.frame_in_parent.orientation;
    const physics::Quat qc = pose(h.child).orientation * h.frame_in_child.orientation;
    const physics::Quat rel = qp.conjugate() * qc;
    angle = 2.0 * std::atan2(rel.z(), rel.w());
    if (angle > M_PI) angle -= 2 * M_PI;
    if (angle <= -M_PI) angle += 2 * M_PI;
    const Vec3 axis = qp * Vec3::UnitZ();
    Vec3 wp = Vec3::Zero(), wc = Vec3::Zero();
    if (dBodyID b = bodies_[h.parent].body) wp = Vec3(dBodyGetAngularVel(b));
    if (dBodyID b = bodies_[h.child].body) wc = Vec3(dBodyGetAngularVel(b));
    rate = (wc - wp).dot(axis);
  }

  // As the backend's collide_pair: the contact's first friction direction along the slip the
  // two bodies' points would have after this step without contacts (gravity and the forces
  // so far included), so that sliding friction is mu N along the slip.
  void friction_along_slip(dContact& c, const Body& a, const Body& b) const {
    const double h = config_.time_step;
    const Vec3 p(c.geom.pos[0], c.geom.pos[1], c.geom.pos[2]);
    const Vec3 normal(c.geom.normal[0], c.geom.normal[1], c.geom.normal[2]);
    auto predicted = [&](const Body& body) {
      if (!body.body) return Vec3(Vec3::Zero());
      dVector3 v;
      dBodyGetPointVel(body.body, p.x(), p.y(), p.z(), v);
      Vec3 out(v[0], v[1], v[2]);
      if (body.dynamic) out += h * (config_.gravity + Vec3(dBodyGetForce(body.body)) / body.mass);
      return out;
    };
    Vec3 slip = predicted(a) - predicted(b);
    slip -= slip.dot(normal) * normal;
    const double s = slip.norm();
    if (!(s > 1e-9)) return;
    slip /= s;
    c.surface.mode |= dContactFDir1;
    c.fdir1[0] = slip.x();
    c.fdir1[1] = slip.y();
    c.fdir1[2] = slip.z();
  }

  Pose pose(std::uint32_t i) const {
    return bodies_[i].body ? pose_of(bodies_[i].body) : static_poses_[i];
  }
  Vec3 point_velocity(std::uint32_t i, const Vec3& p) const {
    if (!bodies_[i].body) return Vec3::Zero();
    dVector3 v;
    dBodyGetPointVel(bodies_[i].body, p.x(), p.y(), p.z(), v);
    return Vec3(v[0], v[1], v[2]);
  }
  // The inverse effective mass of body i's point pushed along dir (or its inverse effective
  // inertia about dir), 0 unless dynamic: for the rows' ERP/CFM.
  double inverse_mass(std::uint32_t i, const Vec3& point, const Vec3& dir, bool angular) const {
    const Body& b = bodies_[i];
    if (!b.body || !b.dynamic) return 0;
    const Pose p = pose_of(b.body);
    const Mat3 R = p.orientation.toRotationMatrix();
    const Mat3 inv_I = R * b.inertia.inverse() * R.transpose();
    const Vec3 u = angular ? dir : Vec3((point - p.position).cross(dir));
    return (angular ? 0.0 : 1.0 / b.mass) + u.dot(inv_I * u);
  }

  void add_spring(const physics::SpringDesc& d) {
    Spring s;
    s.a = d.a.index;
    s.b = d.b.index;
    s.frame_in_a = d.frame_in_a;
    s.frame_in_b = d.frame_in_b;
    if (!d.collide_connected) no_collide_.insert(key(s.a, s.b));
    dBodyID a = bodies_[s.a].body, b = bodies_[s.b].body;
    if (!a && !b) return;  // two static bodies: nothing to spring
    const double h = config_.time_step;
    const Pose frame_a = pose(s.a) * d.frame_in_a;
    const Vec3 anchor_b = pose(s.b).transform_point(d.frame_in_b.position);
    const Mat3 axes = frame_a.orientation.toRotationMatrix();
    for (int i = 0; i < 3; ++i) {
      const double k = d.linear_stiffness[i], c = d.linear_damping[i];
      s.linear_sprung[i] = k > 0;
      if (!(k > 0 || c > 0)) continue;
      // From b's anchor to a point kLever along a's axis i; ODE's body1 must exist.
      dJointID j = dJointCreateDBall(world_, nullptr);
      const Vec3 far = frame_a.position + kLever * axes.col(i);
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
    if (d.lock_rotation || sprung) {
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
        SoftRow row;
        if (d.lock_rotation) {
          row = {settings::kWorldErp, settings::kWorldCfm, 0.0};
        } else if (d.angular_stiffness[i] > 0 || d.angular_damping[i] > 0) {
          const double inv_I =
              inverse_mass(s.a, Vec3::Zero(), ax, true) + inverse_mass(s.b, Vec3::Zero(), ax, true);
          row = soft_row(d.angular_stiffness[i], d.angular_damping[i], inv_I, h);
          if (d.angular_stiffness[i] > 0) s.angular_lag[i] = row.lag;
        } else {
          continue;  // a free axis: no stops, no row
        }
        dJointSetAMotorParam(j, group + dParamLoStop, 0);
        dJointSetAMotorParam(j, group + dParamHiStop, 0);
        dJointSetAMotorParam(j, group + dParamStopERP, row.erp);
        dJointSetAMotorParam(j, group + dParamStopCFM, row.cfm);
      }
      s.angular = j;
    }
    springs_.push_back(s);
  }

  // Each spring row's target from the bodies' current state: the exact displacement along the
  // axis (less the Newmark lag) for the DBall rows, the rotation vector of b's frame relative
  // to a's for the AMotor, whose world-frame axes follow a's frame.
  void update_springs() {
    for (Spring& s : springs_) {
      if (!s.angular && !s.linear[0] && !s.linear[1] && !s.linear[2]) continue;
      const Pose frame_a = pose(s.a) * s.frame_in_a;
      const Pose frame_b = pose(s.b) * s.frame_in_b;
      const Mat3 axes = frame_a.orientation.toRotationMatrix();
      for (int i = 0; i < 3; ++i) {
        if (!s.linear[i] || !s.linear_sprung[i]) continue;
        const Vec3 far = frame_a.position + kLever * axes.col(i);
        const Vec3 r = frame_b.position - far;
        const double length = r.norm();
        const double x = -(frame_b.position - frame_a.position).dot(axes.col(i));
        const double rate =
            r.dot(point_velocity(s.b, frame_b.position) - point_velocity(s.a, far)) / length;
        dJointSetDBallDistance(s.linear[i], length - x + s.linear_lag[i] * rate);
      }
      if (!s.angular) continue;
      const Vec3 theta = rotation_vector(frame_a.orientation.conjugate() * frame_b.orientation);
      const double sign = s.angular_node0_is_b ? 1.0 : -1.0;
      Vec3 wa = Vec3::Zero(), wb = Vec3::Zero();
      if (dBodyID a = bodies_[s.a].body) wa = Vec3(dBodyGetAngularVel(a));
      if (dBodyID b = bodies_[s.b].body) wb = Vec3(dBodyGetAngularVel(b));
      for (int i = 0; i < 3; ++i) {
        const Vec3 ax = axes.col(i);
        dJointSetAMotorAxis(s.angular, i, 0, ax.x(), ax.y(), ax.z());
        dJointSetAMotorAngle(s.angular, i,
                             sign * (theta[i] - s.angular_lag[i] * (wb - wa).dot(ax)));
      }
    }
  }
  struct Pending {
    dContact contact;
    dBodyID b1, b2;
  };

  static std::uint64_t key(std::uint32_t a, std::uint32_t b) {
    if (a > b) std::swap(a, b);
    return (std::uint64_t(a) << 32) | b;
  }

  static void near_callback(void* data, dGeomID o1, dGeomID o2) {
    auto* self = static_cast<OdeRawScene*>(data);
    const auto i1 = reinterpret_cast<std::uintptr_t>(dGeomGetData(o1));
    const auto i2 = reinterpret_cast<std::uintptr_t>(dGeomGetData(o2));
    const Body& a = self->bodies_[i1];
    const Body& b = self->bodies_[i2];
    if (!a.dynamic && !b.dynamic) return;
    if (!((a.group & b.mask) && (b.group & a.mask))) return;
    if (self->no_collide_.count(key(std::uint32_t(i1), std::uint32_t(i2)))) return;
    const int n =
        dCollide(o1, o2, int(self->geoms_.size()), self->geoms_.data(), sizeof(dContactGeom));
    for (int i = 0; i < n; ++i) {
      Pending p{};
      p.contact.geom = self->geoms_[std::size_t(i)];
      p.contact.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      p.contact.surface.mu = std::sqrt(a.friction * b.friction);
      p.contact.surface.soft_erp = self->contact_erp_;
      p.contact.surface.soft_cfm = self->contact_cfm_;
      const double bounce = std::max(a.restitution, b.restitution);
      if (bounce > 0) {
        p.contact.surface.mode |= dContactBounce;
        p.contact.surface.bounce = bounce;
        p.contact.surface.bounce_vel = settings::kBounceVelocity;
      }
      if (self->match_backend_) self->friction_along_slip(p.contact, a, b);
      p.b1 = a.body;
      p.b2 = b.body;
      self->pending_.push_back(p);
    }
  }

  physics::WorldConfig config_;
  bool match_backend_ = false;
  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  double contact_erp_ = 0, contact_cfm_ = 0;
  unsigned long seed_ = 0;
  std::vector<Body> bodies_;
  std::vector<Pose> static_poses_;
  std::vector<dJointID> hinges_;
  std::vector<Hinge> twist_hinges_;  // per hinge, for match_backend
  std::vector<Spring> springs_;
  std::unordered_set<std::uint64_t> no_collide_;
  std::vector<dContactGeom> geoms_;
  std::vector<Pending> pending_;
  std::vector<dJointFeedback> feedback_;
};

}  // namespace

std::unique_ptr<RawScene> make_raw_ode_scene(const RawSceneDesc& desc) {
  return std::make_unique<OdeRawScene>(desc);
}

}  // namespace graspling::bench

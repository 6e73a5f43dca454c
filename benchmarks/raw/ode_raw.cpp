// The raw ODE reference scene: the bodies and hinges of a RawSceneDesc built and stepped with
// plain ODE calls (dBody, dGeom, dJointHinge, dWorldQuickStep), no graspling World in between.
// It uses the ODE backend's settings (backends/ode/src/ode_settings.hpp, included so the two
// cannot drift apart): the same iterations, SOR factor, world and stop ERP/CFM, soft contact
// ERP/CFM, surface layer and correcting velocity, hash-space levels, the core's mass and full
// inertia through dMassSetParameters, capsules and cylinders turned onto the body x axis,
// damping as a per-step scale, friction sqrt(fa fb), restitution max, contacts with feedback,
// the AND rule of collision filtering and no collision across a hinge. Torques go through
// dJointAddHingeTorque every step, as in the backend.
//
// What a plain ODE program does not do, and this scene does not either: measure hinge angles
// from the body orientations (here dJointGetHingeAngle/Rate, zeroed where the joint frames
// coincide as in the backend), put the stops on an angular motor fed that measured angle
// (here the hinge's own stops, same limits and stop ERP/CFM), lock around the dRand seed
// (the per-world seed itself is swapped in, so both shuffle rows alike), spring rows,
// friction directions along the predicted slip, and probe points for single-point
// colliders. Away from the stops it steps the arm bit-identically to the backend; ODE's
// angle differs from the backend's twist angle by a hinge's off-axis error, to first order
// near zero angle (4e-4 rad on the open fingers in the first steps). In closed loop with the
// same PID both reach the same pose to 1e-4 rad. The arm scenes it is built for have no
// contacts.

#include <ode/ode.h>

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
  explicit OdeRawScene(const RawSceneDesc& desc) : config_(desc.config) {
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
    space_ = dHashSpaceCreate(nullptr);
    dHashSpaceSetLevels(space_, settings::kHashMinLevel, settings::kHashMaxLevel);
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
      if (hd.limited) {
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
    }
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

  void read(std::vector<double>& angles, std::vector<double>& rates) const override {
    angles.resize(hinges_.size());
    rates.resize(hinges_.size());
    for (std::size_t i = 0; i < hinges_.size(); ++i) {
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
  };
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
      p.b1 = a.body;
      p.b2 = b.body;
      self->pending_.push_back(p);
    }
  }

  physics::WorldConfig config_;
  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  double contact_erp_ = 0, contact_cfm_ = 0;
  unsigned long seed_ = 0;
  std::vector<Body> bodies_;
  std::vector<Pose> static_poses_;
  std::vector<dJointID> hinges_;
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

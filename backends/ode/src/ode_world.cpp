#include "ode_world.hpp"

#include <cmath>

#include "ode_runtime.hpp"
#include "ode_settings.hpp"

namespace graspling::ode {

using physics::MotionType;

namespace {

/// ODE damps by scaling the velocity by (1 - scale) after each step; the contract's damping
/// is a rate per second.
double damping_scale(double per_second, double h) {
  return 1.0 - std::exp(-per_second * h);
}

void set_mass(dBodyID body, double mass, const Mat3& I) {
  // The core's mass and full inertia tensor, never ODE's dMassSetBox & co, so every engine
  // integrates the same numbers (docs/engine_notes.md #6). The centre of mass is the body origin.
  dMass m;
  dMassSetZero(&m);
  dMassSetParameters(&m, mass, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
  dBodySetMass(body, &m);
}

void place_static_geom(dGeomID geom, const Pose& pose, const Mat3& shape_rotation) {
  dMatrix3 R;
  to_ode(Mat3(pose.orientation.toRotationMatrix() * shape_rotation), R);
  dGeomSetPosition(geom, pose.position.x(), pose.position.y(), pose.position.z());
  dGeomSetRotation(geom, R);
}

}  // namespace

OdeWorld::OdeWorld(const physics::WorldConfig& config) : World(config) {
  init_ode();
  world_ = dWorldCreate();
  // The world's own (single-threaded) job scheduler for its steps: by default every world
  // shares one, which two steps at once on different threads corrupt (ODE INTERNAL ERROR,
  // ReleaseAJob) and which the lock of step_with_seed used to serialise.
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  if (threading_)
    dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_),
                                         threading_);
  const Vec3& g = config.gravity;
  dWorldSetGravity(world_, g.x(), g.y(), g.z());
  dWorldSetERP(world_, settings::kWorldErp);
  dWorldSetCFM(world_, settings::kWorldCfm);
  dWorldSetQuickStepNumIterations(world_, config.solver_iterations);
  dWorldSetQuickStepW(world_, settings::kQuickStepW);
  dWorldSetAutoDisableFlag(world_, 0);  // no sleeping: a resting target must feel a touch
  dWorldSetContactSurfaceLayer(world_, settings::kContactSurfaceLayer);
  dWorldSetContactMaxCorrectingVel(world_, settings::kContactMaxCorrectingVel);

  space_ = settings::create_space();
  contact_group_ = dJointGroupCreate(0);

  const double h = config.time_step;
  const double hk = h * settings::kContactStiffness;
  contact_erp_ = hk / (hk + settings::kContactDamping);
  contact_cfm_ = 1.0 / (hk + settings::kContactDamping);
  geoms_scratch_.resize(std::size_t(config.max_contacts_per_pair));
}

OdeWorld::~OdeWorld() {
  // Contact joints first (dWorldDestroy leaves grouped joints alone), then the space with
  // its geoms, then the world with its bodies and joints. Hull arrays outlive their geoms.
  dJointGroupDestroy(contact_group_);
  for (Body& b : bodies_)
    if (b.probe) dGeomDestroy(b.probe);  // in no space: not destroyed with it
  dSpaceDestroy(space_);
  if (threading_) dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
  dWorldDestroy(world_);
  if (threading_) dThreadingFreeImplementation(threading_);
}

physics::Capabilities OdeWorld::capabilities() const {
  physics::Capabilities c;
  c.convex_hull = true;
  c.native_cylinder = true;
  c.kinematic_bodies = true;
  c.motion_type_switch = true;
  c.angular_springs = true;
  c.implicit_springs = true;
  c.contact_friction_force = true;
  c.deterministic = true;
  c.parallel_worlds = rand_is_per_thread();  // ode_runtime.hpp
  c.precision = "double";
  return c;
}

Pose OdeWorld::pose_of(std::uint32_t slot) const {
  const Body& b = bodies_[slot];
  return b.body ? body_pose(b.body) : b.static_pose;
}

Vec3 OdeWorld::point_velocity(std::uint32_t slot, const Vec3& p) const {
  const Body& b = bodies_[slot];
  if (!b.body) return Vec3::Zero();
  dVector3 v;
  dBodyGetPointVel(b.body, p.x(), p.y(), p.z(), v);
  return to_vec(v);
}

void OdeWorld::do_add_body(std::uint32_t slot, const physics::BodyDesc& d, const BodyBuild& build) {
  if (slot >= bodies_.size()) bodies_.resize(slot + 1);
  Body& b = bodies_[slot];
  b = Body{};
  b.geom = create_geom(space_, d.shape, b.shape_rotation, b.geom_data);
  b.probe = create_probe(d.shape, b.geom_data.get());
  dGeomSetData(b.geom, reinterpret_cast<void*>(std::uintptr_t(slot)));
  // ODE's own category/collide test is an OR of the two directions; it only pre-filters
  // here, and the near callback enforces the contract's AND rule.
  dGeomSetCategoryBits(b.geom, d.collision_group);
  dGeomSetCollideBits(b.geom, d.collision_mask);
  if (d.motion == MotionType::fixed) {
    b.static_pose = d.pose;
    place_static_geom(b.geom, d.pose, b.shape_rotation);
  } else {
    b.body = dBodyCreate(world_);
    dBodySetData(b.body, reinterpret_cast<void*>(std::uintptr_t(slot)));
    place_body(b.body, d.pose);
    if (d.motion == MotionType::dynamic)
      set_mass(b.body, build.mass, build.inertia);
    else
      dBodySetKinematic(b.body);
    dBodySetLinearVel(b.body, d.linear_velocity.x(), d.linear_velocity.y(), d.linear_velocity.z());
    dBodySetAngularVel(b.body, d.angular_velocity.x(), d.angular_velocity.y(),
                       d.angular_velocity.z());
    const double h = config().time_step;
    // ODE damps only above a speed threshold (default 0.01): 0 makes it a plain rate.
    dBodySetLinearDampingThreshold(b.body, 0);
    dBodySetAngularDampingThreshold(b.body, 0);
    dBodySetLinearDamping(b.body, damping_scale(d.linear_damping, h));
    dBodySetAngularDamping(b.body, damping_scale(d.angular_damping, h));
    dBodySetAutoDisableFlag(b.body, 0);
    dGeomSetBody(b.geom, b.body);
    if (b.shape_rotation != Mat3::Identity()) {
      dMatrix3 R;
      to_ode(b.shape_rotation, R);
      dGeomSetOffsetRotation(b.geom, R);
    }
  }
  b.alive = true;
  b.motion = d.motion;
  b.mass = build.mass;
  b.inertia = build.inertia;
  // The Frobenius norm bounds the spectral norm: a cheap upper bound of the angular
  // acceleration per N m.
  if (d.motion == MotionType::dynamic) b.inverse_inertia_bound = build.inertia.inverse().norm();
  b.friction = d.friction;
  b.restitution = d.restitution;
  b.group = d.collision_group;
  b.mask = d.collision_mask;
}

void OdeWorld::do_remove_body(std::uint32_t slot) {
  Body& b = bodies_[slot];
  // The last step's contacts with this body go: the slot may be reused before they are read.
  std::erase_if(contacts_, [slot](const ContactRecord& c) { return c.a == slot || c.b == slot; });
  erase_pair_filters_of(slot);
  dGeomDestroy(b.geom);
  if (b.probe) dGeomDestroy(b.probe);
  if (b.body) dBodyDestroy(b.body);  // contact joints still attached are detached by ODE
  b = Body{};
}

void OdeWorld::do_set_body_pose(std::uint32_t slot, const Pose& pose) {
  Body& b = bodies_[slot];
  if (b.body) {
    place_body(b.body, pose);
  } else {
    b.static_pose = pose;
    place_static_geom(b.geom, pose, b.shape_rotation);
    rebuild_constraints_of(slot);
  }
}

void OdeWorld::do_set_body_velocity(std::uint32_t slot, const Vec3& v, const Vec3& w) {
  Body& b = bodies_[slot];
  if (!b.body) return;  // static bodies never move
  dBodySetLinearVel(b.body, v.x(), v.y(), v.z());
  dBodySetAngularVel(b.body, w.x(), w.y(), w.z());
}

void OdeWorld::do_apply_force(std::uint32_t slot, const Vec3& f, const Vec3& p) {
  Body& b = bodies_[slot];
  // ODE accumulates forces until the next step and clears them after it: "next step only".
  // Kinematic and static bodies are not pushed.
  if (b.body && b.motion == MotionType::dynamic)
    dBodyAddForceAtPos(b.body, f.x(), f.y(), f.z(), p.x(), p.y(), p.z());
}

void OdeWorld::do_set_body_motion(std::uint32_t slot, MotionType motion) {
  Body& b = bodies_[slot];
  if (motion == MotionType::kinematic) {
    dBodySetKinematic(b.body);
  } else {
    dBodySetDynamic(b.body);
    set_mass(b.body, b.mass, b.inertia);
  }
  b.motion = motion;
}

void OdeWorld::do_read_body_states(physics::BodyStates& out) const {
  for (std::uint32_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    if (!b.alive) {
      out.set(i, Vec3::Zero(), Quat(0, 0, 0, 0), Vec3::Zero(), Vec3::Zero());
    } else if (b.body) {
      out.set(i, to_vec(dBodyGetPosition(b.body)), to_quat(dBodyGetQuaternion(b.body)),
              to_vec(dBodyGetLinearVel(b.body)), to_vec(dBodyGetAngularVel(b.body)));
    } else {
      out.set(i, b.static_pose.position, b.static_pose.orientation, Vec3::Zero(), Vec3::Zero());
    }
  }
}

}  // namespace graspling::ode

#include "graspling/physics/world.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string_view>

#include <Eigen/Eigenvalues>

#include "graspling/common/errors.hpp"

namespace graspling::physics {

void require_steps(double seconds, double time_step, const char* field) {
  if (!(seconds / time_step <= kMaxPhaseSteps)) {
    std::ostringstream o;
    o << "must be at most " << kMaxPhaseSteps << " time steps of " << time_step
      << " s (the world's time_step), got " << seconds << " s";
    throw ConfigError(field, o.str());
  }
}

namespace {

bool finite(const Vec3& v) {
  return v.allFinite();
}
bool finite(const Pose& p) {
  return p.position.allFinite() && p.orientation.coeffs().allFinite();
}

// A unit quaternion to within 1e-6 in its norm, tested on the squared norm (no square root
// on the per-step path): |q| in [1 - 1e-6, 1 + 1e-6] exactly when |q|^2 is in these bounds.
constexpr double kUnitLow = (1 - 1e-6) * (1 - 1e-6), kUnitHigh = (1 + 1e-6) * (1 + 1e-6);
bool unit(const Quat& q) {
  const double n2 = q.squaredNorm();
  return n2 >= kUnitLow && n2 <= kUnitHigh;
}

// `field` is a view so that a per-step caller (set_body_pose) builds no string unless it throws.
void check_frame(const Pose& pose, std::string_view field) {
  if (!finite(pose)) throw ConfigError(std::string(field), "frame has a non-finite value");
  if (!unit(pose.orientation))
    throw ConfigError(std::string(field), "frame orientation is not a unit quaternion");
}

void check_nonnegative(const Vec3& v, const std::string& field) {
  if (!finite(v) || (v.array() < 0).any())
    throw ConfigError(field, "must be finite and >= 0 on every axis");
}

}  // namespace

const char* to_string(StepStatus::Code code) {
  switch (code) {
    case StepStatus::Code::ok:
      return "ok";
    case StepStatus::Code::non_finite:
      return "non-finite state (NaN or infinity)";
    case StepStatus::Code::runaway_velocity:
      return "runaway velocity";
  }
  return "?";
}

void validate(const WorldConfig& c) {
  // 100 g: beyond it a step's velocity change at the largest step (0.05 s) outruns the
  // runaway-speed check's meaning, and 1e300 overflows to infinity in the solvers.
  if (!c.gravity.allFinite() || !(c.gravity.norm() <= kMaxGravity))
    throw ConfigError("WorldConfig.gravity",
                      "must be finite with |g| <= " + std::to_string(int(kMaxGravity)) + " m/s^2");
  schema::check(c, "WorldConfig");
  if (c.solver_iterations < 1)
    throw ConfigError("WorldConfig.solver_iterations",
                      "must be >= 1 in a world, got " + std::to_string(c.solver_iterations) +
                          " (0, the backend's default, is resolved before the world is made)");
  if (c.max_contacts_per_pair < 1 || c.max_contacts_per_pair > 64)
    throw ConfigError("WorldConfig.max_contacts_per_pair",
                      "must be in [1, 64], got " + std::to_string(c.max_contacts_per_pair));
  if (!(c.max_linear_speed > 0)) throw ConfigError("WorldConfig.max_linear_speed", "must be > 0");
  if (!(c.max_angular_speed > 0)) throw ConfigError("WorldConfig.max_angular_speed", "must be > 0");
}

namespace {
std::uint64_t next_world_serial() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

World::World(const WorldConfig& config) : config_(config), serial_(next_world_serial()) {
  validate(config_);
}

World::Claim::Claim(const World& world, const char* what) {
  const std::thread::id me = std::this_thread::get_id();
  // Only this thread ever stores its own id, so a relaxed load seeing it is exact: nested.
  if (world.owner_.load(std::memory_order_relaxed) == me) return;
  std::thread::id none{};
  if (!world.owner_.compare_exchange_strong(none, me, std::memory_order_acquire,
                                            std::memory_order_relaxed))
    throw ConcurrentUseError(
        std::string("World.") + what + ": this " + std::string(world.backend_name()) +
        " world is in use by another thread; a World may be used by one thread at a time "
        "(give each thread its own world, or serialise the calls)");
  world_ = &world;
}

World::Claim::~Claim() {
  if (world_) world_->owner_.store(std::thread::id{}, std::memory_order_release);
}

template <class Slots>
std::uint32_t World::take_slot(Slots& slots, std::vector<std::uint32_t>& free) {
  if (!free.empty()) {
    std::uint32_t s = free.back();
    free.pop_back();
    return s;
  }
  slots.emplace_back();
  return std::uint32_t(slots.size() - 1);
}

std::uint32_t World::check(BodyId id, const char* what) const {
  if (id.is_null() || id.index >= bodies_.size() || !bodies_[id.index].alive ||
      bodies_[id.index].generation != id.generation)
    throw StaleIdError(std::string(what) + ": body id (index " + std::to_string(id.index) +
                       ", generation " + std::to_string(id.generation) +
                       ") names no live body in this world");
  return id.index;
}
std::uint32_t World::check(JointId id, const char* what) const {
  if (id.is_null() || id.index >= joints_.size() || !joints_[id.index].alive ||
      joints_[id.index].generation != id.generation)
    throw StaleIdError(std::string(what) + ": joint id (index " + std::to_string(id.index) +
                       ", generation " + std::to_string(id.generation) +
                       ") names no live joint in this world");
  return id.index;
}
std::uint32_t World::check(SpringId id, const char* what) const {
  if (id.is_null() || id.index >= springs_.size() || !springs_[id.index].alive ||
      springs_[id.index].generation != id.generation)
    throw StaleIdError(std::string(what) + ": spring id (index " + std::to_string(id.index) +
                       ", generation " + std::to_string(id.generation) +
                       ") names no live spring in this world");
  return id.index;
}

bool World::is_valid(BodyId id) const {
  const Claim claim(*this, "is_valid");
  return !id.is_null() && id.index < bodies_.size() && bodies_[id.index].alive &&
         bodies_[id.index].generation == id.generation;
}
bool World::is_valid(JointId id) const {
  const Claim claim(*this, "is_valid");
  return !id.is_null() && id.index < joints_.size() && joints_[id.index].alive &&
         joints_[id.index].generation == id.generation;
}
bool World::is_valid(SpringId id) const {
  const Claim claim(*this, "is_valid");
  return !id.is_null() && id.index < springs_.size() && springs_[id.index].alive &&
         springs_[id.index].generation == id.generation;
}

BodyId World::add_body(const BodyDesc& desc) {
  const Claim claim(*this, "add_body");
  const std::string f = "BodyDesc(" + desc.name + ")";
  validate_shape(desc.shape, f + ".shape");
  check_frame(desc.pose, f + ".pose");
  if (!finite(desc.linear_velocity) || !finite(desc.angular_velocity))
    throw ConfigError(f + ".velocity", "must be finite");
  if (!(desc.friction >= 0 && std::isfinite(desc.friction)))
    throw ConfigError(f + ".friction", "must be >= 0");
  if (!(desc.restitution >= 0 && desc.restitution <= 1))
    throw ConfigError(f + ".restitution", "must be in [0, 1]");
  if (!(desc.linear_damping >= 0) || !(desc.angular_damping >= 0))
    throw ConfigError(f + ".damping", "must be >= 0");
  const Capabilities caps = capabilities();
  if (std::holds_alternative<ConvexHull>(desc.shape) && !caps.convex_hull)
    throw UnsupportedError(std::string(backend_name()) + " does not support convex hull shapes");
  if (desc.motion == MotionType::kinematic && !caps.kinematic_bodies)
    throw UnsupportedError(std::string(backend_name()) + " does not support kinematic bodies");

  BodyBuild build;
  if (desc.motion == MotionType::dynamic) {
    if (!(desc.mass > 0 && std::isfinite(desc.mass)))
      throw ConfigError(f + ".mass",
                        "must be > 0 kg for a dynamic body, got " + std::to_string(desc.mass));
    MassProperties mp = mass_properties(desc.shape);
    if (mp.center_of_mass.norm() > 1e-6)
      throw ConfigError(f + ".shape",
                        "the shape's centre of volume must be at the body origin (use "
                        "centered_hull to shift the points)");
    build.mass = desc.mass;
    if (desc.inertia) {
      const Mat3& I = *desc.inertia;
      if (!I.allFinite() || (I - I.transpose()).norm() > 1e-9 * (1 + I.norm()))
        throw ConfigError(f + ".inertia", "must be a finite symmetric matrix");
      Eigen::SelfAdjointEigenSolver<Mat3> es(I);
      if ((es.eigenvalues().array() <= 0).any())
        throw ConfigError(f + ".inertia", "must be positive definite");
      build.inertia = I;
    } else {
      build.inertia = mp.inertia_per_mass * desc.mass;
    }
  }

  std::uint32_t slot = take_slot(bodies_, free_bodies_);
  BodySlot& s = bodies_[slot];
  do_add_body(slot, desc, build);
  s.alive = true;
  s.motion = desc.motion;
  s.mass = build.mass;
  s.name = desc.name;
  s.shape = desc.shape;
  ++live_bodies_;
  return {slot, s.generation};
}

JointId World::add_hinge(const HingeDesc& desc) {
  const Claim claim(*this, "add_hinge");
  const std::string f = "HingeDesc(" + desc.name + ")";
  std::uint32_t p = check(desc.parent, (f + ".parent").c_str());
  std::uint32_t c = check(desc.child, (f + ".child").c_str());
  if (p == c) throw ConfigError(f + ".child", "must differ from the parent");
  check_frame(desc.frame_in_parent, f + ".frame_in_parent");
  check_frame(desc.frame_in_child, f + ".frame_in_child");
  if (desc.limited) {
    if (!(std::isfinite(desc.lower) && std::isfinite(desc.upper) && desc.lower <= desc.upper))
      throw ConfigError(f + ".lower/upper", "need finite lower <= upper");
    if (desc.lower < -M_PI || desc.upper > M_PI)
      throw ConfigError(f + ".lower/upper", "limits must lie in [-pi, pi]");
  }
  std::uint32_t slot = take_slot(joints_, free_joints_);
  do_add_hinge(slot, desc);
  JointSlot& s = joints_[slot];
  s.alive = true;
  s.hinge = true;
  s.parent = p;
  s.child = c;
  return {slot, s.generation};
}

JointId World::add_fixed_joint(const FixedJointDesc& desc) {
  const Claim claim(*this, "add_fixed_joint");
  const std::string f = "FixedJointDesc(" + desc.name + ")";
  std::uint32_t p = check(desc.parent, (f + ".parent").c_str());
  std::uint32_t c = check(desc.child, (f + ".child").c_str());
  if (p == c) throw ConfigError(f + ".child", "must differ from the parent");
  check_frame(desc.frame_in_parent, f + ".frame_in_parent");
  check_frame(desc.frame_in_child, f + ".frame_in_child");
  std::uint32_t slot = take_slot(joints_, free_joints_);
  do_add_fixed_joint(slot, desc);
  JointSlot& s = joints_[slot];
  s.alive = true;
  s.hinge = false;
  s.parent = p;
  s.child = c;
  return {slot, s.generation};
}

SpringId World::add_spring(const SpringDesc& desc) {
  const Claim claim(*this, "add_spring");
  const std::string f = "SpringDesc(" + desc.name + ")";
  std::uint32_t a = check(desc.a, (f + ".a").c_str());
  std::uint32_t b = check(desc.b, (f + ".b").c_str());
  if (a == b) throw ConfigError(f + ".b", "must differ from a");
  check_frame(desc.frame_in_a, f + ".frame_in_a");
  check_frame(desc.frame_in_b, f + ".frame_in_b");
  check_nonnegative(desc.linear_stiffness, f + ".linear_stiffness");
  check_nonnegative(desc.linear_damping, f + ".linear_damping");
  check_nonnegative(desc.angular_stiffness, f + ".angular_stiffness");
  check_nonnegative(desc.angular_damping, f + ".angular_damping");
  if (!desc.lock_rotation &&
      ((desc.angular_stiffness.array() > 0).any() || (desc.angular_damping.array() > 0).any()) &&
      !capabilities().angular_springs)
    throw UnsupportedError(std::string(backend_name()) +
                           " does not support angular springs (use lock_rotation)");
  std::uint32_t slot = take_slot(springs_, free_springs_);
  do_add_spring(slot, desc);
  SpringSlot& s = springs_[slot];
  s.alive = true;
  s.a = a;
  s.b = b;
  return {slot, s.generation};
}

void World::remove_joint(JointId id) {
  const Claim claim(*this, "remove_joint");
  std::uint32_t slot = check(id, "remove_joint");
  do_remove_joint(slot);
  JointSlot& s = joints_[slot];
  s.alive = false;
  ++s.generation;
  free_joints_.push_back(slot);
}

void World::remove_spring(SpringId id) {
  const Claim claim(*this, "remove_spring");
  std::uint32_t slot = check(id, "remove_spring");
  do_remove_spring(slot);
  SpringSlot& s = springs_[slot];
  s.alive = false;
  ++s.generation;
  free_springs_.push_back(slot);
}

void World::remove_body(BodyId id) {
  const Claim claim(*this, "remove_body");
  std::uint32_t slot = check(id, "remove_body");
  for (std::uint32_t j = 0; j < joints_.size(); ++j)
    if (joints_[j].alive && (joints_[j].parent == slot || joints_[j].child == slot))
      remove_joint({j, joints_[j].generation});
  for (std::uint32_t k = 0; k < springs_.size(); ++k)
    if (springs_[k].alive && (springs_[k].a == slot || springs_[k].b == slot))
      remove_spring({k, springs_[k].generation});
  do_remove_body(slot);
  BodySlot& s = bodies_[slot];
  s.alive = false;
  s.shape = Box{};  // a hull's points freed with the body
  ++s.generation;
  --live_bodies_;
  free_bodies_.push_back(slot);
}

void World::set_body_pose(BodyId id, const Pose& pose) {
  const Claim claim(*this, "set_body_pose");
  std::uint32_t slot = check(id, "set_body_pose");
  check_frame(pose, "set_body_pose.pose");
  do_set_body_pose(slot, pose);
}

void World::set_body_velocity(BodyId id, const Vec3& linear, const Vec3& angular) {
  const Claim claim(*this, "set_body_velocity");
  std::uint32_t slot = check(id, "set_body_velocity");
  if (!finite(linear) || !finite(angular))
    throw ConfigError("set_body_velocity", "velocities must be finite");
  do_set_body_velocity(slot, linear, angular);
}

void World::set_body_states(std::span<const BodyId> bodies, std::span<const Pose> poses,
                            std::span<const Vec3> linear, std::span<const Vec3> angular) {
  const Claim claim(*this, "set_body_states");
  const std::size_t n = bodies.size();
  if (poses.size() != n || linear.size() != n || angular.size() != n)
    throw ConfigError("set_body_states", "needs one pose and two velocities per body, got " +
                                             std::to_string(n) + " bodies, " +
                                             std::to_string(poses.size()) + " poses, " +
                                             std::to_string(linear.size()) + " and " +
                                             std::to_string(angular.size()) + " velocities");
  // The field names the entry (set_body_states.poses[2]), built only when it is refused.
  auto entry = [](const char* what, std::size_t i) {
    return std::string("set_body_states.") + what + "[" + std::to_string(i) + "]";
  };
  for (std::size_t i = 0; i < n; ++i) {
    check(bodies[i], "set_body_states");
    if (!finite(poses[i]) || !unit(poses[i].orientation)) check_frame(poses[i], entry("poses", i));
    if (!finite(linear[i])) throw ConfigError(entry("linear", i), "velocities must be finite");
    if (!finite(angular[i])) throw ConfigError(entry("angular", i), "velocities must be finite");
  }
  for (std::size_t i = 0; i < n; ++i) {
    do_set_body_pose(bodies[i].index, poses[i]);
    do_set_body_velocity(bodies[i].index, linear[i], angular[i]);
  }
}

void World::apply_force(BodyId id, const Vec3& force, const Vec3& point) {
  const Claim claim(*this, "apply_force");
  std::uint32_t slot = check(id, "apply_force");
  if (!finite(force) || !finite(point)) throw ConfigError("apply_force", "must be finite");
  do_apply_force(slot, force, point);
}

void World::set_body_motion(BodyId id, MotionType motion) {
  const Claim claim(*this, "set_body_motion");
  std::uint32_t slot = check(id, "set_body_motion");
  BodySlot& s = bodies_[slot];
  if (s.motion == motion) return;
  if (!capabilities().motion_type_switch)
    throw UnsupportedError(std::string(backend_name()) + " cannot change a body's motion type");
  if (s.motion == MotionType::fixed || motion == MotionType::fixed)
    throw ConfigError("set_body_motion",
                      "static bodies cannot be switched (only dynamic <-> kinematic)");
  if (motion == MotionType::dynamic && !(s.mass > 0))
    throw ConfigError(
        "set_body_motion",
        "body '" + s.name + "' was created kinematic and has no mass to become dynamic");
  do_set_body_motion(slot, motion);
  s.motion = motion;
}

void World::set_pair_collision(BodyId a, BodyId b, bool enabled) {
  const Claim claim(*this, "set_pair_collision");
  std::uint32_t sa = check(a, "set_pair_collision");
  std::uint32_t sb = check(b, "set_pair_collision");
  if (sa == sb) return;
  do_set_pair_collision(sa, sb, enabled);
}

void World::set_joint_torques(std::span<const double> torques) {
  const Claim claim(*this, "set_joint_torques");
  // Programmer error rather than user error: the caller sizes the array from this world.
  if (torques.size() != joints_.size())
    throw ConfigError("set_joint_torques", "expected " + std::to_string(joints_.size()) +
                                               " torques (one per joint slot), got " +
                                               std::to_string(torques.size()));
  // A NaN or infinite torque is the caller's error (a controller fed a non-finite state or
  // step), refused here so no engine sees it: ODE would abort the process in its step.
  for (std::size_t i = 0; i < torques.size(); ++i)
    if (!std::isfinite(torques[i]))
      throw ConfigError("set_joint_torques", "the torque of joint slot " + std::to_string(i) +
                                                 " is " + std::to_string(torques[i]) +
                                                 "; torques must be finite");
  do_set_joint_torques(torques);
}

StepStatus World::step() {
  const Claim claim(*this, "step");
  const auto t0 = std::chrono::steady_clock::now();
  StepStatus s = do_step();
  engine_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++steps_;
  return s;
}

void World::read_joint_states(JointStates& out) const {
  const Claim claim(*this, "read_joint_states");
  if (out.angle.size() != joints_.size() || out.velocity.size() != joints_.size())
    out.resize(joints_.size());
  do_read_joint_states(out);
}

void World::read_body_states(BodyStates& out) const {
  const Claim claim(*this, "read_body_states");
  if (out.size() != bodies_.size() || out.orientation.size() != 4 * bodies_.size())
    out.resize(bodies_.size());
  do_read_body_states(out);
}

void World::read_contacts(std::vector<Contact>& out) const {
  const Claim claim(*this, "read_contacts");
  out.clear();
  do_read_contacts(out);
}

BodyId World::body_at(std::uint32_t slot) const {
  const Claim claim(*this, "body_at");
  if (slot >= bodies_.size() || !bodies_[slot].alive) return {};
  return {slot, bodies_[slot].generation};
}

JointId World::joint_at(std::uint32_t slot) const {
  const Claim claim(*this, "joint_at");
  if (slot >= joints_.size() || !joints_[slot].alive) return {};
  return {slot, joints_[slot].generation};
}

const std::string& World::body_name(BodyId id) const {
  const Claim claim(*this, "body_name");
  return bodies_[check(id, "body_name")].name;
}

const Shape& World::body_shape(BodyId id) const {
  const Claim claim(*this, "body_shape");
  return bodies_[check(id, "body_shape")].shape;
}

double World::body_mass(BodyId id) const {
  const Claim claim(*this, "body_mass");
  return bodies_[check(id, "body_mass")].mass;
}

MotionType World::body_motion(BodyId id) const {
  const Claim claim(*this, "body_motion");
  return bodies_[check(id, "body_motion")].motion;
}

StepStatus World::check_body_state(std::uint32_t slot, const Vec3& p, const Vec3& v,
                                   const Vec3& w) const {
  StepStatus s;
  if (!p.allFinite() || !v.allFinite() || !w.allFinite()) {
    s.code = StepStatus::Code::non_finite;
  } else if (v.norm() > config_.max_linear_speed || w.norm() > config_.max_angular_speed) {
    s.code = StepStatus::Code::runaway_velocity;
  } else {
    return s;
  }
  s.body = {slot, bodies_[slot].generation};
  return s;
}

namespace {
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= b[i];
      h *= 1099511628211ull;
    }
  }
  void add(const std::vector<double>& v) { add(v.data(), v.size() * sizeof(double)); }
};
}  // namespace

std::uint64_t state_hash(const World& world) {
  BodyStates bodies;
  JointStates joints;
  world.read_body_states(bodies);
  world.read_joint_states(joints);
  Fnv f;
  f.add(bodies.position);
  f.add(bodies.orientation);
  f.add(bodies.linear_velocity);
  f.add(bodies.angular_velocity);
  f.add(joints.angle);
  f.add(joints.velocity);
  return f.h;
}

}  // namespace graspling::physics

#pragma once
/// The backend contract: an abstract physics world that the core drives through coarse,
/// batched calls. The public functions validate ids and descriptions once, here, so that
/// every backend refuses bad input with the same error; the protected `do_*` functions are
/// what a backend implements, addressed by dense slot numbers.

#include <atomic>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "graspling/physics/capabilities.hpp"
#include "graspling/physics/descriptions.hpp"
#include "graspling/physics/ids.hpp"
#include "graspling/physics/state.hpp"

namespace graspling::physics {

/// A physics world on some engine. Not copyable; create one through a BackendRegistry.
///
/// Threads: a world belongs to one thread at a time. Every public function that reads or
/// changes the world's objects (building, removing, setting, stepping, reading, id lookups)
/// claims the world for the calling thread while it runs; a call from a second thread in
/// the meantime throws ConcurrentUseError naming the rule and leaves the engine untouched.
/// The inline counters (body_slot_count(), step_count(), ...) are not checked. Different
/// worlds may be used from different threads at once. A `Claim` holds the world for a
/// longer sequence of calls (run_reach holds one for the whole reach).
class World {
 public:
  virtual ~World() = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // --- identity -------------------------------------------------------------------------
  /// The registry name of the engine behind this world ("bullet", "ode", ...).
  virtual std::string_view backend_name() const = 0;
  virtual Capabilities capabilities() const = 0;
  const WorldConfig& config() const { return config_; }
  /// A number naming this world, unique in the process and never reused: a HandArm
  /// remembers by it which world it was built in.
  std::uint64_t serial() const { return serial_; }

  // --- threads --------------------------------------------------------------------------
  /// Holds the world for the constructing thread until destroyed: the same thread's calls
  /// (and nested claims) pass, another thread's throw ConcurrentUseError. Throws
  /// ConcurrentUseError itself when another thread holds the world; `what` names the call in
  /// that message.
  class Claim {
   public:
    Claim(const World& world, const char* what);
    ~Claim();
    Claim(const Claim&) = delete;
    Claim& operator=(const Claim&) = delete;

   private:
    const World* world_ = nullptr;  // null for a nested claim, which releases nothing
  };

  // --- building (not in the per-step path) ----------------------------------------------
  /// Adds a body; throws ConfigError for a bad description, UnsupportedError for a shape or
  /// motion type the backend lacks.
  BodyId add_body(const BodyDesc& desc);
  JointId add_hinge(const HingeDesc& desc);
  JointId add_fixed_joint(const FixedJointDesc& desc);
  SpringId add_spring(const SpringDesc& desc);
  /// Removes a body and every joint and spring attached to it.
  void remove_body(BodyId id);
  void remove_joint(JointId id);
  void remove_spring(SpringId id);

  /// Whether the id names a live object of this world.
  bool is_valid(BodyId id) const;
  bool is_valid(JointId id) const;
  bool is_valid(SpringId id) const;

  /// Teleports a body (no collision response on the way); velocities are kept.
  void set_body_pose(BodyId id, const Pose& pose);
  /// Sets a body's linear (m/s) and angular (rad/s) velocity, world frame.
  void set_body_velocity(BodyId id, const Vec3& linear, const Vec3& angular);
  /// Sets several bodies' poses and velocities in one call: for each i in order, the same as
  /// set_body_pose(bodies[i], poses[i]) then set_body_velocity(bodies[i], linear[i],
  /// angular[i]), with one thread claim and no allocation (a sleeping pad lattice carried
  /// every step). The spans have one entry per body; every id and value is checked before
  /// any body moves, so a refused call changes nothing.
  void set_body_states(std::span<const BodyId> bodies, std::span<const Pose> poses,
                       std::span<const Vec3> linear, std::span<const Vec3> angular);
  /// Adds a force (N, world frame) at a point (m, world frame) for the next step only.
  void apply_force(BodyId id, const Vec3& force, const Vec3& point);
  /// Changes a body between dynamic and kinematic (needs Capabilities::motion_type_switch).
  void set_body_motion(BodyId id, MotionType motion);
  /// Stops two bodies from colliding with each other (or allows it again).
  void set_pair_collision(BodyId a, BodyId b, bool enabled);

  // --- per step: one call each --------------------------------------------------------------
  /// Sets the motor torque (N m) of every joint slot, applied at each following step until
  /// changed; size must equal joint_slot_count(). Entries of fixed joints and dead slots
  /// must be 0. ConfigError for a wrong size or a NaN or infinite torque (naming the slot).
  void set_joint_torques(std::span<const double> torques);
  /// Advances the world by config().time_step. Never throws for what happens in the engine:
  /// a non-finite state or a runaway speed is the returned StepStatus (a finite but huge
  /// load that would overflow the engine is reported as non_finite too, see
  /// docs/backends.md). Only ConcurrentUseError, when another thread is using the world.
  StepStatus step();
  /// Joint angles and rates, resized to joint_slot_count().
  void read_joint_states(JointStates& out) const;
  /// Body poses and velocities, resized to body_slot_count().
  void read_body_states(BodyStates& out) const;
  /// Every contact point of the last step (cleared first).
  void read_contacts(std::vector<Contact>& out) const;

  // --- bookkeeping ----------------------------------------------------------------------
  std::size_t body_slot_count() const { return bodies_.size(); }
  std::size_t joint_slot_count() const { return joints_.size(); }
  std::size_t spring_slot_count() const { return springs_.size(); }
  std::size_t body_count() const { return live_bodies_; }
  /// The id living in a body slot, or a null id for a dead slot.
  BodyId body_at(std::uint32_t slot) const;
  JointId joint_at(std::uint32_t slot) const;
  const std::string& body_name(BodyId id) const;
  /// The collision shape a body was built with (in its body frame): what a viewer draws.
  const Shape& body_shape(BodyId id) const;
  /// Number of step() calls so far, and the simulated time (s).
  std::uint64_t step_count() const { return steps_; }
  double time() const { return double(steps_) * config_.time_step; }
  /// s of wall clock spent inside the backend's step so far (the engine's step with the
  /// backend's per-step work around it; without the core's checks and the caller's loop).
  double engine_time() const { return engine_seconds_; }
  /// Total mass (kg) of a body as built (0 for kinematic and static bodies).
  double body_mass(BodyId id) const;
  MotionType body_motion(BodyId id) const;

 protected:
  explicit World(const WorldConfig& config);

  /// The mass, inertia about the centre of mass (body frame) and motion of a body being
  /// added; the core fills it from the description so every engine gets the same numbers.
  struct BodyBuild {
    double mass = 0;
    Mat3 inertia = Mat3::Zero();
  };

  virtual void do_add_body(std::uint32_t slot, const BodyDesc& desc, const BodyBuild& build) = 0;
  virtual void do_add_hinge(std::uint32_t slot, const HingeDesc& desc) = 0;
  virtual void do_add_fixed_joint(std::uint32_t slot, const FixedJointDesc& desc) = 0;
  virtual void do_add_spring(std::uint32_t slot, const SpringDesc& desc) = 0;
  virtual void do_remove_body(std::uint32_t slot) = 0;
  virtual void do_remove_joint(std::uint32_t slot) = 0;
  virtual void do_remove_spring(std::uint32_t slot) = 0;
  virtual void do_set_body_pose(std::uint32_t slot, const Pose& pose) = 0;
  virtual void do_set_body_velocity(std::uint32_t slot, const Vec3& linear,
                                    const Vec3& angular) = 0;
  virtual void do_apply_force(std::uint32_t slot, const Vec3& force, const Vec3& point) = 0;
  virtual void do_set_body_motion(std::uint32_t slot, MotionType motion) = 0;
  virtual void do_set_pair_collision(std::uint32_t a, std::uint32_t b, bool enabled) = 0;
  /// `torques` has joint_slot_count() entries.
  virtual void do_set_joint_torques(std::span<const double> torques) = 0;
  /// One step; the backend reports the first body whose state is non-finite or beyond the
  /// speed limits (see check_body_state). It must not crash or abort on finite torques and
  /// forces of any size: where the engine cannot take them, report non_finite instead.
  virtual StepStatus do_step() = 0;
  /// Fill `out`, already resized, for live slots.
  virtual void do_read_joint_states(JointStates& out) const = 0;
  virtual void do_read_body_states(BodyStates& out) const = 0;
  /// Append contacts; body ids via body_at(slot).
  virtual void do_read_contacts(std::vector<Contact>& out) const = 0;

  /// Helper for do_step: the status for a body slot with this state.
  StepStatus check_body_state(std::uint32_t slot, const Vec3& p, const Vec3& v,
                              const Vec3& w) const;
  bool slot_alive_body(std::uint32_t slot) const {
    return slot < bodies_.size() && bodies_[slot].alive;
  }
  bool slot_is_hinge(std::uint32_t slot) const {
    return slot < joints_.size() && joints_[slot].alive && joints_[slot].hinge;
  }

 private:
  struct BodySlot {
    std::uint32_t generation = 0;
    bool alive = false;
    MotionType motion = MotionType::dynamic;
    double mass = 0;
    std::string name;
    Shape shape;
  };
  struct JointSlot {
    std::uint32_t generation = 0;
    bool alive = false;
    bool hinge = false;
    std::uint32_t parent = 0, child = 0;
  };
  struct SpringSlot {
    std::uint32_t generation = 0;
    bool alive = false;
    std::uint32_t a = 0, b = 0;
  };

  std::uint32_t check(BodyId id, const char* what) const;
  std::uint32_t check(JointId id, const char* what) const;
  std::uint32_t check(SpringId id, const char* what) const;
  template <class Slots>
  static std::uint32_t take_slot(Slots& slots, std::vector<std::uint32_t>& free);

  WorldConfig config_;
  std::uint64_t serial_;
  // The thread inside this world's functions (or holding a Claim); none when free.
  mutable std::atomic<std::thread::id> owner_{};
  std::vector<BodySlot> bodies_;
  std::vector<JointSlot> joints_;
  std::vector<SpringSlot> springs_;
  std::vector<std::uint32_t> free_bodies_, free_joints_, free_springs_;
  std::size_t live_bodies_ = 0;
  std::uint64_t steps_ = 0;
  double engine_seconds_ = 0;
};

/// The most steps a duration of a simulated phase (a trial's timeout, a grasp test's lift, a
/// study's swing) may ask for: 10^9, some 11.6 days simulated at the default 1 ms step, and
/// well inside a 32-bit step count. A longer one is a mistyped duration or step.
inline constexpr double kMaxPhaseSteps = 1e9;
/// ConfigError naming `field` unless `seconds` is at most kMaxPhaseSteps steps of `time_step`
/// (s), e.g. "TrialConfig.timeout: must be at most 1e+09 time steps of 0.001 s (the world's
/// time_step), got 1e+19 s".
void require_steps(double seconds, double time_step, const char* field);

/// A 64-bit FNV-1a hash of every body's pose and velocity and every joint's state, to the
/// last bit: two runs of the same scenario on the same build give the same hash.
std::uint64_t state_hash(const World& world);

}  // namespace graspling::physics

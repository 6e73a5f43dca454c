#pragma once
/// Immutable descriptions from which a world builds its bodies, joints and springs.
/// Every number carries its unit; defaults are chosen to be valid.

#include <cstdint>
#include <optional>
#include <string>

#include "graspling/common/schema.hpp"
#include "graspling/physics/ids.hpp"
#include "graspling/physics/math.hpp"
#include "graspling/physics/shapes.hpp"

namespace graspling::physics {

/// How a body moves: dynamic bodies integrate forces; kinematic bodies move only by the
/// velocity set on them and push dynamic bodies without being pushed; static bodies never move.
enum class MotionType : std::uint8_t { dynamic, kinematic, fixed };

/// Everything needed to create one rigid body.
struct BodyDesc {
  std::string name;  ///< for messages and debugging only
  Shape shape = Box{};
  MotionType motion = MotionType::dynamic;
  double mass = 1.0;  ///< kg; ignored for kinematic and static bodies
  /// Inertia tensor about the centre of mass in the body frame (kg m^2). When empty it is
  /// computed from the shape and the mass by the core (solid, uniform density).
  std::optional<Mat3> inertia;
  Pose pose;                             ///< initial pose of the body frame in the world
  Vec3 linear_velocity = Vec3::Zero();   ///< m/s, world frame
  Vec3 angular_velocity = Vec3::Zero();  ///< rad/s, world frame
  double friction = 0.8;                 ///< Coulomb coefficient; a pair uses the product's sqrt
  double restitution = 0.0;              ///< 0 (plastic) .. 1 (elastic); a pair uses the max
  /// Collision filtering: two bodies collide when (a.group & b.mask) and (b.group & a.mask).
  std::uint32_t collision_group = 1;
  std::uint32_t collision_mask = 0xffffffffu;
  /// Velocity damping rates (1/s, 0 = none), applied by the engine: free velocity decays
  /// as exp(-rate t).
  double linear_damping = 0.0;
  double angular_damping = 0.0;
};

/// A revolute joint. The joint frames are given in each body's frame; the hinge axis is the
/// frames' z axis, and the joint angle is the rotation of the child frame relative to the
/// parent frame about that axis (right-handed), zero when the two frames coincide.
struct HingeDesc {
  std::string name;
  BodyId parent;
  BodyId child;
  Pose frame_in_parent;
  Pose frame_in_child;
  bool limited = false;
  double lower = 0.0;              ///< rad
  double upper = 0.0;              ///< rad
  bool collide_connected = false;  ///< whether parent and child may collide with each other
};

/// Welds two bodies together in the relative pose given by the two frames.
struct FixedJointDesc {
  std::string name;
  BodyId parent;
  BodyId child;
  Pose frame_in_parent;
  Pose frame_in_child;
  bool collide_connected = false;
};

/// A 6-DOF spring-damper between two bodies, at rest when the two frames coincide. The
/// translational axes and rotational axes are those of the frame on `a`; angular deviation
/// is measured as small-angle rotation about each axis.
struct SpringDesc {
  std::string name;
  BodyId a;
  BodyId b;
  Pose frame_in_a;
  Pose frame_in_b;
  Vec3 linear_stiffness = Vec3::Constant(50.0);  ///< N/m per axis
  Vec3 linear_damping = Vec3::Constant(0.05);    ///< N s/m per axis
  Vec3 angular_stiffness = Vec3::Zero();         ///< N m/rad per axis; 0 leaves the axis free
  Vec3 angular_damping = Vec3::Zero();           ///< N m s/rad per axis
  /// When true, rotation of b relative to a is locked (hard constraint) instead of sprung.
  bool lock_rotation = false;
  bool collide_connected = false;
};

/// Engine-independent settings of a world.
/// m/s^2: the largest gravity a world accepts (100 g).
inline constexpr double kMaxGravity = 981.0;

struct WorldConfig {
  Vec3 gravity{0, 0, -9.81};  ///< m/s^2, |g| at most kMaxGravity
  double time_step = 0.001;   ///< s per step()
  /// Iterations of the engine's iterative constraint solver per step. Part of the physics:
  /// spring and contact response depend on how far the solver converges (docs/engine_notes.md #2).
  int solver_iterations = 20;
  /// Largest number of contact points kept per colliding body pair.
  int max_contacts_per_pair = 4;
  /// A body faster than these after a step is reported as a runaway (StepStatus).
  double max_linear_speed = 50.0;     ///< m/s
  double max_angular_speed = 2000.0;  ///< rad/s
};

/// WorldConfig's schema (common/schema.hpp). solver_iterations 0 is allowed here and means
/// "the backend's default": whoever makes the world resolves it first (a World refuses 0).
template <class V>
void fields(V& v, schema::Tag<WorldConfig>) {
  v.field("time_step", &WorldConfig::time_step,
          {"s", {0, 0.05, true, false}, "the engine's step: simulated time per step()"});
  v.field("solver_iterations", &WorldConfig::solver_iterations,
          {"iterations", schema::between(0, 1000),
           "of the engine's iterative constraint solver per step (0: the backend's default)"});
}

/// Validates a world config; throws ConfigError naming the field.
void validate(const WorldConfig& config);

}  // namespace graspling::physics

#pragma once
// graspling's physics::World on Bullet 3.24 (double precision). Private to the backend: the
// only header of graspling where Bullet types meet the contract.

#include <cstdint>
#include <memory>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "bullet_dynamics_world.hpp"
#include "bullet_shapes.hpp"
#include "graspling/physics/world.hpp"

namespace graspling::bullet {

/// A physics::World on a btDiscreteDynamicsWorld with a sequential-impulse solver, stepped
/// once per step() by exactly config().time_step.
class BulletWorld final : public physics::World {
 public:
  /// `name` is the registry name it reports (backend_name): "bullet", or another name when
  /// the engine is registered a second time with other defaults.
  explicit BulletWorld(const physics::WorldConfig& config, std::string_view name = "bullet");
  ~BulletWorld() override;

  std::string_view backend_name() const override { return name_; }
  physics::Capabilities capabilities() const override;

 protected:
  void do_add_body(std::uint32_t slot, const physics::BodyDesc& desc,
                   const BodyBuild& build) override;
  void do_add_hinge(std::uint32_t slot, const physics::HingeDesc& desc) override;
  void do_add_fixed_joint(std::uint32_t slot, const physics::FixedJointDesc& desc) override;
  void do_add_spring(std::uint32_t slot, const physics::SpringDesc& desc) override;
  void do_remove_body(std::uint32_t slot) override;
  void do_remove_joint(std::uint32_t slot) override;
  void do_remove_spring(std::uint32_t slot) override;
  void do_set_body_pose(std::uint32_t slot, const physics::Pose& pose) override;
  void do_set_body_velocity(std::uint32_t slot, const physics::Vec3& linear,
                            const physics::Vec3& angular) override;
  void do_apply_force(std::uint32_t slot, const physics::Vec3& force,
                      const physics::Vec3& point) override;
  void do_set_body_motion(std::uint32_t slot, physics::MotionType motion) override;
  void do_set_pair_collision(std::uint32_t a, std::uint32_t b, bool enabled) override;
  void do_set_joint_torques(std::span<const double> torques) override;
  physics::StepStatus do_step() override;
  void do_read_joint_states(physics::JointStates& out) const override;
  void do_read_body_states(physics::BodyStates& out) const override;
  void do_read_contacts(std::vector<physics::Contact>& out) const override;

 private:
  struct Body {
    std::unique_ptr<btRigidBody> rigid;  ///< null for a dead slot
    BodyShape shape;
    physics::MotionType motion = physics::MotionType::dynamic;
    double mass = 0;                     ///< kg as built (0 if created kinematic or static)
    int group = 1, mask = -1;            ///< broadphase filter
    btVector3 command_linear{0, 0, 0};   ///< kinematic: the velocity it moves by (m/s)
    btVector3 command_angular{0, 0, 0};  ///< kinematic: rad/s, world frame
    std::vector<std::uint32_t> ignored;  ///< slots set_pair_collision turned off for it
  };
  struct Joint {
    std::unique_ptr<btTypedConstraint> constraint;  ///< null for a dead slot
    bool hinge = false;
    std::uint32_t parent = 0, child = 0;
    btTransform frame_parent = btTransform::getIdentity();  ///< in the parent's Bullet frame
    btTransform frame_child = btTransform::getIdentity();   ///< in the child's Bullet frame
  };
  struct Spring {
    std::unique_ptr<btGeneric6DofSpring2Constraint> constraint;  ///< null for a dead slot
    std::uint32_t a = 0, b = 0;
  };

  /// A frame given in the graspling body frame of `slot`, expressed in its Bullet frame.
  btTransform to_body_frame(std::uint32_t slot, const physics::Pose& frame) const;
  /// The Bullet world transform of a body with graspling pose `pose`.
  btTransform to_bullet_pose(std::uint32_t slot, const physics::Pose& pose) const;
  /// Frees the pair's collision algorithm and manifold, so that contacts found before the
  /// pair was filtered out do not linger (Bullet keeps them otherwise).
  void drop_pair(std::uint32_t a, std::uint32_t b);
  void add_to_world(Body& body);
  void rebuild_kinematic_list();
  template <class Slots>
  static void ensure_slot(Slots& slots, std::uint32_t slot) {
    if (slots.size() <= slot) slots.resize(std::size_t(slot) + 1);
  }

  // Declaration order is destruction order reversed: the Bullet objects that the world
  // references outlive it, and the records (bodies, constraints) go first, after the
  // destructor has taken them out of the world.
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btOverlappingPairCache> pair_cache_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<DynamicsWorld> world_;

  std::vector<Body> bodies_;
  std::vector<Joint> joints_;
  std::vector<Spring> springs_;
  std::vector<double> torques_;           ///< N m per joint slot, held until changed
  std::vector<std::uint32_t> kinematic_;  ///< live kinematic body slots
  std::string_view name_;                 // a string literal or the registration's static name
};

}  // namespace graspling::bullet

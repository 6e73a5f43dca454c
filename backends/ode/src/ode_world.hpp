#pragma once
// The ODE world behind graspling's World contract. Private to the backend: the only header
// where ODE types meet graspling's.

#include <ode/ode.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "graspling/physics/world.hpp"
#include "ode_geoms.hpp"
#include "ode_math.hpp"

namespace graspling::ode {

/// One ODE world, space and contact group; objects addressed by the base's slot numbers.
class OdeWorld final : public physics::World {
 public:
  explicit OdeWorld(const physics::WorldConfig& config);
  ~OdeWorld() override;

  std::string_view backend_name() const override { return "ode"; }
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
  void do_set_body_pose(std::uint32_t slot, const Pose& pose) override;
  void do_set_body_velocity(std::uint32_t slot, const Vec3& linear, const Vec3& angular) override;
  void do_apply_force(std::uint32_t slot, const Vec3& force, const Vec3& point) override;
  void do_set_body_motion(std::uint32_t slot, physics::MotionType motion) override;
  void do_set_pair_collision(std::uint32_t a, std::uint32_t b, bool enabled) override;
  void do_set_joint_torques(std::span<const double> torques) override;
  physics::StepStatus do_step() override;
  void do_read_joint_states(physics::JointStates& out) const override;
  void do_read_body_states(physics::BodyStates& out) const override;
  void do_read_contacts(std::vector<physics::Contact>& out) const override;

 private:
  struct Body {
    bool alive = false;
    physics::MotionType motion = physics::MotionType::dynamic;
    dBodyID body = nullptr;  // null for static bodies, which are a geom placed in the world
    dGeomID geom = nullptr;
    dGeomID probe = nullptr;                 // bodiless twin of a capsule, cylinder or hull geom
    Pose static_pose;                        // static bodies only
    Mat3 shape_rotation = Mat3::Identity();  // geom frame -> body frame (x-axis shapes)
    std::unique_ptr<GeomData> geom_data;     // arrays a convex geom points into
    double mass = 0;
    Mat3 inertia = Mat3::Zero();
    double inverse_inertia_bound = 0;  // >= |I^-1| (1/(kg m^2)), for the overflow guard
    double friction = 0, restitution = 0;
    std::uint32_t group = 0, mask = 0;
  };
  struct Joint {
    bool alive = false;
    bool hinge = false;
    std::uint32_t parent = 0, child = 0;
    Pose frame_in_parent, frame_in_child;
    bool limited = false;
    double lower = 0, upper = 0;
    bool collide_connected = false;
    dJointID joint = nullptr;  // null when both bodies are static
    dJointID limit = nullptr;  // the stops of a limited hinge (see build_joint)
    // True when ODE's body1 is the parent (the child is static): the ODE axis is then the
    // negated hinge axis, so ODE's angle, limits and torque keep the contract's sign.
    bool parent_is_body1 = false;
    double torque = 0;  // N m, applied every step
  };
  struct Spring {
    bool alive = false;
    std::uint32_t a = 0, b = 0;
    physics::SpringDesc desc;
    // One distance row per sprung linear axis (dJointTypeDBall with a far anchor, see
    // ode_springs.cpp) and one angular motor for the rotation lock or angular springs.
    std::array<dJointID, 3> linear{nullptr, nullptr, nullptr};
    std::array<bool, 3> linear_sprung{false, false, false};  // k > 0 on this axis
    std::array<double, 3> linear_lag{0, 0, 0};               // s: see soft_row in ode_springs.cpp
    dJointID angular = nullptr;
    std::array<double, 3> angular_lag{0, 0, 0};
    bool angular_node0_is_b = true;  // which body ODE sees as body1 of the angular motor
  };
  /// A contact point of the last step; the joint's forces land in feedback_[feedback].
  struct ContactRecord {
    std::uint32_t a = 0, b = 0;  // body slots of the geoms o1 and o2
    bool a_is_node0 = true;      // whether ODE's body1 of the joint is a (else b)
    std::uint32_t feedback = 0;
    Vec3 position = Vec3::Zero(), normal = Vec3::UnitZ();
    double depth = 0;
  };
  /// Why a pair of bodies does not collide: the user said so, or joints/springs join them.
  struct PairFilter {
    bool user_disabled = false;
    int connections = 0;
  };

  // ode_step.cpp
  /// A non_finite status naming the first body that this step could overflow (see
  /// ode_step.cpp), or ok; the loads are dropped when it is not ok.
  physics::StepStatus overflow_guard();
  // ode_world.cpp
  Pose pose_of(std::uint32_t slot) const;
  Vec3 point_velocity(std::uint32_t slot, const Vec3& p) const;
  // ode_joints.cpp
  void build_joint(std::uint32_t slot);
  /// The contract's angle (rad) and rate (rad/s) of a hinge, from the body states.
  void hinge_state(const Joint& j, double& angle, double& rate) const;
  /// Feeds each limited hinge's stop motor its current angle, before a step.
  void update_joint_limits();
  void destroy_joint_objects(Joint& j);
  // ode_springs.cpp
  void build_spring(std::uint32_t slot);
  void destroy_spring_objects(Spring& s);
  void update_springs();
  /// Inverse of the effective mass (1/kg) of a body's point pushed along `dir`, or with
  /// `angular`, of its effective inertia (1/(kg m^2)) about `dir`; 0 unless dynamic.
  double inverse_mass(std::uint32_t slot, const Vec3& point, const Vec3& dir, bool angular) const;
  // ode_contacts.cpp
  static void near_callback(void* data, dGeomID o1, dGeomID o2);
  void collide_pair(dGeomID o1, dGeomID o2);
  int add_probe_points(dGeomID o1, dGeomID o2, const Body& A, const Body& B);
  void collide();
  static std::uint64_t pair_key(std::uint32_t a, std::uint32_t b);
  void add_connection(std::uint32_t a, std::uint32_t b, int delta);
  void erase_pair_filters_of(std::uint32_t slot);
  /// Joints and springs anchored to a static body keep world-frame anchors in ODE; they are
  /// rebuilt when that body is teleported.
  void rebuild_constraints_of(std::uint32_t slot);

  dWorldID world_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;  // this world's own step scheduler
  dSpaceID space_ = nullptr;
  dJointGroupID contact_group_ = nullptr;
  std::uint32_t seed_ = 0;  // this world's state of ODE's dRand generator (step_with_seed)
  double contact_erp_ = 0, contact_cfm_ = 0;

  std::vector<Body> bodies_;
  std::vector<Joint> joints_;
  std::vector<Spring> springs_;
  std::unordered_map<std::uint64_t, PairFilter> pair_filters_;

  // Per-step scratch, kept to reuse its capacity.
  std::vector<dContact> pending_;
  std::vector<ContactRecord> contacts_;
  std::vector<dJointFeedback> feedback_;
  std::vector<dContactGeom> geoms_scratch_;
};

}  // namespace graspling::ode

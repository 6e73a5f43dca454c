#pragma once
// A World that records every body, hinge, spring and pair filter that graspling's scene
// builders (HandArm::build, FingerPads::build, ...) pass to the backend hooks, so that a raw
// scene gets exactly graspling's scene without re-deriving it. Each call is also made on a
// real backend world, which answers the builders' reads (body states, joint states,
// capabilities): a builder that places bodies from a readout (FingerPads puts its cubes where
// the phalanx reads, in the engine's rounding) then records the very descriptions it passes
// to that backend in a normal run. A recording world does not step.

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "graspling/physics/world.hpp"
#include "raw/raw_scene.hpp"

namespace graspling::bench {

class RecordingWorld final : public physics::World {
 public:
  /// Records into `engine`, an empty world of the backend the raw scene is for (its config
  /// becomes this world's).
  explicit RecordingWorld(std::unique_ptr<physics::World> engine);

  std::string_view backend_name() const override { return engine_->backend_name(); }
  physics::Capabilities capabilities() const override { return engine_->capabilities(); }

  /// The live objects as a raw scene, in slot order (the order the backend created them),
  /// with ids renumbered to positions in RawSceneDesc::bodies; poses, velocities and motion
  /// types as last set.
  RawSceneDesc scene() const;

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
  /// One recorded object and its id in the engine world.
  template <class Desc, class Id>
  struct Entry {
    Desc record;
    Id engine_id;
  };
  /// Stores an entry at `slot`; the engine must have put the object in the same slot (both
  /// worlds see the same sequence of adds and removes), else the ids would not line up.
  template <class T>
  static void put(std::vector<std::optional<T>>& slots, std::uint32_t slot, T entry);

  std::unique_ptr<physics::World> engine_;
  // By slot; empty for a dead slot.
  std::vector<std::optional<Entry<RawBody, physics::BodyId>>> bodies_rec_;
  std::vector<std::optional<Entry<physics::HingeDesc, physics::JointId>>> hinges_rec_;
  std::vector<std::optional<Entry<physics::SpringDesc, physics::SpringId>>> springs_rec_;
  std::set<std::pair<std::uint32_t, std::uint32_t>> disabled_pairs_;  // slots, smaller first
};

}  // namespace graspling::bench

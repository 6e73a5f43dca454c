#pragma once
// One trial's world that a caller drives, step by step or to the end as a trial would run: the
// platform as an agent sees it (what the Python package's Gymnasium environment is built on).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "graspling/body/arm_model.hpp"
#include "graspling/experiment/grasp_trial.hpp"
#include "graspling/experiment/trial.hpp"
#include "graspling/touch/grasp_test.hpp"
#include "graspling/touch/tactile_reward.hpp"
#include "graspling/touch/touch_system.hpp"

namespace graspling::experiment {

/// Built as run_trial builds its world: a fresh world with the hand/arm at rest, its sleeping
/// pads, the target presented at `where` and held by the presenter, touch read and the retina's
/// look taken. Then either
///  - finished as one of the experiment's trials: reach_to_touch() runs the rest of a Stage 1
///    trial, reach_to_grasp() of a Stage 2 trial, with the same numbers as run_trial and
///    run_grasp_trial (built with the same setup, target and presenter); or
///  - stepped: set_goal() sets the PID's goal motor state (every DOF, the closure too), step()
///    advances one physics step, and touch(), motor_state(), reward() and the rest read the frame;
///    test_grasp() ends it with the stable-grasp test.
/// Not thread-safe; one Episode per thread. Errors: Error for a call the episode's state does not
/// allow (stepping a finished episode, finishing one that was stepped), ConfigError for bad
/// arguments.
class Episode {
 public:
  /// `presenter`: how the target is held (nullptr: setup's TrialConfig::presenter; Stage 2's
  /// trials hold it by GraspTrialConfig::presenter). The setup is kept alive by the Episode.
  Episode(std::shared_ptr<const TrialSetup> setup, const scene::TargetSample& where,
          const scene::PresenterConfig* presenter = nullptr);
  ~Episode();
  Episode(Episode&&) noexcept;
  Episode& operator=(Episode&&) noexcept;

  const TrialSetup& setup() const;
  const scene::TargetSample& where() const;
  /// Whether the retina saw the target when it was presented, and where (retina-centred: x, y
  /// normalised, z in m); zero when unseen.
  bool seen() const;
  const Eigen::Vector3d& retina_location() const;

  /// The rest of a Stage 1 trial with the goal arm state `goal` (shoulder yaw, pitch, elbow;
  /// rad): run_trial's result. Only on an episode not yet stepped; the episode is over after.
  TrialResult reach_to_touch(const Eigen::Vector3d& goal);
  /// The rest of a Stage 2 trial at `goal` with `perturbation` (rad, added to the clamped goal
  /// until removal): run_grasp_trial's result. As reach_to_touch, only on a fresh episode.
  GraspTrialResult reach_to_grasp(const GraspTrialConfig& config, const Eigen::Vector3d& goal,
                                  const Eigen::Vector3d& perturbation);

  /// The PID's goal motor state (rad; the closure in [0, 1]), clamped into the joints' ranges.
  void set_goal(const body::MotorState& goal);
  const body::MotorState& goal() const;
  /// One physics step under the PID. A step that fails (the engine's status, or a torn pad
  /// lattice) ends the episode: failed() is true and further steps throw.
  physics::StepStatus step();
  bool failed() const;
  /// Whether nothing more can be done: finished as a trial, tested, or failed.
  bool over() const;
  std::uint64_t steps() const;
  double time() const;  ///< s simulated since the target was presented
  double time_step() const;

  /// The motor state (rad; the closure as a fraction) and its rate (rad/s, 1/s), this frame.
  body::MotorState motor_state() const;
  body::MotorState motor_rate() const;
  /// The touch readings of this frame (Meissner, Pacinian and slip per pad link, touch per part).
  const touch::TouchSystem& touch() const;
  /// This frame's graded tactile reward (touch, or opposition of thumb and finger: Stage 2's).
  touch::TactileReward reward() const;
  /// This frame's Stage 1 reward: the whole hand's touch, graded as a touch.
  double whole_hand_reward() const;
  physics::Pose target_pose() const;
  /// m, world: TrialConfig::hand_point on the palm.
  physics::Vec3 hand_point() const;
  /// m: how far the target's centre is from where it was presented.
  double target_shift() const;
  /// The stable-grasp test from this frame: the presenter lets go, the arm lifts (touch's
  /// GraspTestConfig). The episode is over after it.
  touch::GraspTestResult test_grasp(const touch::GraspTestConfig& config = {});
  const physics::World& world() const;

  // --- watching (a viewer, a recorder) ---------------------------------------------------
  /// One body of the episode's world as built: what a viewer draws.
  struct Body {
    physics::BodyId id;
    std::uint32_t slot = 0;  ///< its row in body_states()
    std::string name;
    physics::Shape shape;  ///< in the body's frame
    physics::MotionType motion = physics::MotionType::dynamic;
  };
  /// Every live body: the arm's links, the hand's phalanges, each pad cube, the target and
  /// the presenter's bodies, in slot order.
  std::vector<Body> bodies() const;
  /// This frame's body poses and velocities, one row per body slot (as touch() read them).
  const physics::BodyStates& body_states() const;
  /// Calls `observer` after every `every_steps`-th physics step from now on, whether the
  /// caller steps the episode or it runs as a trial (reach_to_touch, reach_to_grasp,
  /// test_grasp), once that step's readings are fresh; an empty function stops watching. It
  /// may read the episode but not change it; watching changes no result. ConfigError for
  /// every_steps < 1.
  void watch(std::function<void()> observer, int every_steps = 1);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspling::experiment

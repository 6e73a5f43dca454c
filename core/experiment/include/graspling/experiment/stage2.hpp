#pragma once
/// Stage 2, reaching to grasp (paper §6): the arm perturbation network learns which
/// perturbation of the reach network's goal, applied at the start of the reach and removed
/// near the target, brings the target into the open hand so the grasp reflex can close on
/// it. Each trial: the reach network's goal (plus a little noise), the perturbation network's
/// sample with annealed noise, a grasp trial (grasp_trial.hpp). A trial whose best reward is
/// grasp-like (an opposition touch or a stable grasp, reward >= min_reward) logs (goal ->
/// perturbation, reward) to the perturbation buffer and (retina location -> the best frame's
/// joints, reward) to the reach buffer, and both networks train: the reach network keeps
/// learning during Stage 2. A grid of unseen locations measures it, with and without the
/// perturbation.

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "graspling/common/schema.hpp"
#include "graspling/experiment/grasp_trial.hpp"
#include "graspling/experiment/stage1.hpp"
#include "graspling/learn/perturbation_network.hpp"
#include "graspling/touch/tactile_reward.hpp"

namespace graspling::experiment {

/// What the perturbation network learns from (Stage2Config::perturbation_rule).
enum class PerturbationRule {
  /// The paper's rule (§6): only trials whose reward reaches min_reward log an item, and each
  /// bank learns the bump of the value chosen (PerturbationNetwork::train), so it estimates
  /// where the rewarded choices lay: the density of exploration times how often it succeeds.
  rewarded_choices,
  /// Every trial logs an item, and each bank learns, at the chosen value's units, whether it
  /// reached min_reward (PerturbationNetwork::train_outcomes): its units estimate each
  /// value's success rate, so failures teach as well and the choice does not follow where
  /// the exploration happened to sample most.
  outcomes,
};
const char* to_string(PerturbationRule rule);

/// What the reach network learns from a Stage 2 grasp (Stage2Config::reach_target).
enum class ReachTarget {
  /// The arm state that held the target (paper §6: "a state achieving a stable grasp"). The
  /// next reach carries that goal on by TrialConfig::goal_extension, pushes the held target
  /// further and holds it further on, so over many grasps the goals creep along the
  /// extension (measured: +0.07 rad of pitch and -0.08 rad of elbow per 200 trials).
  held,
  /// The goal whose extension is the held state (the held state less goal_extension along
  /// the line from rest), so the next reach's carried-on goal is the held state itself. A
  /// held state within goal_extension of rest, which no goal extends to, is learnt as it is.
  unextended,
};
const char* to_string(ReachTarget target);

/// Which frame of a Stage 2 grasp gives the arm state the reach network learns
/// (Stage2Config::reach_frame).
enum class ReachFrame {
  /// When the hand had closed on the target (close_time after the reflex): the state that
  /// held it. The arm reaches on while the hand closes, carrying the target towards the goal,
  /// so this state lies near the goal that produced it, wherever the target was.
  held,
  /// The first frame the palm felt the target (GraspTrialResult::seated_joints): the target,
  /// still about where it was presented, lay in the palm. A grasp whose palm never felt the
  /// target teaches the reach nothing.
  seated,
  /// When the grasp reflex triggered (GraspTrialResult::reflex_joints): the hand had just
  /// arrived at the target.
  reflex,
};
const char* to_string(ReachFrame frame);

/// The retina location the reach network pairs with a Stage 2 trial's arm state
/// (Stage2Config::reach_location).
enum class ReachLocation {
  /// Where the target was presented, as the retina saw it before the reach (paper §5's
  /// "visually-derived location of the target", as in Stage 1).
  presented,
  /// Where the retina saw the target in the frame whose arm state is learnt (ReachFrame): the
  /// arm state that held the target, paired with where the target then was. The hand shoves
  /// and carries the softly held target, so the presented location is not where the state
  /// held it; this pairs each state with the place it holds a target.
  at_frame,
};
const char* to_string(ReachLocation location);

/// What the perturbation network is trained to take as its input for a logged perturbation
/// (Stage2Config::perturbation_input).
enum class PerturbationInput {
  /// The goal arm state of the trial that logged it (paper §6: the network maps a goal to a
  /// perturbation of it).
  logged_goal,
  /// The goal the reach network gives now for where that trial's target was seen. The reach
  /// network keeps learning in Stage 2 and its goals move; an item logged for a goal the reach
  /// no longer gives for that target teaches a perturbation for another place. The network
  /// still maps a goal to a perturbation of it; its items follow the reach. The buffer then
  /// holds the retina locations as the items' inputs.
  current_goal,
};
const char* to_string(PerturbationInput input);

/// Where a Stage 2 trial's goal arm state comes from (Stage2Config::goal_source).
enum class GoalSource {
  /// The reach network, from what the retina saw (paper §6).
  network,
  /// The target's own motor state (TargetSample::motor_state: the target lying in the open
  /// hand), with the same reach noise in training; the reach network neither acts nor learns.
  /// A study of the perturbation learner alone, given goals on target; never the paper's.
  own,
};
const char* to_string(GoalSource source);

/// Every number of Stage 2. docs/experiment.md gives each default's reason.
struct Stage2Config {
  /// Training trials (the paper gives no number): 150 in which the reach network learns
  /// (reach_phase), then 450 in which the perturbation network does. Measured over seeds 1-5
  /// (docs/results/2026-12-22-two-part-default.md); 300 in one part until 2026-12-22.
  int trials = 600;
  GraspTrialConfig trial;  ///< perturbation removal, reflex, grasp test
  /// The perturbation network; its goal input ranges are set at creation from the arm's
  /// joint ranges. Perturbations span ±0.3 rad of shoulder yaw and ±1 rad of pitch and elbow,
  /// 41 units per bank (default_network()).
  learn::PerturbationNetworkConfig network = default_network();
  /// Activity-units sd of the noise on the banks (PerturbationNetwork::sample): exponential
  /// 1.0 -> 0.05, time constant 150 trials counted from reach_phase's end; 1.0 picks nearly
  /// uniformly at first, and by the end of the 450 perturbation trials the banks' modes win.
  learn::AnnealingConfig perturbation_noise = default_perturbation_noise();
  /// rad per perturbed DOF (yaw, pitch, elbow): the exploration noise on a bank unit is
  /// scaled by exp(-v^2 / (2 w^2)) for its preferred value v (PerturbationNetwork::sample's
  /// width), so exploration tries perturbations near none first while what the banks learn
  /// wins anywhere in range. 0 in a DOF: the same noise on every unit (the paper's).
  Eigen::Vector3d exploration_width = Eigen::Vector3d::Zero();
  /// rad sd per joint on the reach network's goal during training trials (0.03: the reach
  /// network keeps learning from the grasps' arm states, near what it already knows).
  double reach_noise = 0.03;
  /// Smallest trial reward that logs training items: 3, a stable grasp. The paper (§6) learns
  /// from opposition touches (reward >= 1) as well; measured from the raised start, opposition
  /// touches that did not hold taught the network perturbations worse than none (Bullet seed
  /// 2: 12.9 % of the grid grasped with them against 26.5 % from stable grasps only), and
  /// about one training trial in five ends in a stable grasp, enough to learn from those alone
  /// (docs/results/2026-12-17-grasp-ceiling.md). 1 restores the paper's rule.
  double min_reward = 3.0;
  /// How the perturbation network learns (PerturbationRule).
  PerturbationRule perturbation_rule = PerturbationRule::rewarded_choices;
  /// What the perturbation network takes as its input for the items it learns (PerturbationInput).
  PerturbationInput perturbation_input = PerturbationInput::logged_goal;
  /// With the outcome rule: the smallest loss weight of any bank unit (PerturbationNetwork::
  /// train_outcomes' spread); 0 teaches the chosen value's units only.
  double outcome_spread = 0.0;
  /// Smallest trial reward from which the reach network keeps learning in Stage 2 (its best
  /// frame's arm state for what the retina saw). By default the stable-grasp reward
  /// (touch::TactileRewardConfig::stable_reward, 3; every opposition touch scores below 2):
  /// the reach network learns from stable grasps only, the arm state that holds the target
  /// (paper §6: "by the end of this stage the goal arm state computed from vision is a state
  /// achieving a stable grasp on the target, rather than just a touch"). 1 adds opposition
  /// touches, 0 any touch, as in Stage 1. Only trials with a reward > 0 ever train it.
  double reach_min_reward = touch::TactileRewardConfig{}.stable_reward;
  /// What the reach network learns from such a trial (ReachTarget).
  ReachTarget reach_target = ReachTarget::held;
  /// Which of the trial's frames gives that arm state (ReachFrame).
  ReachFrame reach_frame = ReachFrame::held;
  /// Which retina location that arm state is paired with (ReachLocation).
  ReachLocation reach_location = ReachLocation::at_frame;
  /// Where the goals come from, in training and in the grid evaluations (GoalSource).
  GoalSource goal_source = GoalSource::network;
  /// Trials of a first part of Stage 2 in which only the reach network learns: their
  /// perturbations are drawn with the exploration noise's start value and logged nowhere.
  /// The remaining trials teach only the perturbation network, on the goals of the reach
  /// network as the first part left it, with the exploration schedule counted from the first
  /// part's end. The perturbation network then learns for goals that no longer move under it.
  /// 0 (the paper's, §6): both networks learn together in every trial. 150 by default: the
  /// perturbation network learnt while the goals moved under it added little (docs/
  /// experiment.md). At most `trials` (a shorter Stage 2 sets it too); only with goal_source
  /// network (with `own` the reach network never learns).
  int reach_phase = 150;
  /// How many of Stage 1's reach-buffer items (its newest) Stage 2's reach buffer starts with;
  /// Stage 2's grasps then replace them, oldest first. The default keeps them all (a buffer
  /// holds 175): the reach network goes on learning from Stage 1's touches beside the grasps.
  /// Fewer lets the grasps' arm states, which hold the target, outweigh the touches', which
  /// stop short of it; 0 starts from Stage 1's weights with an empty buffer.
  int reach_stage1_items = 175;
  /// The factor on the reward of every Stage 1 item Stage 2's reach buffer starts with, so the
  /// touches still cover the space the grasps have not reached but pull the goals less than
  /// the grasps (reward 3 against Stage 1's touches' 0.4-1). 1 (the default) keeps them as
  /// they were; 0 keeps them in the buffer with no pull at all.
  double reach_stage1_weight = 1.0;
  learn::TrainingBufferConfig buffer;          ///< perturbation items, 175 of 3 -> 3
  learn::TrainConfig train = default_train();  ///< the perturbation network, per rewarded trial
  /// A factor on train.learning_rate by training trial, counted from reach_phase's end as
  /// perturbation_noise is: an exponential from 1 down to 0.1 lets the early grasps shape the
  /// banks as fast as before and leaves the final network an average of many items rather
  /// than of its last few updates (replayed offline on a run's own items, the grid's choices
  /// then depend half as much on the weights' start and the shuffle); in the experiment it
  /// narrowed the seeds' spread of the learnt rate, not its mean (docs/results/
  /// 2026-12-23-learner-noise.md). Constant 1 (the default) keeps the rate. Must stay > 0.
  learn::AnnealingConfig learning_rate_factor = default_learning_rate_factor();
  /// Evaluation grid in motor space (TargetSampler::grid): 7 yaw x 3 pitch x 7 elbow = 147
  /// locations over the reachable space (paper §6: "a grid of locations unseen in training"),
  /// three pitch levels so the low and high reaches count as much as the middle ones.
  std::array<int, 3> grid{{7, 3, 7}};
  int threads = 2;  ///< threads for the grid evaluation and for a batch's trials
  /// Training trials per batch: the trials of a batch run side by side (on `threads`
  /// threads), all with the networks as the batch found them; then each, in trial order,
  /// logs its items and trains the networks. 1 learns after every trial, as the paper does,
  /// and still uses `threads` cores: the next trials run beside each one from the same
  /// networks and are kept when it taught none (Stage2::run_batch), which gives the numbers
  /// of one trial at a time. 2 lets two cores share every trial, each trial learning from
  /// all but the one beside it. Batches start at trial indices divisible by `batch`, so a run
  /// gives the same numbers on any number of threads and when resumed from any checkpoint.
  int batch = 1;
  /// Training trials per point of the Stage 2 learning curve (the report's
  /// stage2.learning_curve: the opposition and stable-grasp rates of each block of training
  /// trials, exploration noise included); 0 turns it off.
  int curve_interval = 50;
  /// After the grid evaluations, the grasp ceiling of the final reach network's goals
  /// (grasp_ceiling.hpp), for the report to judge the learnt rate against: every grid point
  /// grasped with the learnt perturbation or without one is graspable already; at each other
  /// point the search tries ceiling_points' perturbations (over +-ceiling_span rad, smallest
  /// first) until one grasps. Off by default: it adds up to 25 grasp trials per point left.
  bool ceiling = false;
  std::array<int, 3> ceiling_points{{1, 5, 5}};         ///< candidates per DOF (yaw, pitch, elbow)
  std::array<double, 3> ceiling_span{{0.4, 0.6, 0.6}};  ///< rad, the largest tried per DOF

  static learn::PerturbationNetworkConfig default_network();
  static learn::AnnealingConfig default_perturbation_noise();
  static learn::TrainConfig default_train();
  static learn::AnnealingConfig default_learning_rate_factor();
};

inline constexpr schema::Choice<ReachTarget> kReachTargets[] = {
    {"held", ReachTarget::held}, {"unextended", ReachTarget::unextended}};
inline constexpr schema::Choice<ReachFrame> kReachFrames[] = {
    {"held", ReachFrame::held}, {"seated", ReachFrame::seated}, {"reflex", ReachFrame::reflex}};
inline constexpr schema::Choice<ReachLocation> kReachLocations[] = {
    {"presented", ReachLocation::presented}, {"at_frame", ReachLocation::at_frame}};
inline constexpr schema::Choice<GoalSource> kGoalSources[] = {{"network", GoalSource::network},
                                                              {"own", GoalSource::own}};
inline constexpr schema::Choice<PerturbationRule> kPerturbationRules[] = {
    {"rewarded_choices", PerturbationRule::rewarded_choices},
    {"outcomes", PerturbationRule::outcomes}};
inline constexpr schema::Choice<PerturbationInput> kPerturbationInputs[] = {
    {"logged_goal", PerturbationInput::logged_goal},
    {"current_goal", PerturbationInput::current_goal}};

/// Stage2Config's config-file fields; `threads` is the run's (ExperimentConfig).
template <class V>
void fields(V& v, schema::Tag<Stage2Config>) {
  using S = Stage2Config;
  v.field("trials", &S::trials, {"trials", schema::between(0, 1e6), "training trials"});
  v.field("batch", &S::batch,
          {"trials", schema::between(1, 64), "trials run at once from one learning state"});
  v.field("reach_noise", &S::reach_noise,
          {"rad", schema::at_least(0), "sd of the reach's goal noise per joint"});
  v.field("min_reward", &S::min_reward,
          {"", schema::above(0), "least reward of a trial the perturbation network learns"});
  v.field("reach_min_reward", &S::reach_min_reward,
          {"", schema::at_least(0), "least reward of a trial the reach network learns"});
  v.choice("reach_target", &S::reach_target, kReachTargets,
           "the arm state the reach network learns from a grasp");
  v.choice("reach_frame", &S::reach_frame, kReachFrames, "the frame whose arm state it learns");
  v.choice("reach_location", &S::reach_location, kReachLocations,
           "the retina location it pairs with that state");
  v.field("reach_phase", &S::reach_phase,
          {"trials", schema::between(0, 1e6), "first trials that train the reach network only"});
  v.field("reach_stage1_items", &S::reach_stage1_items,
          {"items", schema::between(0, 1e6), "Stage 1 items kept in the reach buffer"});
  v.field("reach_stage1_weight", &S::reach_stage1_weight,
          {"reward factor", schema::between(0, 1), "the kept Stage 1 items' reward factor"});
  v.choice("goal_source", &S::goal_source, kGoalSources,
           "the goal the perturbation bends: the reach network's, or the target's own");
  v.choice("perturbation_rule", &S::perturbation_rule, kPerturbationRules,
           "what the perturbation network learns from");
  v.choice("perturbation_input", &S::perturbation_input, kPerturbationInputs,
           "the goal it is trained on: as logged, or as the reach network gives it now");
  v.field("outcome_spread", &S::outcome_spread,
          {"loss weight", schema::between(0, 1), "outcomes rule: weight of the spread term"});
  v.field("curve_interval", &S::curve_interval,
          {"trials", schema::between(0, 1e6), "trials between learning-curve points (0: none)"});
  v.field("grid", &S::grid,
          {"points", schema::between(1, 100), "the evaluation grid's points along x, y, z"});
  v.field("ceiling", &S::ceiling,
          {"", {}, "also search each grid point's best fixed perturbation"});
  v.field(
      "ceiling_points", &S::ceiling_points,
      {"points", schema::between(1, 41), "the ceiling's candidates per DOF (yaw, pitch, elbow)"});
  v.field("ceiling_span", &S::ceiling_span,
          {"rad", schema::between(0, 2), "the largest perturbation the ceiling tries per DOF"});
  v.section("perturbation_noise", &S::perturbation_noise,
            "the perturbation's exploration noise, annealed", "activity");
  v.section("learning_rate_factor", &S::learning_rate_factor,
            "the perturbation network's learning-rate factor, annealed", "factor");
  v.field(
      "exploration_width", &S::exploration_width,
      {"rad", schema::between(0, 3.2), "sd of the perturbation's direct exploration per joint"});
  v.section("train", &S::train, "the perturbation network's training");
  v.section("buffer", &S::buffer, "the perturbation items' buffer");
  v.section("network", &S::network, "the perturbation network");
  v.section("trial", &S::trial, "what a grasp trial adds to Stage 1's trial");
}

/// Checks every field; throws ConfigError naming it ("Stage2Config.trials", ...).
void validate(const Stage2Config& config);

/// A grid evaluation: noise-free reaches with (or without) the network's perturbation.
struct GraspEvaluation {
  bool perturbed = true;
  int targets = 0;
  int grasped = 0;
  int opposition = 0;
  int touched = 0;
  int failed = 0;
  double grasp_success_rate = 0;     ///< grasped / targets
  double opposition_touch_rate = 0;  ///< trials with an opposition touch / targets
  double touch_rate = 0;             ///< trials with any touch / targets
  double wall_time = 0;              ///< s
  std::uint64_t sim_steps = 0;
  std::vector<scene::TargetSample> locations;  ///< the grid, in order
  std::vector<GraspTrialResult> results;       ///< one per location
};

/// The mutable state of Stage 2: both networks, both buffers, the random streams.
class Stage2 {
 public:
  /// Continues from a finished (or any) Stage 1: takes copies of its setup, sampler, reach
  /// network and reach buffer. Validates the config.
  static Stage2 create(const Stage2Config& config, const Stage1& stage1);
  /// Every check create() makes, for a Stage 1 of config `stage1` (not yet built): validates
  /// the config, its grasp test's durations against Stage 1's time step, and builds and
  /// discards the perturbation network, its buffer and noise schedule.
  static void check(const Stage2Config& config, const Stage1Config& stage1);

  const Stage2Config& config() const { return config_; }
  const TrialSetup& setup() const { return *setup_; }
  /// The setup shared (an Episode keeps it alive).
  std::shared_ptr<const TrialSetup> setup_ptr() const { return setup_; }
  const learn::ReachNetwork& reach_network() const { return reach_; }
  const learn::PerturbationNetwork& perturbation_network() const { return perturb_; }
  const learn::TrainingBuffer& reach_buffer() const { return reach_buffer_; }
  const learn::TrainingBuffer& perturbation_buffer() const { return perturb_buffer_; }
  /// The items the perturbation network would be trained on now: its buffer, each input a
  /// goal. With PerturbationInput::current_goal the buffer holds retina locations, each
  /// mapped here through the reach network as it is now.
  learn::TrainingBuffer perturbation_items() const;
  int trials_done() const { return trials_done_; }
  int rewarded_trials() const { return rewarded_; }
  /// s of wall clock this object has spent learning from its trials (logging and training the
  /// networks) since it was made or restored; not part of its state.
  double learning_time() const { return learning_seconds_; }
  int opposition_trials() const { return opposition_; }
  int stable_trials() const { return stable_; }
  int failed_trials() const { return failed_; }
  /// The exploration noise of training trial i (counted from the end of reach_phase).
  double noise_at(int i) const { return noise_.value(std::max(0, i - config_.reach_phase)); }
  /// The perturbation network's learning rate when it learns from training trial i (rate
  /// per unit reward: train.learning_rate times learning_rate_factor).
  double learning_rate_at(int i) const;

  /// The target of training trial `i` (Stage 2's own training stream).
  const scene::TargetSample& training_target(int i);
  /// The evaluation grid (TargetSampler::grid(config.grid)).
  std::vector<scene::TargetSample> grid() const;

  /// Runs the next training trial; never throws for engine trouble.
  GraspTrialResult run_trial();
  /// Runs the next trials and returns their results in trial order. With batch > 1: the rest
  /// of the batch (fewer trials at the end), side by side on config().threads threads with
  /// the networks as they are, then learns from each in trial order. With batch 1: the next
  /// `max_trials` (at least 1; fewer at the end), with the numbers of as many run_trial()
  /// calls. config().threads workers keep running the next trials, up to twice as many as
  /// threads ahead of the oldest not yet learnt from, from the networks as that trial will
  /// find them unless a trial before it teaches; a trial that teaches cancels those running
  /// after it, which then run again. More trials per call leave the workers idle less often.
  std::vector<GraspTrialResult> run_batch(int max_trials = 1);
  /// Of the trials run_batch started with batch 1 since this Stage2 was made or restored, how
  /// many, and how many of them it cancelled or discarded: the other cores' wasted work.
  int speculative_trials() const { return speculated_; }
  int discarded_trials() const { return wasted_; }
  /// Noise-free grasp trials at `targets` on `threads` threads, with the network's
  /// perturbation or none. Changes nothing. `cancel` as Stage1::evaluate's.
  GraspEvaluation evaluate(const std::vector<scene::TargetSample>& targets, bool perturbed,
                           int threads, const std::atomic<bool>* cancel = nullptr) const;

  /// The learning state (networks, buffers, training-order stream, counters) as checksummed
  /// bytes, and back; restore() refuses bytes of another shape (FormatError naming `source`).
  std::string state_bytes() const;
  void restore(std::string_view bytes, const std::string& source);

 private:
  Stage2(Stage2Config config, std::uint64_t seed, std::shared_ptr<const TrialSetup> setup,
         std::shared_ptr<const scene::TargetSampler> sampler, learn::ReachNetwork reach,
         learn::TrainingBuffer reach_buffer, learn::TrainConfig reach_train,
         learn::PerturbationNetwork perturb, learn::TrainingBuffer perturb_buffer,
         learn::AnnealingSchedule noise);
  /// Trial i from the networks given (no learning, no counters): thread-safe. `cancel` as
  /// run_grasp_trial's.
  GraspTrialResult attempt(int i, const scene::TargetSample& where,
                           const learn::ReachNetwork& reach,
                           const learn::PerturbationNetwork& perturb,
                           const std::atomic<bool>* cancel = nullptr) const;
  /// Counts the next trial's result and learns from it; whether a network learnt.
  bool learn_from(const GraspTrialResult& r);
  // Trains the perturbation network on perturbation_items() by the config's rule.
  void train_perturbation();
  Stage2Config config_;
  std::uint64_t seed_;
  std::shared_ptr<const TrialSetup> setup_;
  std::shared_ptr<const scene::TargetSampler> sampler_;
  learn::ReachNetwork reach_;
  learn::TrainingBuffer reach_buffer_;
  learn::TrainConfig reach_train_;
  learn::PerturbationNetwork perturb_;
  learn::TrainingBuffer perturb_buffer_;
  learn::AnnealingSchedule noise_;
  scene::TargetStream train_targets_;
  std::vector<scene::TargetSample> drawn_;
  Rng train_rng_;
  int trials_done_ = 0;
  int rewarded_ = 0;
  double learning_seconds_ = 0;
  int opposition_ = 0;
  int stable_ = 0;
  int failed_ = 0;
  int speculated_ = 0;  // trials run by run_batch with batch 1 (not saved)
  int wasted_ = 0;      // of which discarded (a trial before them learnt)
};

/// The summary numbers of a set of grasp-trial results.
GraspEvaluation summarise(std::vector<GraspTrialResult> results, bool perturbed);

}  // namespace graspling::experiment

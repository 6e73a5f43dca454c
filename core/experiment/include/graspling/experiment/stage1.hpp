#pragma once
/// Stage 1, reaching to touch (paper §5): the reach network learns to map the retina's
/// target location to a goal arm state from touch alone. Each trial reaches to the network's
/// goal plus annealed noise; the best touched frame logs (retina location -> joint angles,
/// reward) to the buffer, and after every rewarded trial the network trains on the buffer.
/// Held-out targets measure it: the RMSE of the hand's closest approach during training (the
/// paper's Fig. 4b) and, at the end, the touch success rate and the miss distances.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "graspling/common/random.hpp"
#include "graspling/common/schema.hpp"
#include "graspling/experiment/trial.hpp"
#include "graspling/learn/annealing.hpp"
#include "graspling/learn/reach_network.hpp"
#include "graspling/learn/trainer.hpp"
#include "graspling/learn/training_buffer.hpp"

namespace graspling::experiment {

/// What the exploration noise schedule counts.
enum class NoiseClock {
  trials,   ///< training trials done (the paper's "annealed over trials")
  touches,  ///< rewarded training trials so far: the noise falls as competence grows
};
const char* to_string(NoiseClock clock);

/// Every number of Stage 1. docs/experiment.md gives each default's reason.
struct Stage1Config {
  int trials = 300;        ///< training trials (paper §5: 300)
  std::uint64_t seed = 1;  ///< the run's seed: targets, initial weights, noise, training order
  /// How each trial runs; its hand point is the sampler's touch point, its goal is carried on
  /// 0.2 rad past the network's (goal_extension), its pads are four times stiffer and heavier
  /// than PadSpec's and slip is judged at 2 cm/s (default_trial()).
  TrialConfig trial = default_trial();
  /// The hand/arm: ArmSpec{} but the thumb flexes 0.6 rad per joint at full closure, not
  /// 1.2, so it stops at the experiment's target instead of curling round it; every reach
  /// starts from the folded rest (0, 0.2, 2.4) rad with the hand raised; the closure's torque
  /// is 0.08 N m (default_arm()).
  body::ArmSpec arm = default_arm();
  /// Where targets appear (mean 0.40 m from the hand), touched 3 cm under the palm.
  scene::TargetSamplerConfig sampler = default_sampler();
  /// The paper's horizontal cylinder: 4 cm across (what the 6 cm fingers can wrap), 20 cm
  /// long, 0.1 kg (default_target()).
  scene::TargetSpec target = default_target();
  vision::RetinaSpec retina;  ///< the camera
  /// The reach network; its input ranges cover what the default retina reports for sampled
  /// targets (x ±0.50, y -0.35..0.26, depth 0.45-1.31 m) with a margin; its output
  /// ranges are set at creation from goal_widening and goal_margin.
  learn::ReachNetworkConfig network = default_network();
  /// rad: the network's goals span the sampler's motor ranges (the reachable space where
  /// targets are presented) widened by this on each side, so an untrained network reaches
  /// around the middle of that space rather than anywhere the joints allow; a large value
  /// gives the arm's whole joint ranges (less goal_margin).
  double goal_widening = 0.1;
  /// rad: the network's goals are kept this far inside each joint's range, so no goal drives
  /// a joint into its hard stop (at full PID speed that jerk tore ODE's pads).
  double goal_margin = 0.1;
  /// rad sd per joint: exponential from 1.2 rad to 0.3 rad with a time constant of 10
  /// (touches, with noise_clock): wide until the first touches arrive (touches are rare: ~2 %
  /// of random reaches), narrower as the network learns, never below 0.3 rad so the touches
  /// keep spreading over the space. learn::stage1_reach_noise() (0.6 rad, 60 trials) is the
  /// paper's; it touched 0 times in 300 trials here.
  learn::AnnealingConfig noise = default_noise();
  /// What the noise schedule's time counts (its time_constant and end_trial are in these
  /// units): trials done, or touches (rewarded trials) so far.
  NoiseClock noise_clock = NoiseClock::touches;
  /// A curriculum of target locations (0 trials turns it off; on for the first 200 of the 300
  /// trials from 0.6 rad, docs/experiment.md "A curriculum of target locations": the
  /// babbling touches sooner near the rest pose, and the map grows outwards from there into
  /// the raised, extended arm the plain babbling rarely touched): training trial i takes only
  /// targets whose motor state lies within curriculum_radius(i) of the rest pose (rad, the
  /// Euclidean norm over shoulder yaw, pitch and elbow), the radius growing linearly from
  /// `curriculum_start` at trial 0 to the farthest corner of the sampler's motor ranges at
  /// trial `curriculum_trials`; from then on every target is taken. Targets outside the
  /// radius are skipped in the training stream, so the draws stay reproducible. Held-out
  /// targets never change.
  int curriculum_trials = 200;
  double curriculum_start = 0.6;               ///< rad from the rest pose, at trial 0
  learn::TrainingBufferConfig buffer;          ///< 175 items of 3 -> 3 (paper §5)
  learn::TrainConfig train = default_train();  ///< after every rewarded trial
  /// Trials between learning-curve points (a point before the first trial and after the
  /// last too); 0 turns the curve off.
  int curve_interval = 50;
  int curve_targets = 20;  ///< held-out targets per curve point (the first of the test set)
  int eval_targets = 100;  ///< held-out targets of the final evaluation
  int threads = 2;         ///< threads for training (run_batch) and held-out evaluation

  static learn::ReachNetworkConfig default_network();
  static learn::TrainConfig default_train();
  static learn::AnnealingConfig default_noise();
  static TrialConfig default_trial();
  static body::ArmSpec default_arm();
  static scene::TargetSamplerConfig default_sampler();
  static scene::TargetSpec default_target();
  /// m, palm frame: where the sampler places the target's axis and the trial's hand point:
  /// default_target()'s radius plus the default palm's half thickness under the palm's
  /// centre line, derived from them (a config that changes the target sets it too).
  static physics::Vec3 default_touch_point();
};

inline constexpr schema::Choice<NoiseClock> kNoiseClocks[] = {{"trials", NoiseClock::trials},
                                                              {"touches", NoiseClock::touches}};

/// Stage1Config's config-file fields; `seed` and `threads` are the run's (ExperimentConfig).
template <class V>
void fields(V& v, schema::Tag<Stage1Config>) {
  v.field("trials", &Stage1Config::trials, {"trials", schema::between(0, 1e6), "training trials"});
  v.field(
      "goal_widening", &Stage1Config::goal_widening,
      {"rad", schema::above(0), "the network's goals span the sampler's ranges widened by this"});
  v.field("goal_margin", &Stage1Config::goal_margin,
          {"rad", schema::at_least(0), "goals stay this far inside each joint's range"});
  v.section("noise", &Stage1Config::noise, "the exploration noise's sd per joint, annealed", "rad");
  v.choice("noise_clock", &Stage1Config::noise_clock, kNoiseClocks,
           "what the noise schedule counts: training trials, or rewarded ones");
  v.field(
      "curriculum_trials", &Stage1Config::curriculum_trials,
      {"trials", schema::between(0, 1e6), "trials over which targets grow out from rest (0: off)"});
  v.field("curriculum_start", &Stage1Config::curriculum_start,
          {"rad", schema::above(0), "the curriculum's radius round the rest pose at trial 0"});
  v.section("train", &Stage1Config::train, "the reach network's training after each touch");
  v.section("buffer", &Stage1Config::buffer, "the training buffer");
  v.section("network", &Stage1Config::network, "the reach network");
  v.field("curve_interval", &Stage1Config::curve_interval,
          {"trials", schema::between(0, 1e6), "trials between learning-curve points (0: none)"});
  v.field("curve_targets", &Stage1Config::curve_targets,
          {"targets", schema::between(1, 1e5), "held-out targets per curve point"});
  v.field("eval_targets", &Stage1Config::eval_targets,
          {"targets", schema::between(1, 1e5), "held-out targets of the final evaluation"});
  v.section("trial", &Stage1Config::trial, "how each trial runs");
  v.section("sampler", &Stage1Config::sampler, "where targets are presented");
  v.section("arm", &Stage1Config::arm, "the hand/arm");
  v.section("target", &Stage1Config::target, "the target");
}

/// Checks every field; throws ConfigError naming it ("Stage1Config.trials", ...).
void validate(const Stage1Config& config);

/// A held-out evaluation: noise-free reaches to unseen targets, nothing learnt.
struct Evaluation {
  int targets = 0;
  int touched = 0;
  double success_rate = 0;  ///< touched / targets
  double rmse_cm = 0;       ///< RMS closest approach over all targets (cm; Fig. 4b)
  /// Mean hand-target gap of the misses (cm): the trials that did not touch and did not fail
  /// (a failed trial is not a touch, but its gap up to the failure says nothing of a miss).
  double miss_mean_cm = 0;
  double miss_sd_cm = 0;  ///< its sample SD (cm; 0 with fewer than 2 misses)
  int failed = 0;         ///< trials whose simulation blew up (counted as not touched)
  /// Of those, the ones that touched before the blow-up (the success rate if they counted).
  int touched_then_failed = 0;
  double wall_time = 0;              ///< s
  std::vector<TrialResult> results;  ///< one per target, in target order
};

/// One learning-curve point: after `trials` training trials.
struct CurvePoint {
  int trials = 0;
  double rmse_cm = 0;
  double success_rate = 0;
};

/// A whole Stage 1 run's numbers.
struct Stage1Report {
  std::string backend;
  int trials = 0;
  int rewarded_trials = 0;  ///< training trials that touched (and trained)
  int failed_trials = 0;
  std::vector<CurvePoint> curve;
  Evaluation final_evaluation;
  double training_wall_time = 0;  ///< s, training trials only
  double wall_time = 0;           ///< s, everything
};

/// The mutable state of a Stage 1 run: network, buffer, random streams, trial counter.
class Stage1 {
 public:
  /// Validates the config and builds the setup; `backend` must be in `registry`.
  static Stage1 create(const Stage1Config& config, const physics::BackendRegistry& registry,
                       const std::string& backend);
  /// Every check create() makes that needs no backend: validates the config, then builds and
  /// discards the arm model, target, retina, sampler, reach network, buffer and noise
  /// schedule (and the curriculum's first target). ConfigError naming the component's field.
  static void check(const Stage1Config& config);

  const Stage1Config& config() const { return config_; }
  const TrialSetup& setup() const { return *setup_; }
  /// The setup shared (an Episode keeps it alive).
  std::shared_ptr<const TrialSetup> setup_ptr() const { return setup_; }
  const scene::TargetSampler& sampler() const { return *sampler_; }
  const learn::ReachNetwork& network() const { return network_; }
  const learn::TrainingBuffer& buffer() const { return buffer_; }
  int trials_done() const { return trials_done_; }
  int rewarded_trials() const { return rewarded_; }
  /// s of wall clock this object has spent learning from its trials (logging and training the
  /// networks) since it was made or restored; not part of its state.
  double learning_time() const { return learning_seconds_; }
  int failed_trials() const { return failed_; }
  /// The noise schedule (rad sd) at clock value `t` (trials or touches: noise_clock).
  double noise_at(int t) const { return noise_.value(t); }
  /// The exploration noise (rad sd) of the next training trial: the schedule's.
  double next_noise() const {
    return noise_.value(config_.noise_clock == NoiseClock::touches ? rewarded_ : trials_done_);
  }

  /// rad: how far from the rest pose (yaw, pitch, elbow) training trial `i`'s target may lie
  /// under the curriculum (infinity when it is off or over).
  double curriculum_radius(int i) const;
  /// The target of training trial `i`: the i-th draw of the sampler's training stream, or
  /// under a curriculum the next draw within curriculum_radius(i).
  const scene::TargetSample& training_target(int i);
  /// The first `n` targets of the held-out test stream (disjoint from every training target).
  std::vector<scene::TargetSample> held_out_targets(int n) const;

  /// Runs the next training trial (number trials_done()): network goal + noise, reach, log
  /// the best frame, train after a touch. Never throws for engine trouble.
  TrialResult run_trial();
  /// Runs the next `max_trials` training trials (at least 1; fewer at the end) and returns
  /// them in trial order: the numbers of as many run_trial() calls, on config().threads
  /// threads. Workers keep running the next trials (up to twice as many as threads ahead of
  /// the oldest not yet learnt from) from the learning state as it is, which only a touch
  /// changes; a touch cancels the trials running after it, which then run again.
  std::vector<TrialResult> run_batch(int max_trials = 1);
  /// Training trials from trials_done() to the next learning-curve point (a multiple of
  /// curve_interval, or the last trial): the most one run_batch call may run without
  /// stepping over a point of the curve.
  int trials_to_curve_point() const;
  /// Of the trials run_batch started since this Stage1 was made or restored, how many, and how
  /// many of them it cancelled or discarded (not saved).
  int speculative_trials() const { return speculated_; }
  int discarded_trials() const { return wasted_; }
  /// Noise-free reaches to `targets` with the current network, each trial independent, on
  /// `threads` threads (1 = in the caller's thread). Changes nothing. When `cancel` is given
  /// and becomes true, the trials under way stop and the rest are skipped: a result to throw
  /// away.
  Evaluation evaluate(const std::vector<scene::TargetSample>& targets, int threads,
                      const std::atomic<bool>* cancel = nullptr) const;
  /// After each run_batch call of train(): the first trial's index, the batch's results in
  /// trial order, and whether trials_done() is now at a learning-curve point (a multiple of
  /// curve_interval, or the last trial, with the curve on).
  using BatchDone =
      std::function<void(int first, const std::vector<TrialResult>& batch, bool curve_point)>;
  /// The training loop, the one run() and the experiment driver share: runs training trials
  /// until trials_done() reaches `until` (at most config().trials), in run_batch calls of up
  /// to 25 trials that end at multiples of 25 (so a run resumed from a checkpoint batches as
  /// an uninterrupted one) and never step over a curve point; `done` (may be empty) is called
  /// after each call. Returns the trials run.
  int train(int until, const BatchDone& done = {});
  /// Runs the remaining training trials with the learning curve (a point before the first
  /// trial too), then the final evaluation, through train(); `progress` (may be empty) is
  /// called for each trial in order after its batch.
  Stage1Report run(const std::function<void(int trial, const TrialResult&)>& progress = {});

  /// The learning state (network, buffer, training-order stream, counters) as checksummed
  /// bytes, for checkpoints; restore() puts it back (FormatError naming `source` for bytes
  /// that are damaged or of another shape). Restoring then running trial i gives what an
  /// uninterrupted run gives, to the bit.
  std::string state_bytes() const;
  void restore(std::string_view bytes, const std::string& source);

 private:
  Stage1(Stage1Config config, std::shared_ptr<const TrialSetup> setup,
         std::shared_ptr<const scene::TargetSampler> sampler, learn::ReachNetwork network,
         learn::TrainingBuffer buffer, learn::AnnealingSchedule noise,
         scene::TargetStream train_targets, Rng train_rng);
  // What a training trial's goal depends on: the network, its buffer (the noise near logged
  // touches) and the touch count (the noise clock).
  struct Learnt {
    learn::ReachNetwork network;
    learn::TrainingBuffer buffer;
    int rewarded = 0;
  };
  // Training trial i from `state` (no learning, no counters): thread-safe.
  TrialResult attempt(int i, const scene::TargetSample& where, const Learnt& state,
                      const std::atomic<bool>* cancel = nullptr) const;
  // Counts the next trial's result and learns from it; whether it taught the network.
  bool learn_from(const TrialResult& r);
  // Everything after the trial setup; `setup` may be null for check().
  static Stage1 assemble(Stage1Config config, std::shared_ptr<const body::ArmModel> arm,
                         std::shared_ptr<const TrialSetup> setup);
  Stage1Config config_;
  std::shared_ptr<const TrialSetup> setup_;
  std::shared_ptr<const scene::TargetSampler> sampler_;
  learn::ReachNetwork network_;
  learn::TrainingBuffer buffer_;
  learn::AnnealingSchedule noise_;
  scene::TargetStream train_targets_;
  std::vector<scene::TargetSample> drawn_;  // training targets drawn so far
  Rng train_rng_;                           // training order (shuffles)
  int trials_done_ = 0;
  int rewarded_ = 0;
  double learning_seconds_ = 0;
  int failed_ = 0;
  int speculated_ = 0;  // trials run_batch started (not saved)
  int wasted_ = 0;      // of which cancelled or discarded
};

/// The summary numbers of a set of held-out trial results (success, RMSE, misses).
Evaluation summarise(std::vector<TrialResult> results);

}  // namespace graspling::experiment

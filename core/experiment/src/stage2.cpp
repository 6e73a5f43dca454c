#include "graspling/experiment/stage2.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "detail.hpp"
#include "graspling/common/binary_io.hpp"
#include "graspling/common/errors.hpp"
#include "speculation.hpp"
#include "trial_rig.hpp"

namespace graspling::experiment {

using namespace physics;
using detail::seconds_since;
using detail::Stream;
using detail::stream_seed;

learn::PerturbationNetworkConfig Stage2Config::default_network() {
  learn::PerturbationNetworkConfig c;
  // rad: shoulder yaw +-0.3, pitch and elbow +-1. The target lies across the open hand, so a
  // yaw perturbation slides the approach along its axis rather than turning it; over +-1 rad the
  // network learnt scattered yaw swings of 0.7-1 rad that grasped less than none (Bullet seed 2:
  // 27.9 against 30.6 % of the grid), over +-0.3 rad 49.0 against 27.9 %
  // (docs/results/2026-12-17-stiffer-pads.md).
  c.perturbation_min = {-0.3, -1.0, -1.0};
  c.perturbation_max = {0.3, 1.0, 1.0};
  c.bank_size = 41;
  return c;
}

learn::AnnealingConfig Stage2Config::default_perturbation_noise() {
  learn::AnnealingConfig a;
  a.shape = learn::AnnealingShape::Exponential;
  a.initial = 1.0;
  a.final_value = 0.05;
  a.time_constant = 150;
  return a;
}

learn::TrainConfig Stage2Config::default_train() {
  learn::TrainConfig t;
  t.epochs = 3;
  return t;
}

learn::AnnealingConfig Stage2Config::default_learning_rate_factor() {
  learn::AnnealingConfig a;
  a.shape = learn::AnnealingShape::Constant;
  a.initial = 1.0;
  return a;
}

const char* to_string(PerturbationRule rule) {
  switch (rule) {
    case PerturbationRule::rewarded_choices:
      return "rewarded_choices";
    case PerturbationRule::outcomes:
      return "outcomes";
  }
  return "?";
}

const char* to_string(ReachTarget target) {
  switch (target) {
    case ReachTarget::held:
      return "held";
    case ReachTarget::unextended:
      return "unextended";
  }
  return "?";
}

const char* to_string(PerturbationInput input) {
  return input == PerturbationInput::current_goal ? "current_goal" : "logged_goal";
}

const char* to_string(ReachLocation location) {
  return location == ReachLocation::at_frame ? "at_frame" : "presented";
}

const char* to_string(ReachFrame frame) {
  switch (frame) {
    case ReachFrame::held:
      return "held";
    case ReachFrame::seated:
      return "seated";
    case ReachFrame::reflex:
      return "reflex";
  }
  return "?";
}

const char* to_string(GoalSource source) {
  switch (source) {
    case GoalSource::network:
      return "network";
    case GoalSource::own:
      return "own";
  }
  return "?";
}

void validate(const Stage2Config& c) {
  schema::check(c, "Stage2Config");  // every field's range, its sections' too
  if (c.threads < 1 || c.threads > 64)
    throw ConfigError("Stage2Config.threads",
                      "must be in [1, 64], got " + std::to_string(c.threads));
  if (c.reach_phase < 0 || c.reach_phase > c.trials)
    throw ConfigError("Stage2Config.reach_phase",
                      "must be in [0, trials = " + std::to_string(c.trials) + "], got " +
                          std::to_string(c.reach_phase) +
                          " (a Stage 2 shorter than its reach-only first part: set reach_phase "
                          "too, 0 for one part in which both networks learn)");
  if (c.reach_phase > 0 && c.goal_source != GoalSource::network)
    throw ConfigError("Stage2Config.reach_phase",
                      "is for goal_source network only: with goal_source own the reach network "
                      "never learns, so it has no phase of its own (set reach_phase 0 with it; "
                      "the default is " +
                          std::to_string(Stage2Config{}.reach_phase) + ")");
  if (c.buffer.input_size != 3 || c.buffer.target_size != 3)
    throw ConfigError("Stage2Config.buffer", "items must be 3 -> 3 (goal -> perturbation)");
  validate(c.trial);
  const learn::AnnealingConfig& f = c.learning_rate_factor;
  if (!(f.initial > 0))
    throw ConfigError(
        "Stage2Config.learning_rate_factor.initial",
        "must be > 0 (a factor on train.learning_rate), got " + std::to_string(f.initial));
  if (f.shape != learn::AnnealingShape::Constant && !(f.final_value > 0))
    throw ConfigError(
        "Stage2Config.learning_rate_factor.final_value",
        "must be > 0 (a factor on train.learning_rate), got " + std::to_string(f.final_value));
}

Stage2::Stage2(Stage2Config config, std::uint64_t seed, std::shared_ptr<const TrialSetup> setup,
               std::shared_ptr<const scene::TargetSampler> sampler, learn::ReachNetwork reach,
               learn::TrainingBuffer reach_buffer, learn::TrainConfig reach_train,
               learn::PerturbationNetwork perturb, learn::TrainingBuffer perturb_buffer,
               learn::AnnealingSchedule noise)
    : config_(std::move(config)),
      seed_(seed),
      setup_(std::move(setup)),
      sampler_(std::move(sampler)),
      reach_(std::move(reach)),
      reach_buffer_(std::move(reach_buffer)),
      reach_train_(std::move(reach_train)),
      perturb_(std::move(perturb)),
      perturb_buffer_(std::move(perturb_buffer)),
      noise_(std::move(noise)),
      train_targets_(scene::TargetStream::training(stream_seed(seed, Stream::stage2_targets))),
      train_rng_(stream_seed(seed, Stream::stage2_training)) {}

namespace {

// The perturbation network's config with its goal ranges the arm's joint ranges.
learn::PerturbationNetworkConfig network_config(const Stage2Config& config,
                                                const body::ArmSpec& arm) {
  learn::PerturbationNetworkConfig n = config.network;
  for (int k = 0; k < 3; ++k) {
    n.goal_min[k] = arm.ranges[k].lower;
    n.goal_max[k] = arm.ranges[k].upper;
  }
  return n;
}

// The grasp test runs its settle, lift and hold phases as whole numbers of Stage 1's steps.
void check_test_steps(const Stage2Config& c, double time_step) {
  const touch::GraspTestConfig& t = c.trial.test;
  const std::pair<double, const char*> phases[] = {{t.settle_time, "GraspTestConfig.settle_time"},
                                                   {t.lift_time, "GraspTestConfig.lift_time"},
                                                   {t.hold_time, "GraspTestConfig.hold_time"}};
  for (const auto& [seconds, field] : phases) require_steps(seconds, time_step, field);
}

}  // namespace

Stage2 Stage2::create(const Stage2Config& config, const Stage1& stage1) {
  validate(config);
  check_test_steps(config, stage1.config().trial.world.time_step);
  Stage2Config cfg = config;
  cfg.network = network_config(config, stage1.config().arm);
  const std::uint64_t seed = stage1.config().seed;
  Rng weights(stream_seed(seed, Stream::stage2_weights));
  learn::PerturbationNetwork net = learn::PerturbationNetwork::create(cfg.network, weights);
  auto setup = std::make_shared<const TrialSetup>(stage1.setup());
  auto sampler = std::make_shared<const scene::TargetSampler>(stage1.sampler());
  learn::TrainingBuffer reach_buffer = stage1.buffer();
  const std::size_t keep = std::min(reach_buffer.size(), std::size_t(cfg.reach_stage1_items));
  // Stage 1's newest reach_stage1_items items (all by default), their rewards scaled by
  // reach_stage1_weight.
  if (keep < reach_buffer.size() || cfg.reach_stage1_weight != 1.0) {
    learn::TrainingBuffer newest = learn::TrainingBuffer::create(reach_buffer.config());
    for (std::size_t i = reach_buffer.size() - keep; i < reach_buffer.size(); ++i) {
      learn::TrainingItem item = reach_buffer[i];
      item.reward *= cfg.reach_stage1_weight;
      newest.log(std::move(item));
    }
    reach_buffer = std::move(newest);
  }
  return Stage2(cfg, seed, std::move(setup), std::move(sampler), stage1.network(),
                std::move(reach_buffer), stage1.config().train, std::move(net),
                learn::TrainingBuffer::create(cfg.buffer),
                learn::AnnealingSchedule::create(cfg.perturbation_noise));
}

void Stage2::check(const Stage2Config& config, const Stage1Config& stage1) {
  validate(config);
  check_test_steps(config, stage1.trial.world.time_step);
  Rng weights(0);
  (void)learn::PerturbationNetwork::create(network_config(config, stage1.arm), weights);
  (void)learn::TrainingBuffer::create(config.buffer);
  (void)learn::AnnealingSchedule::create(config.perturbation_noise);
}

const scene::TargetSample& Stage2::training_target(int i) {
  if (i < 0) throw ConfigError("Stage2::training_target.i", "must be >= 0");
  while (int(drawn_.size()) <= i) drawn_.push_back(sampler_->draw(train_targets_));
  return drawn_[std::size_t(i)];
}

std::vector<scene::TargetSample> Stage2::grid() const {
  return sampler_->grid(config_.grid);
}

GraspTrialResult Stage2::attempt(int i, const scene::TargetSample& where,
                                 const learn::ReachNetwork& reach,
                                 const learn::PerturbationNetwork& perturb,
                                 const std::atomic<bool>* cancel) const {
  // Trial i's noise (reach goal and perturbation) from its own generator.
  Rng rng(stream_seed(seed_, Stream::stage2_noise, std::uint64_t(i)));
  const double level = noise_at(i);
  const double reach_sd = config_.reach_noise;
  const bool own = config_.goal_source == GoalSource::own;
  return run_grasp_trial(
      *setup_, config_.trial, where,
      [&](const Eigen::Vector3d& loc) -> Eigen::Vector3d {
        if (!own) return reach.noisy_goal(loc, reach_sd, rng);
        Eigen::Vector3d q = where.motor_state.head<3>();
        for (int k = 0; k < 3; ++k) q[k] += reach_sd * standard_normal(rng);
        return q;
      },
      [&](const Eigen::Vector3d& goal) {
        return perturb.sample(goal, level, rng, config_.exploration_width).perturbation;
      },
      cancel);
}

bool Stage2::learn_from(const GraspTrialResult& r) {
  const detail::AddSeconds timed(learning_seconds_);
  // Which networks this trial teaches (Stage2Config::reach_phase).
  const bool reach_part = trials_done_ < config_.reach_phase;
  const bool perturbation_learns = !reach_part;
  const bool reach_learns = config_.reach_phase == 0 || reach_part;
  ++trials_done_;
  if (r.reach.end == TrialEnd::failed) ++failed_;
  if (r.opposition) ++opposition_;
  if (r.grasped) ++stable_;
  if (r.reward >= config_.min_reward) ++rewarded_;
  // With current_goal the items are keyed by where the target was seen, and the network
  // learns once the reach network has learnt from this trial too.
  const bool reaching = config_.goal_source == GoalSource::network;
  const bool current = reaching && config_.perturbation_input == PerturbationInput::current_goal;
  const Eigen::Vector3d key = current ? r.reach.retina_location : r.reach.goal;
  bool perturbation_logged = false;  // and so the perturbation network trained
  bool reach_trained = false;
  if (!perturbation_learns) {
    // The reach network's part: the perturbation only explores.
  } else if (config_.perturbation_rule == PerturbationRule::outcomes) {
    // Every reach that ran, grasped or not (a blown-up trial says nothing of the perturbation).
    if (r.reach.end != TrialEnd::failed && r.reach.end != TrialEnd::unseen) {
      perturb_buffer_.log(key, r.perturbation, r.reward);
      perturbation_logged = true;
    }
  } else if (r.reward >= config_.min_reward) {
    // The perturbation that led to the grasp-like touch, for the goal it perturbed...
    perturb_buffer_.log(key, r.perturbation, r.reward);
    perturbation_logged = true;
  }
  if (perturbation_logged && !current) train_perturbation();
  // The arm state of the best frame for what the retina saw: the reach network keeps
  // learning (issue 6), its goals drawn towards the states of the best-rewarded touches.
  const bool framed = config_.reach_frame != ReachFrame::seated || r.seated;
  if (reaching && reach_learns && r.reward > 0 && r.reward >= config_.reach_min_reward && framed) {
    const Eigen::Vector3d state = config_.reach_frame == ReachFrame::seated ? r.seated_joints
                                  : config_.reach_frame == ReachFrame::reflex && r.reflex_triggered
                                      ? r.reflex_joints
                                      : Eigen::Vector3d(r.reach.best_joints);
    const Eigen::Vector3d target = config_.reach_target == ReachTarget::unextended
                                       ? detail::unextended_goal(setup_->arm->spec().rest, state,
                                                                 setup_->config.goal_extension)
                                       : state;
    const Eigen::Vector3d seen = config_.reach_frame == ReachFrame::seated ? r.seated_location
                                 : config_.reach_frame == ReachFrame::reflex && r.reflex_triggered
                                     ? r.reflex_location
                                     : Eigen::Vector3d(r.reach.best_retina_location);
    const Eigen::Vector3d location =
        config_.reach_location == ReachLocation::at_frame ? seen : r.reach.retina_location;
    reach_buffer_.log(location, target, r.reward);
    reach_.train(reach_buffer_, reach_train_, train_rng_);
    reach_trained = true;
  }
  if (perturbation_logged && current) train_perturbation();
  return perturbation_logged || reach_trained;
}

learn::TrainingBuffer Stage2::perturbation_items() const {
  if (config_.goal_source != GoalSource::network ||
      config_.perturbation_input != PerturbationInput::current_goal)
    return perturb_buffer_;
  // Each item's retina location through the reach network as it is now.
  learn::TrainingBuffer mapped = learn::TrainingBuffer::create(perturb_buffer_.config());
  for (std::size_t i = 0; i < perturb_buffer_.size(); ++i) {
    const learn::TrainingItem& item = perturb_buffer_[i];
    mapped.log(reach_.goal(item.input), item.target, item.reward);
  }
  return mapped;
}

double Stage2::learning_rate_at(int i) const {
  const double factor = learn::AnnealingSchedule::create(config_.learning_rate_factor)
                            .value(std::max(0, i - config_.reach_phase));
  return config_.train.learning_rate * factor;
}

void Stage2::train_perturbation() {
  const learn::TrainingBuffer items = perturbation_items();
  learn::TrainConfig train = config_.train;
  train.learning_rate = learning_rate_at(trials_done_ - 1);  // the trial just learnt from
  if (config_.perturbation_rule == PerturbationRule::outcomes)
    perturb_.train_outcomes(items, train, config_.min_reward, train_rng_, config_.outcome_spread);
  else
    perturb_.train(items, train, train_rng_);
}

GraspTrialResult Stage2::run_trial() {
  const int i = trials_done_;
  GraspTrialResult r = attempt(i, training_target(i), reach_, perturb_);
  learn_from(r);
  return r;
}

std::vector<GraspTrialResult> Stage2::run_batch(int max_trials) {
  const int first = trials_done_;
  const int b = config_.batch;
  if (first >= config_.trials) return {};
  if (b > 1) {
    // The rest of the batch, side by side from the networks as they are, then learnt from.
    const int n = std::min(b - first % b, config_.trials - first);
    std::vector<scene::TargetSample> where;
    for (int k = 0; k < n; ++k) where.push_back(training_target(first + k));
    std::vector<GraspTrialResult> results(std::size_t(n), GraspTrialResult{});
    detail::parallel_for(std::size_t(n), config_.threads, [&](std::size_t k) {
      results[k] = attempt(first + int(k), where[k], reach_, perturb_);
    });
    for (const auto& r : results) learn_from(r);
    return results;
  }
  // batch 1: trial i+1 starts from the networks that trial i left. Its noise is its own
  // stream and its target is drawn in advance, so run from the networks trial i started
  // from it gives the result it would give after trial i, unless trial i taught a network
  // (detail::run_speculatively): the numbers of one trial at a time, in less time when most
  // trials teach nothing (in the perturbation part, most do not grasp).
  const int n = std::min(std::max(1, max_trials), config_.trials - first);
  const int lookahead = 2 * config_.threads;
  std::vector<scene::TargetSample> where;
  for (int k = 0; k < n; ++k) where.push_back(training_target(first + k));
  struct Networks {
    learn::ReachNetwork reach;
    learn::PerturbationNetwork perturb;
  };
  detail::SpeculationCount count;
  std::vector<GraspTrialResult> results = detail::run_speculatively<GraspTrialResult, Networks>(
      first, n, config_.threads, lookahead,
      [&] {
        return std::make_shared<const Networks>(Networks{reach_, perturb_});
      },
      [&](int i, const Networks& nets, const std::atomic<bool>& cancel) {
        return attempt(i, where[std::size_t(i - first)], nets.reach, nets.perturb, &cancel);
      },
      [&](int, const GraspTrialResult& r) { return learn_from(r); }, count);
  speculated_ += count.started;
  wasted_ += count.discarded;
  return results;
}

GraspEvaluation summarise(std::vector<GraspTrialResult> results, bool perturbed) {
  GraspEvaluation e;
  e.perturbed = perturbed;
  e.targets = int(results.size());
  for (const auto& r : results) {
    e.grasped += r.grasped;
    e.opposition += r.opposition;
    e.touched += r.reach.touched;
    e.failed += r.reach.end == TrialEnd::failed;
    e.sim_steps += r.reach.steps;
  }
  if (e.targets > 0) {
    e.grasp_success_rate = double(e.grasped) / e.targets;
    e.opposition_touch_rate = double(e.opposition) / e.targets;
    e.touch_rate = double(e.touched) / e.targets;
  }
  e.results = std::move(results);
  return e;
}

GraspEvaluation Stage2::evaluate(const std::vector<scene::TargetSample>& targets, bool perturbed,
                                 int threads, const std::atomic<bool>* cancel) const {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<GraspTrialResult> results(targets.size());
  const learn::ReachNetwork& reach = reach_;
  const learn::PerturbationNetwork& perturb = perturb_;
  const TrialSetup& setup = *setup_;
  const GraspTrialConfig& gc = config_.trial;
  const bool own = config_.goal_source == GoalSource::own;
  detail::parallel_for(targets.size(), threads, [&](std::size_t i) {
    if (cancel && cancel->load(std::memory_order_relaxed)) return;
    results[i] = run_grasp_trial(
        setup, gc, targets[i],
        [&](const Eigen::Vector3d& loc) -> Eigen::Vector3d {
          if (own) return targets[i].motor_state.head<3>();
          return reach.goal(loc);
        },
        [&](const Eigen::Vector3d& goal) -> Eigen::Vector3d {
          if (!perturbed) return Eigen::Vector3d::Zero();
          return perturb.best(goal).perturbation;
        },
        cancel);
  });
  GraspEvaluation e = summarise(std::move(results), perturbed);
  e.locations = targets;
  e.wall_time = seconds_since(t0);
  return e;
}

std::string Stage2::state_bytes() const {
  io::ByteWriter w;
  w.bytes("GRSPST2S");
  w.u32(1);
  auto blob = [&](const std::string& b) {
    w.u64(b.size());
    w.bytes(b);
  };
  blob(reach_.to_bytes());
  blob(reach_buffer_.to_bytes());
  blob(perturb_.to_bytes());
  blob(perturb_buffer_.to_bytes());
  std::ostringstream rng;
  rng << train_rng_;
  blob(rng.str());
  for (int v : {trials_done_, rewarded_, opposition_, stable_, failed_}) w.u64(std::uint64_t(v));
  return w.finish();
}

void Stage2::restore(std::string_view bytes, const std::string& source) {
  speculated_ = wasted_ = 0;
  io::ByteReader r(bytes, source);
  r.begin("GRSPST2S", "Stage 2 state");
  auto blob = [&](std::string_view what) { return r.bytes(r.u64(what), what); };
  learn::ReachNetwork reach = reach_;
  reach.from_bytes(blob("reach network"), source);
  learn::TrainingBuffer reach_buffer = reach_buffer_;
  reach_buffer.from_bytes(blob("reach buffer"), source);
  learn::PerturbationNetwork perturb = perturb_;
  perturb.from_bytes(blob("perturbation network"), source);
  learn::TrainingBuffer perturb_buffer = perturb_buffer_;
  perturb_buffer.from_bytes(blob("perturbation buffer"), source);
  Rng rng;
  std::istringstream in{std::string(blob("training-order stream"))};
  in >> rng;
  if (!in) r.fail("the training-order stream does not parse");
  // Trials done, then those rewarded, with an opposition touch, held stable, failed: each
  // a subset of the trials done (read whole, so that no count wraps to a negative int).
  std::uint64_t counts[5];
  for (std::uint64_t& c : counts) c = r.u64("counters");
  r.end();
  if (counts[0] > std::uint64_t(config_.trials))
    r.fail("more trials done than the config's trials");
  for (int k = 1; k < 5; ++k)
    if (counts[k] > counts[0])
      r.fail("counter " + std::to_string(k) + " (" + std::to_string(counts[k]) +
             ") exceeds the trials done (" + std::to_string(counts[0]) + ")");
  reach_ = std::move(reach);
  reach_buffer_ = std::move(reach_buffer);
  perturb_ = std::move(perturb);
  perturb_buffer_ = std::move(perturb_buffer);
  train_rng_ = rng;
  trials_done_ = int(counts[0]);
  rewarded_ = int(counts[1]);
  opposition_ = int(counts[2]);
  stable_ = int(counts[3]);
  failed_ = int(counts[4]);
  drawn_.clear();
  train_targets_ = scene::TargetStream::training(stream_seed(seed_, Stream::stage2_targets));
}

}  // namespace graspling::experiment

#include "graspling/experiment/stage1.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <thread>

#include "detail.hpp"
#include "graspling/common/binary_io.hpp"
#include "graspling/common/errors.hpp"
#include "speculation.hpp"

namespace graspling::experiment {

using namespace physics;
using detail::seconds_since;
using detail::Stream;
using detail::stream_seed;

namespace {}  // namespace

const char* to_string(NoiseClock clock) {
  return clock == NoiseClock::touches ? "touches" : "trials";
}

learn::ReachNetworkConfig Stage1Config::default_network() {
  learn::ReachNetworkConfig c;
  // The default retina reports x in ±0.50, y in -0.35..0.26 and depth 0.45-1.31 m for sampled
  // targets; a margin keeps the inputs inside [-1, 1] for a moved camera or mesh target.
  c.input_min = {-0.7, -0.5, 0.35};
  c.input_max = {0.7, 0.45, 1.45};
  return c;
}

learn::TrainConfig Stage1Config::default_train() {
  learn::TrainConfig t;
  t.epochs = 50;
  t.learning_rate = 0.03;  // the logged joints scatter ~0.25 rad: a smaller step averages them
  return t;
}

learn::AnnealingConfig Stage1Config::default_noise() {
  learn::AnnealingConfig a;
  a.shape = learn::AnnealingShape::Exponential;
  a.initial = 1.2;
  a.final_value = 0.3;
  a.time_constant = 10;  // touches (noise_clock)
  return a;
}

physics::Vec3 Stage1Config::default_touch_point() {
  // The target resting against the palm's underside: its radius plus the palm's half
  // thickness below the palm's centre line (0.02 + 0.01 = 0.03 m), 1 cm towards the fingers.
  const double below = default_target().cylinder.radius + body::ArmSpec{}.palm_half_extents.z();
  return {0.01, 0.0, -below};
}

TrialConfig Stage1Config::default_trial() {
  TrialConfig t;
  t.hand_point = default_touch_point();
  // The logged touches are first contacts on the near side of the target, so a reach aimed at
  // what the network learnt stops at the contact boundary; carried on 0.2 rad it touched
  // 80 / 76 % (Bullet / ODE, mean of seeds 1-5) against 65 / 67 % (docs/experiment.md).
  t.goal_extension = 0.2;
  // Pad cubes four times heavier on springs four times stiffer and more damped than PadSpec's:
  // the same lattice frequencies, a quarter of the deformation, a 50 : 1 target-to-cube mass
  // ratio instead of 200 : 1. The soft pad tore in 26 of 288 grasp trials on Bullet, this one
  // in none, on either engine (docs/results/2026-12-17-stiffer-pads.md).
  t.pads.cube_mass = 4 * t.pads.cube_mass;
  for (body::PadSpringSpec* s : {&t.pads.anchor, &t.pads.neighbour}) {
    s->stiffness *= 4;
    s->damping *= 4;
  }
  // m/s: above the creep floor of holds known to be good (1.1-1.4 cm/s peaks of the low-passed
  // slip on ODE with the target moving < 0.5 mm in the hand); a 2 cm/s slip sustained through
  // the lift would still carry the target past the test's 1 cm drift limit.
  t.touch.slip_threshold = 0.02;
  return t;
}

body::ArmSpec Stage1Config::default_arm() {
  body::ArmSpec a;
  for (auto& d : a.digits)
    if (d.is_thumb) d.max_flexion = 0.6;  // at 1.2 it curled round the 4 cm target and tore its pad
  // The start of every reach: the upper arm forward and a little down, the elbow folded, the
  // hand raised by the shoulder (an infant's hand near its face), so that a reach unfolds the
  // elbow and the palm comes at the target; from ArmSpec's rest (hand low, elbow at 1.6) the
  // hand rose into targets above it back first (docs/results/2026-12-17-stiffer-pads.md).
  a.rest = (body::MotorState() << 0.0, 0.2, 2.4, 0.0, 0.0).finished();
  // N m: the closure's torque, so the digits close by a limited force: about 1.8 N at a
  // fingertip, some 3.5 times the squeeze a 0.1 kg target needs at mu = 1 (the tuned gains'
  // 0.15 N m cap gave 3 N and slips on Bullet).
  a.max_torque[int(body::Dof::closure)] = 0.08;
  return a;
}

scene::TargetSamplerConfig Stage1Config::default_sampler() {
  scene::TargetSamplerConfig s;
  s.touch_point = default_touch_point();
  return s;
}

scene::TargetSpec Stage1Config::default_target() {
  scene::TargetSpec t;
  t.cylinder.radius = 0.02;
  t.cylinder.length = 0.2;
  return t;
}

void validate(const Stage1Config& c) {
  schema::check(c, "Stage1Config");  // every field's range, its sections' too
  if (c.threads < 1 || c.threads > 64)
    throw ConfigError("Stage1Config.threads",
                      "must be in [1, 64], got " + std::to_string(c.threads));
  for (int k = 0; k < 3; ++k)
    if (!(2 * c.goal_margin < c.arm.ranges[k].upper - c.arm.ranges[k].lower))
      throw ConfigError(
          "Stage1Config.goal_margin",
          "must leave each arm joint's range non-empty, got " + std::to_string(c.goal_margin));
  if (c.buffer.input_size != 3 || c.buffer.target_size != 3)
    throw ConfigError("Stage1Config.buffer", "items must be 3 -> 3 (retina location -> joints)");
  validate(c.trial);
}

Stage1::Stage1(Stage1Config config, std::shared_ptr<const TrialSetup> setup,
               std::shared_ptr<const scene::TargetSampler> sampler, learn::ReachNetwork network,
               learn::TrainingBuffer buffer, learn::AnnealingSchedule noise,
               scene::TargetStream train_targets, Rng train_rng)
    : config_(std::move(config)),
      setup_(std::move(setup)),
      sampler_(std::move(sampler)),
      network_(std::move(network)),
      buffer_(std::move(buffer)),
      noise_(std::move(noise)),
      train_targets_(std::move(train_targets)),
      train_rng_(std::move(train_rng)) {}

namespace {

// The config with the reach network's output ranges set from the arm's joints and the
// sampler's motor ranges.
Stage1Config with_goal_ranges(const Stage1Config& config) {
  Stage1Config cfg = config;
  for (int k = 0; k < 3; ++k) {
    const auto& joint = cfg.arm.ranges[k];
    const auto& space = cfg.sampler.motor_ranges[k];
    cfg.network.output_min[k] =
        std::max(joint.lower + cfg.goal_margin, space.lower - cfg.goal_widening);
    cfg.network.output_max[k] =
        std::min(joint.upper - cfg.goal_margin, space.upper + cfg.goal_widening);
  }
  return cfg;
}

}  // namespace

Stage1 Stage1::create(const Stage1Config& config, const BackendRegistry& registry,
                      const std::string& backend) {
  validate(config);
  Stage1Config cfg = with_goal_ranges(config);
  auto arm = std::make_shared<const body::ArmModel>(body::ArmModel::create(cfg.arm));
  auto setup = std::make_shared<const TrialSetup>(
      TrialSetup::create(registry, backend, arm, cfg.target, cfg.retina, cfg.trial));
  return assemble(std::move(cfg), std::move(arm), std::move(setup));
}

void Stage1::check(const Stage1Config& config) {
  validate(config);
  Stage1Config cfg = with_goal_ranges(config);
  auto arm = std::make_shared<const body::ArmModel>(body::ArmModel::create(cfg.arm));
  (void)scene::Target::create(cfg.target);
  (void)vision::Retina::create(cfg.retina);
  (void)assemble(std::move(cfg), std::move(arm), nullptr);
}

Stage1 Stage1::assemble(Stage1Config cfg, std::shared_ptr<const body::ArmModel> arm,
                        std::shared_ptr<const TrialSetup> setup) {
  auto sampler =
      std::make_shared<const scene::TargetSampler>(scene::TargetSampler::create(arm, cfg.sampler));
  Rng weights(stream_seed(cfg.seed, Stream::weights));
  learn::ReachNetwork net = learn::ReachNetwork::create(cfg.network, weights);
  learn::TrainingBuffer buffer = learn::TrainingBuffer::create(cfg.buffer);
  learn::AnnealingSchedule noise = learn::AnnealingSchedule::create(cfg.noise);
  const std::uint64_t seed = cfg.seed;
  Stage1 s(std::move(cfg), std::move(setup), std::move(sampler), std::move(net), std::move(buffer),
           std::move(noise), scene::TargetStream::training(seed),
           Rng(stream_seed(seed, Stream::training)));
  // The curriculum's narrowest radius is trial 0's: if a target lies within it, every later
  // (wider) radius has one too, so a start radius no target meets is refused here, before
  // any trial runs.
  if (s.config_.curriculum_trials > 0) s.training_target(0);
  return s;
}

double Stage1::curriculum_radius(int i) const {
  const int n = config_.curriculum_trials;
  if (n <= 0 || i >= n) return std::numeric_limits<double>::infinity();
  // The farthest corner of the sampler's motor ranges from the rest pose.
  const body::MotorState& rest = config_.arm.rest;
  double far2 = 0;
  for (int k = 0; k < 3; ++k) {
    const auto& r = config_.sampler.motor_ranges[k];
    far2 += std::pow(std::max(std::abs(r.lower - rest[k]), std::abs(r.upper - rest[k])), 2);
  }
  const double start = std::min(config_.curriculum_start, std::sqrt(far2));
  return start + (std::sqrt(far2) - start) * double(i) / n;
}

const scene::TargetSample& Stage1::training_target(int i) {
  if (i < 0) throw ConfigError("Stage1::training_target.i", "must be >= 0");
  const body::MotorState& rest = config_.arm.rest;
  while (int(drawn_.size()) <= i) {
    const double radius = curriculum_radius(int(drawn_.size()));
    for (int attempt = 0;; ++attempt) {
      scene::TargetSample t = sampler_->draw(train_targets_);
      if ((t.motor_state.head<3>() - rest.head<3>()).norm() <= radius) {
        drawn_.push_back(std::move(t));
        break;
      }
      if (attempt == 100000)
        throw ConfigError("Stage1Config.curriculum_start",
                          "no training target within " + std::to_string(radius) +
                              " rad of the rest pose in 10^5 draws: start it wider");
    }
  }
  return drawn_[std::size_t(i)];
}

std::vector<scene::TargetSample> Stage1::held_out_targets(int n) const {
  scene::TargetStream test = scene::TargetStream::test(config_.seed);
  return sampler_->draw(test, n);
}

TrialResult Stage1::attempt(int i, const scene::TargetSample& where, const Learnt& state,
                            const std::atomic<bool>* cancel) const {
  // The noise of trial i comes from its own generator, so trial i is reproducible from
  // (config, backend, seed, i) and the learning state.
  Rng noise_rng(stream_seed(config_.seed, Stream::noise, std::uint64_t(i)));
  const double schedule =
      noise_.value(config_.noise_clock == NoiseClock::touches ? state.rewarded : i);
  const double sd = schedule;
  TrialResult r = experiment::run_trial(
      *setup_, where,
      [&](const Eigen::Vector3d& loc) { return state.network.noisy_goal(loc, sd, noise_rng); },
      cancel);
  r.exploration_noise = sd;
  return r;
}

bool Stage1::learn_from(const TrialResult& r) {
  const detail::AddSeconds timed(learning_seconds_);
  ++trials_done_;
  if (r.end == TrialEnd::failed) ++failed_;
  if (!(r.touched && r.best_reward > 0)) return false;
  // Paper §5: the best frame pairs the seen location with the joint angles of that frame,
  // tagged with its reward; the network trains on the whole buffer after the trial.
  buffer_.log(r.retina_location, r.best_joints, r.best_reward);
  network_.train(buffer_, config_.train, train_rng_);
  ++rewarded_;
  return true;
}

TrialResult Stage1::run_trial() {
  const int i = trials_done_;
  const scene::TargetSample where = training_target(i);
  const Learnt now{network_, buffer_, rewarded_};
  TrialResult r = attempt(i, where, now);
  learn_from(r);
  return r;
}

std::vector<TrialResult> Stage1::run_batch(int max_trials) {
  const int first = trials_done_;
  const int n = std::min(std::max(1, max_trials), config_.trials - first);
  if (n <= 0) return {};
  // Trial i+1 needs the learning state trial i leaves, which changes only after a touch:
  // run speculatively (detail::run_speculatively), the numbers of one trial at a time.
  std::vector<scene::TargetSample> where;
  for (int k = 0; k < n; ++k) where.push_back(training_target(first + k));
  detail::SpeculationCount count;
  std::vector<TrialResult> results = detail::run_speculatively<TrialResult, Learnt>(
      first, n, config_.threads, 2 * config_.threads,
      [&] {
        return std::make_shared<const Learnt>(Learnt{network_, buffer_, rewarded_});
      },
      [&](int i, const Learnt& state, const std::atomic<bool>& cancel) {
        return attempt(i, where[std::size_t(i - first)], state, &cancel);
      },
      [&](int, const TrialResult& r) { return learn_from(r); }, count);
  speculated_ += count.started;
  wasted_ += count.discarded;
  return results;
}

int Stage1::trials_to_curve_point() const {
  int n = config_.trials - trials_done_;
  if (config_.curve_interval > 0)
    n = std::min(n, config_.curve_interval - trials_done_ % config_.curve_interval);
  return std::max(0, n);
}

Evaluation summarise(std::vector<TrialResult> results) {
  Evaluation e;
  e.targets = int(results.size());
  double sq = 0, miss_sum = 0, miss_sq = 0;
  int misses = 0;
  for (const TrialResult& r : results) {
    const double cm = 100.0 * r.closest_distance;
    sq += cm * cm;
    if (r.end == TrialEnd::failed) ++e.failed;
    if (r.end == TrialEnd::failed && r.touched_before_failure) ++e.touched_then_failed;
    if (r.touched) {
      ++e.touched;
    } else if (r.end != TrialEnd::failed) {
      ++misses;
      miss_sum += cm;
      miss_sq += cm * cm;
    }
  }
  if (e.targets > 0) {
    e.success_rate = double(e.touched) / e.targets;
    e.rmse_cm = std::sqrt(sq / e.targets);
  }
  if (misses > 0) e.miss_mean_cm = miss_sum / misses;
  if (misses > 1)
    e.miss_sd_cm = std::sqrt(
        std::max(0.0, (miss_sq - misses * e.miss_mean_cm * e.miss_mean_cm) / (misses - 1)));
  e.results = std::move(results);
  return e;
}

Evaluation Stage1::evaluate(const std::vector<scene::TargetSample>& targets, int threads,
                            const std::atomic<bool>* cancel) const {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<TrialResult> results(targets.size());
  const learn::ReachNetwork& net = network_;
  const TrialSetup& setup = *setup_;
  // Every held-out trial is independent (its own world, no noise, nothing learnt), so they
  // can run in any order on any thread and give the same numbers.
  auto one = [&](std::size_t i) {
    if (cancel && cancel->load(std::memory_order_relaxed)) return;
    results[i] = experiment::run_trial(
        setup, targets[i], [&](const Eigen::Vector3d& loc) { return net.goal(loc); }, cancel);
  };
  detail::parallel_for(targets.size(), threads, one);
  Evaluation e = summarise(std::move(results));
  e.wall_time = seconds_since(t0);
  return e;
}

int Stage1::train(int until, const BatchDone& done) {
  until = std::min(until, config_.trials);
  const int start = trials_done_;
  while (trials_done_ < until) {
    const int first = trials_done_;
    const int n = std::min({detail::kTrialsPerBatch - first % detail::kTrialsPerBatch,
                            trials_to_curve_point(), until - first});
    const std::vector<TrialResult> batch = run_batch(n);
    const bool curve_point =
        config_.curve_interval > 0 &&
        (trials_done_ % config_.curve_interval == 0 || trials_done_ == config_.trials);
    if (done) done(first, batch, curve_point);
  }
  return trials_done_ - start;
}

Stage1Report Stage1::run(const std::function<void(int, const TrialResult&)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  Stage1Report rep;
  rep.backend = setup_->backend;
  const auto curve_set = held_out_targets(config_.curve_targets);
  double evaluating = 0;  // s in the curve's evaluations
  auto curve_point = [&] {
    const auto t1 = std::chrono::steady_clock::now();
    const Evaluation e = evaluate(curve_set, config_.threads);
    rep.curve.push_back({trials_done_, e.rmse_cm, e.success_rate});
    evaluating += seconds_since(t1);
  };
  if (config_.curve_interval > 0) curve_point();
  train(config_.trials, [&](int first, const std::vector<TrialResult>& batch, bool point) {
    if (progress)
      for (std::size_t k = 0; k < batch.size(); ++k) progress(first + int(k), batch[k]);
    if (point) curve_point();
  });
  rep.training_wall_time = seconds_since(t0) - evaluating;
  rep.final_evaluation = evaluate(held_out_targets(config_.eval_targets), config_.threads);
  rep.trials = trials_done_;
  rep.rewarded_trials = rewarded_;
  rep.failed_trials = failed_;
  rep.wall_time = seconds_since(t0);
  return rep;
}

std::string Stage1::state_bytes() const {
  io::ByteWriter w;
  w.bytes("GRSPST1S");
  w.u32(1);
  auto blob = [&](const std::string& b) {
    w.u64(b.size());
    w.bytes(b);
  };
  blob(network_.to_bytes());
  blob(buffer_.to_bytes());
  std::ostringstream rng;
  rng << train_rng_;
  blob(rng.str());
  w.u64(std::uint64_t(trials_done_));
  w.u64(std::uint64_t(rewarded_));
  w.u64(std::uint64_t(failed_));
  return w.finish();
}

void Stage1::restore(std::string_view bytes, const std::string& source) {
  io::ByteReader r(bytes, source);
  r.begin("GRSPST1S", "Stage 1 state");
  auto blob = [&](std::string_view what) { return r.bytes(r.u64(what), what); };
  learn::ReachNetwork net = network_;
  net.from_bytes(blob("reach network"), source);
  learn::TrainingBuffer buf = buffer_;
  buf.from_bytes(blob("reach buffer"), source);
  Rng rng;
  std::istringstream in{std::string(blob("training-order stream"))};
  in >> rng;
  if (!in) r.fail("the training-order stream does not parse");
  const auto done = r.u64("trials done"), rewarded = r.u64("rewarded"), failed = r.u64("failed");
  r.end();
  if (done > std::uint64_t(config_.trials)) r.fail("more trials done than the config's trials");
  if (rewarded > done || failed > done)
    r.fail("more rewarded or failed trials than trials done (" + std::to_string(rewarded) + ", " +
           std::to_string(failed) + " of " + std::to_string(done) + ")");
  network_ = std::move(net);
  buffer_ = std::move(buf);
  train_rng_ = rng;
  trials_done_ = int(done);
  rewarded_ = int(rewarded);
  failed_ = int(failed);
  drawn_.clear();  // targets are redrawn from the start of the stream on demand
  train_targets_ = scene::TargetStream::training(config_.seed);
}

}  // namespace graspling::experiment

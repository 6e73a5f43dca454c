#include "graspling/experiment/soak.hpp"

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <mutex>

#include "detail.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/common/random.hpp"

namespace graspling::experiment {

void validate(const SoakConfig& c) {
  auto probability = [](double p, const char* field) {
    if (!(p >= 0 && p <= 1))
      throw ConfigError(field, "must be in [0, 1], got " + std::to_string(p));
  };
  if (c.trials < 1 || c.trials > 10'000'000)
    throw ConfigError("SoakConfig.trials",
                      "must be in [1, 10000000], got " + std::to_string(c.trials));
  if (c.threads < 1 || c.threads > 256)
    throw ConfigError("SoakConfig.threads",
                      "must be in [1, 256], got " + std::to_string(c.threads));
  probability(c.wild_goal_probability, "SoakConfig.wild_goal_probability");
  probability(c.stop_probability, "SoakConfig.stop_probability");
  probability(c.fast_probability, "SoakConfig.fast_probability");
  if (!(c.goal_noise >= 0 && c.goal_noise <= 3))
    throw ConfigError("SoakConfig.goal_noise",
                      "must be in [0, 3] rad, got " + std::to_string(c.goal_noise));
  if (!(c.fast_reach_time > 0 && c.fast_reach_time <= 10))
    throw ConfigError("SoakConfig.fast_reach_time",
                      "must be in (0, 10] s, got " + std::to_string(c.fast_reach_time));
  for (int k = 0; k < 3; ++k)
    if (!(c.perturbation_min[k] <= c.perturbation_max[k]) ||
        !(std::abs(c.perturbation_min[k]) <= 3.2 && std::abs(c.perturbation_max[k]) <= 3.2))
      throw ConfigError(
          "SoakConfig.perturbation_min",
          "each must be <= perturbation_max and within +-3.2 rad (DOF " + std::to_string(k) + ")");
  if (!(c.audit_distance > 0) || !std::isfinite(c.audit_distance))
    throw ConfigError("SoakConfig.audit_distance",
                      "must be > 0 m, got " + std::to_string(c.audit_distance));
  if (c.memory_interval < 1)
    throw ConfigError("SoakConfig.memory_interval",
                      "must be >= 1 trial, got " + std::to_string(c.memory_interval));
}

SoakTrial soak_trial(const TrialSetup& setup, const GraspTrialConfig& trial,
                     const scene::TargetSampler& sampler, const SoakConfig& config,
                     std::uint64_t trial_seed) {
  SoakTrial t;
  Rng rng(trial_seed);
  auto targets = scene::TargetStream::training(detail::splitmix(trial_seed));
  t.where = sampler.draw(targets);
  const auto& ranges = setup.arm->spec().ranges;
  t.wild_goal = uniform01(rng) < config.wild_goal_probability;
  for (int k = 0; k < 3; ++k) {
    const double lo = ranges[std::size_t(k)].lower, hi = ranges[std::size_t(k)].upper;
    double g = t.wild_goal ? uniform(rng, lo, hi)
                           : t.where.motor_state[k] + config.goal_noise * standard_normal(rng);
    if (uniform01(rng) < config.stop_probability) {
      g = uniform01(rng) < 0.5 ? lo : hi;
      t.stop_goal = true;
    }
    t.goal[k] = std::clamp(g, lo, hi);
    t.perturbation[k] = uniform(rng, config.perturbation_min[std::size_t(k)],
                                config.perturbation_max[std::size_t(k)]);
  }
  t.fast = uniform01(rng) < config.fast_probability;
  const Eigen::Vector3d goal = t.goal, perturbation = t.perturbation;
  auto goal_of = [&](const Eigen::Vector3d&) { return goal; };
  auto perturb_of = [&](const Eigen::Vector3d&) { return perturbation; };
  if (t.fast) {
    TrialSetup fast = setup;
    fast.config.reach_time = config.fast_reach_time;
    t.result = run_grasp_trial(fast, trial, t.where, goal_of, perturb_of);
  } else {
    t.result = run_grasp_trial(setup, trial, t.where, goal_of, perturb_of);
  }
  return t;
}

std::string audit(const GraspTrialResult& g, double max_distance) {
  const TrialResult& r = g.reach;
  auto finite = [](const auto& v) { return v.allFinite(); };
  if (!finite(r.final_joints) || !finite(r.final_hand) || !finite(r.best_joints) ||
      !finite(r.best_target_position) || !finite(r.best_retina_location) ||
      !finite(r.closest_joints) || !std::isfinite(r.closest_distance) ||
      !std::isfinite(r.target_max_shift) || !std::isfinite(g.max_deviation) ||
      !std::isfinite(g.target_shift_closed) || !std::isfinite(g.test.drift) ||
      !std::isfinite(g.test.max_slip) || !std::isfinite(g.reward))
    return "a non-finite number in the result";
  if ((r.final_hand - r.target_position).norm() > max_distance)
    return "the hand ended " + std::to_string((r.final_hand - r.target_position).norm()) +
           " m from the target's place";
  if (r.target_max_shift > max_distance)
    return "the target moved " + std::to_string(r.target_max_shift) + " m";
  if (r.best_reward < 0 || g.reward < 0) return "a negative reward";
  return {};
}

double resident_mib() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  if (!(statm >> pages >> resident)) return 0;
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

namespace {

std::string cause_of(const GraspTrialResult& g) {
  const TrialResult& r = g.reach;
  if (!r.state_problem.empty()) return "state_check: " + r.state_problem;
  if (!r.pads_intact) return "pads_torn";
  switch (r.status.code) {
    case physics::StepStatus::Code::non_finite:
      return "non_finite";
    case physics::StepStatus::Code::runaway_velocity:
      return "runaway_velocity";
    default:
      return "failed";
  }
}

// The cause's kind, for the counts ("state_check: link ..." counts as "state_check").
std::string kind_of(const std::string& cause) {
  const auto colon = cause.find(':');
  return colon == std::string::npos ? cause : cause.substr(0, colon);
}

}  // namespace

SoakResult run_soak(const TrialSetup& setup, const GraspTrialConfig& trial,
                    const scene::TargetSampler& sampler, const SoakConfig& config,
                    const SoakProgress& progress) {
  validate(config);
  validate(trial);
  const auto t0 = std::chrono::steady_clock::now();
  SoakResult out;
  out.memory.emplace_back(0, resident_mib());
  // Blocks of memory_interval trials, each run on the threads, then counted in trial order.
  for (int first = 0; first < config.trials; first += config.memory_interval) {
    const int n = std::min(config.memory_interval, config.trials - first);
    std::vector<SoakTrial> block(static_cast<std::size_t>(n));
    detail::parallel_for(std::size_t(n), config.threads, [&](std::size_t k) {
      const int i = first + int(k);
      block[k] =
          soak_trial(setup, trial, sampler, config,
                     detail::stream_seed(config.seed, detail::Stream::soak, std::uint64_t(i)));
    });
    for (int k = 0; k < n; ++k) {
      const SoakTrial& t = block[std::size_t(k)];
      const GraspTrialResult& g = t.result;
      const int i = first + k;
      ++out.trials;
      ++out.outcomes[outcome(g)];
      out.fast_trials += t.fast;
      out.stop_goals += t.stop_goal;
      out.wild_goals += t.wild_goal;
      out.grasp_tests += g.tested;
      out.sim_steps += g.reach.steps;
      SoakFailure f;
      f.trial = i;
      f.trial_seed = detail::stream_seed(config.seed, detail::Stream::soak, std::uint64_t(i));
      f.fast = t.fast;
      f.goal = t.goal;
      f.perturbation = t.perturbation;
      if (g.reach.end == TrialEnd::failed) {
        f.cause = cause_of(g);
        ++out.failure_causes[kind_of(f.cause)];
        out.detected.push_back(f);
      } else if (std::string finding = audit(g, config.audit_distance); !finding.empty()) {
        f.cause = std::move(finding);
        out.undetected.push_back(f);
      }
    }
    out.memory.emplace_back(out.trials, resident_mib());
    out.wall_time = detail::seconds_since(t0);
    if (progress) progress(out);
  }
  out.wall_time = detail::seconds_since(t0);
  return out;
}

}  // namespace graspling::experiment

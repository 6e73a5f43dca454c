#include "graspling/experiment/grasp_ceiling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include "detail.hpp"
#include "graspling/common/errors.hpp"

namespace graspling::experiment {

namespace {
// m: a target whose axis lies further than this from the hand point when the hand has closed
// is out of the hand (the hand point is where the axis lies in the open hand): shoved away.
constexpr double kShoved = 0.03;
}  // namespace

void validate(const GraspCeilingConfig& c) {
  for (int k = 0; k < 3; ++k) {
    if (c.points[k] < 1 || c.points[k] > 41)
      throw ConfigError("GraspCeilingConfig.points",
                        "each count must be in [1, 41], got " + std::to_string(c.points[k]));
    if (!(c.span[k] >= 0 && c.span[k] <= 2))
      throw ConfigError("GraspCeilingConfig.span",
                        "each must be in [0, 2] rad, got " + std::to_string(c.span[k]));
    if (!(std::abs(c.center[k]) <= 2))
      throw ConfigError("GraspCeilingConfig.center",
                        "each must be in [-2, 2] rad, got " + std::to_string(c.center[k]));
  }
  if (c.threads < 1 || c.threads > 64)
    throw ConfigError("GraspCeilingConfig.threads",
                      "must be in [1, 64], got " + std::to_string(c.threads));
}

std::vector<Eigen::Vector3d> ceiling_candidates(const GraspCeilingConfig& c) {
  validate(c);
  auto values = [&](int k) {
    std::vector<double> v;
    const int n = c.points[k];
    for (int i = 0; i < n; ++i)
      v.push_back(n == 1 ? 0.0 : -c.span[k] + 2.0 * c.span[k] * double(i) / double(n - 1));
    return v;
  };
  std::vector<Eigen::Vector3d> out;
  for (double a : values(0))
    for (double b : values(1))
      for (double e : values(2)) out.emplace_back(a, b, e);
  std::stable_sort(out.begin(), out.end(), [](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
    return x.squaredNorm() < y.squaredNorm() - 1e-12;
  });
  const Eigen::Vector3d center(c.center[0], c.center[1], c.center[2]);
  for (auto& v : out) v += center;
  return out;
}

const char* to_string(GraspFailure f) {
  switch (f) {
    case GraspFailure::none:
      return "grasped";
    case GraspFailure::missed:
      return "missed";
    case GraspFailure::pushed_off:
      return "pushed_off";
    case GraspFailure::shoved_away:
      return "shoved_away";
    case GraspFailure::no_opposition:
      return "no_opposition";
    case GraspFailure::dropped:
      return "dropped";
    case GraspFailure::lost_contact:
      return "lost_contact";
    case GraspFailure::slipped:
      return "slipped";
    case GraspFailure::pad_torn:
      return "pad_torn";
    case GraspFailure::engine_failure:
      return "engine_failure";
  }
  return "?";
}

GraspFailure grasp_failure(const GraspTrialResult& r) {
  if (r.grasped) return GraspFailure::none;
  if (r.reach.end == TrialEnd::failed)
    return r.reach.pads_intact ? GraspFailure::engine_failure : GraspFailure::pad_torn;
  if (r.tested) {
    if (!r.test.stayed) return GraspFailure::dropped;
    if (!r.test.contact_kept) return GraspFailure::lost_contact;
    return GraspFailure::slipped;
  }
  if (!r.reflex_triggered) return r.reach.touched ? GraspFailure::pushed_off : GraspFailure::missed;
  if (r.hand_to_axis_closed > kShoved) return GraspFailure::shoved_away;
  return GraspFailure::no_opposition;
}

namespace {

// goal_at(k, retina location) gives location k's goal; it must be safe to call from threads.
using GoalAt = std::function<Eigen::Vector3d(std::size_t, const Eigen::Vector3d&)>;

CeilingReport search(const TrialSetup& setup, const GraspTrialConfig& trial,
                     const std::vector<scene::TargetSample>& locations, const GoalAt& goal_at,
                     const GraspCeilingConfig& config) {
  const auto t0 = std::chrono::steady_clock::now();
  validate(config);
  validate(trial);
  CeilingReport rep;
  rep.candidates = ceiling_candidates(config);
  rep.points.resize(locations.size());
  detail::parallel_for(locations.size(), config.threads, [&](std::size_t k) {
    CeilingPoint& p = rep.points[k];
    p.where = locations[k];
    for (const Eigen::Vector3d& pert : rep.candidates) {
      const GraspTrialResult r = run_grasp_trial(
          setup, trial, p.where, [&](const Eigen::Vector3d& seen) { return goal_at(k, seen); },
          [&](const Eigen::Vector3d&) { return pert; });
      if (p.tried == 0) p.goal = r.reach.goal;
      const GraspFailure f = grasp_failure(r);
      p.outcomes.push_back(f);
      p.trials.push_back(r);
      ++p.causes[std::size_t(f)];
      ++p.tried;
      if (f == GraspFailure::none) {
        if (!p.graspable) p.best = pert;
        p.graspable = true;
        ++p.grasps;
        if (config.stop_at_first) break;
      }
    }
  });
  const bool zero_first = !rep.candidates.empty() && rep.candidates[0].isZero();
  for (const CeilingPoint& p : rep.points) {
    rep.graspable += p.graspable;
    rep.trials += p.tried;
    if (zero_first && !p.outcomes.empty() && p.outcomes[0] == GraspFailure::none)
      ++rep.unperturbed_grasps;
    for (int c = 0; c < kGraspFailures; ++c) rep.causes[c] += p.causes[c];
  }
  rep.ceiling = rep.points.empty() ? 0.0 : double(rep.graspable) / double(rep.points.size());
  rep.wall_time = detail::seconds_since(t0);
  return rep;
}

}  // namespace

CeilingReport grasp_ceiling(const TrialSetup& setup, const GraspTrialConfig& trial,
                            const std::vector<scene::TargetSample>& locations,
                            const std::vector<Eigen::Vector3d>& goals,
                            const GraspCeilingConfig& config) {
  if (goals.size() != locations.size())
    throw ConfigError("grasp_ceiling.goals", "needs one goal per location (" +
                                                 std::to_string(locations.size()) + "), got " +
                                                 std::to_string(goals.size()));
  return search(
      setup, trial, locations, [&](std::size_t k, const Eigen::Vector3d&) { return goals[k]; },
      config);
}

CeilingReport grasp_ceiling(const TrialSetup& setup, const GraspTrialConfig& trial,
                            const std::vector<scene::TargetSample>& locations,
                            const learn::ReachNetwork& network, const GraspCeilingConfig& config) {
  return search(
      setup, trial, locations,
      [&](std::size_t, const Eigen::Vector3d& seen) { return network.goal(seen); }, config);
}

const char* to_string(CeilingStart start) {
  return start == CeilingStart::own ? "own" : "network";
}

CeilingReport grasp_ceiling(const Stage1& stage1, const Stage2Config& stage2, CeilingStart from,
                            const GraspCeilingConfig& config) {
  validate(stage2);
  const std::vector<scene::TargetSample> grid = stage1.sampler().grid(stage2.grid);
  if (from == CeilingStart::network)
    return grasp_ceiling(stage1.setup(), stage2.trial, grid, stage1.network(), config);
  std::vector<Eigen::Vector3d> own;
  for (const auto& where : grid) own.push_back(where.motor_state.head<3>());
  return grasp_ceiling(stage1.setup(), stage2.trial, grid, own, config);
}

CeilingReport grasp_ceiling(const Stage1& stage1, const Stage2Config& stage2,
                            const std::vector<Eigen::Vector3d>& goals,
                            const GraspCeilingConfig& config) {
  validate(stage2);
  return grasp_ceiling(stage1.setup(), stage2.trial, stage1.sampler().grid(stage2.grid), goals,
                       config);
}

}  // namespace graspling::experiment

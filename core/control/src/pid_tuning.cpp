#include "graspling/control/pid_tuning.hpp"

#include <cmath>
#include <random>

#include "graspling/body/hand_arm.hpp"
#include "graspling/common/errors.hpp"

namespace graspling::control {

using body::kDofs;

void validate(const PidTuningConfig& c) {
  if (c.goals < 1) throw ConfigError("PidTuningConfig.goals", "must be >= 1");
  if (!(c.goal_margin >= 0 && c.goal_margin < 0.5))
    throw ConfigError("PidTuningConfig.goal_margin", "must be in [0, 0.5)");
  if (!(c.error_weight >= 0)) throw ConfigError("PidTuningConfig.error_weight", "must be >= 0");
  validate(c.reach);
  physics::validate(c.world);
}

std::vector<body::MotorState> tuning_goals(const body::ArmSpec& spec, const PidTuningConfig& c) {
  validate(c);
  std::mt19937_64 rng(c.seed);
  // Uniform in [0, 1) from the top 53 bits: the same numbers with every standard library.
  auto u01 = [&] { return double(rng() >> 11) * 0x1.0p-53; };
  std::vector<body::MotorState> goals;
  for (int i = 0; i < c.goals; ++i) {
    body::MotorState g;
    for (int k = 0; k < kDofs; ++k) {
      const double lo = spec.ranges[k].lower + c.goal_margin;
      const double hi = spec.ranges[k].upper - c.goal_margin;
      g[k] = lo + (hi - lo) * u01();
    }
    goals.push_back(g);
  }
  return goals;
}

ReachMeasure reach_measure(const physics::BackendRegistry& registry, const std::string& backend,
                           const body::ArmSpec& spec, const ArmControllerConfig& gains,
                           const PidTuningConfig& c) {
  validate(c);
  validate(gains);
  auto model = std::make_shared<const body::ArmModel>(body::ArmModel::create(spec));
  ReachMeasure m;
  for (const auto& goal : tuning_goals(spec, c)) {
    auto world = registry.create(backend, c.world);
    body::HandArm arm = body::HandArm::build(*world, model, spec.rest);
    ArmController controller(arm, gains);
    ReachResult r = run_reach(*world, arm, controller, goal, c.reach);
    ++m.goals;
    if (!r.status.ok()) {
      ++m.failed;
      m.value += c.reach.timeout + c.error_weight * 1.0;
      m.mean_settle_time += c.reach.timeout;
      m.mean_max_joint_error += 1.0;
      continue;
    }
    m.settled += r.settled;
    const double t = r.settled ? r.settle_time : c.reach.timeout;
    m.value += t + c.error_weight * r.max_joint_error;
    m.mean_settle_time += t;
    m.mean_max_joint_error += r.max_joint_error;
    for (double o : r.overshoot) m.mean_overshoot += o / kDofs;
  }
  m.value /= m.goals;
  m.mean_settle_time /= m.goals;
  m.mean_max_joint_error /= m.goals;
  m.mean_overshoot /= m.goals;
  return m;
}

namespace {
ArmControllerConfig scaled(const ArmControllerConfig& start, const std::vector<double>& x) {
  ArmControllerConfig c = start;
  for (int k = 0; k < kDofs; ++k) {
    const double sp = std::exp(x[2 * k]), sd = std::exp(x[2 * k + 1]);
    c.gains[k].kp *= sp;
    c.gains[k].ki *= sp;
    c.gains[k].kd *= sd;
  }
  return c;
}
}  // namespace

PidTuningResult tune_pid(const physics::BackendRegistry& registry, const std::string& backend,
                         const body::ArmSpec& spec, const ArmControllerConfig& start,
                         const PidTuningConfig& c) {
  validate(c);
  validate(start);
  PidTuningResult r;
  r.before = start;
  r.measure_before = reach_measure(registry, backend, spec, start, c);
  auto objective = [&](const std::vector<double>& x) {
    return reach_measure(registry, backend, spec, scaled(start, x), c).value;
  };
  NelderMeadResult nm = nelder_mead(objective, std::vector<double>(2 * kDofs, 0.0), c.search);
  r.after = nm.value < r.measure_before.value ? scaled(start, nm.x) : start;
  r.measure_after = reach_measure(registry, backend, spec, r.after, c);
  r.evaluations = nm.evaluations + 2;
  r.best_by_evaluation = nm.best_by_evaluation;
  return r;
}

}  // namespace graspling::control

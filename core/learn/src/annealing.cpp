#include "graspling/learn/annealing.hpp"

#include <cmath>
#include <string>

#include "graspling/common/errors.hpp"

namespace graspling::learn {

AnnealingConfig stage1_reach_noise() {
  AnnealingConfig c;
  c.shape = AnnealingShape::Exponential;
  c.initial = 0.6;
  c.final_value = 0.01;
  c.time_constant = 60.0;
  c.end_trial = 300.0;
  return c;
}

AnnealingConfig stage2_perturbation_noise() {
  AnnealingConfig c;
  c.shape = AnnealingShape::Exponential;
  c.initial = 0.5;
  c.final_value = 0.03;
  c.time_constant = 100.0;
  c.end_trial = 500.0;
  return c;
}

AnnealingSchedule AnnealingSchedule::create(const AnnealingConfig& config) {
  schema::check(config, "AnnealingConfig");
  AnnealingSchedule s;
  s.config_ = config;
  return s;
}

double AnnealingSchedule::value(double trial) const {
  const double t = trial > 0.0 ? trial : 0.0;
  const AnnealingConfig& c = config_;
  switch (c.shape) {
    case AnnealingShape::Exponential:
      return c.final_value + (c.initial - c.final_value) * std::exp(-t / c.time_constant);
    case AnnealingShape::Linear:
      if (t >= c.end_trial) return c.final_value;
      return c.initial + (c.final_value - c.initial) * (t / c.end_trial);
    case AnnealingShape::Constant:
      return c.initial;
  }
  return c.initial;
}

}  // namespace graspling::learn

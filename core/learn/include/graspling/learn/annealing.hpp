#pragma once
/// Annealing schedules: exploration noise that starts high and falls over the trials (paper §5:
/// "the noise term is initialised to a high value, and gradually annealed over trials"; §6: the
/// perturbation network's outputs are "annealed with noise over the course of Stage 2").

#include "graspling/common/schema.hpp"

namespace graspling::learn {

/// The shape of a schedule.
enum class AnnealingShape : unsigned char {
  /// value(t) = final + (initial - final) * exp(-t / time_constant): initial at t = 0,
  /// final + (initial - final)/e at t = time_constant, approaching final for t >> time_constant.
  Exponential = 0,
  /// value(t) = initial + (final - initial) * t / end_trial for t < end_trial, final afterwards.
  Linear = 1,
  /// value(t) = initial for every t (no annealing; for ablations).
  Constant = 2,
};

/// A schedule's description. Values are in the unit of what is annealed (rad of goal noise in
/// Stage 1, bank-activity units in Stage 2); times are in trials.
struct AnnealingConfig {
  AnnealingShape shape = AnnealingShape::Exponential;  ///< The curve.
  double initial = 1.0;                                ///< Value at trial 0.
  double final_value = 0.0;     ///< Asymptote (Exponential) or value from end_trial on (Linear).
  double time_constant = 60.0;  ///< Exponential only: trials for the excess to fall by 1/e (> 0).
  double end_trial = 300.0;     ///< Linear only: trial at which final_value is reached (> 0).
};

inline constexpr schema::Choice<AnnealingShape> kAnnealingShapes[] = {
    {"exponential", AnnealingShape::Exponential},
    {"linear", AnnealingShape::Linear},
    {"constant", AnnealingShape::Constant}};

/// A schedule's unit is its section's (noise in rad, a factor).
template <class V>
void fields(V& v, schema::Tag<AnnealingConfig>) {
  v.choice("shape", &AnnealingConfig::shape, kAnnealingShapes, "the curve");
  v.field("initial", &AnnealingConfig::initial, {nullptr, schema::at_least(0), "value at trial 0"});
  v.field("final_value", &AnnealingConfig::final_value,
          {nullptr, schema::at_least(0),
           "asymptote (exponential) or value from end_trial on (linear)"});
  v.field("time_constant", &AnnealingConfig::time_constant,
          {"trials", schema::above(0), "exponential: trials for the excess to fall by 1/e"});
  v.field("end_trial", &AnnealingConfig::end_trial,
          {"trials", schema::above(0), "linear: the trial at which final_value is reached"});
}

/// The paper's Stage 1 reach noise: sd of Gaussian noise added to each goal joint angle, in rad.
/// Exponential from 0.6 rad to 0.01 rad with a 60-trial time constant, so it is at 0.23 rad after
/// 60 trials and below 0.015 rad by trial 300, the paper's length of Stage 1.
AnnealingConfig stage1_reach_noise();

/// Stage 2 exploration: sd of Gaussian noise added to each perturbation bank unit's activity
/// (activities are in (0, 1)). Exponential from 0.5 to 0.03 with a 100-trial time constant.
AnnealingConfig stage2_perturbation_noise();

/// A validated schedule: value(trial) of the annealed quantity.
class AnnealingSchedule {
 public:
  /// Validates `config`; throws ConfigError naming the field ("AnnealingConfig.time_constant",
  /// ...).
  static AnnealingSchedule create(const AnnealingConfig& config);
  /// The description this schedule was created with.
  const AnnealingConfig& config() const { return config_; }
  /// The value at `trial` (0-based, >= 0; a negative trial counts as 0).
  double value(double trial) const;

 private:
  AnnealingSchedule() = default;
  AnnealingConfig config_;
};

}  // namespace graspling::learn

#include "graspling/learn/population_code.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "graspling/common/errors.hpp"

namespace graspling::learn {

PopulationCode PopulationCode::create(const PopulationCodeConfig& config) {
  if (config.size < 3 || config.size > (1 << 16))
    throw ConfigError("PopulationCodeConfig.size",
                      "a bank needs between 3 and 65536 units (WTA refines the winner with its two "
                      "neighbours), got " +
                          std::to_string(config.size));
  if (!std::isfinite(config.min) || !std::isfinite(config.max) || !(config.max > config.min))
    throw ConfigError("PopulationCodeConfig.max",
                      "the range [min, max] must be finite and "
                      "non-empty (max > min), got [" +
                          std::to_string(config.min) + ", " + std::to_string(config.max) + "]");
  if (!std::isfinite(config.tuning_width) || config.tuning_width <= 0.0)
    throw ConfigError(
        "PopulationCodeConfig.tuning_width",
        "must be finite and > 0 unit spacings, got " + std::to_string(config.tuning_width));
  PopulationCode code;
  code.config_ = config;
  code.spacing_ = (config.max - config.min) / (config.size - 1);
  code.sigma_ = config.tuning_width * code.spacing_;
  return code;
}

double PopulationCode::preferred(int i) const {
  if (i < 0 || i >= config_.size)
    throw ConfigError("PopulationCode.unit", "must be in [0, " + std::to_string(config_.size) +
                                                 "), got " + std::to_string(i));
  // The last unit sits exactly on max, not on min + (size-1)*spacing with rounding.
  if (i == config_.size - 1) return config_.max;
  return config_.min + i * spacing_;
}

Eigen::VectorXd PopulationCode::encode(double value) const {
  Eigen::VectorXd a(config_.size);
  const double inv = 1.0 / (2.0 * sigma_ * sigma_);
  for (int i = 0; i < config_.size; ++i) {
    const double d = value - preferred(i);
    a[i] = std::exp(-d * d * inv);
  }
  return a;
}

Eigen::VectorXd PopulationCode::encode(std::span<const double> values) const {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(config_.size);
  for (double v : values) a = a.cwiseMax(encode(v));
  return a;
}

int PopulationCode::winner(const Eigen::VectorXd& activity) const {
  if (activity.size() != config_.size)
    throw ConfigError("PopulationCode.activity", "has " + std::to_string(activity.size()) +
                                                     " values, the bank has " +
                                                     std::to_string(config_.size) + " units");
  int best = 0;
  for (int i = 1; i < config_.size; ++i)
    if (activity[i] > activity[best]) best = i;
  return best;
}

Decoded PopulationCode::decode(const Eigen::VectorXd& activity) const {
  const int k = winner(activity);
  const int n = config_.size;
  const double s = spacing_;
  double value = preferred(k);
  if (k > 0 && k < n - 1) {
    const double l = activity[k - 1], c = activity[k], r = activity[k + 1];
    double offset = 0.0;  // in spacings
    if (l > 0.0 && c > 0.0 && r > 0.0) {
      // Gaussian interpolation: log activity of a Gaussian bump is a parabola.
      const double ll = std::log(l), lc = std::log(c), lr = std::log(r);
      const double den = ll - 2.0 * lc + lr;
      if (den < 0.0) offset = 0.5 * (ll - lr) / den;
    } else {
      const double den = l - 2.0 * c + r;
      if (den < 0.0) offset = 0.5 * (l - r) / den;
    }
    value += std::clamp(offset, -0.5, 0.5) * s;
  } else {
    // Edge: no outer neighbour, so solve the Gaussian ratio of the winner and its inner
    // neighbour with the known sigma: v = midpoint + sigma^2 ln(a_hi / a_lo) / s.
    const int lo = k == 0 ? 0 : n - 2;
    const double a_lo = activity[lo], a_hi = activity[lo + 1];
    if (a_lo > 0.0 && a_hi > 0.0) {
      const double mid = 0.5 * (preferred(lo) + preferred(lo + 1));
      const double v = mid + sigma_ * sigma_ * std::log(a_hi / a_lo) / s;
      value = k == 0 ? std::clamp(v, preferred(0), mid) : std::clamp(v, mid, preferred(n - 1));
    }
  }
  return {k, std::clamp(value, config_.min, config_.max)};
}

double PopulationCode::normalise(double value) const {
  return 2.0 * (value - config_.min) / (config_.max - config_.min) - 1.0;
}

}  // namespace graspling::learn

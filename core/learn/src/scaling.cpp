#include "graspling/learn/scaling.hpp"

#include <cmath>

#include "graspling/common/errors.hpp"

namespace graspling::learn {

Scaling Scaling::create(const Eigen::VectorXd& min, const Eigen::VectorXd& max,
                        const std::string& field) {
  if (min.size() != max.size() || min.size() == 0)
    throw ConfigError(field, "min and max must have the same, non-zero number of components");
  for (Eigen::Index i = 0; i < min.size(); ++i) {
    if (!std::isfinite(min[i]) || !std::isfinite(max[i]) || !(max[i] > min[i]))
      throw ConfigError(field, "component " + std::to_string(i) + ": the range [" +
                                   std::to_string(min[i]) + ", " + std::to_string(max[i]) +
                                   "] must be finite and non-empty (max > min)");
  }
  Scaling s;
  s.min_ = min;
  s.max_ = max;
  s.half_span_ = 0.5 * (max - min);
  s.centre_ = 0.5 * (max + min);
  return s;
}

Eigen::VectorXd Scaling::to_unit(const Eigen::VectorXd& x) const {
  return ((x - centre_).array() / half_span_.array()).matrix();
}

Eigen::VectorXd Scaling::from_unit(const Eigen::VectorXd& u) const {
  return (centre_.array() + u.array() * half_span_.array()).matrix();
}

Eigen::VectorXd Scaling::clamp(const Eigen::VectorXd& x) const {
  return x.cwiseMax(min_).cwiseMin(max_);
}

}  // namespace graspling::learn

#pragma once
/// Linear normalisation between a quantity's own range (retina coordinates, joint angles in rad)
/// and the [-1, 1] range the networks work in.

#include <string>

#include <Eigen/Core>

namespace graspling::learn {

/// Maps each component of a vector from [min_i, max_i] to [-1, 1] and back.
class Scaling {
 public:
  /// Validates that every range is finite and non-empty (max > min); on failure throws
  /// ConfigError naming `field` (e.g. "ReachNetworkConfig.input_max") and the component.
  static Scaling create(const Eigen::VectorXd& min, const Eigen::VectorXd& max,
                        const std::string& field);
  /// Lower ends of the ranges.
  const Eigen::VectorXd& min() const { return min_; }
  /// Upper ends of the ranges.
  const Eigen::VectorXd& max() const { return max_; }
  /// Number of components.
  Eigen::Index size() const { return min_.size(); }
  /// [min, max] -> [-1, 1], componentwise; values outside the range map outside [-1, 1].
  Eigen::VectorXd to_unit(const Eigen::VectorXd& x) const;
  /// [-1, 1] -> [min, max], componentwise (the inverse of to_unit).
  Eigen::VectorXd from_unit(const Eigen::VectorXd& u) const;
  /// `x` clamped componentwise into [min, max].
  Eigen::VectorXd clamp(const Eigen::VectorXd& x) const;

 private:
  Scaling() = default;
  Eigen::VectorXd min_, max_, half_span_, centre_;
};

}  // namespace graspling::learn

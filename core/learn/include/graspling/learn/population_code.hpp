#pragma once
/// Population codes (paper §6): a bank of units with Gaussian response profiles tuned to preferred
/// values evenly spaced across a range. A value is encoded as a bump of activity; the bank can hold
/// several bumps at once (alternative perturbations), and winner-take-all picks one of them.

#include <span>

#include <Eigen/Core>

namespace graspling::learn {

/// A bank's description. Units are those of the coded value (rad for perturbations).
struct PopulationCodeConfig {
  /// Number of units (>= 3, so the winner always has a neighbour on each side or is at an edge).
  int size = 21;
  /// Preferred value of the first unit.
  double min = -0.5;
  /// Preferred value of the last unit (> min).
  double max = 0.5;
  /// Standard deviation of each unit's Gaussian tuning curve, in multiples of the unit spacing
  /// (max - min) / (size - 1). 1.0: a bump covers about five units above 5% activity.
  double tuning_width = 1.0;
};

/// What winner-take-all decoding found.
struct Decoded {
  int winner = 0;      ///< Index of the most active unit (the lowest index on an exact tie).
  double value = 0.0;  ///< The winner's preferred value refined by its two neighbours, in range.
};

/// A validated bank: encodes values as Gaussian bumps and decodes bank activity by WTA.
class PopulationCode {
 public:
  /// Validates `config`; throws ConfigError naming the field ("PopulationCodeConfig.size", ...).
  static PopulationCode create(const PopulationCodeConfig& config);

  /// The description this bank was created with.
  const PopulationCodeConfig& config() const { return config_; }
  /// Number of units.
  int size() const { return config_.size; }
  /// Distance between neighbouring preferred values.
  double spacing() const { return spacing_; }
  /// Tuning-curve sd in value units (tuning_width x spacing()).
  double sigma() const { return sigma_; }
  /// Preferred value of unit `i` (ConfigError unless 0 <= i < size()).
  double preferred(int i) const;

  /// The bump for `value`: unit i's activity is exp(-(value - preferred(i))^2 / (2 sigma^2)),
  /// peak 1. Values outside [min, max] are not clamped: their bump is the tail of the Gaussian.
  Eigen::VectorXd encode(double value) const;
  /// Several bumps in one bank: the elementwise maximum of the single bumps, so every bump keeps
  /// peak height 1 and nearby bumps do not merge into a taller one between them.
  Eigen::VectorXd encode(std::span<const double> values) const;

  /// Index of the most active unit (lowest index on an exact tie). `activity` has size() values
  /// (ConfigError otherwise).
  int winner(const Eigen::VectorXd& activity) const;
  /// WTA decoding: the winner's preferred value, refined by a three-point fit over the winner and
  /// its two neighbours only. Interior winner: a parabola through the logs of the three
  /// activities (exact for one clean Gaussian bump) when all three are > 0, otherwise a parabola
  /// through the activities themselves; either way the refinement stays within half a spacing of
  /// the winner, so two separate bumps are never averaged. Edge winner: the two-unit Gaussian
  /// ratio with the known sigma, kept between the edge and half a spacing inwards. The result is
  /// clamped to [min, max].
  Decoded decode(const Eigen::VectorXd& activity) const;

  /// Maps a value in [min, max] linearly to [-1, 1] (network input scaling).
  double normalise(double value) const;

 private:
  PopulationCode() = default;
  PopulationCodeConfig config_;
  double spacing_ = 0.0;
  double sigma_ = 0.0;
};

}  // namespace graspling::learn

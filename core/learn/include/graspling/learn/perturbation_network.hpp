#pragma once
/// The arm perturbation network (paper §6, Fig. 3b): three subnetworks N1, N2, N3 run in series,
/// one per perturbed motor dimension (shoulder 1, shoulder 2, elbow). Ni sees the goal arm state
/// and the perturbation values already chosen by N1..N(i-1) (after their WTA), and outputs a
/// population-coded bank of sigmoid units for its own dimension; WTA on that bank gives its value.
/// The three values are the perturbation added to the goal arm state at the start of a reach.

#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "graspling/common/random.hpp"
#include "graspling/common/schema.hpp"
#include "graspling/learn/mlp.hpp"
#include "graspling/learn/population_code.hpp"
#include "graspling/learn/scaling.hpp"
#include "graspling/learn/trainer.hpp"
#include "graspling/learn/training_buffer.hpp"

namespace graspling::learn {

/// The perturbation network's description (angles in rad).
struct PerturbationNetworkConfig {
  /// Lower joint limits (shoulder 1, shoulder 2, elbow), rad, for normalising the goal input to
  /// [-1, 1]; use the arm's limits (the defaults match ReachNetworkConfig's placeholders).
  Eigen::Vector3d goal_min{-1.6, -1.6, 0.0};
  /// Upper joint limits, rad.
  Eigen::Vector3d goal_max{1.6, 1.6, 2.6};
  /// Smallest perturbation per dimension, rad (the first bank unit's preferred value).
  Eigen::Vector3d perturbation_min{-0.5, -0.5, -0.5};
  /// Largest perturbation per dimension, rad (the last bank unit's preferred value).
  Eigen::Vector3d perturbation_max{0.5, 0.5, 0.5};
  /// Units per bank (>= 3). 21 over ±0.5 rad: a unit every 0.05 rad.
  int bank_size = 21;
  /// Tuning-curve sd in unit spacings (1.0: 0.05 rad with the defaults).
  double tuning_width = 1.0;
  /// How each subnetwork sees the goal. 0: as three values scaled linearly to [-1, 1] (the
  /// paper's input). k >= 3: each goal dimension as a population code of k units with
  /// preferred values evenly spaced over [goal_min, goal_max] (3k inputs, each in (0, 1]), so
  /// a hidden unit can respond to one region of goal space and what the network learns at one
  /// goal changes its choice mostly at nearby goals instead of over the whole workspace.
  int goal_code_size = 0;
  /// Tuning-curve sd of the goal code in unit spacings (used when goal_code_size > 0).
  double goal_code_width = 1.0;
  /// Hidden layer sizes of each subnetwork (units).
  std::vector<int> hidden_layers = {24};
  /// Hidden unit transfer function (the bank units are always sigmoid).
  Activation hidden_activation = Activation::Tanh;
  /// Initial weight distribution.
  WeightInit init = WeightInit::GlorotUniform;
};

/// PerturbationNetworkConfig's config-file fields (its goal range is set by Stage 2).
template <class V>
void fields(V& v, schema::Tag<PerturbationNetworkConfig>) {
  v.field("bank_size", &PerturbationNetworkConfig::bank_size,
          {"units", schema::between(3, 1000), "units per population-coded output bank"});
  v.field("tuning_width", &PerturbationNetworkConfig::tuning_width,
          {"unit spacings", schema::above(0), "sd of each unit's tuning curve"});
  v.field("perturbation_min", &PerturbationNetworkConfig::perturbation_min,
          {"rad", schema::between(-3.2, 3.2), "lowest perturbation per arm joint"});
  v.field("perturbation_max", &PerturbationNetworkConfig::perturbation_max,
          {"rad", schema::between(-3.2, 3.2), "highest perturbation per arm joint"});
  v.list("hidden_layers", &PerturbationNetworkConfig::hidden_layers,
         {"units", schema::between(1, 4096), "the hidden layers' sizes"}, 1, 8);
  v.field("goal_code_size", &PerturbationNetworkConfig::goal_code_size,
          {"units", schema::between(0, 1000), "population code of the goal input (0: plain)"});
  v.field("goal_code_width", &PerturbationNetworkConfig::goal_code_width,
          {"unit spacings", schema::above(0), "sd of the goal code's tuning curves"});
}

/// One sampled perturbation, with the banks it came from (for inspection and plots).
struct PerturbationSample {
  Eigen::Vector3d perturbation = Eigen::Vector3d::Zero();  ///< The chosen values, rad.
  std::array<Eigen::VectorXd, 3> activity;        ///< Each Ni's bank output (sigmoid, in (0, 1)).
  std::array<Eigen::VectorXd, 3> noisy_activity;  ///< The bank after the exploration noise.
  std::array<int, 3> winner{};                    ///< WTA winner unit of each bank.
};

/// Goal arm state -> perturbation (rad), by three population-coded subnetworks in series.
class PerturbationNetwork {
 public:
  /// Builds N1..N3 with weights drawn from `rng` (N1 first); throws ConfigError naming the field.
  static PerturbationNetwork create(const PerturbationNetworkConfig& config, Rng& rng);

  /// The description this network was created with.
  const PerturbationNetworkConfig& config() const { return config_; }

  /// Samples a perturbation for `goal` (rad). For i = 1..3: Ni's bank activity, plus independent
  /// Gaussian noise of sd `noise_level` (activity units) on every unit, is decoded by WTA
  /// (PopulationCode::decode) and the value is fed to the later subnetworks. Noise this large
  /// compared with the bank's peaks (~1) makes WTA pick almost uniformly over the range (early
  /// exploration); smaller noise picks among the bank's modes in proportion to how close their
  /// heights are, and among a mode's neighbouring units (exploration around a mode). Draws
  /// 3 x bank_size normals from `rng`, none when noise_level is 0. `width` (rad per dimension)
  /// narrows the exploration around no perturbation: where width[i] > 0, the noise on the
  /// unit preferring value v is scaled by exp(-v^2 / (2 width[i]^2)), so noise-driven picks
  /// fall mostly within about ±width of 0 while units the network has learnt still win
  /// anywhere in range; 0 (the default) puts the same noise on every unit. Throws ConfigError
  /// when noise_level is negative or not finite, or a width negative or not finite.
  PerturbationSample sample(const Eigen::Vector3d& goal, double noise_level, Rng& rng,
                            const Eigen::Vector3d& width = Eigen::Vector3d::Zero()) const;
  /// The noise-free choice (plain WTA in every bank); draws nothing.
  PerturbationSample best(const Eigen::Vector3d& goal) const;

  /// Trains N1..N3 on every item of `buffer` (input: the goal arm state, rad; target: the
  /// perturbation that was applied, rad; reward: the grasp reward). Ni's target is the Gaussian
  /// bump of the applied value in dimension i and its input the goal plus the applied values of
  /// the earlier dimensions, so each subnetwork learns the distribution of rewarded choices given
  /// those made before it. Each step is scaled by the item's reward. N1, N2, N3 are trained in
  /// turn, each with its own visiting order drawn from `rng`. Throws ConfigError when the
  /// buffer's items are not 3 -> 3 or `config` is invalid.
  std::array<TrainReport, 3> train(const TrainingBuffer& buffer, const TrainConfig& config,
                                   Rng& rng);

  /// The outcome rule, an alternative to train(): every reach is an item, grasped or not
  /// (input: the goal, rad; target: the perturbation applied, rad; reward: the trial's). Ni
  /// learns the item's outcome, 1 when its reward is >= `success_reward` and 0 otherwise, at
  /// the units tuned near the applied value only (the loss of each unit weighted by its
  /// response to that value, PopulationCode::encode), its input as in train(). Each bank then
  /// estimates, per preferred value, how often that choice succeeded for the goal (and the
  /// earlier dimensions' choices), whatever the exploration's density of choices, and WTA
  /// picks the likeliest. Every step has size config.learning_rate (rewards only decide the
  /// outcome). `spread` (>= 0) is a loss weight every other unit gets as well, so values never
  /// tried for a goal drift to the goal's overall success rate instead of keeping their initial
  /// activity (about 0.5, more than most values' rate). Throws ConfigError as train() does,
  /// and when success_reward is not > 0 or spread not in [0, 1].
  std::array<TrainReport, 3> train_outcomes(const TrainingBuffer& buffer, const TrainConfig& config,
                                            double success_reward, Rng& rng, double spread = 0.0);

  /// Subnetwork Ni for i = 0, 1, 2 (input goal_inputs() + i values, output bank_size units).
  const Mlp& subnetwork(int i) const { return nets_.at(static_cast<std::size_t>(i)); }
  /// Subnetwork Ni, mutable.
  Mlp& subnetwork(int i) { return nets_.at(static_cast<std::size_t>(i)); }
  /// The population code of dimension i (preferred values in rad).
  const PopulationCode& bank(int i) const { return banks_.at(static_cast<std::size_t>(i)); }
  /// Number of goal inputs of each subnetwork: 3, or 3 x goal_code_size with a goal code.
  int goal_inputs() const;
  /// Ni's normalised input for a goal (rad) and the perturbation values of dimensions < i (rad).
  Eigen::VectorXd subnetwork_input(int i, const Eigen::Vector3d& goal,
                                   const Eigen::Vector3d& perturbation) const;

  /// Checkpoint bytes: magic "GRSPPRT1", version, ranges, bank shape and goal code, the three
  /// networks. Files of version 1 (before the goal code) load into a network without one.
  std::string to_bytes() const;
  /// Replaces the weights; throws FormatError naming `source` when the data is malformed,
  /// truncated, corrupted, of another shape, or saved with other ranges or banks.
  void from_bytes(std::string_view bytes, const std::string& source = "<memory>");
  /// Saves to `path` atomically (temporary file in the same directory, then rename).
  void save(const std::filesystem::path& path) const;
  /// Loads weights saved by save(); same errors as from_bytes, naming the file.
  void load(const std::filesystem::path& path);

  /// Format version written by to_bytes().
  static constexpr unsigned format_version = 2;

 private:
  PerturbationNetwork(PerturbationNetworkConfig config, Scaling goal,
                      std::array<PopulationCode, 3> banks, std::vector<PopulationCode> goal_codes,
                      std::array<Mlp, 3> nets);
  PerturbationSample run(const Eigen::Vector3d& goal, double noise_level, Rng* rng,
                         const Eigen::Vector3d& width) const;
  /// Trains N1..N3 in turn on the buffer's items; `make(i, applied value of dimension i,
  /// reward, item)` sets the item's target, weight and reward (its input is already set).
  using ItemMaker = std::function<void(int, double, double, ScaledItem&)>;
  std::array<TrainReport, 3> train_banks(const TrainingBuffer& buffer, const TrainConfig& config,
                                         Rng& rng, const ItemMaker& make);

  PerturbationNetworkConfig config_;
  Scaling goal_scaling_;
  std::array<PopulationCode, 3> banks_;
  std::vector<PopulationCode> goal_codes_;  // one per goal dimension, empty without a goal code
  std::array<Mlp, 3> nets_;
};

}  // namespace graspling::learn

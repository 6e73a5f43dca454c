#pragma once
/// A small fully connected feedforward network trained by back-propagation: the building block of
/// the paper's reach network and of each arm perturbation subnetwork.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "graspling/common/random.hpp"
#include "graspling/learn/activation.hpp"

namespace graspling::learn {

/// How the initial weights are drawn (biases always start at 0).
enum class WeightInit : unsigned char {
  /// Xavier/Glorot uniform: U(-a, a) with a = sqrt(6 / (fan_in + fan_out)); keeps tanh, sigmoid
  /// and linear layers' activations and gradients of similar size across layers.
  GlorotUniform = 0,
  /// He uniform: U(-a, a) with a = sqrt(6 / fan_in); the usual choice for relu layers.
  HeUniform = 1,
};

/// The shape of a network: its description, kept apart from its weights.
struct MlpConfig {
  /// Units per layer, input layer first and output layer last (at least two layers, each >= 1).
  std::vector<int> layer_sizes = {3, 16, 3};
  /// One activation per non-input layer (layer_sizes.size() - 1 entries).
  std::vector<Activation> activations = {Activation::Tanh, Activation::Linear};
  /// The initial weight distribution.
  WeightInit init = WeightInit::GlorotUniform;
};

/// Throws ConfigError naming the field ("MlpConfig.layer_sizes", "MlpConfig.activations") when
/// `config` is not a valid network shape.
void validate(const MlpConfig& config);

/// The derivative of the loss with respect to every weight and bias, laid out like the network.
struct MlpGradient {
  std::vector<Eigen::MatrixXd> weights;  ///< One (out x in) matrix per non-input layer.
  std::vector<Eigen::VectorXd> biases;   ///< One vector per non-input layer.
  /// All entries in the order of Mlp::parameters(): per layer, weights column-major then biases.
  Eigen::VectorXd flat() const;
};

/// Scratch space for a forward and backward pass (net inputs, activations, deltas), so repeated
/// training does not allocate; owned by the caller, never part of a network's state.
struct MlpWorkspace {
  std::vector<Eigen::VectorXd> net;         ///< Net input z of each non-input layer.
  std::vector<Eigen::VectorXd> activation;  ///< a of every layer; [0] is the input.
  std::vector<Eigen::VectorXd> delta;       ///< dLoss/dz of each non-input layer.
  Eigen::VectorXd derivative;               ///< f'(z) of the layer being back-propagated.
};

/// A feedforward network: y = f_L(W_L ... f_1(W_1 x + b_1) ... + b_L). The loss of one item is
/// 0.5 * ||y - target||^2 (squared error, as in Rumelhart et al. 1986).
class Mlp {
 public:
  /// Builds a network of the given shape with weights drawn from `rng` (see MlpConfig.init).
  /// Throws ConfigError on a bad config.
  static Mlp create(const MlpConfig& config, Rng& rng);

  /// The shape this network was created with.
  const MlpConfig& config() const { return config_; }
  /// Number of input units.
  int input_size() const { return config_.layer_sizes.front(); }
  /// Number of output units.
  int output_size() const { return config_.layer_sizes.back(); }
  /// Number of trainable numbers (weights and biases).
  std::size_t parameter_count() const;

  /// The output for `input` (size input_size()); allocates, so prefer the workspace form in loops.
  Eigen::VectorXd forward(const Eigen::VectorXd& input) const;
  /// The output for `input`, computed in `ws` (which keeps every layer's activity for backward).
  const Eigen::VectorXd& forward(const Eigen::VectorXd& input, MlpWorkspace& ws) const;

  /// The loss 0.5 * ||forward(input) - target||^2 of one item.
  double loss(const Eigen::VectorXd& input, const Eigen::VectorXd& target) const;
  /// Back-propagation: writes dLoss/dparameters for one item into `out` and returns the loss.
  double gradient(const Eigen::VectorXd& input, const Eigen::VectorXd& target, MlpWorkspace& ws,
                  MlpGradient& out) const;
  /// The same for the weighted loss 0.5 * sum_k weight_k (y_k - target_k)^2 (weight: one value
  /// >= 0 per output; an output of weight 0 teaches nothing).
  double gradient(const Eigen::VectorXd& input, const Eigen::VectorXd& target,
                  const Eigen::VectorXd& weight, MlpWorkspace& ws, MlpGradient& out) const;

  /// One plain gradient step on one item: parameters += -step_size * dLoss/dparameters, where
  /// step_size = learning rate x the item's reward scale. A step_size of 0 leaves the network
  /// untouched bit for bit. If `applied` is given, the step that was added is written to it.
  /// Returns the item's loss before the step. With `weight`, the loss is the weighted one
  /// (see gradient).
  double train_item(const Eigen::VectorXd& input, const Eigen::VectorXd& target, double step_size,
                    MlpWorkspace& ws, MlpGradient& scratch, MlpGradient* applied = nullptr,
                    const Eigen::VectorXd* weight = nullptr);

  /// Adds `scale * step` to every parameter.
  void add_scaled(const MlpGradient& step, double scale);

  /// All parameters as one vector (per layer: weights column-major, then biases).
  Eigen::VectorXd parameters() const;
  /// Sets all parameters from a vector laid out like parameters(); the size must match.
  void set_parameters(const Eigen::VectorXd& values);
  /// The weight matrix (out x in) of non-input layer `layer` (0-based).
  const Eigen::MatrixXd& weights(std::size_t layer) const { return weights_[layer]; }
  /// The bias vector of non-input layer `layer` (0-based).
  const Eigen::VectorXd& biases(std::size_t layer) const { return biases_[layer]; }

  /// The checkpoint bytes: magic "GRSPMLP1", version, shape, activations, weights as IEEE-754
  /// bit patterns, checksum. Exact to the bit.
  std::string to_bytes() const;
  /// Replaces the weights with those in `bytes`; throws FormatError naming `source` when the data
  /// is malformed, truncated, corrupted, or of another shape or activations than this network.
  void from_bytes(std::string_view bytes, const std::string& source = "<memory>");
  /// Saves to `path` atomically (temporary file in the same directory, then rename).
  void save(const std::filesystem::path& path) const;
  /// Loads weights saved by save(); same errors as from_bytes, naming the file.
  void load(const std::filesystem::path& path);

  /// Bitwise equality of shape and parameters (for tests and checkpoint checks).
  bool identical_to(const Mlp& other) const;

  /// Format version written by to_bytes().
  static constexpr unsigned format_version = 1;

 private:
  Mlp() = default;
  double backward(const Eigen::VectorXd& input, const Eigen::VectorXd& target,
                  const Eigen::VectorXd* weight, MlpWorkspace& ws, MlpGradient& out) const;

  MlpConfig config_;
  std::vector<Eigen::MatrixXd> weights_;
  std::vector<Eigen::VectorXd> biases_;
};

}  // namespace graspling::learn

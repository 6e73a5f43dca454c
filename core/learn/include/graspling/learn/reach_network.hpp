#pragma once
/// The reach network (paper §5, Fig. 3a): a feedforward network from the 3D retina-centred target
/// location to a goal arm state of three localist units, the goal angles of the two shoulder
/// joints and the elbow. Trained in Stage 1 (and on through Stage 2) on the buffer of touches.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "graspling/common/random.hpp"
#include "graspling/common/schema.hpp"
#include "graspling/learn/mlp.hpp"
#include "graspling/learn/scaling.hpp"
#include "graspling/learn/trainer.hpp"
#include "graspling/learn/training_buffer.hpp"

namespace graspling::learn {

/// The reach network's description. The ranges come from the retina and the arm (built
/// elsewhere); the defaults are placeholders of the right kind and should be replaced by the
/// experiment with the retina's coordinate ranges and the arm's joint limits.
struct ReachNetworkConfig {
  /// Lower ends of the retina coordinate ranges (x, y retinal; z depth). Retina units (x, y) and
  /// metres (z); mapped to -1 at the network input.
  Eigen::Vector3d input_min{-1.0, -1.0, 0.1};
  /// Upper ends of the retina coordinate ranges; mapped to +1 at the network input.
  Eigen::Vector3d input_max{1.0, 1.0, 0.8};
  /// Lower joint limits, rad: (shoulder 1, shoulder 2, elbow); mapped to the output unit's -1.
  Eigen::Vector3d output_min{-1.6, -1.6, 0.0};
  /// Upper joint limits, rad; mapped to the output unit's +1.
  Eigen::Vector3d output_max{1.6, 1.6, 2.6};
  /// Hidden layer sizes (units). One layer of 16 fits the smooth 3D->3D inverse kinematics map to
  /// about 0.03 rad (see docs/learning.md) at a few µs per item.
  std::vector<int> hidden_layers = {16};
  /// Hidden unit transfer function.
  Activation hidden_activation = Activation::Tanh;
  /// Output unit transfer function; linear, as the outputs are joint angles (regression).
  Activation output_activation = Activation::Linear;
  /// Initial weight distribution.
  WeightInit init = WeightInit::GlorotUniform;
  /// Clamp goal() to [output_min, output_max], so a goal never lies beyond a joint limit.
  bool clamp_goal = true;
};

/// ReachNetworkConfig's config-file fields (its output range is set by Stage 1).
template <class V>
void fields(V& v, schema::Tag<ReachNetworkConfig>) {
  v.list("hidden_layers", &ReachNetworkConfig::hidden_layers,
         {"units", schema::between(1, 4096), "the hidden layers' sizes"}, 1, 8);
  v.field("input_min", &ReachNetworkConfig::input_min,
          {"", schema::any(), "retina location (x, y, depth) mapped to -1"});
  v.field("input_max", &ReachNetworkConfig::input_max,
          {"", schema::any(), "retina location (x, y, depth) mapped to +1"});
}

/// What noisy_goal does with a noisy goal that falls outside the network's output range.
enum class NoiseBound : unsigned char {
  clamp,    ///< onto the range's end: wide noise piles up at the ends (and in the corners)
  reflect,  ///< mirrored back in at the end it crossed: wide noise spreads evenly inside
};
const char* to_string(NoiseBound bound);

/// Retina location -> goal arm state (rad). The config is fixed; the weights are the state.
class ReachNetwork {
 public:
  /// Builds the network with weights drawn from `rng`; throws ConfigError naming the field.
  static ReachNetwork create(const ReachNetworkConfig& config, Rng& rng);

  /// The description this network was created with.
  const ReachNetworkConfig& config() const { return config_; }
  /// The goal arm state (shoulder 1, shoulder 2, elbow; rad) for a retina-centred location.
  Eigen::Vector3d goal(const Eigen::Vector3d& retina_location) const;
  /// goal() plus independent Gaussian noise of sd `noise_sd` rad on each joint (Stage 1
  /// exploration), kept in the output range by `bound` (clamped, or reflected at the end it
  /// crossed, as often as needed). Draws 3 normals (6 draws) from `rng`, none when noise_sd is
  /// 0. Throws ConfigError when noise_sd is negative or not finite.
  Eigen::Vector3d noisy_goal(const Eigen::Vector3d& retina_location, double noise_sd, Rng& rng,
                             NoiseBound bound = NoiseBound::clamp) const;
  /// Trains on every item of `buffer` (inputs: raw retina locations; targets: raw joint angles in
  /// rad; each step scaled by the item's reward). Throws ConfigError when the buffer's item sizes
  /// are not 3 -> 3 or `config` is invalid.
  TrainReport train(const TrainingBuffer& buffer, const TrainConfig& config, Rng& rng);

  /// Normalised network input for a raw retina location (as used in training).
  Eigen::VectorXd normalise_input(const Eigen::Vector3d& retina_location) const;
  /// Normalised network target for raw joint angles (as used in training).
  Eigen::VectorXd normalise_target(const Eigen::Vector3d& joint_angles) const;

  /// The underlying network (normalised units).
  const Mlp& network() const { return net_; }
  /// The underlying network, mutable (for tools such as gradient checks).
  Mlp& network() { return net_; }

  /// Checkpoint bytes: magic "GRSPRCH1", version, the normalisation ranges, the network.
  std::string to_bytes() const;
  /// Replaces the weights; throws FormatError naming `source` when the data is malformed,
  /// truncated, corrupted, of another shape, or saved with other normalisation ranges.
  void from_bytes(std::string_view bytes, const std::string& source = "<memory>");
  /// Saves to `path` atomically (temporary file in the same directory, then rename).
  void save(const std::filesystem::path& path) const;
  /// Loads weights saved by save(); same errors as from_bytes, naming the file.
  void load(const std::filesystem::path& path);

  /// Format version written by to_bytes().
  static constexpr unsigned format_version = 1;

 private:
  ReachNetwork(ReachNetworkConfig config, Scaling in, Scaling out, Mlp net);
  ReachNetworkConfig config_;
  Scaling input_scaling_;
  Scaling output_scaling_;
  Mlp net_;
};

}  // namespace graspling::learn

#pragma once
/// Reward-weighted back-propagation over a list of training items: what happens to a network
/// after each rewarded trial (paper §5–6: "the network is trained on all the items in this
/// buffer", each item's learning constant set by its reward).

#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "graspling/common/random.hpp"
#include "graspling/common/schema.hpp"
#include "graspling/learn/mlp.hpp"

namespace graspling::learn {

/// The order in which the items are visited in each epoch.
enum class BatchOrder : unsigned char {
  InOrder = 0,   ///< Oldest to newest, every epoch the same; draws nothing from the generator.
  Shuffled = 1,  ///< A fresh Fisher–Yates permutation per epoch, drawn from the caller's Rng.
};

/// How to train on a buffer after a rewarded trial. Every item gets one plain (online) gradient
/// step per epoch of size learning_rate x min(reward, max_reward).
struct TrainConfig {
  /// Passes over all items per call. 1: the paper trains once on the buffer after each trial.
  int epochs = 1;
  /// Step size per unit of reward (per item, on the normalised loss 0.5 ||y - t||^2). 0.1 fits
  /// both networks (docs/learning.md): lower is slower, 0.2 and up makes the reach RMSE noisy and
  /// the perturbation banks favour the most recent items.
  double learning_rate = 0.1;
  /// Visiting order within an epoch.
  BatchOrder order = BatchOrder::Shuffled;
  /// Rewards above this are clipped to it before scaling the step, so one very large touch reward
  /// cannot make a step that diverges; infinity (the default) applies no clip. Reward units.
  double max_reward = std::numeric_limits<double>::infinity();
};

inline constexpr schema::Choice<BatchOrder> kBatchOrders[] = {{"shuffled", BatchOrder::Shuffled},
                                                              {"in_order", BatchOrder::InOrder}};

template <class V>
void fields(V& v, schema::Tag<TrainConfig>) {
  v.field("epochs", &TrainConfig::epochs,
          {"passes", schema::between(1, 1000), "passes over the buffer per training"});
  v.field("learning_rate", &TrainConfig::learning_rate, {"", schema::above(0), "SGD step size"});
  v.choice("order", &TrainConfig::order, kBatchOrders, "the order items are trained in");
}

/// Throws ConfigError naming the field ("TrainConfig.epochs", "TrainConfig.learning_rate",
/// "TrainConfig.max_reward", "TrainConfig.order") when `config` is invalid.
void validate(const TrainConfig& config);

/// One training item already in the network's own (normalised) units.
struct ScaledItem {
  Eigen::VectorXd input;   ///< Network input, size Mlp::input_size().
  Eigen::VectorXd target;  ///< Network target, size Mlp::output_size().
  double reward = 1.0;     ///< Reward magnitude (>= 0), the item's learning-rate scale.
  /// Per-output loss weights (each >= 0, size Mlp::output_size()), for a loss on some outputs
  /// only: 0.5 * sum_k weight_k (y_k - target_k)^2. Empty: every output weighs 1.
  Eigen::VectorXd weight = Eigen::VectorXd();
};

/// What a training call did, for learning curves.
struct TrainReport {
  std::size_t steps = 0;       ///< Item updates made (items with zero reward are skipped).
  double mean_loss_first = 0;  ///< Reward-unweighted mean loss of the items in the first epoch.
  double mean_loss_last = 0;   ///< The same in the last epoch (before each item's own step).
};

/// Trains `net` on `items` for config.epochs epochs; items with a zero (clipped) step are skipped
/// and leave the weights untouched. Draws from `rng` only when config.order is Shuffled.
/// Throws ConfigError on a bad config or an item of the wrong size.
TrainReport train_items(Mlp& net, const std::vector<ScaledItem>& items, const TrainConfig& config,
                        Rng& rng);

}  // namespace graspling::learn

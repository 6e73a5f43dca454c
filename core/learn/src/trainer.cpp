#include "graspling/learn/trainer.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "graspling/common/errors.hpp"

namespace graspling::learn {

void validate(const TrainConfig& config) {
  schema::check(config, "TrainConfig");
  if (std::isnan(config.max_reward) || config.max_reward <= 0.0)
    throw ConfigError("TrainConfig.max_reward", "must be > 0 (infinity for no clip), got " +
                                                    std::to_string(config.max_reward));
}

TrainReport train_items(Mlp& net, const std::vector<ScaledItem>& items, const TrainConfig& config,
                        Rng& rng) {
  validate(config);
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].input.size() != net.input_size() || items[i].target.size() != net.output_size())
      throw ConfigError(
          "ScaledItem",
          "item " + std::to_string(i) + " has " + std::to_string(items[i].input.size()) + " -> " +
              std::to_string(items[i].target.size()) + " values, the network takes " +
              std::to_string(net.input_size()) + " -> " + std::to_string(net.output_size()));
    if (items[i].weight.size() != 0 &&
        (items[i].weight.size() != net.output_size() || !items[i].weight.allFinite() ||
         (items[i].weight.array() < 0.0).any()))
      throw ConfigError("ScaledItem.weight", "item " + std::to_string(i) +
                                                 " needs one finite weight >= 0 per output (" +
                                                 std::to_string(net.output_size()) + ")");
    if (!std::isfinite(items[i].reward) || items[i].reward < 0.0)
      throw ConfigError("ScaledItem.reward", "item " + std::to_string(i) + " has reward " +
                                                 std::to_string(items[i].reward) +
                                                 "; rewards must be finite and >= 0");
  }
  TrainReport report;
  if (items.empty()) return report;
  std::vector<std::size_t> order(items.size());
  MlpWorkspace ws;
  MlpGradient scratch;
  for (int epoch = 0; epoch < config.epochs; ++epoch) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    if (config.order == BatchOrder::Shuffled) shuffle(order, rng);
    double loss_sum = 0.0;
    for (std::size_t i : order) {
      const ScaledItem& item = items[i];
      const double step = config.learning_rate * std::min(item.reward, config.max_reward);
      const Eigen::VectorXd* weight = item.weight.size() ? &item.weight : nullptr;
      if (step == 0.0) {
        const Eigen::VectorXd& y = net.forward(item.input, ws);
        loss_sum += weight ? 0.5 * ((y - item.target).array().square() * weight->array()).sum()
                           : 0.5 * (y - item.target).squaredNorm();
        continue;
      }
      loss_sum += net.train_item(item.input, item.target, step, ws, scratch, nullptr, weight);
      ++report.steps;
    }
    const double mean = loss_sum / static_cast<double>(items.size());
    if (epoch == 0) report.mean_loss_first = mean;
    report.mean_loss_last = mean;
  }
  return report;
}

}  // namespace graspling::learn

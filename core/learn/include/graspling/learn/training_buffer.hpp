#pragma once
/// The buffer of the most recently logged training items (paper §5: 175 items): each pairs an
/// input with a target and is tagged with the reward of the trial that produced it.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "graspling/common/schema.hpp"

namespace graspling::learn {

/// One logged training item. Inputs and targets are raw (unnormalised: retina coordinates, joint
/// angles in rad); the network that trains on them normalises.
struct TrainingItem {
  Eigen::VectorXd input;   ///< What the network sees (e.g. the retina location of the target).
  Eigen::VectorXd target;  ///< What it should output (e.g. the joint angles that touched it).
  double reward = 1.0;     ///< Reward magnitude (>= 0); scales this item's learning rate.
};

/// The buffer's description.
struct TrainingBufferConfig {
  /// Items kept; the oldest is dropped when a new one arrives at capacity. The paper's 175.
  std::size_t capacity = 175;
  /// Length of every item's input (3 for both of the paper's networks).
  int input_size = 3;
  /// Length of every item's target (3 for both of the paper's networks).
  int target_size = 3;
};

template <class V>
void fields(V& v, schema::Tag<TrainingBufferConfig>) {
  v.field(
      "capacity", &TrainingBufferConfig::capacity,
      {"items", schema::between(1, 1e6), "most items kept (the oldest is dropped for a new one)"});
}

/// A ring buffer of the most recent TrainingItems, oldest first. Its content is state; its
/// config is fixed at creation.
class TrainingBuffer {
 public:
  /// Builds an empty buffer; throws ConfigError naming the field on a bad config.
  static TrainingBuffer create(const TrainingBufferConfig& config);

  /// The description this buffer was created with.
  const TrainingBufferConfig& config() const { return config_; }
  /// Logs an item, dropping the oldest one when full. Throws ConfigError when the sizes differ
  /// from the config, or the reward is negative or not finite, or any value is not finite.
  void log(TrainingItem item);
  /// Logs an item from its parts (see log(TrainingItem)).
  void log(const Eigen::VectorXd& input, const Eigen::VectorXd& target, double reward);
  /// Removes every item (total_logged() is kept).
  void clear();

  /// Number of items held (at most capacity()).
  std::size_t size() const { return count_; }
  /// Maximum number of items held.
  std::size_t capacity() const { return config_.capacity; }
  /// True when no item is held.
  bool empty() const { return count_ == 0; }
  /// Item `i` in age order: 0 is the oldest, size() - 1 the newest.
  const TrainingItem& operator[](std::size_t i) const;
  /// Number of items ever logged, including those since dropped.
  std::uint64_t total_logged() const { return total_logged_; }

  /// The checkpoint bytes: magic "GRSPBUF1", version, config, counters, items oldest first (values
  /// as IEEE-754 bit patterns), checksum.
  std::string to_bytes() const;
  /// Replaces the content with that in `bytes`; throws FormatError naming `source` when the data
  /// is malformed, truncated, corrupted, or has another capacity or item size than this buffer.
  void from_bytes(std::string_view bytes, const std::string& source = "<memory>");
  /// Saves to `path` atomically (temporary file in the same directory, then rename).
  void save(const std::filesystem::path& path) const;
  /// Loads a buffer saved by save(); same errors as from_bytes, naming the file.
  void load(const std::filesystem::path& path);

  /// Format version written by to_bytes().
  static constexpr unsigned format_version = 1;

 private:
  TrainingBuffer() = default;

  TrainingBufferConfig config_;
  std::vector<TrainingItem> items_;  // ring storage of capacity slots
  std::size_t head_ = 0;             // slot of the oldest item
  std::size_t count_ = 0;
  std::uint64_t total_logged_ = 0;
};

}  // namespace graspling::learn

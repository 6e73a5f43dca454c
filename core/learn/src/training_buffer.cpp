#include "graspling/learn/training_buffer.hpp"

#include <cassert>
#include <cmath>

#include "graspling/common/binary_io.hpp"
#include "graspling/common/errors.hpp"

namespace graspling::learn {

namespace {

constexpr std::string_view kMagic = "GRSPBUF1";
// A buffer bigger than this is a mistake (the paper uses 175), and the bound keeps a bad config
// from reserving absurd memory.
constexpr std::size_t kMaxCapacity = std::size_t{1} << 24;
constexpr int kMaxItemSize = 1 << 16;

}  // namespace

TrainingBuffer TrainingBuffer::create(const TrainingBufferConfig& config) {
  if (config.capacity == 0 || config.capacity > kMaxCapacity)
    throw ConfigError("TrainingBufferConfig.capacity", "must be between 1 and " +
                                                           std::to_string(kMaxCapacity) + ", got " +
                                                           std::to_string(config.capacity));
  if (config.input_size < 1 || config.input_size > kMaxItemSize)
    throw ConfigError("TrainingBufferConfig.input_size",
                      "must be between 1 and " + std::to_string(kMaxItemSize) + ", got " +
                          std::to_string(config.input_size));
  if (config.target_size < 1 || config.target_size > kMaxItemSize)
    throw ConfigError("TrainingBufferConfig.target_size",
                      "must be between 1 and " + std::to_string(kMaxItemSize) + ", got " +
                          std::to_string(config.target_size));
  TrainingBuffer b;
  b.config_ = config;
  b.items_.reserve(config.capacity);
  return b;
}

void TrainingBuffer::log(TrainingItem item) {
  if (item.input.size() != config_.input_size)
    throw ConfigError("TrainingItem.input", "has " + std::to_string(item.input.size()) +
                                                " values, the buffer takes " +
                                                std::to_string(config_.input_size));
  if (item.target.size() != config_.target_size)
    throw ConfigError("TrainingItem.target", "has " + std::to_string(item.target.size()) +
                                                 " values, the buffer takes " +
                                                 std::to_string(config_.target_size));
  if (!item.input.allFinite())
    throw ConfigError("TrainingItem.input", "holds a NaN or infinite value");
  if (!item.target.allFinite())
    throw ConfigError("TrainingItem.target", "holds a NaN or infinite value");
  if (!std::isfinite(item.reward) || item.reward < 0.0)
    throw ConfigError("TrainingItem.reward",
                      "must be finite and >= 0, got " + std::to_string(item.reward));
  if (count_ < config_.capacity) {
    const std::size_t slot = (head_ + count_) % config_.capacity;
    if (slot == items_.size())
      items_.push_back(std::move(item));
    else
      items_[slot] = std::move(item);
    ++count_;
  } else {
    items_[head_] = std::move(item);
    head_ = (head_ + 1) % config_.capacity;
  }
  ++total_logged_;
}

void TrainingBuffer::log(const Eigen::VectorXd& input, const Eigen::VectorXd& target,
                         double reward) {
  log(TrainingItem{input, target, reward});
}

void TrainingBuffer::clear() {
  items_.clear();
  head_ = 0;
  count_ = 0;
}

const TrainingItem& TrainingBuffer::operator[](std::size_t i) const {
  assert(i < count_);
  return items_[(head_ + i) % config_.capacity];
}

std::string TrainingBuffer::to_bytes() const {
  io::ByteWriter w;
  w.bytes(kMagic);
  w.u32(format_version);
  w.u64(config_.capacity);
  w.u32(static_cast<std::uint32_t>(config_.input_size));
  w.u32(static_cast<std::uint32_t>(config_.target_size));
  w.u64(count_);
  w.u64(total_logged_);
  for (std::size_t i = 0; i < count_; ++i) {
    const TrainingItem& item = (*this)[i];
    w.vector(item.input);
    w.vector(item.target);
    w.f64(item.reward);
  }
  return w.finish();
}

void TrainingBuffer::from_bytes(std::string_view bytes, const std::string& source) {
  io::ByteReader r(bytes, source);
  const std::uint32_t version = r.begin(kMagic, "graspling training buffer");
  if (version != format_version)
    r.fail("unsupported training buffer format version " + std::to_string(version) +
           " (this build reads " + std::to_string(format_version) + ")");
  const std::uint64_t capacity = r.u64("the capacity");
  const std::uint32_t input_size = r.u32("the input size");
  const std::uint32_t target_size = r.u32("the target size");
  if (capacity != config_.capacity ||
      input_size != static_cast<std::uint32_t>(config_.input_size) ||
      target_size != static_cast<std::uint32_t>(config_.target_size))
    r.fail("buffer shape mismatch: the file holds a buffer of capacity " +
           std::to_string(capacity) + " with items of " + std::to_string(input_size) + " -> " +
           std::to_string(target_size) + " values, this buffer has capacity " +
           std::to_string(config_.capacity) + " with items of " +
           std::to_string(config_.input_size) + " -> " + std::to_string(config_.target_size));
  const std::uint64_t count = r.u64("the item count");
  if (count > capacity)
    r.fail("malformed buffer: " + std::to_string(count) + " items in a buffer of capacity " +
           std::to_string(capacity));
  const std::uint64_t total = r.u64("the total logged count");
  if (total < count)
    r.fail("malformed buffer: " + std::to_string(total) + " items ever logged but " +
           std::to_string(count) + " held");
  std::vector<TrainingItem> items(count);
  for (std::uint64_t i = 0; i < count; ++i) {
    TrainingItem& item = items[i];
    item.input.resize(config_.input_size);
    item.target.resize(config_.target_size);
    const std::string which = " of item " + std::to_string(i);
    r.vector(item.input, "the input" + which);
    r.vector(item.target, "the target" + which);
    item.reward = r.f64("the reward" + which);
    if (!std::isfinite(item.reward) || item.reward < 0.0 || !item.input.allFinite() ||
        !item.target.allFinite())
      r.fail("malformed buffer: item " + std::to_string(i) +
             " holds a non-finite value or a negative reward");
  }
  r.end();
  items.reserve(config_.capacity);
  items_ = std::move(items);
  head_ = 0;
  count_ = static_cast<std::size_t>(count);
  total_logged_ = total;
}

void TrainingBuffer::save(const std::filesystem::path& path) const {
  io::atomic_write_file(path, to_bytes());
}

void TrainingBuffer::load(const std::filesystem::path& path) {
  from_bytes(io::read_whole_file(path), path.string());
}

}  // namespace graspling::learn

#pragma once
// Private helpers of the experiment: seeded random streams, wall clocks, a tiny thread pool.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace graspling::experiment::detail {

inline std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// One generator per purpose, seeded apart: changing how many draws one purpose makes never
// shifts another's.
enum class Stream : std::uint64_t {
  weights = 1,
  noise = 2,
  training = 3,
  stage2_weights = 4,
  stage2_noise = 5,
  stage2_training = 6,
  stage2_targets = 7,
  soak = 8,
};
inline std::uint64_t stream_seed(std::uint64_t seed, Stream s, std::uint64_t index = 0) {
  return splitmix(splitmix(splitmix(seed) ^ std::uint64_t(s)) + index);
}

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Adds the wall clock of its scope to `total` (s).
class AddSeconds {
 public:
  explicit AddSeconds(double& total) : total_(total) {}
  AddSeconds(const AddSeconds&) = delete;
  AddSeconds& operator=(const AddSeconds&) = delete;
  ~AddSeconds() { total_ += seconds_since(t0_); }

 private:
  double& total_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

// Calls fn(i) for every i < n on up to `threads` threads (indices from an atomic counter);
// fn must only write its own slot of any shared output.
inline void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& fn) {
  const int t = std::max(1, std::min<int>(threads, int(n)));
  if (t == 1) {
    for (std::size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (int k = 0; k < t; ++k)
    pool.emplace_back([&] {
      for (std::size_t i = next++; i < n; i = next++) fn(i);
    });
  for (auto& th : pool) th.join();
}

}  // namespace graspling::experiment::detail

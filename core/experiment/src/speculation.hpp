#pragma once
// Private: trials that learn one after another, run several at a time with the numbers of one
// at a time (Stage2::run_batch with batch 1).
//
// Trial i must start from the learning state that trials 0..i-1 left. That state changes only
// when a trial teaches, and most do not, so trial i+1 can start beside trial i from the same
// state and is right unless trial i taught. Here `threads` workers keep running the next
// trials (up to `lookahead` past the oldest not yet learnt from) from a snapshot of the state;
// the calling thread learns from each result in trial order. When a trial teaches, the state
// moves on: every trial still running from the old snapshot is cancelled (it stops at its next
// step) and runs again from the new one. No worker waits for a slower partner, and the results
// are those of one trial at a time, on any number of threads.

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace graspling::experiment::detail {

// Training trials per run_batch call of an experiment's loops (about 15-20 s of Stage 2
// trials on 2 cores): the workers seldom wait for a call's last trial, and a checkpoint is
// written at least that often.
constexpr int kTrialsPerBatch = 25;

// What a speculative run did: trials started, and of those the ones cancelled or thrown away
// because a trial before them taught.
struct SpeculationCount {
  int started = 0;
  int discarded = 0;
};

// Runs trials first .. first+count-1 and returns their results in trial order.
// - snapshot(): a copy of the learning state as it is now (called on the calling thread);
// - attempt(i, state, cancel): trial i from `state`, on a worker (must be thread-safe and read
//   nothing that learn() writes); it may stop early once `cancel` is true, and its result is
//   then never used;
// - learn(i, result): learns from trial i's result, in trial order on the calling thread, and
//   says whether the learning state changed.
template <class Result, class State>
std::vector<Result> run_speculatively(
    int first, int count, int threads, int lookahead,
    const std::function<std::shared_ptr<const State>()>& snapshot,
    const std::function<Result(int, const State&, const std::atomic<bool>&)>& attempt,
    const std::function<bool(int, const Result&)>& learn, SpeculationCount& counted) {
  struct Flight {
    std::atomic<bool> cancel{false};
    bool done = false;
    Result result{};
  };
  std::vector<Result> out;
  if (count <= 0) return out;
  out.reserve(std::size_t(count));
  const int end = first + count;
  threads = std::max(1, threads);
  lookahead = std::max(1, lookahead);

  std::mutex m;
  std::condition_variable cv;
  std::shared_ptr<const State> state = snapshot();
  std::map<int, std::shared_ptr<Flight>> flights;  // the one current run of each trial index
  int next = first;                                // the oldest trial not yet learnt from
  bool stop = false;
  // The lowest trial of the window [next, next + lookahead) not running from `state`, or -1.
  auto open_trial = [&]() -> int {
    for (int j = next; j < std::min(end, next + lookahead); ++j)
      if (!flights.count(j)) return j;
    return -1;
  };
  auto cancel_all = [&] {
    for (auto& [j, f] : flights) {
      f->cancel = true;
      ++counted.discarded;
    }
    flights.clear();
  };

  std::vector<std::thread> workers;
  for (int w = 0; w < threads; ++w)
    workers.emplace_back([&] {
      std::unique_lock lock(m);
      for (;;) {
        cv.wait(lock, [&] { return stop || open_trial() >= 0; });
        if (stop) return;
        const int j = open_trial();
        auto f = std::make_shared<Flight>();
        flights[j] = f;
        // A snapshot, taken under the lock: `state` is replaced once the lock is released.
        // NOLINTNEXTLINE(performance-unnecessary-copy-initialization)
        const std::shared_ptr<const State> from = state;
        ++counted.started;
        lock.unlock();
        Result r = attempt(j, *from, f->cancel);
        lock.lock();
        f->result = std::move(r);
        f->done = true;
        cv.notify_all();
      }
    });

  // Stops the workers however the loop below ends (learn() may throw).
  struct Joiner {
    std::mutex& m;
    std::condition_variable& cv;
    bool& stop;
    std::function<void()> cancel_all;
    std::vector<std::thread>& workers;
    ~Joiner() {
      {
        std::lock_guard lock(m);
        stop = true;
        cancel_all();
      }
      cv.notify_all();
      for (auto& t : workers) t.join();
    }
  } joiner{m, cv, stop, cancel_all, workers};
  {
    std::unique_lock lock(m);
    while (next < end) {
      cv.wait(lock, [&] {
        const auto it = flights.find(next);
        return it != flights.end() && it->second->done;
      });
      const std::shared_ptr<Flight> f = flights.at(next);
      flights.erase(next);
      // The workers read only their snapshots, so learning needs no lock; the next trials
      // keep running meanwhile.
      lock.unlock();
      const bool taught = learn(next, f->result);
      std::shared_ptr<const State> moved = taught ? snapshot() : nullptr;
      lock.lock();
      out.push_back(std::move(f->result));
      ++next;
      if (taught) {
        cancel_all();  // they started from the state before this trial taught
        state = std::move(moved);
      }
      cv.notify_all();
    }
  }
  return out;
}

}  // namespace graspling::experiment::detail

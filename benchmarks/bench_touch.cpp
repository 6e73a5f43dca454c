// What the soft pads cost: steps per second of the hand/arm with pads (always live, and with
// the sleep optimisation) against the rigid hand without pads, on each backend, over the
// shared grasp scenario (touch/grasp_scenario.hpp), and the cost of one touch readout.
//
//   ./build/cmake/benchmarks/bench_touch
//   ./build/cmake/benchmarks/bench_touch --benchmark_filter=Reach
//
// Workloads: "Reach" = the 1.5 s reach with the cylinder 25 cm below the hand (nothing near
// the pads); "Grasp" = reach, presentation of the cylinder, 1.5 s of closing on it (the pads
// in contact for the last ~1.3 s). items_per_second is simulated steps per wall second.

#include <benchmark/benchmark.h>

#include "graspling/backends.hpp"
#include "graspling/touch/grasp_scenario.hpp"

using namespace graspling;

namespace {

enum Variant : int { kNoPads = 0, kPadsLive = 1, kPadsSleeping = 2 };
const char* kVariantNames[] = {"no_pads", "pads_live", "pads_sleeping"};

touch::GraspScenario make(const std::string& backend, int variant) {
  touch::GraspScenarioConfig cfg;
  cfg.with_pads = variant != kNoPads;
  cfg.sleep.enabled = variant == kPadsSleeping;
  return touch::GraspScenario::create(default_registry().create(backend, {}), cfg);
}

void run_workload(benchmark::State& state, const std::string& backend, bool grasp) {
  const int variant = int(state.range(0));
  std::int64_t steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    touch::GraspScenario s = make(backend, variant);
    const std::uint64_t before = s.world->step_count();
    state.ResumeTiming();
    bool ok = s.reach();
    if (grasp) ok = ok && s.present() && s.close();
    if (!ok) state.SkipWithError("a step failed");
    steps += std::int64_t(s.world->step_count() - before);
  }
  state.SetItemsProcessed(steps);
  state.SetLabel(kVariantNames[variant]);
}

void BM_Reach(benchmark::State& state, std::string backend) {
  run_workload(state, backend, false);
}
void BM_Grasp(benchmark::State& state, std::string backend) {
  run_workload(state, backend, true);
}

// One touch readout (read_body_states + read_contacts + the three sensor arrays and the
// hand-part touch) with the hand closed on the cylinder: every pad in contact.
void BM_TouchReadout(benchmark::State& state, std::string backend) {
  touch::GraspScenario s = make(backend, kPadsLive);
  if (!(s.reach() && s.present() && s.close())) state.SkipWithError("scenario failed");
  for (auto _ : state) {
    s.touch->read(*s.world);
    benchmark::DoNotOptimize(s.touch->readings().total_touch);
  }
  state.counters["contacts"] = double(s.touch->contacts().size());
}

void register_all() {
  for (const std::string& b : available_backends()) {
    for (int v : {kNoPads, kPadsLive, kPadsSleeping}) {
      benchmark::RegisterBenchmark(("Reach/" + b).c_str(), BM_Reach, b)
          ->Arg(v)
          ->Iterations(3)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
      benchmark::RegisterBenchmark(("Grasp/" + b).c_str(), BM_Grasp, b)
          ->Arg(v)
          ->Iterations(2)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
    benchmark::RegisterBenchmark(("TouchReadout/" + b).c_str(), BM_TouchReadout, b)
        ->Unit(benchmark::kMicrosecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// Scene building costs: the convex hull of a mesh target's vertices (what Target::from_mesh
// and a ConvexHull body compute), for points on a sphere (every point on the hull, the worst
// case) and in a cube (few on it). Expected about n log n; the plain incremental hull it
// replaced was quadratic (60,000 vertices over 100 s).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "graspling/physics/convex_hull.hpp"

using namespace graspling::physics;

namespace {

std::vector<Vec3> points(int n, bool on_sphere) {
  std::mt19937 rng(1);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(-0.1, 0.1);
  std::vector<Vec3> p;
  p.reserve(std::size_t(n));
  for (int i = 0; i < n; ++i)
    p.push_back(on_sphere ? Vec3(Vec3(normal(rng), normal(rng), normal(rng)).normalized() * 0.1)
                          : Vec3(uniform(rng), uniform(rng), uniform(rng)));
  return p;
}

void BM_HullSphere(benchmark::State& state) {
  const auto p = points(int(state.range(0)), true);
  for (auto _ : state) benchmark::DoNotOptimize(convex_hull(p));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_HullSphere)
    ->RangeMultiplier(4)
    ->Range(1000, 256000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNLogN);

void BM_HullCube(benchmark::State& state) {
  const auto p = points(int(state.range(0)), false);
  for (auto _ : state) benchmark::DoNotOptimize(convex_hull(p));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_HullCube)
    ->RangeMultiplier(4)
    ->Range(1000, 256000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNLogN);

}  // namespace

BENCHMARK_MAIN();

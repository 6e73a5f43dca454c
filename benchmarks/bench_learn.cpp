// Forward and backward passes per second of the two learning networks, at their default sizes
// (reach: 3-16-3 tanh/linear; perturbation: three subnetworks (3+i)-24-21 tanh/sigmoid).
// "Forward" is what a trial asks of a network once per reach; "backward" is one reward-weighted
// back-propagation step on one item (forward, backward, weight update), and "train buffer" the
// whole post-trial training call on a full 175-item buffer.

#include <benchmark/benchmark.h>

#include "graspling/learn/perturbation_network.hpp"
#include "graspling/learn/reach_network.hpp"

namespace {

using namespace graspling;
using namespace graspling::learn;

Eigen::Vector3d random_location(Rng& rng) {
  return {uniform(rng, -0.8, 0.8), uniform(rng, -0.8, 0.8), uniform(rng, 0.2, 0.7)};
}

Eigen::Vector3d random_angles(Rng& rng) {
  return {uniform(rng, -1.2, 1.2), uniform(rng, -1.2, 1.2), uniform(rng, 0.3, 2.3)};
}

Eigen::Vector3d random_perturbation(Rng& rng) {
  return {uniform(rng, -0.5, 0.5), uniform(rng, -0.5, 0.5), uniform(rng, -0.5, 0.5)};
}

TrainingBuffer full_buffer(Rng& rng, bool reach) {
  auto buffer = TrainingBuffer::create({});
  for (std::size_t i = 0; i < buffer.capacity(); ++i) {
    if (reach)
      buffer.log(random_location(rng), random_angles(rng), uniform(rng, 0.5, 1.5));
    else
      buffer.log(random_angles(rng), random_perturbation(rng), uniform(rng, 0.5, 1.5));
  }
  return buffer;
}

void BM_ReachForward(benchmark::State& state) {
  Rng rng(1);
  const ReachNetwork net = ReachNetwork::create({}, rng);
  const Eigen::Vector3d p = random_location(rng);
  for (auto _ : state) benchmark::DoNotOptimize(net.goal(p));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ReachForward);

void BM_ReachBackward(benchmark::State& state) {
  Rng rng(2);
  ReachNetwork net = ReachNetwork::create({}, rng);
  const Eigen::VectorXd x = net.normalise_input(random_location(rng));
  const Eigen::VectorXd t = net.normalise_target(random_angles(rng));
  MlpWorkspace ws;
  MlpGradient scratch;
  for (auto _ : state) benchmark::DoNotOptimize(net.network().train_item(x, t, 1e-6, ws, scratch));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ReachBackward);

void BM_ReachTrainBuffer(benchmark::State& state) {
  Rng rng(3);
  ReachNetwork net = ReachNetwork::create({}, rng);
  const TrainingBuffer buffer = full_buffer(rng, true);
  TrainConfig tc;
  tc.learning_rate = 1e-6;  // keep the weights where they are, the cost is the same
  for (auto _ : state) benchmark::DoNotOptimize(net.train(buffer, tc, rng));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(buffer.size()));
}
BENCHMARK(BM_ReachTrainBuffer);

void BM_PerturbationForward(benchmark::State& state) {
  Rng rng(4);
  const PerturbationNetwork net = PerturbationNetwork::create({}, rng);
  const Eigen::Vector3d goal = random_angles(rng);
  const double noise = static_cast<double>(state.range(0)) / 100.0;
  for (auto _ : state) benchmark::DoNotOptimize(net.sample(goal, noise, rng));
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("noise " + std::to_string(noise).substr(0, 4) + "; N1+N2+N3 + WTA");
}
BENCHMARK(BM_PerturbationForward)->Arg(0)->Arg(10);

void BM_PerturbationBackward(benchmark::State& state) {
  Rng rng(5);
  PerturbationNetwork net = PerturbationNetwork::create({}, rng);
  const Eigen::Vector3d goal = random_angles(rng), pert = random_perturbation(rng);
  std::array<Eigen::VectorXd, 3> x, t;
  for (int i = 0; i < 3; ++i) {
    x[i] = net.subnetwork_input(i, goal, pert);
    t[i] = net.bank(i).encode(pert[i]);
  }
  MlpWorkspace ws;
  MlpGradient scratch;
  for (auto _ : state)
    for (int i = 0; i < 3; ++i)
      benchmark::DoNotOptimize(net.subnetwork(i).train_item(x[i], t[i], 1e-6, ws, scratch));
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("one item = a step in each of N1, N2, N3");
}
BENCHMARK(BM_PerturbationBackward);

void BM_PerturbationTrainBuffer(benchmark::State& state) {
  Rng rng(6);
  PerturbationNetwork net = PerturbationNetwork::create({}, rng);
  const TrainingBuffer buffer = full_buffer(rng, false);
  TrainConfig tc;
  tc.learning_rate = 1e-6;
  for (auto _ : state) benchmark::DoNotOptimize(net.train(buffer, tc, rng));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(buffer.size()));
}
BENCHMARK(BM_PerturbationTrainBuffer);

}  // namespace

BENCHMARK_MAIN();

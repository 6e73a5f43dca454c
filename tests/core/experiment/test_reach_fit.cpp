// How many touches does the reach network need? An engine-free probe of the learner alone:
// K training targets arrive one at a time as items (retina location -> the target's own motor
// state plus Gaussian jitter, the spread of where along the hand a touch happens), the network
// trains on the buffer after each as in Stage 1, and its goal error on 100 held-out targets is
// printed (rad RMS per joint). Hidden; run as
//   tests_experiment "[reach-fit]"   (FIT_EPOCHS, FIT_LR, FIT_HIDDEN, FIT_JITTER override)

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>

#include "graspling/experiment/stage1.hpp"
#include "graspling/scene/target.hpp"
#include "graspling/scene/target_sampler.hpp"
#include "graspling/vision/retina.hpp"

using namespace graspling;
using namespace graspling::experiment;

TEST_CASE("reach network sample efficiency", "[.][reach-fit]") {
  Stage1Config c;
  auto env = [](const char* n, double d) {
    const char* v = std::getenv(n);
    return v ? std::atof(v) : d;
  };
  c.train.epochs = int(env("FIT_EPOCHS", c.train.epochs));
  c.train.learning_rate = env("FIT_LR", c.train.learning_rate);
  c.network.hidden_layers = {int(env("FIT_HIDDEN", 16))};
  const double jitter = env("FIT_JITTER", 0.05);
  auto arm = std::make_shared<const body::ArmModel>(body::ArmModel::create(c.arm));
  for (int k = 0; k < 3; ++k) {
    c.network.output_min[k] = std::max(c.arm.ranges[k].lower + c.goal_margin,
                                       c.sampler.motor_ranges[k].lower - c.goal_widening);
    c.network.output_max[k] = std::min(c.arm.ranges[k].upper - c.goal_margin,
                                       c.sampler.motor_ranges[k].upper + c.goal_widening);
  }
  const auto sampler = scene::TargetSampler::create(arm, c.sampler);
  const auto target = scene::Target::create(c.target);
  const auto retina = vision::Retina::create(c.retina);
  auto location = [&](const scene::TargetSample& s) {
    vision::RetinaFrame f;
    retina.look(target.surface(), {s.position, s.orientation}, f);
    return *f.location();
  };
  auto test_stream = scene::TargetStream::test(1);
  const auto tests = sampler.draw(test_stream, 100);
  std::vector<Eigen::Vector3d> test_loc;
  for (const auto& t : tests) test_loc.push_back(location(t));
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    learn::Rng w(seed), order(seed + 100), jit(seed + 200);
    auto net = learn::ReachNetwork::create(c.network, w);
    auto buffer = learn::TrainingBuffer::create(c.buffer);
    auto stream = scene::TargetStream::training(seed);
    std::cout << "seed " << seed << " epochs " << c.train.epochs << " lr " << c.train.learning_rate
              << " hidden " << c.network.hidden_layers[0] << " jitter " << jitter << ":";
    for (int k = 1; k <= 80; ++k) {
      const auto s = sampler.draw(stream);
      Eigen::Vector3d q = s.motor_state.head<3>();
      for (int j = 0; j < 3; ++j) q[j] += jitter * learn::standard_normal(jit);
      buffer.log(location(s), q, 0.95);
      net.train(buffer, c.train, order);
      if (k == 5 || k == 10 || k == 20 || k == 30 || k == 40 || k == 60 || k == 80) {
        double sq = 0;
        for (std::size_t i = 0; i < tests.size(); ++i)
          sq += (net.goal(test_loc[i]) - tests[i].motor_state.head<3>()).squaredNorm();
        std::cout << " " << k << ":" << std::sqrt(sq / (3.0 * tests.size()));
      }
    }
    std::cout << "\n";
  }
}

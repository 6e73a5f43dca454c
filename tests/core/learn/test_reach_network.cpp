#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <numbers>

#include "graspling/common/errors.hpp"
#include "graspling/learn/reach_network.hpp"
#include "temp_dir.hpp"

using namespace graspling;
using namespace graspling::learn;

namespace {

// A planar two-link arm (upper arm 0.28 m, forearm 0.25 m) in the x-y plane, plus an elevation
// angle for the height: the "known smooth map" the reach network must learn. Output order as
// the reach network's: (shoulder 1 = yaw, shoulder 2 = elevation, elbow).
constexpr double kL1 = 0.28, kL2 = 0.25;

Eigen::Vector3d inverse_kinematics(const Eigen::Vector3d& p) {
  const double r = std::hypot(p.x(), p.y());
  const double elbow = std::acos((r * r - kL1 * kL1 - kL2 * kL2) / (2 * kL1 * kL2));
  const double yaw =
      std::atan2(p.y(), p.x()) - std::atan2(kL2 * std::sin(elbow), kL1 + kL2 * std::cos(elbow));
  return {yaw, std::atan2(p.z(), r), elbow};
}

// Targets uniform over the reachable annulus 0.20..0.45 m, bearing -45..90 degrees, height
// ±0.1 m (the elbow stays well away from its singular straight and folded positions).
Eigen::Vector3d random_target(Rng& rng) {
  const double r = std::sqrt(uniform(rng, 0.20 * 0.20, 0.45 * 0.45));
  const double phi = uniform(rng, -std::numbers::pi / 4, std::numbers::pi / 2);
  return {r * std::cos(phi), r * std::sin(phi), uniform(rng, -0.1, 0.1)};
}

ReachNetworkConfig ik_config() {
  ReachNetworkConfig c;
  c.input_min = {-0.05, -0.35, -0.12};
  c.input_max = {0.50, 0.50, 0.12};
  c.output_min = {-2.0, -0.6, 0.0};
  c.output_max = {1.2, 0.6, 2.6};
  return c;
}

double rmse(const ReachNetwork& net, const std::vector<Eigen::Vector3d>& targets) {
  double sum = 0.0;
  for (const auto& p : targets) sum += (net.goal(p) - inverse_kinematics(p)).squaredNorm();
  return std::sqrt(sum / (3.0 * static_cast<double>(targets.size())));
}

bool bit_equal(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}

}  // namespace

TEST_CASE("the reach network learns two-link inverse kinematics from a buffer-fed stream",
          "[learn][reach]") {
  Rng rng(1);
  ReachNetwork net = ReachNetwork::create(ik_config(), rng);
  auto buffer = TrainingBuffer::create({});  // 175 items, the paper's size
  const TrainConfig train;                   // the defaults: 1 shuffled epoch, rate 0.1
  Rng test_rng(999);
  std::vector<Eigen::Vector3d> unseen;
  for (int i = 0; i < 500; ++i) unseen.push_back(random_target(test_rng));

  const double before = rmse(net, unseen);
  double at_100 = 0.0;
  // One item logged per trial (the touch that was rewarded), then train on the whole buffer.
  for (int trial = 1; trial <= 300; ++trial) {
    const Eigen::Vector3d p = random_target(rng);
    buffer.log(p, inverse_kinematics(p), 1.0);
    net.train(buffer, train, rng);
    if (trial == 100) at_100 = rmse(net, unseen);
  }
  const double after = rmse(net, unseen);
  std::cout << "reach network IK RMSE on 500 unseen targets (rad): untrained " << before
            << ", after 100 trials " << at_100 << ", after 300 trials " << after << "\n";
  // Measured 0.026-0.036 rad over seeds 1-8 (docs/learning.md); 0.05 leaves margin.
  REQUIRE(after < 0.05);
  REQUIRE(after < 0.2 * before);
}

TEST_CASE("reward scales learning: zero-reward items teach nothing", "[learn][reach][reward]") {
  Rng rng(2);
  const ReachNetwork start = ReachNetwork::create(ik_config(), rng);
  ReachNetwork net = start;
  auto buffer = TrainingBuffer::create({});
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d p = random_target(rng);
    buffer.log(p, inverse_kinematics(p), 0.0);
  }
  net.train(buffer, TrainConfig{}, rng);
  REQUIRE(net.network().identical_to(start.network()));
}

TEST_CASE("noisy_goal adds the requested spread and stays within the joint ranges",
          "[learn][reach]") {
  Rng rng(3);
  const ReachNetwork net = ReachNetwork::create(ik_config(), rng);
  const Eigen::Vector3d p(0.3, 0.1, 0.0);
  Rng a(5);
  CHECK(bit_equal(net.noisy_goal(p, 0.0, a), net.goal(p)));
  CHECK(a == Rng(5));  // no draws without noise
  double sq = 0.0;
  int n = 0;
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector3d q = net.noisy_goal(p, 0.05, a);
    sq += (q - net.goal(p)).squaredNorm();
    n += 3;
    const auto& c = net.config();
    REQUIRE((q.array() >= c.output_min.array()).all());
    REQUIRE((q.array() <= c.output_max.array()).all());
  }
  CHECK(std::sqrt(sq / n) == Approx(0.05).epsilon(0.05));
  REQUIRE_THROWS_AS(net.noisy_goal(p, -1.0, a), graspling::ConfigError);
}

TEST_CASE("wide noise is clamped onto the range's ends or reflected evenly inside it",
          "[learn][reach]") {
  Rng rng(3);
  const ReachNetwork net = ReachNetwork::create(ik_config(), rng);
  const auto& c = net.config();
  const Eigen::Vector3d p(0.3, 0.1, 0.0);
  // Noise far wider than the range: clamped, a large share lands exactly on an end; reflected,
  // none does and each joint's goals fill the range about evenly (a quarter in each quarter).
  const int n = 8000;
  for (NoiseBound bound : {NoiseBound::clamp, NoiseBound::reflect}) {
    Rng a(7);
    int at_end = 0;
    std::array<std::array<int, 4>, 3> quarter{};
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d q = net.noisy_goal(p, 10.0, a, bound);
      for (int j = 0; j < 3; ++j) {
        REQUIRE(q[j] >= c.output_min[j]);
        REQUIRE(q[j] <= c.output_max[j]);
        if (q[j] == c.output_min[j] || q[j] == c.output_max[j]) ++at_end;
        const double u = (q[j] - c.output_min[j]) / (c.output_max[j] - c.output_min[j]);
        ++quarter[j][std::min(3, int(u * 4))];
      }
    }
    INFO(to_string(bound));
    if (bound == NoiseBound::clamp) {
      CHECK(at_end > 3 * n * 0.8);
    } else {
      CHECK(at_end == 0);
      for (const auto& joint : quarter)
        for (int k : joint) CHECK(k == Approx(n / 4.0).epsilon(0.08));
    }
  }
  // Small noise far from the ends: the two modes agree to the bit.
  Rng a(9), b(9);
  CHECK(bit_equal(net.noisy_goal(p, 1e-3, a, NoiseBound::clamp),
                  net.noisy_goal(p, 1e-3, b, NoiseBound::reflect)));
}

TEST_CASE("reach network save and load give bit-identical goals", "[learn][reach][checkpoint]") {
  test::TempDir dir;
  Rng rng(4);
  ReachNetwork net = ReachNetwork::create(ik_config(), rng);
  auto buffer = TrainingBuffer::create({});
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d p = random_target(rng);
    buffer.log(p, inverse_kinematics(p), 1.0);
  }
  net.train(buffer, TrainConfig{}, rng);
  net.save(dir / "reach.bin");
  Rng other(40);
  ReachNetwork loaded = ReachNetwork::create(ik_config(), other);
  loaded.load(dir / "reach.bin");
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d p = random_target(rng);
    REQUIRE(bit_equal(loaded.goal(p), net.goal(p)));
  }
  // Training continues identically.
  Rng r1(8), r2(8);
  net.train(buffer, TrainConfig{}, r1);
  loaded.train(buffer, TrainConfig{}, r2);
  REQUIRE(loaded.network().identical_to(net.network()));

  SECTION("another hidden size is refused") {
    ReachNetworkConfig c = ik_config();
    c.hidden_layers = {12};
    ReachNetwork small = ReachNetwork::create(c, other);
    REQUIRE_THROWS_WITH(small.load(dir / "reach.bin"),
                        Catch::Contains("reach.bin") && Catch::Contains("shape mismatch"));
  }
  SECTION("other normalisation ranges are refused") {
    ReachNetworkConfig c = ik_config();
    c.output_max[2] = 3.0;
    ReachNetwork moved = ReachNetwork::create(c, other);
    REQUIRE_THROWS_WITH(moved.load(dir / "reach.bin"), Catch::Contains("normalisation mismatch") &&
                                                           Catch::Contains("output_max[2]"));
  }
  SECTION("a truncated file is refused") {
    const std::string bytes = net.to_bytes();
    std::ofstream(dir / "cut.bin", std::ios::binary) << bytes.substr(0, 100);
    REQUIRE_THROWS_WITH(loaded.load(dir / "cut.bin"),
                        Catch::Contains("cut.bin") && Catch::Contains("truncated"));
  }
  SECTION("a network file of another kind is refused") {
    net.network().save(dir / "mlp.bin");
    REQUIRE_THROWS_AS(loaded.load(dir / "mlp.bin"), FormatError);
    REQUIRE_THROWS_WITH(loaded.load(dir / "mlp.bin"),
                        Catch::Contains("not a graspling reach network"));
  }
}

TEST_CASE("bad reach network configs are refused naming the field", "[learn][reach][config]") {
  const auto field_of = [](const ReachNetworkConfig& c) -> std::string {
    Rng rng(1);
    try {
      ReachNetwork::create(c, rng);
    } catch (const graspling::ConfigError& e) {
      return e.field();
    }
    return "<no ConfigError>";
  };
  ReachNetworkConfig c = ik_config();
  c.input_min[1] = c.input_max[1];
  CHECK(field_of(c) == "ReachNetworkConfig.input_max");
  c = ik_config();
  c.output_min[0] = 2.0;
  CHECK(field_of(c) == "ReachNetworkConfig.output_max");
  c = ik_config();
  c.hidden_layers = {16, 0};
  CHECK(field_of(c) == "ReachNetworkConfig.hidden_layers[1]");
  c = ik_config();
  c.input_max[2] = NAN;
  CHECK(field_of(c) == "ReachNetworkConfig.input_max[2]");

  Rng rng(1);
  ReachNetwork net = ReachNetwork::create(ik_config(), rng);
  TrainingBufferConfig wrong;
  wrong.input_size = 2;
  REQUIRE_THROWS_AS(net.train(TrainingBuffer::create(wrong), TrainConfig{}, rng),
                    graspling::ConfigError);
  TrainConfig bad;
  bad.learning_rate = -1.0;
  REQUIRE_THROWS_AS(net.train(TrainingBuffer::create({}), bad, rng), graspling::ConfigError);
}

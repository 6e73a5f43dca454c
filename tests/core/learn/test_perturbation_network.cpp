#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>

#include "graspling/common/errors.hpp"
#include "graspling/learn/perturbation_network.hpp"
#include "temp_dir.hpp"

using namespace graspling;
using namespace graspling::learn;

namespace {

bool bit_equal(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol) {
  return (a - b).cwiseAbs().maxCoeff() < tol;
}

const Eigen::Vector3d kGoal(0.2, -0.3, 1.2);
// Two different perturbations, rewarded equally for the same goal state (e.g. approach from
// the left or from the right).
const Eigen::Vector3d kModeA(0.30, -0.20, 0.15);
const Eigen::Vector3d kModeB(-0.30, 0.25, -0.10);

// Items logged one at a time into the 175-item buffer, alternating A and B, training after each.
PerturbationNetwork train_bimodal(Rng& rng) {
  PerturbationNetwork net = PerturbationNetwork::create({}, rng);
  auto buffer = TrainingBuffer::create({});
  for (int trial = 0; trial < 300; ++trial) {
    buffer.log(kGoal, trial % 2 ? kModeA : kModeB, 1.0);
    net.train(buffer, TrainConfig{}, rng);
  }
  return net;
}

}  // namespace

TEST_CASE("the subnetworks run in series on the goal and the earlier choices",
          "[learn][perturbation]") {
  Rng rng(1);
  const PerturbationNetwork net = PerturbationNetwork::create({}, rng);
  for (int i = 0; i < 3; ++i) {
    CHECK(net.subnetwork(i).input_size() == 3 + i);
    CHECK(net.subnetwork(i).output_size() == 21);
    CHECK(net.subnetwork(i).config().activations.back() == Activation::Sigmoid);
  }
  const Eigen::Vector3d pert(0.25, -0.5, 0.0);
  const Eigen::VectorXd x = net.subnetwork_input(2, kGoal, pert);
  CHECK(x.size() == 5);
  CHECK(x[3] == Approx(0.5));   // 0.25 rad of ±0.5 rad
  CHECK(x[4] == Approx(-1.0));  // -0.5 rad
  // Each Ni's bank output, and the value it passes on, is what sample() reports.
  const PerturbationSample s = net.best(kGoal);
  for (int i = 0; i < 3; ++i) {
    const Eigen::VectorXd out =
        net.subnetwork(i).forward(net.subnetwork_input(i, kGoal, s.perturbation));
    CHECK(bit_equal(out, s.activity[i]));
    CHECK(s.perturbation[i] == net.bank(i).decode(s.activity[i]).value);
  }
}

TEST_CASE("trained on a bimodal reward the perturbation network keeps both modes",
          "[learn][perturbation]") {
  Rng rng(1);
  const PerturbationNetwork net = train_bimodal(rng);

  // Without noise: plain WTA gives one of the two modes, not their mean.
  const PerturbationSample best = net.best(kGoal);
  const Eigen::Vector3d mean = 0.5 * (kModeA + kModeB);
  const bool is_a = near(best.perturbation, kModeA, 0.03);
  const bool is_b = near(best.perturbation, kModeB, 0.03);
  std::cout << "bimodal: WTA without noise gives (" << best.perturbation.transpose() << ") = mode "
            << (is_a   ? "A"
                : is_b ? "B"
                       : "none")
            << "; N1 bank peaks " << best.activity[0][net.bank(0).decode(best.activity[0]).winner]
            << "\n";
  REQUIRE((is_a || is_b));
  REQUIRE((best.perturbation - mean).norm() > 0.2);
  // N1's bank holds both bumps, of nearly equal height.
  const auto& n1 = best.activity[0];
  const int ia = 16, ib = 4;  // units preferring +0.30 and -0.30 rad
  CHECK(n1[ia] > 0.35);
  CHECK(n1[ib] > 0.35);
  CHECK(std::abs(n1[ia] - n1[ib]) < 0.1);
  CHECK(n1[10] < 0.1);  // nothing at the mean

  // With noise: both modes appear, and the later dimensions follow N1's choice (no A/B mixtures).
  for (double noise : {0.05, 0.1, 0.2}) {
    Rng sampler(7);
    int a = 0, b = 0, other = 0;
    const int n = 1000;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector3d p = net.sample(kGoal, noise, sampler).perturbation;
      if (near(p, kModeA, 0.1))
        ++a;
      else if (near(p, kModeB, 0.1))
        ++b;
      else
        ++other;
    }
    std::cout << "bimodal: noise " << noise << ": mode A " << a << ", mode B " << b
              << ", elsewhere " << other << " of " << n << " samples\n";
    REQUIRE(a > n / 4);
    REQUIRE(b > n / 4);
    REQUIRE(other < n / 10);
  }
}

TEST_CASE("the outcome rule picks the likeliest choice, the paper's rule the most rewarded one",
          "[learn][perturbation]") {
  // Exploration tried A eight times in eleven and it grasped 3 of 8; B 3 times, grasping 2.
  // The paper's rule logs the 3 + 2 grasps and its WTA follows the more often rewarded A; the
  // outcome rule logs every trial and picks B, the choice that succeeds more often.
  const Eigen::Vector3d a(-0.3, -0.3, -0.3), b(0.3, 0.3, 0.3);
  const std::array<int, 11> choice{0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0};  // 1: B
  const std::array<int, 11> grasp{1, 0, 1, 0, 1, 0, 0, 0, 1, 1, 0};
  Rng rng_paper(5), rng_outcome(5);
  PerturbationNetwork paper = PerturbationNetwork::create({}, rng_paper);
  PerturbationNetwork outcome = PerturbationNetwork::create({}, rng_outcome);
  auto rewarded = TrainingBuffer::create({});
  auto every = TrainingBuffer::create({});
  for (int trial = 0; trial < 220; ++trial) {
    const int k = trial % 11;
    const Eigen::Vector3d& applied = choice[k] ? b : a;
    const double reward = grasp[k] ? 3.0 : 0.5;
    if (reward >= 3.0) {
      rewarded.log(kGoal, applied, reward);
      paper.train(rewarded, TrainConfig{}, rng_paper);
    }
    every.log(kGoal, applied, reward);
    outcome.train_outcomes(every, TrainConfig{}, 3.0, rng_outcome);
  }
  const PerturbationSample p = paper.best(kGoal), o = outcome.best(kGoal);
  std::cout << "paper rule picks " << p.perturbation.transpose() << ", outcome rule "
            << o.perturbation.transpose() << "\n";
  CHECK(near(p.perturbation, a, 0.05));
  // B's neighbours learn its outcome too (their weights are its bump), so WTA may land a unit
  // or two beside it: 0.1 rad, against the 0.6 rad between A and B.
  CHECK(near(o.perturbation, b, 0.1));
  // The outcome rule's units at A and B estimate the two success rates (3/8 and 2/3).
  const int ua = 4, ub = 16;  // units preferring -0.3 and +0.3 rad
  CHECK(o.activity[0][ua] == Approx(3.0 / 8).margin(0.1));
  CHECK(o.activity[0][ub] == Approx(2.0 / 3).margin(0.1));
  Rng r(1);
  CHECK_THROWS_AS(outcome.train_outcomes(every, TrainConfig{}, 0.0, r), graspling::ConfigError);
}

TEST_CASE("with a spread the outcome rule's untried values drift to the goal's success rate",
          "[learn][perturbation]") {
  // Only A is ever tried, and it grasps one time in five: with spread 0.1 every unit learns a
  // little of every outcome, so B's units, never tried, estimate about 0.2 as well.
  const Eigen::Vector3d a(-0.3, -0.3, -0.3);
  Rng rng(9);
  PerturbationNetwork net = PerturbationNetwork::create({}, rng);
  auto every = TrainingBuffer::create({});
  for (int trial = 0; trial < 200; ++trial) {
    every.log(kGoal, a, trial % 5 == 0 ? 3.0 : 0.0);
    net.train_outcomes(every, TrainConfig{}, 3.0, rng, 0.1);
  }
  const PerturbationSample s = net.best(kGoal);
  for (int unit : {4, 10, 16}) CHECK(s.activity[0][unit] == Approx(0.2).margin(0.1));
  CHECK_THROWS_AS(net.train_outcomes(every, TrainConfig{}, 3.0, rng, 1.5), graspling::ConfigError);
}

TEST_CASE("large exploration noise samples the whole perturbation range", "[learn][perturbation]") {
  Rng rng(2);
  const PerturbationNetwork net = PerturbationNetwork::create({}, rng);
  Rng sampler(3);
  std::array<std::array<int, 5>, 3> bins{};
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d p = net.sample(kGoal, 0.5, sampler).perturbation;
    for (int i = 0; i < 3; ++i) {
      REQUIRE(std::abs(p[i]) <= 0.5);
      ++bins[i][std::min(4, static_cast<int>((p[i] + 0.5) / 0.2))];
    }
  }
  for (const auto& dim : bins)
    for (int count : dim) CHECK(count > 200);  // every fifth of the range, ~400 expected
}

TEST_CASE("an exploration width keeps noise-driven picks near no perturbation",
          "[learn][perturbation]") {
  Rng rng(2);
  const PerturbationNetwork net = PerturbationNetwork::create({}, rng);
  const Eigen::Vector3d width(0.1, 0.0, 0.2);  // yaw narrow, pitch flat, elbow wider
  Rng flat_rng(3), narrow_rng(3);
  double flat[3] = {0, 0, 0}, narrow[3] = {0, 0, 0};
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d f = net.sample(kGoal, 0.5, flat_rng).perturbation;
    const Eigen::Vector3d w = net.sample(kGoal, 0.5, narrow_rng, width).perturbation;
    for (int i = 0; i < 3; ++i) {
      flat[i] += std::abs(f[i]) / n;
      narrow[i] += std::abs(w[i]) / n;
    }
  }
  // Flat over +-0.5 rad: a mean |v| near 0.25. Within the widths: about 0.1 and 0.2 at most.
  for (int i = 0; i < 3; ++i) CHECK(flat[i] == Approx(0.25).margin(0.03));
  CHECK(narrow[0] < 0.1);
  CHECK(narrow[2] < 0.2);
  CHECK(narrow[0] < narrow[2]);
  CHECK(narrow[1] > 0.18);  // a width of 0 leaves the noise flat in that DOF (the picks of
                            // the earlier DOFs change its input, so not the same values)
  // A width of 0 everywhere is the plain sampler, draw for draw.
  Rng a(7), b(7);
  for (int k = 0; k < 10; ++k)
    REQUIRE(net.sample(kGoal, 0.5, a).perturbation ==
            net.sample(kGoal, 0.5, b, Eigen::Vector3d::Zero()).perturbation);
  // A learnt mode still wins outside the width once the noise is small.
  Rng t(5);
  const PerturbationNetwork trained = train_bimodal(t);
  Rng s(11);
  int far = 0;
  for (int k = 0; k < 50; ++k)
    far +=
        std::abs(trained.sample(kGoal, 0.05, s, Eigen::Vector3d::Constant(0.05)).perturbation[0]) >
        0.2;
  CHECK(far == 50);  // both modes lie at |yaw| = 0.3, six widths out
  CHECK_THROWS_WITH(net.sample(kGoal, 0.5, a, Eigen::Vector3d(0, -0.1, 0)),
                    Catch::Contains("width"));
}

TEST_CASE("sampling and training are deterministic under the seed",
          "[learn][perturbation][determinism]") {
  Rng a(5), b(5);
  const PerturbationNetwork na = train_bimodal(a);
  const PerturbationNetwork nb = train_bimodal(b);
  for (int i = 0; i < 3; ++i) REQUIRE(na.subnetwork(i).identical_to(nb.subnetwork(i)));
  Rng sa(9), sb(9);
  for (int k = 0; k < 20; ++k) {
    const auto x = na.sample(kGoal, 0.1, sa);
    const auto y = nb.sample(kGoal, 0.1, sb);
    REQUIRE(std::memcmp(x.perturbation.data(), y.perturbation.data(), sizeof(double) * 3) == 0);
  }
  Rng none(4);
  na.sample(kGoal, 0.0, none);
  REQUIRE(none == Rng(4));  // no draws without noise
}

TEST_CASE("perturbation network save and load give bit-identical samples",
          "[learn][perturbation][checkpoint]") {
  test::TempDir dir;
  Rng rng(6);
  PerturbationNetwork net = PerturbationNetwork::create({}, rng);
  auto buffer = TrainingBuffer::create({});
  for (int k = 0; k < 40; ++k) buffer.log(kGoal, k % 2 ? kModeA : kModeB, 0.5 + 0.01 * k);
  net.train(buffer, TrainConfig{}, rng);
  net.save(dir / "pert.bin");
  REQUIRE(test::count_entries(dir.path()) == 1);

  Rng other(60);
  PerturbationNetwork loaded = PerturbationNetwork::create({}, other);
  loaded.load(dir / "pert.bin");
  Rng s1(1), s2(1);
  for (int k = 0; k < 20; ++k) {
    const auto x = net.sample(kGoal, 0.2, s1);
    const auto y = loaded.sample(kGoal, 0.2, s2);
    for (int i = 0; i < 3; ++i) REQUIRE(bit_equal(x.activity[i], y.activity[i]));
    REQUIRE(std::memcmp(x.perturbation.data(), y.perturbation.data(), sizeof(double) * 3) == 0);
  }

  SECTION("another bank size is refused") {
    PerturbationNetworkConfig c;
    c.bank_size = 15;
    PerturbationNetwork small = PerturbationNetwork::create(c, other);
    REQUIRE_THROWS_WITH(small.load(dir / "pert.bin"),
                        Catch::Contains("pert.bin") && Catch::Contains("shape mismatch"));
  }
  SECTION("another hidden size is refused, naming the subnetwork") {
    PerturbationNetworkConfig c;
    c.hidden_layers = {10};
    PerturbationNetwork small = PerturbationNetwork::create(c, other);
    REQUIRE_THROWS_WITH(small.load(dir / "pert.bin"),
                        Catch::Contains("N1") && Catch::Contains("shape mismatch"));
  }
  SECTION("a truncated file is refused and changes nothing") {
    const std::string bytes = net.to_bytes();
    std::ofstream(dir / "cut.bin", std::ios::binary) << bytes.substr(0, bytes.size() * 2 / 3);
    PerturbationNetwork fresh = PerturbationNetwork::create({}, other);
    const PerturbationNetwork before = fresh;
    REQUIRE_THROWS_WITH(fresh.load(dir / "cut.bin"),
                        Catch::Contains("cut.bin") && Catch::Contains("truncated"));
    for (int i = 0; i < 3; ++i) REQUIRE(fresh.subnetwork(i).identical_to(before.subnetwork(i)));
  }
}

TEST_CASE("bad perturbation network configs are refused naming the field",
          "[learn][perturbation][config]") {
  const auto field_of = [](const PerturbationNetworkConfig& c) -> std::string {
    Rng rng(1);
    try {
      PerturbationNetwork::create(c, rng);
    } catch (const graspling::ConfigError& e) {
      return e.field();
    }
    return "<no ConfigError>";
  };
  PerturbationNetworkConfig c;
  c.bank_size = 2;
  CHECK(field_of(c) == "PerturbationNetworkConfig.bank_size");
  c = {};
  c.tuning_width = 0.0;
  CHECK(field_of(c) == "PerturbationNetworkConfig.tuning_width");
  c = {};
  c.perturbation_min[2] = 0.5;
  CHECK(field_of(c) == "PerturbationNetworkConfig.perturbation_max");
  c = {};
  c.goal_max[0] = c.goal_min[0];
  CHECK(field_of(c) == "PerturbationNetworkConfig.goal_max");
  c = {};
  c.hidden_layers = {0};
  CHECK(field_of(c) == "PerturbationNetworkConfig.hidden_layers[0]");

  Rng rng(1);
  const PerturbationNetwork net = PerturbationNetwork::create({}, rng);
  REQUIRE_THROWS_AS(net.sample(kGoal, -0.1, rng), graspling::ConfigError);
  REQUIRE_THROWS_AS(net.sample(kGoal, NAN, rng), graspling::ConfigError);
}

namespace {

PerturbationNetworkConfig goal_coded(int units) {
  PerturbationNetworkConfig c;
  c.goal_code_size = units;
  return c;
}

// FNV-1a over the bytes, the checksum every learn checkpoint ends with.
std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char ch : bytes) {
    h ^= static_cast<unsigned char>(ch);
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace

TEST_CASE("with a goal code each subnetwork sees the goal as three population codes",
          "[learn][perturbation][goal_code]") {
  Rng rng(3);
  const PerturbationNetwork net = PerturbationNetwork::create(goal_coded(9), rng);
  CHECK(net.goal_inputs() == 27);
  for (int i = 0; i < 3; ++i) CHECK(net.subnetwork(i).input_size() == 27 + i);
  // Shoulder 1's code spans [-1.6, 1.6] in 8 spacings of 0.4 rad: 0.4 rad is unit 5's value.
  const Eigen::Vector3d goal(0.4, -1.6, 2.6);
  const Eigen::VectorXd x = net.subnetwork_input(2, goal, Eigen::Vector3d(0.25, -0.5, 0.0));
  REQUIRE(x.size() == 29);
  CHECK(x[5] == Approx(1.0));
  CHECK(x[4] == Approx(std::exp(-0.5)));  // one spacing away, tuning sd one spacing
  CHECK(x[9] == Approx(1.0));             // shoulder 2 at its lower limit: its first unit
  CHECK(x[26] == Approx(1.0));            // the elbow at its upper limit: its last unit
  CHECK(x.head(27).minCoeff() >= 0.0);
  CHECK(x[27] == Approx(0.5));  // the earlier choices stay linear: 0.25 rad of ±0.5 rad
  CHECK(x[28] == Approx(-1.0));
}

TEST_CASE("with a goal code the network learns different choices at goals apart",
          "[learn][perturbation][goal_code]") {
  // Only shoulder 1 tells the two goals apart; each is rewarded for its own perturbation.
  const Eigen::Vector3d goal_a(-1.0, 0.3, 0.8), goal_b(1.0, 0.3, 0.8);
  const Eigen::Vector3d pert_a(0.3, -0.3, 0.3), pert_b(-0.3, 0.3, -0.3);
  Rng rng(11);
  PerturbationNetwork net = PerturbationNetwork::create(goal_coded(9), rng);
  auto buffer = TrainingBuffer::create({});
  for (int trial = 0; trial < 300; ++trial) {
    if (trial % 2)
      buffer.log(goal_a, pert_a, 1.0);
    else
      buffer.log(goal_b, pert_b, 1.0);
    net.train(buffer, TrainConfig{}, rng);
  }
  CHECK(near(net.best(goal_a).perturbation, pert_a, 0.1));
  CHECK(near(net.best(goal_b).perturbation, pert_b, 0.1));
}

TEST_CASE("a goal-coded network saves, loads and refuses other goal inputs",
          "[learn][perturbation][goal_code][io]") {
  test::TempDir dir;
  Rng rng(5);
  PerturbationNetwork net = PerturbationNetwork::create(goal_coded(7), rng);
  auto buffer = TrainingBuffer::create({});
  for (int k = 0; k < 20; ++k) buffer.log(kGoal, k % 2 ? kModeA : kModeB, 1.0);
  net.train(buffer, TrainConfig{}, rng);
  net.save(dir / "coded.bin");

  Rng other(6);
  PerturbationNetwork loaded = PerturbationNetwork::create(goal_coded(7), other);
  loaded.load(dir / "coded.bin");
  for (int i = 0; i < 3; ++i)
    REQUIRE(bit_equal(loaded.best(kGoal).activity[i], net.best(kGoal).activity[i]));

  PerturbationNetwork linear = PerturbationNetwork::create({}, other);
  REQUIRE_THROWS_WITH(linear.load(dir / "coded.bin"),
                      Catch::Contains("coded.bin") && Catch::Contains("goal_code_size 7"));
  PerturbationNetworkConfig wider = goal_coded(7);
  wider.goal_code_width = 2.0;
  PerturbationNetwork wide = PerturbationNetwork::create(wider, other);
  REQUIRE_THROWS_WITH(wide.load(dir / "coded.bin"), Catch::Contains("goal code width"));
}

TEST_CASE("a perturbation network file of format 1 loads into a network without a goal code",
          "[learn][perturbation][goal_code][io]") {
  Rng rng(8);
  const PerturbationNetwork net = PerturbationNetwork::create({}, rng);
  // Format 1 is format 2 without the goal code's u32 size and f64 width, which follow the
  // magic (8 bytes), the version (4), four 3-vectors (96), the bank size (4) and width (8).
  std::string body = net.to_bytes();
  body.resize(body.size() - 8);  // the checksum
  body.erase(120, 12);
  body[8] = 1;
  std::uint64_t sum = fnv1a(body);
  for (int i = 0; i < 8; ++i) body.push_back(static_cast<char>((sum >> (8 * i)) & 0xffu));

  Rng other(9);
  PerturbationNetwork old = PerturbationNetwork::create({}, other);
  old.from_bytes(body, "v1.bin");
  for (int i = 0; i < 3; ++i) REQUIRE(old.subnetwork(i).identical_to(net.subnetwork(i)));
  PerturbationNetwork coded = PerturbationNetwork::create(goal_coded(5), other);
  REQUIRE_THROWS_WITH(coded.from_bytes(body, "v1.bin"), Catch::Contains("goal_code_size 0"));
}

TEST_CASE("bad goal codes are refused naming the field", "[learn][perturbation][goal_code]") {
  Rng rng(1);
  PerturbationNetworkConfig c = goal_coded(2);
  REQUIRE_THROWS_WITH(PerturbationNetwork::create(c, rng),
                      Catch::Contains("PerturbationNetworkConfig.goal_code_size"));
  c = goal_coded(5);
  c.goal_code_width = 0.0;
  REQUIRE_THROWS_WITH(PerturbationNetwork::create(c, rng),
                      Catch::Contains("PerturbationNetworkConfig.goal_code_width"));
  c.goal_code_width = NAN;
  REQUIRE_THROWS_WITH(PerturbationNetwork::create(c, rng),
                      Catch::Contains("PerturbationNetworkConfig.goal_code_width"));
}

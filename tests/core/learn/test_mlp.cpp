#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>

#include "graspling/common/errors.hpp"
#include "graspling/learn/mlp.hpp"
#include "graspling/learn/trainer.hpp"
#include "temp_dir.hpp"

using namespace graspling;
using namespace graspling::learn;
using graspling::ConfigError;

namespace {

Eigen::VectorXd random_vector(int n, Rng& rng, double lo = -1.0, double hi = 1.0) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = uniform(rng, lo, hi);
  return v;
}

bool bit_equal(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

MlpConfig config_of(Activation f) {
  MlpConfig c;
  c.layer_sizes = {4, 7, 5, 3};
  c.activations = {f, f, f};
  return c;
}

// Central finite differences of `loss` (of the network's current parameters) per parameter.
Eigen::VectorXd numeric_gradient(Mlp& net, const std::function<double()>& loss) {
  const Eigen::VectorXd p = net.parameters();
  const double h = 1e-6;
  Eigen::VectorXd numeric(p.size());
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    Eigen::VectorXd q = p;
    q[i] = p[i] + h;
    net.set_parameters(q);
    const double up = loss();
    q[i] = p[i] - h;
    net.set_parameters(q);
    numeric[i] = (up - loss()) / (2 * h);
  }
  net.set_parameters(p);
  return numeric;
}

std::string field_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "<no ConfigError>";
}

}  // namespace

TEST_CASE("back-propagation matches central finite differences", "[learn][mlp]") {
  const Activation f =
      GENERATE(Activation::Tanh, Activation::Sigmoid, Activation::Linear, Activation::Relu);
  Rng rng(2024);
  Mlp net = Mlp::create(config_of(f), rng);
  // Non-zero biases so every path of the gradient is exercised.
  Eigen::VectorXd p = net.parameters();
  for (Eigen::Index i = 0; i < p.size(); ++i) p[i] += uniform(rng, -0.3, 0.3);
  net.set_parameters(p);
  const Eigen::VectorXd x = random_vector(4, rng);
  const Eigen::VectorXd t = random_vector(3, rng);

  MlpWorkspace ws;
  MlpGradient g;
  net.gradient(x, t, ws, g);
  const Eigen::VectorXd analytic = g.flat();

  const Eigen::VectorXd numeric = numeric_gradient(net, [&] { return net.loss(x, t); });
  const double rel = (analytic - numeric).norm() / std::max(analytic.norm(), numeric.norm());
  std::cout << "gradient check " << activation_name(f) << ": relative error " << rel << " over "
            << p.size() << " parameters (|g| = " << analytic.norm() << ")\n";
  REQUIRE(analytic.norm() > 1e-3);  // the check is not vacuous
  REQUIRE(rel < 1e-6);
}

TEST_CASE("the weighted loss's gradient matches finite differences and ignores weight-0 outputs",
          "[learn][mlp]") {
  Rng rng(77);
  Mlp net = Mlp::create(config_of(Activation::Sigmoid), rng);
  const Eigen::VectorXd x = random_vector(4, rng);
  Eigen::VectorXd t = random_vector(3, rng, 0.0, 1.0);
  const Eigen::Vector3d w(0.8, 0.0, 0.3);
  const auto weighted_loss = [&](const Eigen::VectorXd& target) {
    const Eigen::VectorXd y = net.forward(x);
    return 0.5 * ((y - target).array().square() * w.array()).sum();
  };
  MlpWorkspace ws;
  MlpGradient g;
  const double loss = net.gradient(x, t, w, ws, g);
  CHECK(loss == Approx(weighted_loss(t)));
  const Eigen::VectorXd analytic = g.flat();
  const Eigen::VectorXd numeric = numeric_gradient(net, [&] { return weighted_loss(t); });
  const double rel = (analytic - numeric).norm() / std::max(analytic.norm(), numeric.norm());
  REQUIRE(analytic.norm() > 1e-3);
  REQUIRE(rel < 1e-6);
  // Output 1 weighs 0: its target cannot change the step.
  Eigen::VectorXd t2 = t;
  t2[1] = 1.0 - t[1];
  MlpGradient g2;
  net.gradient(x, t2, w, ws, g2);
  CHECK((g.flat().array() == g2.flat().array()).all());  // equal values (signs of 0 aside)
  // Through the trainer: a ScaledItem's weight is the same loss, and a bad one is refused.
  Mlp a = net, b = net;
  MlpGradient scratch;
  const Eigen::VectorXd wx = w;
  a.train_item(x, t, 0.1, ws, scratch, nullptr, &wx);
  std::vector<ScaledItem> items(1);
  items[0].input = x;
  items[0].target = t;
  items[0].weight = w;
  TrainConfig tc;
  tc.epochs = 1;
  tc.learning_rate = 0.1;
  train_items(b, items, tc, rng);
  CHECK(bit_equal(a.parameters(), b.parameters()));
  items[0].weight = Eigen::Vector2d(1, 1);
  CHECK(field_of([&] { train_items(b, items, tc, rng); }) == "ScaledItem.weight");
  items[0].weight = Eigen::Vector3d(1, -1, 1);
  CHECK(field_of([&] { train_items(b, items, tc, rng); }) == "ScaledItem.weight");
}

TEST_CASE("an item with reward 0 leaves the weights unchanged", "[learn][mlp][reward]") {
  Rng rng(5);
  Mlp net = Mlp::create(config_of(Activation::Tanh), rng);
  const Mlp before = net;
  std::vector<ScaledItem> zero{{random_vector(4, rng), random_vector(3, rng), 0.0}};
  TrainConfig tc;
  tc.epochs = 3;
  const auto report = train_items(net, zero, tc, rng);
  CHECK(report.steps == 0);
  REQUIRE(net.identical_to(before));

  // A reward-0 item mixed into a buffer changes nothing compared with leaving it out.
  const ScaledItem useful{random_vector(4, rng), random_vector(3, rng), 1.0};
  Mlp with = before, without = before;
  tc.order = BatchOrder::InOrder;
  train_items(with, {zero[0], useful, zero[0]}, tc, rng);
  train_items(without, {useful}, tc, rng);
  REQUIRE(with.identical_to(without));
  REQUIRE_FALSE(with.identical_to(before));
}

TEST_CASE("doubling an item's reward doubles its weight step", "[learn][mlp][reward]") {
  Rng rng(6);
  const Mlp start = Mlp::create(config_of(Activation::Sigmoid), rng);
  const Eigen::VectorXd x = random_vector(4, rng), t = random_vector(3, rng);
  const double lr = 0.05, reward = 0.7;

  // Exactly, for one plain gradient step.
  Mlp a = start, b = start;
  MlpWorkspace ws;
  MlpGradient scratch, step_a, step_b;
  a.train_item(x, t, lr * reward, ws, scratch, &step_a);
  b.train_item(x, t, lr * (2 * reward), ws, scratch, &step_b);
  const Eigen::VectorXd sa = step_a.flat(), sb = step_b.flat();
  REQUIRE(sa.norm() > 0.0);
  REQUIRE(bit_equal(sb, (2.0 * sa).eval()));
  // The step reported is the step taken.
  REQUIRE((a.parameters() - start.parameters() - sa).cwiseAbs().maxCoeff() < 1e-15);

  // Through the buffer trainer: the weight change doubles (up to the rounding of w + step - w).
  Mlp c = start, d = start;
  TrainConfig tc;
  tc.learning_rate = lr;
  train_items(c, {{x, t, reward}}, tc, rng);
  train_items(d, {{x, t, 2 * reward}}, tc, rng);
  const Eigen::VectorXd dc = c.parameters() - start.parameters();
  const Eigen::VectorXd dd = d.parameters() - start.parameters();
  REQUIRE((dd - 2.0 * dc).norm() < 1e-12 * dd.norm());
}

TEST_CASE("max_reward clips the reward scale", "[learn][mlp][reward]") {
  Rng rng(8);
  const Mlp start = Mlp::create(config_of(Activation::Tanh), rng);
  const ScaledItem item{random_vector(4, rng), random_vector(3, rng), 10.0};
  TrainConfig tc;
  tc.max_reward = 2.0;
  Mlp clipped = start, two = start;
  train_items(clipped, {item}, tc, rng);
  train_items(two, {{item.input, item.target, 2.0}}, TrainConfig{}, rng);
  REQUIRE(clipped.identical_to(two));
}

TEST_CASE("training on an item lowers its loss", "[learn][mlp]") {
  Rng rng(9);
  Mlp net = Mlp::create(config_of(Activation::Tanh), rng);
  const Eigen::VectorXd x = random_vector(4, rng), t = random_vector(3, rng, -0.5, 0.5);
  const double before = net.loss(x, t);
  TrainConfig tc;
  tc.epochs = 200;
  train_items(net, {{x, t, 1.0}}, tc, rng);
  REQUIRE(net.loss(x, t) < 1e-3 * before);
}

TEST_CASE("training is deterministic under the seed", "[learn][mlp][determinism]") {
  Rng init(1);
  const Mlp start = Mlp::create(config_of(Activation::Tanh), init);
  std::vector<ScaledItem> items;
  Rng data(2);
  for (int i = 0; i < 20; ++i)
    items.push_back({random_vector(4, data), random_vector(3, data), 1.0});
  TrainConfig tc;
  tc.epochs = 4;
  Mlp a = start, b = start, c = start;
  Rng ra(77), rb(77), rc(78);
  train_items(a, items, tc, ra);
  train_items(b, items, tc, rb);
  train_items(c, items, tc, rc);
  REQUIRE(a.identical_to(b));
  REQUIRE_FALSE(a.identical_to(c));  // the shuffle order matters, so the seed does

  // In order: no draws, and the result does not depend on the generator.
  tc.order = BatchOrder::InOrder;
  Mlp d = start, e = start;
  Rng rd(1), re(2);
  train_items(d, items, tc, rd);
  train_items(e, items, tc, re);
  REQUIRE(d.identical_to(e));
  REQUIRE(rd == Rng(1));
}

TEST_CASE("weights are drawn Glorot-uniform from the seeded generator", "[learn][mlp]") {
  MlpConfig c;
  c.layer_sizes = {30, 50};
  c.activations = {Activation::Tanh};
  Rng a(3), b(3);
  const Mlp n1 = Mlp::create(c, a), n2 = Mlp::create(c, b);
  REQUIRE(n1.identical_to(n2));
  const double limit = std::sqrt(6.0 / 80.0);
  REQUIRE(n1.weights(0).cwiseAbs().maxCoeff() <= limit);
  REQUIRE(n1.weights(0).cwiseAbs().maxCoeff() > 0.9 * limit);
  REQUIRE(n1.biases(0).isZero());
  c.init = WeightInit::HeUniform;
  const Mlp he = Mlp::create(c, a);
  REQUIRE(he.weights(0).cwiseAbs().maxCoeff() > limit);  // He's limit sqrt(6/30) is wider
  REQUIRE(he.weights(0).cwiseAbs().maxCoeff() <= std::sqrt(6.0 / 30.0));
}

TEST_CASE("save and load are exact to the bit", "[learn][mlp][checkpoint]") {
  test::TempDir dir;
  Rng rng(10);
  Mlp net = Mlp::create(config_of(Activation::Tanh), rng);
  std::vector<ScaledItem> items{{random_vector(4, rng), random_vector(3, rng), 0.3}};
  TrainConfig tc;
  tc.epochs = 5;
  train_items(net, items, tc, rng);
  const auto path = dir / "net.bin";
  net.save(path);
  REQUIRE(test::count_entries(dir.path()) == 1);  // no temporary file left behind

  Rng other(99);
  Mlp loaded = Mlp::create(config_of(Activation::Tanh), other);
  REQUIRE_FALSE(loaded.identical_to(net));
  loaded.load(path);
  REQUIRE(loaded.identical_to(net));
  for (int i = 0; i < 10; ++i) {
    const Eigen::VectorXd x = random_vector(4, rng);
    REQUIRE(bit_equal(loaded.forward(x), net.forward(x)));
  }
  // Both keep learning identically.
  Rng r1(5), r2(5);
  train_items(net, items, tc, r1);
  train_items(loaded, items, tc, r2);
  REQUIRE(loaded.identical_to(net));

  // Saving again replaces the file atomically.
  net.save(path);
  loaded.load(path);
  REQUIRE(loaded.identical_to(net));
  REQUIRE(test::count_entries(dir.path()) == 1);
}

TEST_CASE("a damaged or mismatched network file is refused with a clear error",
          "[learn][mlp][checkpoint]") {
  test::TempDir dir;
  Rng rng(12);
  const Mlp net = Mlp::create(config_of(Activation::Tanh), rng);
  const std::string bytes = net.to_bytes();
  const auto write = [&](const std::string& name, const std::string& content) {
    std::ofstream(dir / name, std::ios::binary) << content;
    return dir / name;
  };
  Mlp target = Mlp::create(config_of(Activation::Tanh), rng);
  const Mlp untouched = target;

  const auto message_of = [&](const std::filesystem::path& p) -> std::string {
    try {
      target.load(p);
    } catch (const FormatError& e) {
      CHECK(e.source() == p.string());
      return e.what();
    }
    return "<loaded>";
  };

  SECTION("truncated in the weights") {
    const auto p = write("half.bin", bytes.substr(0, bytes.size() / 2));
    const std::string m = message_of(p);
    CHECK_THAT(m, Catch::Contains(p.string()) && Catch::Contains("truncated") &&
                      Catch::Contains("weights"));
  }
  SECTION("truncated before the checksum") {
    const auto p = write("nosum.bin", bytes.substr(0, bytes.size() - 8));
    CHECK_THAT(message_of(p), Catch::Contains("truncated") && Catch::Contains("checksum"));
  }
  SECTION("empty") {
    const auto p = write("empty.bin", "");
    CHECK_THAT(message_of(p),
               Catch::Contains("not a graspling network") && Catch::Contains("empty"));
  }
  SECTION("corrupted") {
    std::string bad = bytes;
    bad[bad.size() - 20] ^= 0x40;
    const auto p = write("flip.bin", bad);
    CHECK_THAT(message_of(p), Catch::Contains("checksum mismatch"));
  }
  SECTION("trailing garbage") {
    const auto p = write("long.bin", bytes + "xyz");
    CHECK_THAT(message_of(p), Catch::Contains("trailing"));
  }
  SECTION("another version") {
    std::string bad = bytes;
    bad[8] = 7;
    const auto p = write("v7.bin", bad);
    CHECK_THAT(message_of(p), Catch::Contains("version 7"));
  }
  SECTION("another shape") {
    MlpConfig c = config_of(Activation::Tanh);
    c.layer_sizes = {4, 8, 5, 3};
    const auto p = write("shape.bin", Mlp::create(c, rng).to_bytes());
    CHECK_THAT(message_of(p), Catch::Contains("shape mismatch") && Catch::Contains("4-8-5-3") &&
                                  Catch::Contains("4-7-5-3"));
  }
  SECTION("another activation") {
    const auto p = write("act.bin", Mlp::create(config_of(Activation::Relu), rng).to_bytes());
    CHECK_THAT(message_of(p), Catch::Contains("activation mismatch") && Catch::Contains("relu"));
  }
  SECTION("missing file") {
    CHECK_THAT(message_of(dir / "nope.bin"), Catch::Contains("cannot open"));
  }
  // A refused file never changes the network.
  REQUIRE(target.identical_to(untouched));
}

TEST_CASE("a failed save leaves the previous checkpoint and no temporary file",
          "[learn][mlp][checkpoint]") {
  test::TempDir dir;
  Rng rng(13);
  const Mlp net = Mlp::create(config_of(Activation::Tanh), rng);
  // A directory where the file should go: the rename fails after the temp file was written.
  const auto blocked = dir / "blocked";
  std::filesystem::create_directory(blocked);
  std::ofstream(blocked / "keep.txt") << "previous";
  REQUIRE_THROWS_AS(net.save(blocked), graspling::Error);
  REQUIRE(std::filesystem::is_directory(blocked));
  REQUIRE(test::count_entries(dir.path()) == 1);  // the temporary file was removed
  // A directory that does not exist.
  REQUIRE_THROWS_WITH(net.save(dir / "missing" / "net.bin"), Catch::Contains("missing"));
}

TEST_CASE("bad network configs are refused naming the field", "[learn][mlp][config]") {
  Rng rng(1);
  MlpConfig c;
  c.layer_sizes = {3, 0, 3};
  CHECK(field_of([&] { Mlp::create(c, rng); }) == "MlpConfig.layer_sizes");
  c.layer_sizes = {3};
  c.activations = {};
  CHECK(field_of([&] { Mlp::create(c, rng); }) == "MlpConfig.layer_sizes");
  c.layer_sizes = {3, 4, 3};
  c.activations = {Activation::Tanh};
  CHECK(field_of([&] { Mlp::create(c, rng); }) == "MlpConfig.activations");

  TrainConfig tc;
  Mlp net = Mlp::create(MlpConfig{}, rng);
  const std::vector<ScaledItem> items;
  tc.learning_rate = -0.1;
  CHECK(field_of([&] { train_items(net, items, tc, rng); }) == "TrainConfig.learning_rate");
  tc.learning_rate = 0.0;
  CHECK(field_of([&] { train_items(net, items, tc, rng); }) == "TrainConfig.learning_rate");
  tc.learning_rate = std::nan("");
  CHECK(field_of([&] { train_items(net, items, tc, rng); }) == "TrainConfig.learning_rate");
  tc = TrainConfig{};
  tc.epochs = 0;
  CHECK(field_of([&] { train_items(net, items, tc, rng); }) == "TrainConfig.epochs");
  tc = TrainConfig{};
  tc.max_reward = 0.0;
  CHECK(field_of([&] { train_items(net, items, tc, rng); }) == "TrainConfig.max_reward");
  tc = TrainConfig{};
  CHECK(field_of([&] {
          train_items(net, {{Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3), -1.0}}, tc, rng);
        }) == "ScaledItem.reward");
  CHECK(field_of([&] {
          train_items(net, {{Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(3), 1.0}}, tc, rng);
        }) == "ScaledItem");
}

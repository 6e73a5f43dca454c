#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <iostream>

#include "graspling/common/errors.hpp"
#include "graspling/common/random.hpp"
#include "graspling/learn/population_code.hpp"

using namespace graspling;
using namespace graspling::learn;

namespace {

PopulationCode bank(int size = 21, double lo = -0.5, double hi = 0.5, double width = 1.0) {
  PopulationCodeConfig c;
  c.size = size;
  c.min = lo;
  c.max = hi;
  c.tuning_width = width;
  return PopulationCode::create(c);
}

}  // namespace

TEST_CASE("preferred values are evenly spaced across the range", "[learn][population]") {
  const auto b = bank();
  CHECK(b.spacing() == Approx(0.05));
  CHECK(b.sigma() == Approx(0.05));
  CHECK(b.preferred(0) == -0.5);
  CHECK(b.preferred(20) == 0.5);
  CHECK(b.preferred(10) == Approx(0.0).margin(1e-15));
  const Eigen::VectorXd a = b.encode(b.preferred(7));
  CHECK(a[7] == 1.0);
  CHECK(a[6] == Approx(std::exp(-0.5)));
  CHECK(a[9] == Approx(std::exp(-2.0)));
}

TEST_CASE("encode then decode returns the value within half a spacing over the whole range",
          "[learn][population]") {
  const int size = GENERATE(3, 5, 21);
  const double width = GENERATE(0.5, 1.0, 2.0);
  const auto b = bank(size, -0.5, 0.5, width);
  double worst = 0.0;
  const int n = 4001;
  for (int i = 0; i < n; ++i) {
    const double v = -0.5 + i * (1.0 / (n - 1));
    const Decoded d = b.decode(b.encode(v));
    worst = std::max(worst, std::abs(d.value - v));
    REQUIRE(std::abs(d.value - v) <= 0.5 * b.spacing());
    REQUIRE(std::abs(b.preferred(d.winner) - v) <= 0.5 * b.spacing() + 1e-12);
  }
  std::cout << "population code (" << size << " units, width " << width
            << " spacings): worst encode/decode error " << worst << " (spacing " << b.spacing()
            << ")\n";
  // For one clean bump the Gaussian fit is exact, far inside half a spacing.
  CHECK(worst < 1e-9);
}

TEST_CASE("two equal bumps: WTA returns one of the two values, never their mean",
          "[learn][population]") {
  const auto b = bank();
  const double lo = b.preferred(4), hi = b.preferred(15);
  const std::array<double, 2> both{lo, hi};
  // As encode() builds it (elementwise max) and as a network trained on both would output it
  // (the mean of the two target bumps).
  const Eigen::VectorXd max_form = b.encode(both);
  const Eigen::VectorXd mean_form = 0.5 * (b.encode(lo) + b.encode(hi));
  for (const Eigen::VectorXd& a : {max_form, mean_form}) {
    const Decoded d = b.decode(a);
    const bool is_lo = std::abs(d.value - lo) < 1e-9;
    const bool is_hi = std::abs(d.value - hi) < 1e-9;
    REQUIRE((is_lo || is_hi));
    REQUIRE(std::abs(d.value - 0.5 * (lo + hi)) > 0.2);
  }
  // Exact tie: the lowest index wins, deterministically.
  CHECK(b.winner(max_form) == 4);
  // A slightly taller second bump wins.
  Eigen::VectorXd taller = max_form;
  taller.segment(12, 7) *= 1.01;
  CHECK(b.decode(taller).winner == 15);
}

TEST_CASE("decoding noisy activity stays within half a spacing of the winner",
          "[learn][population]") {
  const auto b = bank();
  Rng rng(3);
  for (int t = 0; t < 2000; ++t) {
    Eigen::VectorXd a = b.encode(uniform(rng, -0.5, 0.5));
    for (Eigen::Index i = 0; i < a.size(); ++i) a[i] += 0.3 * standard_normal(rng);
    const Decoded d = b.decode(a);
    REQUIRE(std::abs(d.value - b.preferred(d.winner)) <= 0.5 * b.spacing() + 1e-12);
    REQUIRE(d.value >= -0.5);
    REQUIRE(d.value <= 0.5);
  }
}

TEST_CASE("bad population-code configs are refused naming the field",
          "[learn][population][config]") {
  const auto field_of = [](int size, double lo, double hi, double width) -> std::string {
    try {
      bank(size, lo, hi, width);
    } catch (const graspling::ConfigError& e) {
      return e.field();
    }
    return "<no ConfigError>";
  };
  CHECK(field_of(2, -1, 1, 1) == "PopulationCodeConfig.size");
  CHECK(field_of(0, -1, 1, 1) == "PopulationCodeConfig.size");
  CHECK(field_of(5, 1, 1, 1) == "PopulationCodeConfig.max");
  CHECK(field_of(5, 1, -1, 1) == "PopulationCodeConfig.max");
  CHECK(field_of(5, -1, 1, 0) == "PopulationCodeConfig.tuning_width");
  CHECK(field_of(5, -1, 1, -2) == "PopulationCodeConfig.tuning_width");
}

TEST_CASE("an activity of another size or a unit out of range is refused, not read past",
          "[learn][population]") {
  // Found by the Python property test: PopulationCode.winner(np.zeros(3)) on a bank of 21
  // units read past the array (an assert only, off in a release build: SIGSEGV).
  const PopulationCode code = bank(21, -0.5, 0.5, 1.0);
  for (int n : {0, 3, 20, 22}) {
    CHECK_THROWS_AS(code.winner(Eigen::VectorXd::Zero(n)), graspling::ConfigError);
    CHECK_THROWS_AS(code.decode(Eigen::VectorXd::Zero(n)), graspling::ConfigError);
  }
  CHECK_THROWS_WITH(code.winner(Eigen::VectorXd::Zero(3)),
                    Catch::Contains("has 3 values, the bank has 21 units"));
  for (int i : {-1, 21, 1 << 30}) CHECK_THROWS_AS(code.preferred(i), graspling::ConfigError);
  CHECK(code.winner(code.encode(0.1)) == 12);
}

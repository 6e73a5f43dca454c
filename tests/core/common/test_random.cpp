#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "graspling/common/random.hpp"

using namespace graspling;

TEST_CASE("samplers are reproducible from the seed and in range", "[common][random]") {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) {
    const double u = uniform01(a);
    REQUIRE(u == uniform01(b));
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    REQUIRE(standard_normal(a) == standard_normal(b));
    const auto k = uniform_index(a, 7);
    REQUIRE(k == uniform_index(b, 7));
    REQUIRE(k < 7);
  }
}

TEST_CASE("standard_normal has mean 0 and sd 1", "[common][random]") {
  Rng rng(7);
  const int n = 200000;
  double sum = 0.0, sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = standard_normal(rng);
    sum += x;
    sq += x * x;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sq / n - mean * mean);
  CHECK(std::abs(mean) < 0.01);
  CHECK(std::abs(sd - 1.0) < 0.01);
}

TEST_CASE("standard_normal uses exactly two draws and caches nothing", "[common][random]") {
  Rng a(3), b(3);
  standard_normal(a);
  b.discard(2);
  REQUIRE(a == b);
}

TEST_CASE("shuffle is a permutation, reproducible, and visits every position", "[common][random]") {
  Rng a(11), b(11);
  std::vector<std::size_t> x(10), y(10);
  std::iota(x.begin(), x.end(), std::size_t{0});
  y = x;
  shuffle(x, a);
  shuffle(y, b);
  REQUIRE(x == y);
  std::vector<std::size_t> sorted = x;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::size_t> id(10);
  std::iota(id.begin(), id.end(), std::size_t{0});
  REQUIRE(sorted == id);
  REQUIRE(x != id);  // 1 in 10! chance of a false failure for this fixed seed: none
  // Every element lands in position 0 at some point over many shuffles.
  std::vector<int> first(10, 0);
  for (int t = 0; t < 2000; ++t) {
    std::vector<std::size_t> v = id;
    shuffle(v, a);
    ++first[v[0]];
  }
  for (int c : first) CHECK(c > 120);
}

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "graspling/common/errors.hpp"
#include "graspling/learn/annealing.hpp"

using namespace graspling;
using namespace graspling::learn;
using Catch::Detail::Approx;

TEST_CASE("the exponential schedule hits its documented values", "[learn][annealing]") {
  AnnealingConfig c;
  c.shape = AnnealingShape::Exponential;
  c.initial = 0.8;
  c.final_value = 0.05;
  c.time_constant = 40.0;
  const auto s = AnnealingSchedule::create(c);
  CHECK(s.value(0.0) == 0.8);
  CHECK(s.value(-3.0) == 0.8);
  CHECK(s.value(40.0) == Approx(0.05 + 0.75 / std::exp(1.0)).epsilon(1e-14));
  CHECK(s.value(400.0) == Approx(0.05 + 0.75 * std::exp(-10.0)).epsilon(1e-14));
  CHECK(s.value(1e6) == 0.05);
  // Strictly decreasing towards the final value.
  for (int t = 1; t < 300; ++t) CHECK(s.value(t) < s.value(t - 1));
}

TEST_CASE("the linear schedule hits its documented values", "[learn][annealing]") {
  AnnealingConfig c;
  c.shape = AnnealingShape::Linear;
  c.initial = 1.0;
  c.final_value = 0.1;
  c.end_trial = 200.0;
  const auto s = AnnealingSchedule::create(c);
  CHECK(s.value(0.0) == 1.0);
  CHECK(s.value(100.0) == Approx(0.55).epsilon(1e-14));
  CHECK(s.value(200.0) == 0.1);
  CHECK(s.value(201.0) == 0.1);
  CHECK(s.value(5000.0) == 0.1);
  CHECK(s.value(199.0) > 0.1);
}

TEST_CASE("the constant schedule never changes", "[learn][annealing]") {
  AnnealingConfig c;
  c.shape = AnnealingShape::Constant;
  c.initial = 0.3;
  const auto s = AnnealingSchedule::create(c);
  CHECK(s.value(0.0) == 0.3);
  CHECK(s.value(1000.0) == 0.3);
}

TEST_CASE("the stage presets hit the values their docs state", "[learn][annealing]") {
  const auto s1 = AnnealingSchedule::create(stage1_reach_noise());
  CHECK(s1.value(0.0) == 0.6);
  CHECK(s1.value(60.0) == Approx(0.01 + 0.59 / std::exp(1.0)));
  CHECK(s1.value(60.0) == Approx(0.227).margin(0.001));
  CHECK(s1.value(300.0) < 0.015);
  const auto s2 = AnnealingSchedule::create(stage2_perturbation_noise());
  CHECK(s2.value(0.0) == 0.5);
  CHECK(s2.value(100.0) == Approx(0.03 + 0.47 / std::exp(1.0)));
}

TEST_CASE("bad annealing configs are refused naming the field", "[learn][annealing][config]") {
  const auto field_of = [](const AnnealingConfig& c) -> std::string {
    try {
      AnnealingSchedule::create(c);
    } catch (const graspling::ConfigError& e) {
      return e.field();
    }
    return "<no ConfigError>";
  };
  AnnealingConfig c;
  c.time_constant = 0.0;
  CHECK(field_of(c) == "AnnealingConfig.time_constant");
  c.time_constant = -5.0;
  CHECK(field_of(c) == "AnnealingConfig.time_constant");
  c = {};
  c.shape = AnnealingShape::Linear;
  c.end_trial = 0.0;
  CHECK(field_of(c) == "AnnealingConfig.end_trial");
  c = {};
  c.initial = std::nan("");
  CHECK(field_of(c) == "AnnealingConfig.initial");
  c = {};
  c.final_value = INFINITY;
  CHECK(field_of(c) == "AnnealingConfig.final_value");
}

#include <catch2/catch.hpp>

#include <memory>

#include "graspling/common/errors.hpp"
#include "graspling/scene/target_sampler.hpp"

using namespace graspling;
using namespace graspling::scene;

namespace {
std::shared_ptr<const body::ArmModel> default_arm() {
  static auto arm = std::make_shared<const body::ArmModel>(body::ArmModel::create({}));
  return arm;
}
}  // namespace

TEST_CASE("every sampled target is reachable: IK brings the hand within 1 cm", "[scene][sampler]") {
  const auto s = TargetSampler::create(default_arm());
  auto train = TargetStream::training(7);
  auto test = TargetStream::test(7);
  double worst = 0;
  for (auto* stream : {&train, &test})
    for (const auto& t : s.draw(*stream, 150)) {
      // Solved from the location alone, not from the motor state that produced it.
      const TouchIkResult r = solve_touch_ik(s.arm(), s.config().touch_point, t.position);
      worst = std::max(worst, r.error);
      s.arm().check_in_range(r.motor_state, "ik");
    }
  INFO("worst IK residual " << worst << " m");
  CHECK(worst < 0.01);
}

TEST_CASE("the mean distance from the hand's start is the configured 0.40 m", "[scene][sampler]") {
  const auto s = TargetSampler::create(default_arm());
  // The hand's start is the palm centre at rest.
  CHECK((s.hand_start() - default_arm()->hand_position(default_arm()->spec().rest)).norm() == 0);
  for (auto stream : {TargetStream::training(1), TargetStream::test(1)}) {
    double sum = 0;
    const auto v = s.draw(stream, 3000);
    for (const auto& t : v) {
      sum += t.distance;
      CHECK(t.distance >= s.config().min_distance);
    }
    const double mean = sum / double(v.size());
    INFO("mean distance " << mean << " m");
    CHECK(std::abs(mean - 0.40) < 0.04);
    CHECK(std::abs(mean - 0.40) < 0.01);  // tighter than asked: the tilt is tuned, not guessed
  }
  TargetSamplerConfig c;
  c.mean_distance = 0.30;
  const auto s30 = TargetSampler::create(default_arm(), c);
  auto st = TargetStream::training(3);
  double sum = 0;
  for (const auto& t : s30.draw(st, 2000)) sum += t.distance;
  CHECK(sum / 2000 == Approx(0.30).epsilon(0.05));
}

TEST_CASE("training and test streams never share a location", "[scene][sampler]") {
  const auto s = TargetSampler::create(default_arm());
  auto train = TargetStream::training(11);
  auto test = TargetStream::test(11);
  const auto a = s.draw(train, 1500), b = s.draw(test, 1500);
  double closest = 1e9;
  for (const auto& x : a) {
    CHECK(s.in_set(x.position, TargetSet::training));
    CHECK_FALSE(s.in_set(x.position, TargetSet::test));
  }
  for (const auto& y : b) {
    CHECK(s.in_set(y.position, TargetSet::test));
    for (const auto& x : a) closest = std::min(closest, (x.position - y.position).norm());
  }
  INFO("closest train-test pair " << closest << " m");
  CHECK(closest >= 2 * s.config().split_margin - 1e-12);
}

TEST_CASE("the same seed gives the same locations; another seed others", "[scene][sampler]") {
  const auto s = TargetSampler::create(default_arm());
  auto a = TargetStream::training(5), b = TargetStream::training(5), c = TargetStream::training(6);
  const auto va = s.draw(a, 50), vb = s.draw(b, 50), vc = s.draw(c, 50);
  int same_c = 0;
  for (int i = 0; i < 50; ++i) {
    CHECK(va[i].position == vb[i].position);
    same_c += va[i].position == vc[i].position;
  }
  CHECK(same_c == 0);
  // A sampler created twice is the same description.
  CHECK(TargetSampler::create(default_arm()).tilt() == s.tilt());
}

TEST_CASE("the coverage grid: 7 x 7 reachable points over the motor sub-ranges",
          "[scene][sampler]") {
  const auto s = TargetSampler::create(default_arm());
  const auto g = s.grid();
  REQUIRE(g.size() == 49);
  for (const auto& t : g) {
    CHECK((s.touch_point(t.motor_state) - t.position).norm() < 1e-12);
    CHECK(solve_touch_ik(s.arm(), s.config().touch_point, t.position).error < 0.01);
  }
  // Regular: neighbours along yaw differ by one grid step.
  CHECK(g[7].motor_state[0] - g[0].motor_state[0] == Approx(1.8 / 7));
  CHECK(s.grid({3, 3, 3}).size() == 27);
  CHECK_THROWS_AS(s.grid({0, 1, 1}), ConfigError);
}

TEST_CASE("bad sampler configs name the field", "[scene][sampler]") {
  TargetSamplerConfig c;
  c.motor_ranges[2] = {0.0, 3.0};
  CHECK_THROWS_WITH(TargetSampler::create(default_arm(), c),
                    Catch::StartsWith("TargetSamplerConfig.motor_ranges[elbow]"));
  c = {};
  c.mean_distance = 2.0;
  CHECK_THROWS_WITH(TargetSampler::create(default_arm(), c),
                    Catch::StartsWith("TargetSamplerConfig.mean_distance"));
  c = {};
  // Every range a single point (all zero, as a config file might leave them): one place.
  for (auto& r : c.motor_ranges) r = {0.0, 0.0};
  CHECK_THROWS_WITH(TargetSampler::create(default_arm(), c),
                    Catch::StartsWith("TargetSamplerConfig.motor_ranges:"));
  CHECK_THROWS_WITH(validate(c, body::ArmSpec{}), Catch::Contains("are all single points"));
  c = {};
  c.split_margin = 0.02;
  CHECK_THROWS_WITH(TargetSampler::create(default_arm(), c),
                    Catch::StartsWith("TargetSamplerConfig.split_margin"));
}

TEST_CASE("samples are presented horizontal and across the open hand", "[scene][sampler]") {
  const auto s = TargetSampler::create(default_arm());
  auto st = TargetStream::training(9);
  for (const auto& t : s.draw(st, 100)) {
    const physics::Vec3 axis = t.orientation * physics::Vec3::UnitX();
    CHECK(std::abs(axis.z()) < 1e-12);  // horizontal
    const physics::Vec3 across =
        s.arm().link_poses(t.motor_state)[s.arm().palm()].orientation * physics::Vec3::UnitY();
    CHECK(std::abs(axis.dot(across)) == Approx(1.0).margin(1e-9));  // twist 0: palm y is level
  }
}

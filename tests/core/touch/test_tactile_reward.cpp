// Tactile reward grading: touch < opposition touch < stable grasp, continuous within grades.

#include <catch2/catch.hpp>

#include <cmath>

#include "graspling/common/errors.hpp"
#include "graspling/touch/tactile_reward.hpp"

using namespace graspling;
using namespace graspling::touch;

TEST_CASE("rewards are graded touch < opposition < stable", "[touch][reward]") {
  const TactileRewardConfig c;
  const double contact = 0.005;
  const TactileReward none = tactile_reward(0.0, 0.0, 0.0, contact, c);
  CHECK(none.grade == TouchGrade::none);
  CHECK(none.value == 0);
  // The strongest touch without opposition (100 N on the palm) stays below any opposition.
  const TactileReward big_touch = tactile_reward(100.0, 0.0, 0.0, contact, c);
  const TactileReward weak_opp = tactile_reward(0.05, 0.021, 0.021, contact, c);
  const TactileReward strong_opp = tactile_reward(20.0, 10.0, 10.0, contact, c);
  const TactileReward stable = tactile_reward(0.05, 0.021, 0.021, contact, c, true);
  CHECK(big_touch.grade == TouchGrade::touch);
  CHECK(weak_opp.grade == TouchGrade::opposition);
  CHECK(stable.grade == TouchGrade::stable);
  CHECK(big_touch.value < 1.0);
  CHECK(big_touch.value < weak_opp.value);
  CHECK(strong_opp.value < 2.0);
  CHECK(strong_opp.value < stable.value);
  CHECK(stable.value == c.stable_reward);
}

TEST_CASE("touch and opposition rewards grow with force", "[touch][reward]") {
  const TactileRewardConfig c;
  double last = 0;
  for (double f : {0.01, 0.1, 0.5, 1.0, 3.0}) {
    const TactileReward r = tactile_reward(f, 0, f, 0.005, c);  // fingers only: a touch
    CHECK(r.grade == TouchGrade::touch);
    CHECK(r.value > last);
    last = r.value;
  }
  CHECK(tactile_reward(0.5, 0, 0, 0.005, c).value == Approx(0.5));
  last = 1.0;
  for (double f : {0.03, 0.1, 0.3, 1.0}) {
    const TactileReward r = tactile_reward(2 * f + 1, f, 2 * f, 0.005, c);
    CHECK(r.grade == TouchGrade::opposition);
    CHECK(r.value > last);  // grows with the weaker side (the thumb here)
    last = r.value;
  }
  // Only one side above the opposition threshold is a plain touch.
  CHECK(tactile_reward(1.0, 0.01, 1.0, 0.005, c).grade == TouchGrade::touch);
  // Below the contact threshold nothing is felt.
  CHECK(tactile_reward(0.004, 0, 0, 0.005, c).grade == TouchGrade::none);
}

TEST_CASE("reward configs are validated", "[touch][reward]") {
  TactileRewardConfig c;
  c.stable_reward = 1.5;  // would not be above an opposition touch
  CHECK_THROWS_WITH(validate(c), Catch::StartsWith("TactileRewardConfig.stable_reward"));
  c = {};
  c.touch_scale = 0;
  CHECK_THROWS_WITH(validate(c), Catch::StartsWith("TactileRewardConfig.touch_scale"));
  for (const double w : {-0.1, 1.5, std::nan("")}) {
    c = {};
    c.back_weight = w;
    CHECK_THROWS_WITH(validate(c), Catch::StartsWith("TactileRewardConfig.back_weight"));
  }
  c.back_weight = 0;
  CHECK_NOTHROW(validate(c));
}

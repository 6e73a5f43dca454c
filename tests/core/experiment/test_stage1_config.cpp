// Engine-free parts of the experiment: config validation names the field, and the held-out
// summary (success rate, RMSE, miss mean and SD in cm) is computed as documented.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "graspling/common/errors.hpp"
#include "graspling/experiment/stage1.hpp"
#include "graspling/experiment/trial.hpp"

using namespace graspling;
using namespace graspling::experiment;

namespace {

template <class F>
std::string field_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "(no error)";
}

TrialResult result(double closest_m, bool touched, TrialEnd end = TrialEnd::settled) {
  TrialResult r;
  r.closest_distance = closest_m;
  r.touched = touched;
  r.end = touched ? TrialEnd::touched : end;
  return r;
}

}  // namespace

TEST_CASE("trial config errors name the field", "[experiment]") {
  TrialConfig c;
  CHECK_NOTHROW(validate(c));
  c.timeout = 0;
  CHECK(field_of([&] { validate(c); }) == "TrialConfig.timeout");
  c = {};
  c.settle_tolerance = -1;
  CHECK(field_of([&] { validate(c); }) == "TrialConfig.settle_tolerance");
  c = {};
  c.touch_window = std::nan("");
  CHECK(field_of([&] { validate(c); }) == "TrialConfig.touch_window");
  c = {};
  c.reach_time = -0.5;
  CHECK(field_of([&] { validate(c); }) == "TrialConfig.reach_time");
  c = {};
  c.world.time_step = 0;
  CHECK(field_of([&] { validate(c); }) == "TrialConfig.world.time_step");
  c = {};
  c.goal_extension = -0.1;
  CHECK(field_of([&] { validate(c); }) == "TrialConfig.goal_extension");
  c.goal_extension = std::nan("");
  CHECK(field_of([&] { validate(c); }) == "TrialConfig.goal_extension");
  c = {};
  c.reward.touch_scale = 0;
  CHECK(field_of([&] { validate(c); }) == "TrialConfig.reward.touch_scale");
}

TEST_CASE("Stage 1 config errors name the field", "[experiment]") {
  Stage1Config c;
  CHECK_NOTHROW(validate(c));
  CHECK(c.trials == 300);           // paper §5
  CHECK(c.buffer.capacity == 175);  // paper §5
  CHECK(c.eval_targets >= 100);
  c.trials = -1;
  CHECK(field_of([&] { validate(c); }) == "Stage1Config.trials");
  c = {};
  c.eval_targets = 0;
  CHECK(field_of([&] { validate(c); }) == "Stage1Config.eval_targets");
  c = {};
  c.threads = 0;
  CHECK(field_of([&] { validate(c); }) == "Stage1Config.threads");
  c = {};
  c.goal_margin = 2.0;
  CHECK(field_of([&] { validate(c); }) == "Stage1Config.goal_margin");
  c = {};
  c.buffer.target_size = 5;
  CHECK(field_of([&] { validate(c); }) == "Stage1Config.buffer");
  c = {};
  c.trial.timeout = -2;
  CHECK(field_of([&] { validate(c); }) == "Stage1Config.trial.timeout");
  c = {};
  c.curriculum_trials = -1;
  CHECK(field_of([&] { validate(c); }) == "Stage1Config.curriculum_trials");
  c = {};
  c.curriculum_start = 0;
  CHECK(field_of([&] { validate(c); }) == "Stage1Config.curriculum_start");
  c.curriculum_start = std::numeric_limits<double>::quiet_NaN();
  CHECK(field_of([&] { validate(c); }) == "Stage1Config.curriculum_start");
}

TEST_CASE("the held-out summary: success rate, RMSE and the misses' mean and SD in cm",
          "[experiment]") {
  // Two touches (gap 0), three misses at 2, 4 and 6 cm, and a failed trial that touched
  // before its pads tore (gap 0): not a touch, and not a miss distance either.
  TrialResult torn = result(0.0, false, TrialEnd::failed);
  torn.touched_before_failure = true;
  const Evaluation e =
      summarise({result(0.0, true), result(0.02, false), result(0.0, true),
                 result(0.04, false, TrialEnd::timeout), result(0.06, false), torn});
  CHECK(e.targets == 6);
  CHECK(e.touched == 2);
  CHECK(e.failed == 1);
  CHECK(e.touched_then_failed == 1);
  CHECK(e.success_rate == Approx(2.0 / 6));
  CHECK(e.miss_mean_cm == Approx(4.0));
  CHECK(e.miss_sd_cm == Approx(2.0));  // sample SD of 2, 4, 6
  CHECK(e.rmse_cm == Approx(std::sqrt((4 + 16 + 36) / 6.0)));
  CHECK(e.results.size() == 6);

  const Evaluation all = summarise({result(0.0, true)});
  CHECK(all.success_rate == 1.0);
  CHECK(all.miss_mean_cm == 0.0);
  CHECK(all.miss_sd_cm == 0.0);
  CHECK(to_string(TrialEnd::failed) == std::string("failed"));
}

TEST_CASE("the experiment's target is the 4 cm x 20 cm cylinder the hand can wrap",
          "[experiment]") {
  // Stage1Config chooses the experiment's target, touch point and thumb; the components'
  // own defaults (TargetSpec{}, TargetSamplerConfig{}, ArmSpec{}) stay as they are.
  const Stage1Config c;
  CHECK(c.target.cylinder.radius == 0.02);
  CHECK(c.target.cylinder.length == 0.2);
  CHECK(c.target.cylinder.mass == scene::TargetSpec{}.cylinder.mass);
  CHECK(scene::TargetSpec{}.cylinder.radius == 0.03);
  // The sampler places the target where the trial measures the hand point: the target's
  // axis one radius plus 1 cm (the palm's half thickness) under the palm's centre line.
  CHECK(c.sampler.touch_point == c.trial.hand_point);
  CHECK(c.sampler.touch_point.z() == -(c.target.cylinder.radius + c.arm.palm_half_extents.z()));
  CHECK(c.sampler.touch_point == physics::Vec3(0.01, 0.0, -0.03));  // what was measured
  CHECK(scene::TargetSamplerConfig{}.touch_point == TrialConfig{}.hand_point);
  // Only the thumb's flexion changes: the fingers keep ArmSpec{}'s.
  const body::ArmSpec plain;
  REQUIRE(c.arm.digits.size() == plain.digits.size());
  int thumbs = 0;
  for (std::size_t i = 0; i < plain.digits.size(); ++i) {
    if (plain.digits[i].is_thumb) {
      ++thumbs;
      CHECK(c.arm.digits[i].max_flexion == 0.6);
      CHECK(plain.digits[i].max_flexion == 1.2);
    } else {
      CHECK(c.arm.digits[i].max_flexion == plain.digits[i].max_flexion);
    }
  }
  CHECK(thumbs == 1);
  CHECK_NOTHROW(validate(c));
}

TEST_CASE("a trial's solver iterations are the backend's declared ones unless the config sets them",
          "[experiment][backend_defaults]") {
  physics::BackendRegistry r;
  auto add = [&r](const std::string& name, int iterations) {
    physics::BackendInfo b;
    b.name = name;
    b.create = [](const physics::WorldConfig&) -> std::unique_ptr<physics::World> {
      return nullptr;
    };
    b.defaults.solver_iterations = iterations;
    r.add(std::move(b));
  };
  add("declares", 37);
  add("silent", 0);
  CHECK(default_solver_iterations(r, "declares") == 37);
  CHECK(default_solver_iterations(r, "silent") == physics::WorldConfig{}.solver_iterations);
  CHECK_THROWS_AS(default_solver_iterations(r, "absent"), BackendError);
  const auto arm = std::make_shared<const body::ArmModel>(body::ArmModel::create({}));
  TrialConfig c;  // solver_iterations 0: the backend's
  CHECK(TrialSetup::create(r, "declares", arm, {}, {}, c).config.world.solver_iterations == 37);
  c.world.solver_iterations = 12;  // set: kept
  CHECK(TrialSetup::create(r, "declares", arm, {}, {}, c).config.world.solver_iterations == 12);
}

// The experiment's config file: every key round-trips, absent keys keep their defaults, and
// an unknown key, a wrong type or a value out of range is refused naming the key's path.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "graspling/experiment/config.hpp"
#include "graspling/physics/errors.hpp"

using namespace graspling;
using namespace graspling::experiment;

namespace {

// The error of parsing `text`: (field, message), or ("", "") when it parses.
std::pair<std::string, std::string> refusal(const std::string& text) {
  try {
    config_from_json(text, "test.json");
  } catch (const ConfigError& e) {
    return {e.field(), e.what()};
  }
  return {"", ""};
}

}  // namespace

TEST_CASE("the defaults written as a file read back to the same config", "[experiment]") {
  const std::string text = to_json(ExperimentConfig{});
  const ExperimentConfig back = config_from_json(text);
  CHECK(to_json(back) == text);
  CHECK(back.stage1.trials == 300);
  CHECK(back.stage2.grid == std::array<int, 3>{7, 3, 7});
}

TEST_CASE("a config file sets what it names and keeps the rest", "[experiment]") {
  const ExperimentConfig c = config_from_json(
      R"({"seed": 7, "stage1": {"trials": 12, "trial": {"timeout": 2.5, "reward_time_constant": 0.2,
          "world": {"solver_iterations": 40},
          "touch": {"sense_self_contact": true}}, "noise": {"shape": "linear"},
          "noise_bound": "reflect", "item_location": "best_frame",
          "sampler": {"touch_point": [0.01, 0, -0.03]},
          "arm": {"digits": {"thumb": {"max_flexion": 0.6}}}},
          "stage2": {"grid": [3, 2, 4], "reach_min_reward": 0,
                     "trial": {"arm_at_reflex": "stop",
                               "reflex": {"palm_triggers": false, "pads_trigger": false}}}})");
  CHECK(c.seed == 7);
  CHECK(c.stage1.trials == 12);
  CHECK(c.stage1.trial.timeout == 2.5);
  CHECK(c.stage1.trial.touch.sense_self_contact);
  CHECK(c.stage1.noise.shape == learn::AnnealingShape::Linear);
  CHECK(c.stage2.grid == std::array<int, 3>{3, 2, 4});
  CHECK_FALSE(c.stage2.trial.reflex.palm_triggers);
  CHECK_FALSE(c.stage2.trial.reflex.pads_trigger);
  CHECK(c.stage1.noise_bound == learn::NoiseBound::reflect);
  CHECK(c.stage1.item_location == ItemLocation::best_frame);
  CHECK(c.stage1.trial.reward_time_constant == 0.2);
  CHECK(c.stage1.trial.world.solver_iterations == 40);
  CHECK(c.stage2.trial.arm_at_reflex == ArmAtReflex::stop);
  CHECK(c.stage2.reach_min_reward == 0);
  CHECK(c.stage1.sampler.touch_point.z() == -0.03);
  const ExperimentConfig d;
  for (std::size_t i = 0; i < d.stage1.arm.digits.size(); ++i)
    CHECK(c.stage1.arm.digits[i].max_flexion ==
          (c.stage1.arm.digits[i].is_thumb ? 0.6 : d.stage1.arm.digits[i].max_flexion));
  CHECK(c.stage1.eval_targets == d.stage1.eval_targets);
  CHECK(c.stage2.trials == d.stage2.trials);
  CHECK(c.resolved_stage1().seed == 7);
}

TEST_CASE("an unknown key is refused with its path and a suggestion", "[experiment]") {
  auto [field, what] = refusal(R"({"stage1": {"trial": {"timeuot": 2}}})");
  CHECK(field == "stage1.trial.timeuot");
  CHECK_THAT(what, Catch::Contains("unknown key") && Catch::Contains("timeout") &&
                       Catch::Contains("test.json"));
  CHECK(refusal(R"({"stage3": {}})").first == "stage3");
  CHECK(refusal(R"({"stage2": {"trial": {"test": {"lift": 1}}}})").first ==
        "stage2.trial.test.lift");
}

TEST_CASE("a wrong type is refused with its path", "[experiment]") {
  CHECK(refusal(R"({"stage1": {"trials": "300"}})").first == "stage1.trials");
  CHECK(refusal(R"({"stage1": {"trials": 30.5}})").first == "stage1.trials");
  CHECK(refusal(R"({"stage2": {"trial": {"reflex": {"palm_triggers": 1}}}})").first ==
        "stage2.trial.reflex.palm_triggers");
  CHECK(refusal(R"({"stage1": {"trial": []}})").first == "stage1.trial");
  CHECK(refusal(R"({"stage2": {"grid": [7, 7]}})").first == "stage2.grid");
  CHECK(refusal(R"({"stage1": {"noise": {"shape": "cubic"}}})").first == "stage1.noise.shape");
  CHECK(refusal(R"({"stage1": {"noise_bound": "wrap"}})").first == "stage1.noise_bound");
  CHECK(refusal(R"({"stage2": {"trial": {"arm_at_reflex": true}}})").first ==
        "stage2.trial.arm_at_reflex");
  CHECK(refusal(R"({"seed": -1})").first == "seed");
}

TEST_CASE("a value out of range is refused with its path and range", "[experiment]") {
  CHECK(refusal(R"({"stage2": {"reach_min_reward": -0.5}})").first == "stage2.reach_min_reward");
  CHECK(refusal(R"({"stage1": {"arm": {"digits": {"thumb": {"max_flexion": 5}}}}})").first ==
        "stage1.arm.digits.thumb.max_flexion");
  CHECK(refusal(R"({"stage1": {"arm": {"digits": {"pinky": {"max_flexion": 1}}}}})").first ==
        "stage1.arm.digits.pinky");
  auto [field, what] = refusal(R"({"stage1": {"trial": {"timeout": -1}}})");
  CHECK(field == "stage1.trial.timeout");
  CHECK_THAT(what, Catch::Contains("> 0 s") && Catch::Contains("-1"));
  CHECK(refusal(R"({"threads": 0})").first == "threads");
  CHECK(refusal(R"({"stage1": {"trial": {"goal_extension": 2}}})").first ==
        "stage1.trial.goal_extension");
  CHECK(refusal(R"({"stage1": {"curriculum_trials": -5}})").first == "stage1.curriculum_trials");
  CHECK(refusal(R"({"stage1": {"curriculum_start": 0}})").first == "stage1.curriculum_start");
  CHECK(refusal(R"({"stage1": {"trial": {"world": {"solver_iterations": -1}}}})").first ==
        "stage1.trial.world.solver_iterations");
  CHECK(refusal(R"({"stage2": {"grid": [7, 0, 7]}})").first == "stage2.grid[1]");
  CHECK(refusal(R"({"stage1": {"trial": {"hand_point": [0, 0, 9]}}})").first ==
        "stage1.trial.hand_point[2]");
  CHECK(refusal(R"({"stage2": {"trial": {"reflex": {"closed": 1.5}}}})").first ==
        "stage2.trial.reflex.closed");
}

TEST_CASE("a file that is not a JSON object, or not there, is refused", "[experiment]") {
  CHECK(refusal("{\"stage1\": ").first == "config");
  CHECK(refusal("[1, 2]").first == "config");
  const auto missing = std::filesystem::temp_directory_path() / "graspling-no-such-config.json";
  try {
    load_config(missing);
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Catch::Contains(missing.string()));
  }
}

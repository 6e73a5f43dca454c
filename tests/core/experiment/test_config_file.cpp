// The experiment's config file: every key round-trips, absent keys keep their defaults, and
// an unknown key, a wrong type or a value out of range is refused naming the key's path.

#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "graspling/common/errors.hpp"
#include "graspling/experiment/config.hpp"
#include "graspling/scene/target.hpp"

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
          "sampler": {"touch_point": [0.01, 0, -0.03]},
          "arm": {"digits": {"thumb": {"max_flexion": 0.6}}}},
          "stage2": {"grid": [3, 2, 4], "reach_min_reward": 0, "reach_frame": "seated",
                     "exploration_width": [0.1, 0.4, 0.3],
                     "reach_location": "presented", "perturbation_input": "current_goal",
                     "trial": {"arm_at_reflex": "stop",
                               "reflex": {"palm_triggers": false, "pads_trigger": false},
                               "test": {"stop_when_decided": false}}}})");
  CHECK(c.seed == 7);
  CHECK(c.stage1.trials == 12);
  CHECK(c.stage1.trial.timeout == 2.5);
  CHECK(c.stage1.trial.touch.sense_self_contact);
  CHECK(c.stage1.noise.shape == learn::AnnealingShape::Linear);
  CHECK(c.stage2.grid == std::array<int, 3>{3, 2, 4});
  CHECK(c.stage2.exploration_width == Eigen::Vector3d(0.1, 0.4, 0.3));
  CHECK(ExperimentConfig{}.stage2.exploration_width == Eigen::Vector3d::Zero());
  CHECK_FALSE(c.stage2.trial.reflex.palm_triggers);
  CHECK_FALSE(c.stage2.trial.reflex.pads_trigger);
  CHECK_FALSE(c.stage2.trial.test.stop_when_decided);
  CHECK(ExperimentConfig{}.stage2.trial.test.stop_when_decided);
  CHECK(c.stage1.trial.reward_time_constant == 0.2);
  CHECK(c.stage1.trial.world.solver_iterations == 40);
  CHECK(c.stage2.trial.arm_at_reflex == ArmAtReflex::stop);
  CHECK(c.stage2.reach_min_reward == 0);
  CHECK(c.stage2.reach_frame == ReachFrame::seated);
  CHECK(ExperimentConfig{}.stage2.reach_frame == ReachFrame::held);
  CHECK(c.stage2.reach_location == ReachLocation::presented);
  CHECK(ExperimentConfig{}.stage2.reach_location == ReachLocation::at_frame);
  CHECK(c.stage2.perturbation_input == PerturbationInput::current_goal);
  CHECK(ExperimentConfig{}.stage2.perturbation_input == PerturbationInput::logged_goal);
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

TEST_CASE("a renamed key is refused naming the key that replaced it", "[experiment]") {
  auto [field, what] = refusal(R"({"stage2": {"trial": {"test": {"grace_steps": 20}}}})");
  CHECK(field == "stage2.trial.test.grace_steps");
  CHECK_THAT(what, Catch::Contains("unknown key") && Catch::Contains("renamed \"grace_time\"") &&
                       Catch::Contains("seconds"));
}

TEST_CASE("a removed option is refused saying it was removed", "[experiment]") {
  for (const char* key : {"noise_bound", "item_location", "noise_competence_radius", "noise_near",
                          "novelty_noise", "novelty_from", "novelty_to"}) {
    auto [field, what] = refusal(std::string(R"({"stage1": {")") + key + R"(": 1}})");
    CHECK(field == std::string("stage1.") + key);
    CHECK_THAT(what, Catch::Contains("unknown key") && Catch::Contains("removed"));
  }
  // Only in Stage 1's section: elsewhere the same name is a plain unknown key.
  CHECK_THAT(refusal(R"({"stage2": {"novelty_noise": 1}})").second, !Catch::Contains("removed"));
}

TEST_CASE("a wrong type is refused with its path", "[experiment]") {
  CHECK(refusal(R"({"stage1": {"trials": "300"}})").first == "stage1.trials");
  CHECK(refusal(R"({"stage1": {"trials": 30.5}})").first == "stage1.trials");
  CHECK(refusal(R"({"stage2": {"trial": {"reflex": {"palm_triggers": 1}}}})").first ==
        "stage2.trial.reflex.palm_triggers");
  CHECK(refusal(R"({"stage2": {"trial": {"test": {"stop_when_decided": "yes"}}}})").first ==
        "stage2.trial.test.stop_when_decided");
  CHECK(refusal(R"({"stage1": {"trial": []}})").first == "stage1.trial");
  CHECK(refusal(R"({"stage2": {"grid": [7, 7]}})").first == "stage2.grid");
  CHECK(refusal(R"({"stage1": {"noise": {"shape": "cubic"}}})").first == "stage1.noise.shape");
  CHECK(refusal(R"({"stage1": {"noise_clock": "wrap"}})").first == "stage1.noise_clock");
  CHECK(refusal(R"({"stage2": {"trial": {"arm_at_reflex": true}}})").first ==
        "stage2.trial.arm_at_reflex");
  CHECK(refusal(R"({"stage2": {"reach_frame": "palm"}})").first == "stage2.reach_frame");
  CHECK(refusal(R"({"stage2": {"reach_location": "seen"}})").first == "stage2.reach_location");
  CHECK(refusal(R"({"stage2": {"perturbation_input": "goal"}})").first ==
        "stage2.perturbation_input");
  CHECK(refusal(R"({"seed": -1})").first == "seed");
}

TEST_CASE("a value out of range is refused with its path and range", "[experiment]") {
  CHECK(refusal(R"({"stage2": {"reach_min_reward": -0.5}})").first == "stage2.reach_min_reward");
  CHECK(refusal(R"({"stage2": {"reach_phase": -1}})").first == "stage2.reach_phase");
  CHECK(refusal(R"({"stage2": {"reach_stage1_items": -1}})").first == "stage2.reach_stage1_items");
  CHECK(refusal(R"({"stage2": {"reach_stage1_weight": 2}})").first == "stage2.reach_stage1_weight");
  CHECK(config_from_json(R"({"stage2": {"reach_stage1_items": 0}})").stage2.reach_stage1_items ==
        0);
  {
    auto [field, what] = refusal(R"({"stage2": {"trials": 100, "reach_phase": 101}})");
    CHECK(field == "stage2.reach_phase");
    CHECK_THAT(what, Catch::Contains("trials = 100") && Catch::Contains("101"));
  }
  {
    // The default two-part Stage 2 does not fit in 100 trials: the refusal says what to set.
    auto [field, what] = refusal(R"({"stage2": {"trials": 100}})");
    CHECK(field == "stage2.reach_phase");
    CHECK_THAT(what, Catch::Contains("trials = 100") && Catch::Contains("set reach_phase"));
    auto [field_own, what_own] = refusal(R"({"stage2": {"goal_source": "own"}})");
    CHECK(field_own == "stage2.reach_phase");
    CHECK_THAT(what_own, Catch::Contains("reach_phase 0"));
    CHECK(config_from_json(R"({"stage2": {"goal_source": "own", "reach_phase": 0}})")
              .stage2.goal_source == GoalSource::own);
  }
  CHECK(refusal(R"({"stage2": {"goal_source": "own", "reach_phase": 10}})").first ==
        "stage2.reach_phase");
  CHECK(config_from_json(R"({"stage2": {"trials": 100, "reach_phase": 100}})").stage2.reach_phase ==
        100);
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
  CHECK(refusal(R"({"stage2": {"exploration_width": [0, -0.1, 0]}})").first ==
        "stage2.exploration_width[1]");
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

// ---- issue 18: limits, the components' own checks by key, steps, seeds ----

TEST_CASE("a config nested deeper than 64 levels or over 1 MiB is refused by name",
          "[experiment]") {
  auto nested = [](int depth) {
    return R"({"stage1": {"network": {"hidden_layers": )" + std::string(std::size_t(depth), '[') +
           std::string(std::size_t(depth), ']') + "}}}";
  };
  auto [field, what] = refusal(nested(100000));
  CHECK(field == "config");
  CHECK_THAT(what, Catch::Contains("64 levels") && Catch::Contains("test.json"));
  CHECK(refusal(nested(61)).first == "stage1.network.hidden_layers");  // 64 levels: read
  // Brackets inside strings do not count.
  CHECK(refusal(R"({"x": ")" + std::string(100, '[') + R"("})").first == "x");
  const std::string defaults = to_json(ExperimentConfig{});
  CHECK(refusal(defaults + std::string(kMaxConfigBytes - defaults.size(), ' ')).first.empty());
  auto [big, message] = refusal(defaults + std::string(kMaxConfigBytes - defaults.size() + 1, ' '));
  CHECK(big == "config");
  CHECK_THAT(message, Catch::Contains("1048576 bytes"));
}

TEST_CASE("an endless file is refused after the size limit", "[experiment]") {
  if (!std::filesystem::exists("/dev/zero")) return;
  try {
    load_config("/dev/zero");
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Catch::Contains("/dev/zero") && Catch::Contains("larger than"));
  }
}

TEST_CASE("a number out of double's range and bytes that are not UTF-8 are refused as text",
          "[experiment]") {
  auto [field, what] = refusal(R"({"stage1": {"trial": {"timeout": 1e309}}})");
  CHECK(field == "config");
  CHECK_THAT(what, Catch::Contains("not valid JSON"));
  auto [f2, w2] = refusal("{\"stage1\": \xff}");
  CHECK(f2 == "config");
  CHECK_THAT(w2, Catch::Contains("\\xFF"));
  CHECK(w2.find('\xff') == std::string::npos);
}

TEST_CASE("what the components refuse is named by its config key", "[experiment]") {
  CHECK(refusal(R"({"stage1": {"network": {"input_min": [0, 0, 0], "input_max": [0, 1, 1]}}})")
            .first == "stage1.network.input_max");
  CHECK(
      refusal(
          R"({"stage2": {"network": {"perturbation_min": [0.3, 0, 0], "perturbation_max": [0.1, 0.3, 0.3]}}})")
          .first.rfind("stage2.network.perturbation_", 0) == 0);
  CHECK_THAT(
      refusal(
          R"({"stage2": {"network": {"perturbation_min": [0.3, 0, 0], "perturbation_max": [0.1, 0.3, 0.3]}}})")
          .second,
      !Catch::Contains("Config."));
  auto [field, what] = refusal(R"({"stage1": {"sampler": {"min_distance": 100}}})");
  CHECK(field == "stage1.sampler.min_distance");
  CHECK_THAT(what, Catch::Contains("(in test.json)"));
  CHECK(refusal(R"({"stage1": {"sampler": {"motor_ranges": [[0, 0], [0, 0], [0, 0], [0, 0]]}}})")
            .first.rfind("stage1.sampler.", 0) == 0);
  // Stage 2's learning-rate factor: its own fields, not perturbation_noise's.
  auto [rate_field, rate_what] = refusal(R"({"stage2": {"learning_rate_factor": {"initial": 0}}})");
  CHECK(rate_field == "stage2.learning_rate_factor.initial");
  CHECK_THAT(rate_what, Catch::Contains("> 0") && !Catch::Contains("Config."));
  CHECK(
      refusal(R"({"stage2": {"learning_rate_factor": {"shape": "exponential", "final_value": 0}}})")
          .first == "stage2.learning_rate_factor.final_value");
  CHECK(refusal(
            R"({"stage2": {"learning_rate_factor": {"shape": "exponential", "time_constant": 0}}})")
            .first == "stage2.learning_rate_factor.time_constant");
  // validate() itself, for a config built in code.
  ExperimentConfig c;
  c.stage1.sampler.min_distance = 100;
  try {
    validate(c);
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK(e.field() == "stage1.sampler.min_distance");
  }
}

TEST_CASE("a duration of more than 1e9 time steps is refused", "[experiment]") {
  auto [field, what] = refusal(R"({"stage1": {"trial": {"timeout": 1e19}}})");
  CHECK(field == "stage1.trial.timeout");
  CHECK_THAT(what, Catch::Contains("time steps"));
  CHECK(refusal(R"({"stage1": {"trial": {"timeout": 1e5}}})").first == "");  // 1e8 steps
  CHECK(
      refusal(R"({"stage1": {"trial": {"timeout": 1e6, "world": {"time_step": 0.0001}}}})").first ==
      "stage1.trial.timeout");
  CHECK(refusal(R"({"stage1": {"trial": {"touch_window": 1e12}}})").first ==
        "stage1.trial.touch_window");
  CHECK(refusal(R"({"stage2": {"trial": {"test": {"lift_time": 1e19}}}})").first ==
        "stage2.trial.test.lift_time");
}

TEST_CASE("a seed anywhere from 0 to 2^64 - 1 reads back from the file it writes", "[experiment]") {
  for (const std::uint64_t seed :
       {std::uint64_t(1) << 63, (std::uint64_t(1) << 63) + 12345, ~std::uint64_t(0)}) {
    ExperimentConfig c;
    c.seed = seed;
    CHECK(config_from_json(to_json(c)).seed == seed);
  }
  CHECK(refusal(R"({"stage2": {"reach_frame": "palm"}})").first == "stage2.reach_frame");
  CHECK(refusal(R"({"seed": -1})").first == "seed");
  CHECK(refusal(R"({"seed": 18446744073709551616})").first != "");
}

TEST_CASE("docs/config-reference.md is the config schema's reference, and every key has a doc",
          "[experiment]") {
  const std::string want = config_reference();
  const auto path = std::filesystem::path(GRASPLING_TEST_DATA_DIR).parent_path().parent_path() /
                    "docs" / "config-reference.md";
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in);
  const std::string got((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  INFO("regenerate it: graspling config --reference > docs/config-reference.md");
  CHECK(got == want);
  // Every key of the default file has a row, and every row says what its key does.
  std::size_t rows = 0, start = 0;
  while ((start = want.find("\n| `", start)) != std::string::npos) {
    const std::size_t end = want.find('\n', start + 1);
    const std::string row = want.substr(start + 1, end - start - 1);
    INFO(row);
    CHECK(row.size() > 4);
    CHECK(row.substr(row.size() - 4) != "|  |");  // the meaning cell is not empty
    ++rows;
    start = end;
  }
  std::size_t values = 0;  // leaf keys of the default config file: one per line with a ':'
  const std::string json = to_json(ExperimentConfig{});
  for (std::size_t at = 0; (at = json.find("\": ", at)) != std::string::npos; ++at)
    if (json[at + 3] != '{') ++values;
  CHECK(rows == values);
}

TEST_CASE("a mesh target is named by its file, relative to the config file", "[experiment]") {
  const auto repo = std::filesystem::path(GRASPLING_TEST_DATA_DIR).parent_path().parent_path();
  const auto dir = std::filesystem::temp_directory_path() / "graspling_test_mesh_config";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "meshes");
  std::filesystem::copy_file(repo / "data" / "meshes" / "hex_prism.stl",
                             dir / "meshes" / "prism.stl");
  auto write = [&](const std::string& text) {
    std::ofstream(dir / "c.json") << text;
    return dir / "c.json";
  };
  const ExperimentConfig c = load_config(
      write(R"({"stage1": {"target": {"kind": "mesh", "mesh": {"path": "meshes/prism.stl"}}}})"));
  CHECK(c.stage1.target.kind == scene::TargetKind::mesh);
  CHECK(c.stage1.target.mesh.path == (dir / "meshes" / "prism.stl").lexically_normal());
  CHECK(c.stage1.target.mesh.density == scene::MeshTargetSpec{}.density);
  // The run folder's config.json names the file absolutely: it reads back from anywhere.
  CHECK(config_from_json(to_json(c)).stage1.target.mesh.path == c.stage1.target.mesh.path);

  auto refused = [&](const std::string& text) -> std::pair<std::string, std::string> {
    try {
      load_config(write(text));
    } catch (const ConfigError& e) {
      return {e.field(), e.what()};
    }
    return {"", ""};
  };
  auto [field, what] =
      refused(R"({"stage1": {"target": {"kind": "mesh", "mesh": {"path": "meshes/nope.stl"}}}})");
  CHECK(field == "stage1.target.mesh.path");
  CHECK_THAT(what, Catch::Contains("nope.stl") && Catch::Contains("c.json"));
  CHECK(refused(R"({"stage1": {"target": {"kind": "mesh"}}})").first == "stage1.target.mesh.path");
  CHECK(refused(R"({"stage1": {"target": {"kind": "sphere"}}})").first == "stage1.target.kind");
  CHECK(refused(R"({"stage1": {"target": {"mesh": {"path": 3}}}})").first ==
        "stage1.target.mesh.path");
  CHECK(refused(R"({"stage1": {"target": {"mesh": {"scale": 0}}}})").first ==
        "stage1.target.mesh.scale");
  // A file that cannot be a target's body: refused naming the key and the file, and why.
  std::filesystem::copy_file(repo / "data" / "meshes" / "open_box.obj", dir / "open.obj");
  std::ofstream(dir / "garbage.stl") << "not a mesh at all\n";
  // Closed (every edge shared by two faces) but flat: a tetrahedron of four coplanar points.
  std::ofstream(dir / "flat.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                     "f 1 2 3\nf 1 4 2\nf 2 4 3\nf 3 4 1\n";
  for (const char* file : {"open.obj", "garbage.stl", "flat.obj"}) {
    auto [f, w] =
        refused(std::string(R"({"stage1": {"target": {"kind": "mesh", "mesh": {"path": ")") + file +
                R"("}}}})");
    INFO(file << ": " << w);
    CHECK(f == "stage1.target.mesh.path");
    CHECK_THAT(w, Catch::Contains(file));
  }
  // Turned by `orientation` (roll, pitch, yaw): the prism's 5 cm length along body x, or,
  // turned a quarter about z, across it.
  const auto turned = [&](const std::string& rpy) {
    return scene::Target::create(
        load_config(write(R"({"stage1": {"target": {"kind": "mesh", "mesh": {"path": )"
                          R"("meshes/prism.stl", "scale": 0.001, "orientation": )" +
                          rpy + "}}}}"))
            .stage1.target);
  };
  const scene::Target plain = turned("[0, 0, 0]"), across = turned("[0, 0, 1.5707963267948966]");
  CHECK(plain.volume() == Approx(across.volume()));
  CHECK(plain.capsule_half_length() != Approx(across.capsule_half_length()));
  CHECK(refused(R"({"stage1": {"target": {"mesh": {"orientation": [0, 0, 7]}}}})").first ==
        "stage1.target.mesh.orientation[2]");
  // A cylinder config with a mesh section keeps the cylinder: the mesh is not loaded.
  CHECK(load_config(write(R"({"stage1": {"target": {"mesh": {"path": "nope.stl"}}}})"))
            .stage1.target.kind == scene::TargetKind::cylinder);
  std::filesystem::remove_all(dir);
}

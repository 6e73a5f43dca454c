#pragma once
/// The whole experiment's configuration (both stages) and its JSON file form.
///
/// A config file is a JSON object with the keys of `to_json(ExperimentConfig{})` (every key
/// is optional; a missing key keeps its default). Reading is strict: an unknown key, a value
/// of the wrong type or out of its range is refused with a ConfigError naming the key's full
/// path ("stage1.trial.timeout: must be > 0 s, got -1"), before anything runs.
/// docs/config-reference.md lists every key with its unit, range and default: it is
/// config_reference(), generated from the fields() declarations (common/schema.hpp).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "graspling/common/schema.hpp"
#include "graspling/experiment/stage1.hpp"
#include "graspling/experiment/stage2.hpp"

namespace graspling::experiment {

struct ExperimentConfig {
  std::uint64_t seed = 1;  ///< the run's seed (Stage 1's and Stage 2's streams derive from it)
  /// Threads for the held-out and grid evaluations (the machine's 2 cores); overrides the
  /// stages' own `threads`.
  int threads = 2;
  Stage1Config stage1;  ///< its `seed` and `threads` come from the fields above
  Stage2Config stage2;  ///< its `threads` comes from the field above

  /// The stage configs with the run-wide fields applied.
  Stage1Config resolved_stage1() const;
  Stage2Config resolved_stage2() const;
};

template <class V>
void fields(V& v, schema::Tag<ExperimentConfig>) {
  v.field("seed", &ExperimentConfig::seed,
          {"", schema::at_least(0), "the run's seed: both stages' random streams derive from it"});
  v.field("threads", &ExperimentConfig::threads,
          {"threads", schema::between(1, 64), "for training batches and the evaluations"});
  v.section("stage1", &ExperimentConfig::stage1, "Stage 1: learning to reach");
  v.section("stage2", &ExperimentConfig::stage2, "Stage 2: learning to grasp");
}

/// Checks every field, and every check the stages and their components make when built
/// (Stage1::check, Stage2::check): ConfigError naming the config key ("stage1.sampler.
/// min_distance"), so a run refuses a config before it writes anything.
void validate(const ExperimentConfig& config);

/// The most bytes a config file may have (1 MiB; the defaults are some 6 KB).
inline constexpr std::size_t kMaxConfigBytes = std::size_t(1) << 20;

/// Parses a config file's text and validates it; `source` names it in errors. Keys absent
/// keep the defaults. Text over kMaxConfigBytes, or nesting lists and objects more than 64
/// deep, is refused before parsing. A relative mesh path (stage1.target.mesh.path) is taken
/// relative to `base_dir` when one is given (load_config: the file's folder), else to the
/// working folder; validating loads the mesh, so a missing or unusable one is refused here.
ExperimentConfig config_from_json(std::string_view text, const std::string& source = "<string>",
                                  const std::filesystem::path& base_dir = {});
/// Reads and parses a config file (ConfigError naming the file when it cannot be read, is a
/// folder, or holds more than kMaxConfigBytes: at most that many bytes are read). A relative
/// mesh path in it becomes an absolute one, resolved from the file's folder.
ExperimentConfig load_config(const std::filesystem::path& path);
/// Every key with its value, as an indented JSON object: a complete config file.
std::string to_json(const ExperimentConfig& config);

/// The config reference as Markdown: every key of a config file with its default, unit, range
/// and meaning, from the schema (docs/config-reference.md is this text).
std::string config_reference();

}  // namespace graspling::experiment

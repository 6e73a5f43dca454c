#pragma once
/// The whole experiment's configuration (both stages) and its JSON file form.
///
/// A config file is a JSON object with the keys of `to_json(ExperimentConfig{})` (every key
/// is optional; a missing key keeps its default). Reading is strict: an unknown key, a value
/// of the wrong type or out of its range is refused with a ConfigError naming the key's full
/// path ("stage1.trial.timeout: must be > 0 s, got -1"), before anything runs.
/// docs/experiment.md lists every key with its unit and default.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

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

/// Checks every field (ConfigError naming it).
void validate(const ExperimentConfig& config);

/// Parses a config file's text; `source` names it in errors. Keys absent keep the defaults.
ExperimentConfig config_from_json(std::string_view text, const std::string& source = "<string>");
/// Reads and parses a config file (ConfigError naming the file when it cannot be read).
ExperimentConfig load_config(const std::filesystem::path& path);
/// Every key with its value, as an indented JSON object: a complete config file.
std::string to_json(const ExperimentConfig& config);

}  // namespace graspling::experiment

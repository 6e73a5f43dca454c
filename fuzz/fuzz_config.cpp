// Fuzzes the config file reader: text -> config_from_json (parse, depth and size limits, every
// key's type and range, the stages' and components' own checks, i.e. validate). An accepted
// config must also pass validate() and read back from its own file form (to_json) to the
// same config, as a run's config.json is read on --resume.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "graspling/experiment/config.hpp"
#include "harness.hpp"

using graspling::experiment::ExperimentConfig;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::optional<ExperimentConfig> config;
  if (!fuzz::accepts([&] { config = graspling::experiment::config_from_json(text, "fuzz.json"); }))
    return 0;
  fuzz::check(fuzz::accepts([&] { graspling::experiment::validate(*config); }),
              "validate() refuses a config that config_from_json accepted");
  const std::string file = graspling::experiment::to_json(*config);
  std::optional<ExperimentConfig> again;
  fuzz::check(
      fuzz::accepts([&] { again = graspling::experiment::config_from_json(file, "again"); }),
      "an accepted config's to_json does not read back:\n" + file);
  fuzz::check(graspling::experiment::to_json(*again) == file,
              "an accepted config's to_json reads back to another config:\n" + file);
  return 0;
}

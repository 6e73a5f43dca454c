#pragma once
/// Backends are registered explicitly (no static initialisers that a linker may drop) or
/// loaded at run time from plugin shared libraries.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "graspling/physics/world.hpp"

namespace graspling::physics {

/// How to make worlds on one engine.
struct BackendInfo {
  std::string name;         ///< registry key, lower case ("bullet", "ode")
  std::string description;  ///< engine and version, precision, for reports
  std::function<std::unique_ptr<World>(const WorldConfig&)> create;
};

/// A set of backends, keyed by name.
class BackendRegistry {
 public:
  /// Adds a backend; throws BackendError if the name is taken or the info is incomplete.
  void add(BackendInfo info);
  bool has(std::string_view name) const;
  /// Names in registration order.
  std::vector<std::string> names() const;
  const BackendInfo& info(std::string_view name) const;
  /// A new world on the named backend; an unknown name throws BackendError naming it and
  /// listing the available ones. The config is validated first (ConfigError).
  std::unique_ptr<World> create(std::string_view name, const WorldConfig& config = {}) const;

  /// Loads one plugin library and lets it register its backends; returns the names it
  /// added. Throws BackendError when the file does not load, lacks the entry point, or was
  /// built against another plugin ABI.
  std::vector<std::string> load_plugin(const std::filesystem::path& file);
  /// Loads every file named `*graspling_*_plugin.so` in the directories of `search_path`
  /// (separated by ':'); directories that do not exist are skipped, and backends already
  /// registered are not loaded twice. Returns the names added.
  std::vector<std::string> load_plugins(std::string_view search_path);

 private:
  std::vector<BackendInfo> backends_;
  std::vector<std::shared_ptr<void>> libraries_;  // keeps loaded plugins mapped
};

}  // namespace graspling::physics

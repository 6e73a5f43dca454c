#pragma once
/// Backends are registered explicitly (no static initialisers that a linker may drop) or
/// loaded at run time from plugin shared libraries.

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "graspling/physics/world.hpp"

namespace graspling::physics {

/// What the library's experiments run a backend with unless told otherwise, declared by the
/// backend when it registers (backends/<name>/): the core names no backend. Each layer above
/// physics reads what concerns it and keeps its own default for what a backend leaves out.
struct BackendDefaults {
  /// The world's constraint-solver iterations (WorldConfig::solver_iterations) for the
  /// experiment's trials; 0: WorldConfig's own default.
  int solver_iterations = 0;
  /// Numbers tuned on this engine for the layers above, by key. Keys read today:
  /// "pid.<dof>" (dof as body::dof_name gives it: "shoulder_yaw", ..., "closure") = {kp
  /// (N m/rad), ki (N m/(rad s)), kd (N m s/rad), integral_limit (rad s)}, the gains
  /// `graspling tune-pid` found (control::ArmControllerConfig::for_backend).
  std::map<std::string, std::vector<double>> tuned;
};

/// How to make worlds on one engine.
struct BackendInfo {
  std::string name;         ///< registry key, lower case ("bullet", "ode")
  std::string description;  ///< engine and version, precision, for reports
  std::function<std::unique_ptr<World>(const WorldConfig&)> create;
  BackendDefaults defaults;  ///< what the experiments run it with (above)
};

/// A set of backends, keyed by name.
class BackendRegistry {
 public:
  /// Adds a backend; throws BackendError if the name is taken, the info is incomplete, or a
  /// default is out of range (negative iterations, a non-finite tuned number).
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
  // Declared first so destroyed last: a plugin stays mapped until the factories (whose code
  // is in it) are gone. The other order crashed at exit with a plugin in default_registry().
  std::vector<std::shared_ptr<void>> libraries_;
  std::vector<BackendInfo> backends_;
};

}  // namespace graspling::physics

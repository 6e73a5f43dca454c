#include "graspling/physics/registry.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "graspling/common/errors.hpp"
#include "graspling/physics/plugin.hpp"

namespace graspling::physics {

namespace {
std::string join(const std::vector<std::string>& v) {
  std::ostringstream s;
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  return v.empty() ? std::string("none") : s.str();
}
}  // namespace

void BackendRegistry::add(BackendInfo info) {
  if (info.name.empty()) throw BackendError("a backend needs a name");
  if (!info.create) throw BackendError("backend '" + info.name + "' has no factory");
  if (has(info.name)) throw BackendError("backend '" + info.name + "' is already registered");
  if (info.defaults.solver_iterations < 0)
    throw BackendError("backend '" + info.name +
                       "': defaults.solver_iterations must be >= 0, got " +
                       std::to_string(info.defaults.solver_iterations));
  for (const auto& [key, values] : info.defaults.tuned)
    for (double v : values)
      if (!std::isfinite(v))
        throw BackendError("backend '" + info.name + "': defaults.tuned[\"" + key +
                           "\"] holds a non-finite number");
  backends_.push_back(std::move(info));
}

bool BackendRegistry::has(std::string_view name) const {
  return std::any_of(backends_.begin(), backends_.end(),
                     [&](const BackendInfo& b) { return b.name == name; });
}

std::vector<std::string> BackendRegistry::names() const {
  std::vector<std::string> n;
  for (const auto& b : backends_) n.push_back(b.name);
  return n;
}

const BackendInfo& BackendRegistry::info(std::string_view name) const {
  for (const auto& b : backends_)
    if (b.name == name) return b;
  throw BackendError("unknown backend '" + std::string(name) + "'; available: " + join(names()));
}

std::unique_ptr<World> BackendRegistry::create(std::string_view name,
                                               const WorldConfig& config) const {
  const BackendInfo& b = info(name);
  validate(config);
  return b.create(config);
}

std::vector<std::string> BackendRegistry::load_plugin(const std::filesystem::path& file) {
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* err = ::dlerror();
    throw BackendError("plugin '" + file.string() + "' does not load: " + (err ? err : "?"));
  }
  std::shared_ptr<void> lib(handle, [](void* h) { ::dlclose(h); });
  using Entry = int (*)(BackendRegistry*, int);
  auto entry = reinterpret_cast<Entry>(::dlsym(handle, GRASPLING_PLUGIN_ENTRY));
  if (!entry)
    throw BackendError("plugin '" + file.string() +
                       "' has no " GRASPLING_PLUGIN_ENTRY " entry point");
  // Register into a scratch registry first so a clash leaves this one untouched.
  BackendRegistry scratch;
  if (entry(&scratch, kPluginAbiVersion) != 0)
    throw BackendError("plugin '" + file.string() + "' was built for another plugin ABI (this is " +
                       std::to_string(kPluginAbiVersion) + ")");
  std::vector<std::string> added;
  for (auto& b : scratch.backends_) {
    if (has(b.name)) continue;  // a built-in of the same name wins
    added.push_back(b.name);
    backends_.push_back(std::move(b));
  }
  if (!added.empty()) libraries_.push_back(std::move(lib));
  return added;
}

std::vector<std::string> BackendRegistry::load_plugins(std::string_view search_path) {
  std::vector<std::string> added;
  std::string path(search_path);
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t end = path.find(':', start);
    if (end == std::string::npos) end = path.size();
    std::filesystem::path dir = path.substr(start, end - start);
    start = end + 1;
    std::error_code ec;
    if (dir.empty() || !std::filesystem::is_directory(dir, ec)) continue;
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
      const std::string n = e.path().filename().string();
      if (n.find("graspling_") != std::string::npos && n.size() > 10 && n.ends_with("_plugin.so"))
        files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());  // deterministic order
    for (const auto& f : files) {
      auto names = load_plugin(f);
      added.insert(added.end(), names.begin(), names.end());
    }
  }
  return added;
}

}  // namespace graspling::physics

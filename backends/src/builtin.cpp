#include "graspling/backends.hpp"

#include <cstdlib>
#include <mutex>

// register_each_builtin(): one registration per backend folder this build found
// (backends/CMakeLists.txt writes it).
#include "builtin_backends.inc"
#include "graspling/common/errors.hpp"

namespace graspling {

void register_builtin_backends(physics::BackendRegistry& registry) {
  detail::register_each_builtin(registry);
}

physics::BackendRegistry& default_registry() {
  static physics::BackendRegistry registry;
  static std::once_flag once;
  std::call_once(once, [] {
    register_builtin_backends(registry);
    if (const char* path = std::getenv("GRASPLING_PLUGIN_PATH")) registry.load_plugins(path);
  });
  return registry;
}

std::vector<std::string> available_backends() {
  return default_registry().names();
}

std::string default_backend() {
  const auto names = available_backends();
  const std::string preferred = detail::kDefaultBackend;  // the build's (backends/CMakeLists.txt)
  for (const auto& n : names)
    if (n == preferred) return n;
  if (names.empty()) throw BackendError("this build of graspling has no physics backend");
  return names.front();
}

}  // namespace graspling

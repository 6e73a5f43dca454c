#include "graspling/backends.hpp"

#include <cstdlib>
#include <mutex>

#include "graspling/common/errors.hpp"
#ifdef GRASPLING_HAVE_BULLET
#include "graspling/bullet/register.hpp"
#endif
#ifdef GRASPLING_HAVE_ODE
#include "graspling/ode/register.hpp"
#endif

namespace graspling {

void register_builtin_backends(physics::BackendRegistry& registry) {
#ifdef GRASPLING_HAVE_BULLET
  if (!registry.has("bullet")) bullet::register_bullet_backend(registry);
#endif
#ifdef GRASPLING_HAVE_ODE
  if (!registry.has("ode")) ode::register_ode_backend(registry);
#endif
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
  auto names = available_backends();
  for (const auto& n : names)
    if (n == "bullet") return n;
  if (names.empty()) throw BackendError("this build of graspling has no physics backend");
  return names.front();
}

}  // namespace graspling

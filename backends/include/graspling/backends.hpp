#pragma once
/// The backends built into this copy of graspling, and the process-wide default registry.

#include <string>
#include <vector>

#include "graspling/physics/registry.hpp"

namespace graspling {

/// Registers every backend compiled into this build (explicitly; no static initialisers).
void register_builtin_backends(physics::BackendRegistry& registry);

/// The registry used when no other is given: the built-in backends, then any plugins found
/// on the GRASPLING_PLUGIN_PATH environment variable (':' separated), loaded once.
physics::BackendRegistry& default_registry();

/// Names of the backends in the default registry.
std::vector<std::string> available_backends();

/// The backend used when none is named: the build's GRASPLING_DEFAULT_BACKEND ("bullet"
/// unless configured otherwise) when built in, else the first available.
std::string default_backend();

}  // namespace graspling

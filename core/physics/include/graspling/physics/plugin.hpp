#pragma once
/// The entry point a backend plugin library exports. The ABI version changes whenever the
/// World interface or the description structs change layout; a mismatched plugin is refused.

#include "graspling/physics/registry.hpp"

namespace graspling::physics {
inline constexpr int kPluginAbiVersion = 2;  // 2: BackendInfo::defaults
}

/// Name of the symbol the registry looks up in a plugin.
#define GRASPLING_PLUGIN_ENTRY "graspling_plugin_register"

/// Exports `graspling_plugin_register` calling `register_fn(registry)`. Use once per plugin.
#define GRASPLING_DEFINE_BACKEND_PLUGIN(register_fn)                               \
  extern "C" __attribute__((visibility("default"))) int graspling_plugin_register( \
      ::graspling::physics::BackendRegistry* registry, int abi_version) {          \
    if (abi_version != ::graspling::physics::kPluginAbiVersion) return 1;          \
    register_fn(*registry);                                                        \
    return 0;                                                                      \
  }

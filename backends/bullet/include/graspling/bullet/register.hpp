#pragma once
/// Registers the Bullet backend (Bullet 3.24, double precision) under the name "bullet".
/// No Bullet type appears in this header.

#include "graspling/physics/registry.hpp"

namespace graspling::bullet {
void register_bullet_backend(physics::BackendRegistry& registry);
}

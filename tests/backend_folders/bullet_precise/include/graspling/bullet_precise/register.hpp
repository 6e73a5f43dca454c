#pragma once
/// Registers Bullet a second time, as "bullet_precise", with its own defaults (60 solver
/// iterations, no tuned gains): the test of a backend added as one folder.

#include "graspling/physics/registry.hpp"

namespace graspling::bullet_precise {
void register_bullet_precise_backend(physics::BackendRegistry& registry);
}

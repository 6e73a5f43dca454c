// The run-time plugin entry point of the bullet_precise test backend.
#include "graspling/physics/plugin.hpp"
#include "graspling/bullet_precise/register.hpp"

GRASPLING_DEFINE_BACKEND_PLUGIN(graspling::bullet_precise::register_bullet_precise_backend)

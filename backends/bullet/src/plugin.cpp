// The run-time plugin entry point of the Bullet backend (libgraspling_bullet_plugin.so).
#include "graspling/physics/plugin.hpp"
#include "graspling/bullet/register.hpp"

GRASPLING_DEFINE_BACKEND_PLUGIN(graspling::bullet::register_bullet_backend)

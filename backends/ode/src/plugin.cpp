// The run-time plugin entry point of the ODE backend (libgraspling_ode_plugin.so).

#include "graspling/physics/plugin.hpp"
#include "graspling/ode/register.hpp"

GRASPLING_DEFINE_BACKEND_PLUGIN(graspling::ode::register_ode_backend)

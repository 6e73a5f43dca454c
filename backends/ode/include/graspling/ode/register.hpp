#pragma once
/// Registers the ODE backend (ODE 0.16, double precision, dWorldQuickStep) under "ode".
/// No ODE type appears in this header.

#include "graspling/physics/registry.hpp"

namespace graspling::ode {
void register_ode_backend(physics::BackendRegistry& registry);
}

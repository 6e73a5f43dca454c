#pragma once
// Process-wide ODE state: library initialisation, per-thread data, and the random generator
// that dWorldQuickStep uses to reorder constraint rows.

#include <cstdint>
#include <functional>

namespace graspling::ode {

/// Calls dInitODE2 once per process (never closed: worlds may exist until exit) and checks
/// that the library is the double-precision build this backend was compiled for; throws
/// BackendError if not.
void init_ode();

/// Allocates ODE's per-thread data for the calling thread, once per thread.
void ensure_thread_data();

/// Runs `step` (a dWorldQuickStep) with `seed` as the state of ODE's dRand generator, which
/// quickstep uses to reorder constraint rows every 8th iteration, and leaves in `seed` the
/// state the step left: each world carries its own, so worlds stepped in any order or thread
/// give the same numbers. ODE 0.16 keeps that state in one global; this backend defines
/// dRand itself (ode_runtime.cpp) with a per-thread state, so that worlds on different
/// threads step at once. Where the loaded ODE does not call this dRand (checked once: another
/// copy of it or the library's own came first in the symbol lookup), the steps take turns
/// under a process-wide lock around ODE's global, as before.
void step_with_seed(std::uint32_t& seed, const std::function<void()>& step);

/// Whether step_with_seed runs steps at once (this dRand is the one ODE calls) or in turn.
bool rand_is_per_thread();

}  // namespace graspling::ode

#pragma once
// Process-wide ODE state: library initialisation and the global random generator that
// dWorldQuickStep uses to reorder constraint rows.

#include <mutex>

namespace graspling::ode {

/// Calls dInitODE2 once per process (never closed: worlds may exist until exit) and checks
/// that the library is the double-precision build this backend was compiled for; throws
/// BackendError if not.
void init_ode();

/// Allocates ODE's per-thread data for the calling thread, once per thread.
void ensure_thread_data();

/// Held around every dWorldQuickStep: ODE's dRand seed is one global, and each world swaps
/// its own seed in and out so that worlds stepped in any order or thread are reproducible.
std::mutex& rand_mutex();

}  // namespace graspling::ode

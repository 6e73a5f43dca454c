#include "ode_runtime.hpp"

#include <dlfcn.h>
#include <ode/ode.h>

#include <mutex>

#include "graspling/common/errors.hpp"

#ifndef dDOUBLE
#error "graspling's ODE backend needs ODE's double-precision build (dDOUBLE)"
#endif

namespace graspling::ode {

void init_ode() {
  static std::once_flag once;
  static bool ok = false;
  std::call_once(
      once, [] { ok = dInitODE2(0) != 0 && dAllocateODEDataForThread(dAllocateMaskAll) != 0; });
  if (!ok) throw BackendError("ode: dInitODE2 failed");
  if (!dCheckConfiguration("ODE_double_precision"))
    throw BackendError(std::string("ode: the loaded ODE library is not double precision (") +
                       dGetConfiguration() + ")");
}

void ensure_thread_data() {
  thread_local bool allocated = false;
  if (!allocated) allocated = dAllocateODEDataForThread(dAllocateMaskAll) != 0;
}

namespace {

// The generator's state for the step running on this thread (step_with_seed), or none.
struct ThreadRand {
  bool active = false;
  std::uint32_t seed = 0;
};
thread_local ThreadRand t_rand;

// ODE 0.16's dRand: a 32-bit linear congruential step (misc.cpp).
std::uint32_t next_seed(std::uint32_t s) {
  return s * 1664525u + 1013904223u;
}

// Whether the loaded ODE's dRandInt (which calls dRand through the symbol table) reaches this
// file's dRand, and leaves ODE's own global alone.
bool check_per_thread() {
  const unsigned long global = dRandGetSeed();
  t_rand = {true, 0x2545f491u};
  dRandInt(1000);  // one draw
  const bool ours = t_rand.seed == next_seed(0x2545f491u) && dRandGetSeed() == global;
  t_rand = {};
  dRandSetSeed(global);
  return ours;
}

}  // namespace

bool rand_is_per_thread() {
  static const bool per_thread = check_per_thread();
  return per_thread;
}

void step_with_seed(std::uint32_t& seed, const std::function<void()>& step) {
  if (rand_is_per_thread()) {
    t_rand = {true, seed};
    step();
    seed = t_rand.seed;
    t_rand = {};
    return;
  }
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  dRandSetSeed(seed);
  step();
  seed = std::uint32_t(dRandGetSeed());
}

}  // namespace graspling::ode

// ODE's dRand, interposed (ode_runtime.hpp, step_with_seed): inside a step, this thread's
// state; otherwise the next definition in the lookup order (the library's own), unchanged.
extern "C" __attribute__((visibility("default"))) unsigned long dRand() {
  using graspling::ode::t_rand;
  if (t_rand.active) return t_rand.seed = graspling::ode::next_seed(t_rand.seed);
  using Rand = unsigned long (*)();
  static const Rand next = reinterpret_cast<Rand>(::dlsym(RTLD_NEXT, "dRand"));
  if (next) return next();
  // No other definition: ODE linked statically into this one. Its global, unguarded, as
  // ODE's own would be (only steps outside step_with_seed get here).
  static std::uint32_t global = 0;
  return global = graspling::ode::next_seed(global);
}

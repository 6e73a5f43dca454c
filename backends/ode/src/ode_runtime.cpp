#include "ode_runtime.hpp"

#include <ode/ode.h>

#include "graspling/physics/errors.hpp"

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

std::mutex& rand_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace graspling::ode

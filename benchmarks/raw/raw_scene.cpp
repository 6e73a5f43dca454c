#include "raw/raw_scene.hpp"

#include <stdexcept>

namespace graspling::bench {

#ifdef GRASPLING_HAVE_BULLET
std::unique_ptr<RawScene> make_raw_bullet_scene(const RawSceneDesc& desc);
#endif
#ifdef GRASPLING_HAVE_ODE
std::unique_ptr<RawScene> make_raw_ode_scene(const RawSceneDesc& desc);
#endif

std::unique_ptr<RawScene> make_raw_scene(const std::string& engine, const RawSceneDesc& desc) {
#ifdef GRASPLING_HAVE_BULLET
  if (engine == "bullet") return make_raw_bullet_scene(desc);
#endif
#ifdef GRASPLING_HAVE_ODE
  if (engine == "ode") return make_raw_ode_scene(desc);
#endif
  throw std::runtime_error("no raw scene for engine '" + engine + "' in this build");
}

}  // namespace graspling::bench

#pragma once
// A reference scene stepped directly on an engine, without graspling's World, so that
// graspling's overhead is a ratio measured in one benchmark run. It is built from the same
// description structs (ids in the hinge descriptions are indices into `bodies`), but every
// call below goes straight to the engine. No engine header here: each engine's scene is
// behind a factory in raw/<engine>_raw.cpp.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "graspling/physics/descriptions.hpp"

namespace graspling::bench {

/// A body for a raw scene: the description plus the mass and the inertia about its centre.
struct RawBody {
  physics::BodyDesc desc;
  double mass = 0;
  physics::Mat3 inertia = physics::Mat3::Zero();
};

/// What a raw scene is made of. Hinge parent/child ids use `index` = position in `bodies`.
struct RawSceneDesc {
  physics::WorldConfig config;
  std::vector<RawBody> bodies;
  std::vector<physics::HingeDesc> hinges;
};

class RawScene {
 public:
  virtual ~RawScene() = default;
  /// Applies one torque per hinge (N m, in `hinges` order) and steps once.
  virtual void step(std::span<const double> hinge_torques) = 0;
  /// Hinge angles (rad) and rates (rad/s), in `hinges` order.
  virtual void read(std::vector<double>& angles, std::vector<double>& rates) const = 0;
};

/// A raw scene on the named engine ("bullet", "ode"); throws std::runtime_error if this
/// build lacks it.
std::unique_ptr<RawScene> make_raw_scene(const std::string& engine, const RawSceneDesc& desc);

}  // namespace graspling::bench

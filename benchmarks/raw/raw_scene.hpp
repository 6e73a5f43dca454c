#pragma once
// A reference scene stepped directly on an engine, without graspling's World, so that
// graspling's overhead is a ratio measured in one benchmark run. It is built from the same
// description structs (ids in the hinge and spring descriptions are indices into `bodies`),
// but every call below goes straight to the engine. No engine header here: each engine's
// scene is behind a factory in raw/<engine>_raw.cpp. A RecordingWorld (recording_world.hpp)
// captures the description of any scene graspling's builders make.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "graspling/physics/descriptions.hpp"

namespace graspling::bench {

/// A body for a raw scene: the description plus the mass and the inertia about its centre.
struct RawBody {
  physics::BodyDesc desc;
  double mass = 0;
  physics::Mat3 inertia = physics::Mat3::Zero();
};

/// What a raw scene is made of. Hinge parent/child and spring a/b ids use `index` =
/// position in `bodies`. Collision filtering is the bodies' groups and masks (the AND rule
/// of BodyDesc), no collision across a hinge or spring that does not collide_connected, and
/// `disabled_pairs`; contact material is the bodies' friction and restitution, combined as
/// the backends do; every other contact and solver setting is the backend's own.
struct RawSceneDesc {
  physics::WorldConfig config;
  std::vector<RawBody> bodies;
  std::vector<physics::HingeDesc> hinges;
  std::vector<physics::SpringDesc> springs;
  /// Body pairs (indices into `bodies`) turned off with World::set_pair_collision.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> disabled_pairs;
  /// ODE only: also do the per-step work the ODE backend adds to a plain ODE program, so that
  /// the two step bit-identically (for checking a scene; the overhead is measured without):
  /// hinge limits on the stops of an angular motor fed the contract's twist angle (and read()
  /// reporting that angle and rate), and each contact's first friction direction along the
  /// predicted slip. Off: the hinge's own stops and dJointGetHingeAngle, which differ from the
  /// twist angle by a hinge's off-axis error, and ODE's friction directions. (Bullet's hinge
  /// measures its limits on that angle itself, and the Bullet backend adds no contact work.)
  bool match_backend = false;
};

class RawScene {
 public:
  virtual ~RawScene() = default;
  /// Applies one torque per hinge (N m, in `hinges` order) and steps once.
  virtual void step(std::span<const double> hinge_torques) = 0;
  /// Hinge angles (rad) and rates (rad/s), in `hinges` order, as a plain program on the
  /// engine reads them (ODE: dJointGetHingeAngle, see ode_raw.cpp).
  virtual void read(std::vector<double>& angles, std::vector<double>& rates) const = 0;
  /// Body poses (the body origin, graspling's body frame), in `bodies` order. Not for the
  /// timed loop: for comparing a raw scene's state with graspling's.
  virtual void read_poses(std::vector<physics::Pose>& poses) const = 0;
};

/// A raw scene on the named engine ("bullet", "ode"); throws std::runtime_error if this
/// build lacks it.
std::unique_ptr<RawScene> make_raw_scene(const std::string& engine, const RawSceneDesc& desc);

}  // namespace graspling::bench

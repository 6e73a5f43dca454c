#pragma once
/// RetinaSpec: the immutable description of the fixed camera above the hand/arm (paper §5).
/// Camera frame: x to the image's right, y down the image, z along the optical axis (the
/// pinhole convention of computer vision). Units: metres, radians, pixels.

#include "graspling/physics/math.hpp"

namespace graspling::vision {

using physics::Quat;
using physics::Vec3;

struct RetinaSpec {
  /// Camera centre in the world (m): 0.75 m above the shoulder, 0.25 m ahead of it, over the
  /// middle of the reachable space.
  Vec3 position{0.25, 0.0, 0.75};
  /// Camera-to-world rotation (columns: the camera's x, y, z axes in the world). The default
  /// looks straight down (-z) with the top of the image ahead (+x), the image's right on the
  /// arm's right (-y).
  Quat orientation = looking_down();
  double horizontal_fov = 1.9;  ///< rad (about 109 degrees), across the image width
  int width = 256;              ///< pixels
  int height = 256;             ///< pixels; square pixels, so the vertical fov follows
  double near = 0.02;           ///< m; any part of the target closer (or behind) is "not seen"

  /// The default orientation: optical axis down, image top towards +x.
  static Quat looking_down();
  /// A camera at `eye` looking at `centre`, with world `up` towards the top of the image.
  static RetinaSpec looking_at(const Vec3& eye, const Vec3& centre, const Vec3& up = Vec3::UnitX());
};

/// Checks every field; throws ConfigError naming it (e.g. "RetinaSpec.horizontal_fov").
void validate(const RetinaSpec& spec);

}  // namespace graspling::vision

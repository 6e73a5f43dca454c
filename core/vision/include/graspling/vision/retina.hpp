#pragma once
/// The retina (paper §5): the target's mesh projected onto a fixed pinhole camera by software
/// rasterisation; the centroid of the projection gives the retinal x and y, and the physics
/// state gives the retina-centred depth z. The 3-D retina-centred location the reach network
/// takes is (x, y, z): x and y normalised to [-1, 1] across the image (x to the right, y
/// down; 0 at the image centre), z the distance in metres along the optical axis from the
/// camera to the target's centre of mass.

#include <optional>

#include "graspling/physics/convex_hull.hpp"
#include "graspling/physics/math.hpp"
#include "graspling/vision/rasteriser.hpp"
#include "graspling/vision/retina_spec.hpp"

namespace graspling::vision {

using physics::Pose;

/// Whether, and why not, the retina sees a target.
enum class Visibility {
  seen,            ///< the whole projection is inside the image
  outside_fov,     ///< no pixel of it falls in the image
  partly_outside,  ///< it crosses the image border: its centroid would be biased
  behind,          ///< part of it is behind the camera or nearer than RetinaSpec::near
  too_small,       ///< its projection covers no pixel centre
};

const char* to_string(Visibility v);

/// One look: the image and what was read from it (the mutable state of the retina).
struct RetinaFrame {
  Image image;  ///< 255 where the target covers a pixel centre, else 0
  Visibility visibility = Visibility::outside_fov;
  int pixel_count = 0;  ///< covered pixels
  Eigen::Vector2d centroid_pixels =
      Eigen::Vector2d::Zero();                         ///< (u, v), pixels from the top-left corner
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  ///< normalised (x, y) in [-1, 1]
  double depth = 0;  ///< m along the optical axis to the target's centre (filled even if unseen)
  bool seen() const { return visibility == Visibility::seen; }
  /// The retina-centred location (x, y normalised, z in m), only when seen.
  std::optional<Eigen::Vector3d> location() const {
    if (!seen()) return std::nullopt;
    return Eigen::Vector3d(centroid.x(), centroid.y(), depth);
  }
};

/// The camera: a validated spec and its pinhole intrinsics.
class Retina {
 public:
  /// Validates the spec (ConfigError naming the field).
  static Retina create(const RetinaSpec& spec = {});

  const RetinaSpec& spec() const { return spec_; }
  /// Focal length in pixels.
  double focal_length() const { return focal_; }
  /// A world point in the camera frame (m).
  Vec3 to_camera(const Vec3& world) const;
  /// Where a world point projects (pixels, (u, v) from the top-left corner); nullopt when it
  /// is nearer than `near` or behind the camera (it may fall outside the image).
  std::optional<Eigen::Vector2d> project(const Vec3& world) const;
  /// Pixel coordinates to the normalised retinal (x, y): -1 and +1 at the image's edges
  /// (x = (u - W/2) / (W/2), y = (v - H/2) / (H/2)).
  Eigen::Vector2d normalise(const Eigen::Vector2d& pixels) const;

  /// Rasterises `surface` (body frame, m) at `pose` (the target body's pose from the
  /// world's body states) into `frame`, and reads centroid and depth. Never throws.
  void look(const physics::TriangleMesh& surface, const Pose& pose, RetinaFrame& frame) const;

 private:
  RetinaSpec spec_;
  physics::Mat3 world_to_camera_ = physics::Mat3::Identity();
  double focal_ = 1;
};

}  // namespace graspling::vision

#pragma once
/// A small software rasteriser (no GPU): fills the pixels whose centres lie inside projected
/// triangles, into a caller-owned binary image.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace graspling::vision {

/// A single-channel image, row-major: pixel (u, v) = column u, row v at data[v * width + u].
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> data;
  void reset(int w, int h) {
    width = w;
    height = h;
    data.assign(std::size_t(w) * std::size_t(h), 0);
  }
  std::uint8_t at(int u, int v) const { return data[std::size_t(v) * width + u]; }
};

/// Sets to `value` every pixel whose centre (u + 0.5, v + 0.5) lies inside or on the
/// triangle with these image-plane corners (pixels), whatever its winding.
void fill_triangle(Image& image, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   const Eigen::Vector2d& c, std::uint8_t value = 255);

}  // namespace graspling::vision

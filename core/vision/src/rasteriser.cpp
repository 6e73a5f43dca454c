#include "graspling/vision/rasteriser.hpp"

#include <algorithm>
#include <cmath>

namespace graspling::vision {

void fill_triangle(Image& image, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   const Eigen::Vector2d& c, std::uint8_t value) {
  const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  if (area == 0 || !std::isfinite(area)) return;
  const double s = area > 0 ? 1.0 : -1.0;  // makes the edge functions non-negative inside
  const double xmin = std::min({a.x(), b.x(), c.x()}), xmax = std::max({a.x(), b.x(), c.x()});
  const double ymin = std::min({a.y(), b.y(), c.y()}), ymax = std::max({a.y(), b.y(), c.y()});
  // Pixel u's centre is u + 0.5: the first column with centre >= xmin.
  const int u0 = std::max(0, int(std::ceil(xmin - 0.5)));
  const int u1 = std::min(image.width - 1, int(std::floor(xmax - 0.5)));
  const int v0 = std::max(0, int(std::ceil(ymin - 0.5)));
  const int v1 = std::min(image.height - 1, int(std::floor(ymax - 0.5)));
  auto edge = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, double x, double y) {
    return (q.x() - p.x()) * (y - p.y()) - (q.y() - p.y()) * (x - p.x());
  };
  for (int v = v0; v <= v1; ++v) {
    const double y = v + 0.5;
    for (int u = u0; u <= u1; ++u) {
      const double x = u + 0.5;
      if (s * edge(a, b, x, y) >= 0 && s * edge(b, c, x, y) >= 0 && s * edge(c, a, x, y) >= 0)
        image.data[std::size_t(v) * image.width + u] = value;
    }
  }
}

}  // namespace graspling::vision

#include "graspling/body/pad_spec.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "graspling/common/errors.hpp"

namespace graspling::body {

namespace {
std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
void positive(double v, const std::string& field, const char* unit) {
  if (!(v > 0 && std::isfinite(v)))
    throw ConfigError(field, std::string("must be > 0 ") + unit + ", got " + num(v));
}
}  // namespace

void validate(const PadSpec& s) {
  if (s.rows < 3) throw ConfigError("PadSpec.rows", "must be >= 3, got " + std::to_string(s.rows));
  if (s.columns < 3)
    throw ConfigError("PadSpec.columns", "must be >= 3, got " + std::to_string(s.columns));
  if (s.layers < 1)
    throw ConfigError("PadSpec.layers", "must be >= 1, got " + std::to_string(s.layers));
  if (s.cubes() > 512)
    throw ConfigError("PadSpec.rows", "a pad of more than 512 cubes is not a pad");
  positive(s.cube_size, "PadSpec.cube_size", "m");
  positive(s.pitch, "PadSpec.pitch", "m");
  if (s.pitch < s.cube_size)
    throw ConfigError("PadSpec.pitch", "must be >= cube_size (" + num(s.cube_size) +
                                           " m) so cubes do not overlap, got " + num(s.pitch));
  schema::check(s, "PadSpec");
  for (int i = 0; i < 3; ++i)
    if (!(s.anchor.stiffness[i] > 0))
      throw ConfigError("PadSpec.anchor.stiffness",
                        std::string("must be > 0 N/m on every axis (a cube needs a rest "
                                    "position), got 0 on axis ") +
                            "xyz"[i]);
  if (!std::isfinite(s.offset_along)) throw ConfigError("PadSpec.offset_along", "must be finite");
}

double max_explicit_time_step(const PadSpec& s) {
  // Springs act per axis of the phalanx frame, so each axis has its own stiffness matrix:
  // the anchor on the diagonal plus the neighbour stiffness times the lattice's graph
  // Laplacian. The lattice is a product of paths, whose Laplacian's largest eigenvalue is
  // the sum over its dimensions of 2 + 2 cos(pi / n) (0 for a dimension of one).
  auto path = [](int n) { return n < 2 ? 0.0 : 2.0 + 2.0 * std::cos(M_PI / n); };
  const double laplacian = path(s.rows) + path(s.columns) + path(s.layers);
  double lambda_max = 0;
  for (int axis = 0; axis < 3; ++axis)
    lambda_max =
        std::max(lambda_max, s.anchor.stiffness[axis] + laplacian * s.neighbour.stiffness[axis]);
  return 2.0 / std::sqrt(lambda_max / s.cube_mass);
}

}  // namespace graspling::body

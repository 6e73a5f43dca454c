#include "graspling/body/arm_spec.hpp"

#include <cmath>
#include <string>

#include "graspling/common/errors.hpp"

namespace graspling::body {

namespace {
void positive(double v, const std::string& field, const char* unit) {
  if (!(v > 0 && std::isfinite(v)))
    throw ConfigError(field, std::string("must be > 0 ") + unit + ", got " + std::to_string(v));
}
}  // namespace

const char* dof_name(int dof) {
  static const char* names[kDofs] = {"shoulder_yaw", "shoulder_pitch", "elbow", "forearm_twist",
                                     "closure"};
  return dof >= 0 && dof < kDofs ? names[dof] : "?";
}

std::vector<DigitSpec> ArmSpec::default_digits() {
  std::vector<DigitSpec> d(3);
  // Two fingers on the palm's distal edge, pointing ahead, curling towards the palmar side.
  d[0].name = "index";
  d[0].mount_position = {0.04, 0.02, 0.0};
  d[1].name = "middle";
  d[1].mount_position = {0.04, -0.02, 0.0};
  // The thumb on the proximal palmar edge, pointing down, curling forward under the palm to
  // oppose the fingers: together they close around a horizontal cylinder below the palm.
  d[2].name = "thumb";
  d[2].is_thumb = true;
  d[2].mount_position = {-0.03, 0.0, -0.01};
  d[2].mount_pitch = M_PI / 2;
  d[2].curl_direction = -1;
  d[2].max_flexion = 1.2;
  return d;
}

void validate(const ArmSpec& s) {
  if (!s.shoulder_position.allFinite())
    throw ConfigError("ArmSpec.shoulder_position", "must be finite");
  positive(s.shoulder_link_radius, "ArmSpec.shoulder_link_radius", "m");
  positive(s.shoulder_link_mass, "ArmSpec.shoulder_link_mass", "kg");
  for (auto [seg, name] :
       {std::pair{&s.upper_arm, "upper_arm"}, std::pair{&s.forearm, "forearm"}}) {
    const std::string f = std::string("ArmSpec.") + name;
    positive(seg->length, f + ".length", "m");
    positive(seg->radius, f + ".radius", "m");
    positive(seg->mass, f + ".mass", "kg");
  }
  for (int i = 0; i < 3; ++i) positive(s.palm_half_extents[i], "ArmSpec.palm_half_extents", "m");
  positive(s.palm_mass, "ArmSpec.palm_mass", "kg");
  int thumbs = 0, fingers = 0;
  for (std::size_t i = 0; i < s.digits.size(); ++i) {
    const DigitSpec& d = s.digits[i];
    const std::string f = "ArmSpec.digits[" + std::to_string(i) + "]";
    if (!d.mount_position.allFinite()) throw ConfigError(f + ".mount_position", "must be finite");
    if (!std::isfinite(d.mount_pitch)) throw ConfigError(f + ".mount_pitch", "must be finite");
    if (d.curl_direction != 1 && d.curl_direction != -1)
      throw ConfigError(f + ".curl_direction", "must be +1 or -1");
    if (d.phalanges < 2 || d.phalanges > 4)
      throw ConfigError(f + ".phalanges", "must be 2, 3 or 4, got " + std::to_string(d.phalanges));
    positive(d.phalanx_length, f + ".phalanx_length", "m");
    positive(d.phalanx_width, f + ".phalanx_width", "m");
    positive(d.phalanx_thickness, f + ".phalanx_thickness", "m");
    positive(d.phalanx_mass, f + ".phalanx_mass", "kg");
    (d.is_thumb ? thumbs : fingers)++;
  }
  if (thumbs != 1) throw ConfigError("ArmSpec.digits", "needs exactly one thumb (is_thumb)");
  if (fingers < 2)
    throw ConfigError("ArmSpec.digits", "needs at least two fingers besides the thumb");
  for (int k = 0; k < kDofs; ++k) {
    const std::string f = std::string("ArmSpec.ranges[") + dof_name(k) + "]";
    const Range& r = s.ranges[k];
    if (!(std::isfinite(r.lower) && std::isfinite(r.upper) && r.lower < r.upper))
      throw ConfigError(f, "needs finite lower < upper");
    if (k < 4 && (r.lower < -M_PI || r.upper > M_PI))
      throw ConfigError(f, "must lie within [-pi, pi] rad");
    if (k == 4 && (r.lower < 0 || r.upper > 1)) throw ConfigError(f, "must lie within [0, 1]");
    if (!r.contains(s.rest[k]))
      throw ConfigError(std::string("ArmSpec.rest[") + dof_name(k) + "]",
                        "must lie within its range");
  }
  schema::check(s, "ArmSpec");  // rest, max_torque, friction, each digit's max_flexion
}

}  // namespace graspling::body

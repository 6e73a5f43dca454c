#pragma once
/// PadSpec: the immutable description of one soft finger pad (paper §4.2): a lattice of
/// small rigid cubes on the inner (palmar) face of a distal phalanx, each cube sprung to the
/// phalanx and to its lattice neighbours by 6-DOF springs. Units: metres, kilograms,
/// newtons per metre, newton-seconds per metre, seconds. docs/touch.md gives every reason.

#include "graspling/common/schema.hpp"
#include "graspling/physics/math.hpp"

namespace graspling::body {

using physics::Vec3;

/// Stiffness and damping of one family of springs, per axis of the phalanx frame
/// (x along the digit, y across it, z palmar-dorsal).
struct PadSpringSpec {
  Vec3 stiffness = Vec3::Constant(50.0);  ///< N/m per axis
  Vec3 damping = Vec3::Constant(0.05);    ///< N s/m per axis
};

template <class V>
void fields(V& v, schema::Tag<PadSpringSpec>) {
  v.field("stiffness", &PadSpringSpec::stiffness,
          {"N/m", schema::at_least(0), "spring stiffness along x, y, z (the anchor's > 0)"});
  v.field("damping", &PadSpringSpec::damping,
          {"N s/m", schema::at_least(0), "spring damping along x, y, z"});
}

/// One pad. The lattice has `rows` links along the phalanx, `columns` across it and `layers`
/// deep; layer 0 is the skin surface (the links that touch), the last layer lies on the
/// phalanx. `PadSpec{}` is the documented default pad, the same on every backend.
struct PadSpec {
  int rows = 3;               ///< surface links along the phalanx (>= 3)
  int columns = 3;            ///< surface links across the phalanx (>= 3)
  int layers = 2;             ///< layers deep (>= 1); layer 0 is the surface
  double cube_size = 0.006;   ///< m, edge of each cube
  double pitch = 0.007;       ///< m, centre-to-centre spacing (>= cube_size)
  double cube_mass = 0.0005;  ///< kg per cube
  /// Springs from every cube to the phalanx (rotation of the cube relative to the phalanx
  /// locked, so cubes translate only), and between lattice neighbours (6-connected).
  PadSpringSpec anchor{};
  PadSpringSpec neighbour{};
  /// Offset (m) of the lattice centre along the phalanx's +x (towards the tip) from the
  /// phalanx centre; the lattice's distal edge is flush with the tip by default.
  double offset_along = 0.005;
  double friction = 1.0;  ///< Coulomb coefficient of the pad surface (docs/engine_notes.md: mu = 1)

  int surface_links() const { return rows * columns; }
  int cubes() const { return rows * columns * layers; }
};

/// PadSpec's config-file fields (the lattice's shape is PadSpec's own check's).
template <class V>
void fields(V& v, schema::Tag<PadSpec>) {
  v.field("cube_mass", &PadSpec::cube_mass, {"kg", schema::above(0), "mass of each cube"});
  v.field("friction", &PadSpec::friction,
          {"", schema::at_least(0), "Coulomb friction coefficient of the pad surface"});
  v.section("anchor", &PadSpec::anchor, "the springs from every cube to its phalanx");
  v.section("neighbour", &PadSpec::neighbour, "the springs between lattice neighbours");
}

/// Checks every field; throws graspling::ConfigError naming the first bad one
/// (e.g. "PadSpec.cube_size: must be > 0 m, got 0").
void validate(const PadSpec& spec);

/// The largest time step (s) at which explicit springs (Bullet) integrate this lattice
/// stably: 2 / omega_max, the symplectic-Euler limit of the lattice's fastest mode,
/// omega_max^2 = (k_anchor + k_neighbour * lambda_max(lattice Laplacian)) / m on the worst
/// axis (2.1 ms for the default pad; measured on Bullet: stable to 3 ms, docs/touch.md).
double max_explicit_time_step(const PadSpec& spec);

}  // namespace graspling::body

#pragma once
// Solver and contact settings of the ODE backend, in one place so that the raw-ODE benchmark
// scene (benchmarks/raw/ode_raw.cpp) steps with exactly the same numbers. Plain constants
// (converted to ERP/CFM for the world's time step where used) and the collision space.

#include <ode/ode.h>

namespace graspling::ode::settings {

/// Error reduction of the hard joint rows (hinge, fixed, rotation locks): ODE's own default.
/// It removes 20% of a joint's drift per step, which at 1 ms closes a gap in ~20 ms without
/// the jitter that ERP near 1 gives with an iterative solver.
inline constexpr double kWorldErp = 0.2;
/// Constraint force mixing of the hard rows. Not 0: a little softness regularises the
/// projected Gauss-Seidel solve of closed loops and of many contacts on light pad cubes,
/// while 1e-8 is still rigid (the equivalent stiffness ERP/(h CFM) is 2e10 N/m at 1 ms).
inline constexpr double kWorldCfm = 1e-8;

/// Joint limits are hard stops: a tiny CFM keeps the stop stiff (0.5 N m deflects it by well
/// under 1 mrad), and ERP 0.2 closes an overshoot in ~10 steps. A stop row acts only while the
/// joint is past the stop, so the ERP correction velocity stays with the joint when it leaves:
/// at ERP 0.5 that kick made fingers resting on their stop jitter at 0.14 rad/s rms (1 ms,
/// 20 iterations), at 0.2 at 0.08 rad/s.
inline constexpr double kStopErp = 0.2;
inline constexpr double kStopCfm = 1e-9;

/// Contacts are deliberately soft, per contact point: 2e5 N/m makes a 1.5 kg arm segment
/// resting on four points sink ~0.02 mm, while 1e3 N s/m damps the contact of a 1.5 kg body
/// near critically (zeta ~ 0.9) and that of a 0.5 g pad cube far beyond it, so contacts are
/// plastic (no bounce unless restitution asks for it) and a grasp does not chatter. Softness
/// also spreads the load over the points of a manifold instead of letting the iterative
/// solver pick one arbitrarily. Converted with ERP = h k / (h k + c), CFM = 1 / (h k + c).
inline constexpr double kContactStiffness = 2e5;  // N/m
inline constexpr double kContactDamping = 1e3;    // N s/m

/// Contacts may penetrate this much before they push back (m): keeps resting contacts from
/// flickering between touching and separated. 0.05 mm is < 1% of a 6 mm pad cube.
inline constexpr double kContactSurfaceLayer = 5e-5;
/// Largest velocity (m/s) with which penetration is corrected, so a body teleported into
/// another is pushed out instead of shot out.
inline constexpr double kContactMaxCorrectingVel = 1.0;
/// Smallest approach speed (m/s) at which restitution applies.
inline constexpr double kBounceVelocity = 0.01;

/// Over-relaxation of dWorldQuickStep's SOR iterations: ODE's default, stated explicitly.
inline constexpr double kQuickStepW = 1.3;

/// The collision space: ODE's simple space, which tests every pair of bounding boxes. For
/// the padded hand (about 70 geoms: 54 pad cubes of 6 mm, the arm, a target, a floor) that
/// is ~2,400 box tests a step, cheaper than the hash space's walk over its cell levels
/// (2^-8 m for the cubes to 2^4 m for a floor, 13 levels): with the hash space, its collide
/// was a fifth of the short bench experiment's samples, and the experiment took 47 s of CPU
/// against 26 s with the simple space (docs/results/2026-12-23-trial-overhead.md). The simple
/// space's cost grows with the square of the geom count; at a few hundred bodies a hash or
/// sweep-and-prune space would be cheaper again.
inline dSpaceID create_space() {
  return dSimpleSpaceCreate(nullptr);
}

}  // namespace graspling::ode::settings

#pragma once
/// graspling's random generator (the learning code's draws, the target sampler's, the noise)
/// and portable samplers built on it. The standard library's distributions
/// (std::normal_distribution, std::uniform_int_distribution, std::shuffle) are not specified
/// bit for bit and differ between standard libraries, so graspling draws only through these
/// functions: a run is then reproducible from its seed on any platform whose libm gives the
/// same log/cos/sqrt.

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace graspling {

/// The generator every random draw in graspling comes from; the caller owns and seeds it.
using Rng = std::mt19937_64;

/// A uniform double in [0, 1), from the top 53 bits of one draw.
double uniform01(Rng& rng);

/// A uniform double in [lo, hi), from one draw.
double uniform(Rng& rng, double lo, double hi);

/// A standard normal double (mean 0, sd 1) by the Box–Muller transform; uses exactly two draws and
/// keeps no cached second value, so all the sampler's state is in `rng`.
double standard_normal(Rng& rng);

/// A uniform integer in [0, n) without modulo bias (rejection on 64-bit draws); n must be > 0.
std::uint64_t uniform_index(Rng& rng, std::uint64_t n);

/// Shuffles `values` in place by Fisher–Yates, with uniform_index as its only source of draws.
void shuffle(std::vector<std::size_t>& values, Rng& rng);

}  // namespace graspling

#pragma once
/// @file
/// The one uniform draw: every sampler in grasp turns generator output into
/// doubles through uniform01, so a seed gives the same numbers on every platform.

#include <random>

namespace grasp {

/// A double in [0, 1) from the top 53 bits of one draw of the generator:
/// (rng() >> 11) * 2^-53. The same on every platform, unlike
/// std::uniform_real_distribution, whose algorithm is implementation-defined.
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace grasp

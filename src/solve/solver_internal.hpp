#pragma once
// What the fast and the general force-distribution paths share
// (src/solve/force_distribution.cpp and src/solve/general.cpp).

#include "grasp/solve/force_distribution.hpp"

namespace grasp::detail {

// Relative thresholds for degenerate geometry, against the grasp's own size.
inline constexpr double kDegenerate = 1e-12;
// A finger counts as slipping only past this relative margin above mu, so that a
// finger the scaling put exactly on its cone (eq. 20) does not flip on rounding.
inline constexpr double kSlipMargin = 1e-9;

// tan(phi) from tangential and normal components; NaN when the finger would pull.
inline double friction_ratio(double tangential, double normal) {
  if (normal > 0.0) return tangential / normal;
  if (normal == 0.0 && tangential == 0.0) return 0.0;  // no force at all
  return kNaN;
}

// Solves any valid problem (every Method, Interaction and degenerate case) and
// fills every field of *out; the fast path's fallback. Same contract as
// solve_force_distribution.
void solve_general(const Contact* contacts, int n, const Wrench& load, const SolveOptions& options,
                   ForceDistribution* out);

}  // namespace grasp::detail

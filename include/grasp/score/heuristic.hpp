#pragma once
/// @file
/// The paper's grasp-posture heuristic (section 4): the best grip has normals
/// concurrent at the contact centroid and is symmetric about the load's wrench
/// axis (the centroid on the axis). Pure functions of the contacts and the solve.

#include <iosfwd>

#include <Eigen/Core>

#include "grasp/solve/force_distribution.hpp"

namespace grasp {

/// The heuristic's terms for one grasp.
struct HeuristicTerms {
  /// Largest angle between a contact's outward normal and the direction from the
  /// contact centroid to that contact; 0 when the normals meet at the centroid [deg].
  double normal_concurrency_deg{kNaN};
  /// Distance from the centroid to the wrench axis over the RMS distance of the
  /// contacts from the centroid; 0 when the grip is centred on the axis.
  double axis_offset{kNaN};
  /// Largest tan_phi_actual / mu over the fingers; NaN when a finger would pull.
  double worst_friction_ratio{kNaN};
  double max_finger_force{kNaN};  ///< largest |F_i| [N]
  /// Singular values of the grasp matrix G (6 x 3n; rows force and moment/L, L the
  /// RMS contact distance from the centroid, so both halves are in newtons).
  double grasp_matrix_min_singular_value{kNaN};
  double grasp_matrix_max_singular_value{kNaN};
};
std::ostream& operator<<(std::ostream& os, const HeuristicTerms& t);

/// Weights of the score's terms (any non-negative values, not all zero).
struct HeuristicWeights {
  double concurrency{0.3};  ///< 1 - angle/90 deg
  double axis{0.3};         ///< 1 / (1 + axis_offset)
  double friction{0.2};     ///< 1 - worst_friction_ratio (0 when it exceeds 1 or a finger pulls)
  double force{0.1};        ///< W / (W + max_finger_force), W the load's magnitude
  double isotropy{0.1};     ///< sigma_min / sigma_max of the grasp matrix
};

/// Computes the terms; `contacts` need true normals, and their mu (which may differ
/// from the mu the solve used) is the one friction is judged against.
HeuristicTerms heuristic_terms(const Contact* contacts, int n, const ForceDistribution& d);

/// Whether every finger holds: no finger pulls and worst_friction_ratio <= 1 (+1e-9).
bool holds(const HeuristicTerms& t);

/// The weighted mean m in [0, 1] of the terms above: the paper's posture heuristic,
/// which the planner's ranking uses within a tier (score/ranking.hpp). A term that
/// is undefined (no feasible paper solution: a finger pulls, the force is NaN)
/// scores 0.
double posture_score(const HeuristicTerms& t, const HeuristicWeights& w, double load_magnitude);

/// The paper-only score in [0, 1]: the weighted mean m of the terms above, mapped to
/// 0.5 + 0.5 m for a grasp that holds and 0.5 m for one that does not, so every
/// holding grasp ranks above every slipping one. `load_magnitude` is W [N].
double heuristic_score(const HeuristicTerms& t, const HeuristicWeights& w, double load_magnitude);

}  // namespace grasp

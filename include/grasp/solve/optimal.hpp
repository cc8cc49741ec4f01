#pragma once
/// @file
/// The optimal baseline: a linear program that minimises the largest normal force
/// over every force distribution that balances the load with each finger force
/// inside a linearised friction cone about the TRUE surface normal. Kumar &
/// Waldron (1989) compare their fast sub-optimal solver against this kind of LP.
///
/// Also the small LP behind Interaction::kLp: the interaction forces of eq. 16/20
/// that keep the largest interaction force smallest.
///
/// Conventions as in force_distribution.hpp: forces act ON the object, in the
/// object frame O; normals point OUT of the object; the load is the wrench the
/// fingers must apply together. Both solvers use GLPK and allocate.

#include <vector>

#include <Eigen/Core>

#include "grasp/solve/force_distribution.hpp"
#include "grasp/solve/wrench.hpp"

namespace grasp {

struct OptimalOptions {
  /// Number of edges m of each friction pyramid; must be >= 3.
  int pyramid_sides{8};
  /// Soft-finger contacts (Murray, Li & Sastry's model): besides its force, each
  /// finger may apply a torque tau_i about its normal with |tau_i| <= torsion *
  /// (normal force). Per newton of normal force [m], >= 0; 0 gives point contacts
  /// with friction. For a uniform pressure over a patch of radius a, the torsion is
  /// (2/3) mu a (soft_contact_torsion).
  double torsion{0.0};
  /// Also solve the circumscribed pyramid (the lower bracket); the planner skips it.
  bool circumscribed{true};
};

/// The torsion limit per newton of normal force of a circular contact patch of
/// radius `contact_radius` [m] under uniform pressure: (2/3) mu a [m].
inline double soft_contact_torsion(double mu, double contact_radius) {
  return 2.0 / 3.0 * mu * contact_radius;
}

/// One LP solve with one kind of friction pyramid.
struct OptimalSolution {
  bool feasible{false};
  double max_normal_force{kNaN};         ///< the LP optimum t [N]
  std::vector<Eigen::Vector3d> force_O;  ///< per contact, force on the object, frame O [N]
  std::vector<double> normal_force;      ///< -F_i . n_i, n_i the unit outward normal [N]
  /// Tangential over normal force with respect to the true normal; NaN when the
  /// normal force is <= 0.
  std::vector<double> tan_phi;
  /// Torque each finger applies about its outward unit normal [N m] (soft contacts;
  /// all 0 for point contacts). The moment on the object is torsion_i * n_i.
  std::vector<double> torsion;
};

/// Both linearisations of the friction cones, which bracket the true optimum.
struct OptimalResult {
  /// Pyramid inscribed in the cone (edges ON the cone): its forces satisfy the true
  /// cones, and its optimum is >= the true optimum.
  OptimalSolution inscribed;
  /// Pyramid circumscribed about the cone (faces tangent to it, edge slope
  /// mu / cos(pi/m)): its optimum is <= the true optimum.
  OptimalSolution circumscribed;
  int pyramid_sides{8};
};

/// Minimises the largest normal force over all force distributions that balance
/// `load` (sum F_i = force_O, sum p_i x F_i + tau_i n_i = load.moment_about(0),
/// tau_i = 0 unless options.torsion > 0) with each force
/// inside its friction pyramid about the true normal. Needs normals (any non-zero
/// length; they are normalised). Each force is F_i = sum_j lambda_ij v_ij with
/// lambda >= 0 and pyramid edges v_ij = -n_i + k (cos theta_j t1 + sin theta_j t2),
/// theta_j = 2 pi j / m, k = mu_i (inscribed) or mu_i / cos(pi/m) (circumscribed).
/// A zero load gives feasible solutions with all forces zero. An infeasible load
/// (e.g. two contacts and a moment about the line joining them) gives feasible = false
/// and the vectors filled with NaN.
/// @param contacts n contacts in the object frame O (positions [m], outward normals)
/// @param n        number of contacts, >= 1
/// @throws std::invalid_argument if a contact has no normal ("contacts[i].normal is
///         required by the LP solver ..."), a zero-length normal, a non-finite position,
///         mu not finite and > 0, a non-finite load, n < 1, pyramid_sides < 3, or a
///         torsion that is negative or not finite. With circumscribed = false, the
///         circumscribed solution is left empty (feasible = false).
OptimalResult solve_optimal_lp(const Contact* contacts, int n, const Wrench& load,
                               const OptimalOptions& options = {});

/// Convenience overload for a vector of contacts.
OptimalResult solve_optimal_lp(const std::vector<Contact>& contacts, const Wrench& load,
                               const OptimalOptions& options = {});

/// Minimises max_i F_I[i] subject to sum_i F_I[i] e_i = 0 (paper eq. 16) and
/// F_I[i] >= lower[i] (eq. 20).
/// @param e     n unit vectors e_i = (p_i - O)/|p_i - O| in the object frame
/// @param lower n lower bounds >= 0 [N]
/// @param F_I   output, n interaction magnitudes [N] (>= 0 means squeezing)
/// @return false when GLPK finds no optimum or the input is not finite, lower < 0
///         or n < 1; F_I is then left untouched.
bool min_max_interaction_lp(const Eigen::Vector3d* e, const double* lower, int n, double* F_I);

}  // namespace grasp

#pragma once
/// @file
/// Kumar & Waldron's fast sub-optimal force distribution (IEEE J. Robotics and
/// Automation 5(4), 1989): equilibrating forces (Method I, eq. 2-8; Method II,
/// eq. 9-12) plus interaction forces along the centroid directions (eq. 13-20).
///
/// Conventions (see ../shared/paper/NOTES.md): every force is a force exerted by a
/// finger ON the object; the load is the wrench the fingers must apply together;
/// normals point OUT of the object; tan(phi) is tangential over normal force.

#include <array>
#include <iosfwd>
#include <vector>

#include <Eigen/Core>

#include "grasp/solve/wrench.hpp"

namespace grasp {

/// Largest number of contacts the allocation-free solver takes.
inline constexpr int kMaxContacts = 16;
/// The magnitudes validate_problem takes: coordinates (contact positions, the load's
/// point) within +-kMaxCoordinate [m] of the origin, and the load's force and couple
/// components within +-kMaxLoad [N, N m]. Far beyond any grasp, and far from where
/// the arithmetic overflows; larger values are refused as out of range.
inline constexpr double kMaxCoordinate = 1e6;
inline constexpr double kMaxLoad = 1e12;
/// See Infeasibility::kNearSingular.
inline constexpr double kMaxForceRatio = 1e6;
/// A load whose force f and couple M about the centroid have f L <= kPureCoupleRatio
/// |M| (L the contacts' RMS distance from their centroid) is taken as a pure couple:
/// the force's axis would lie more than 1e10 grasp sizes away (pitch against span).
inline constexpr double kPureCoupleRatio = 1e-10;

/// One fingertip point contact, in the object frame O.
struct Contact {
  Eigen::Vector3d p_OC{kNaN, kNaN, kNaN};      ///< contact position [m]
  Eigen::Vector3d normal_O{kNaN, kNaN, kNaN};  ///< OUTWARD UNIT surface normal; NaN = unknown
  double mu{kNaN};                             ///< Coulomb friction coefficient, > 0

  bool has_normal() const { return !normal_O.array().isNaN().any(); }
};

/// How the equilibrating forces are found (paper section 2.2).
enum class Method {
  kI,   ///< eq. 2-8: zero interaction planar forces, then F_z from eq. 8
  kII,  ///< eq. 9-12: planar forces from the 5x2n system, decoupled F_z
};

/// How the interaction forces F_iI along e_i = (p_i - O)/|p_i - O| are chosen.
/// For n = 2, 3 and for non-coplanar n = 4 the solution space of eq. 16 is
/// one-dimensional, F_iI = s |p_i - O|, and every variant gives that answer.
enum class Interaction {
  kPaper,          ///< section 2.3: F_1I = 1, the rest by pseudo-inverse of eq. 16, then
                   ///< scaled; falls back to kCentroid when that vector is not all positive
  kCombinatorial,  ///< section 2.3: every nC(n-k) choice of fingers set to their eq. 20
                   ///< minimum, the rest by elimination; the smallest valid maximum wins
  kLp,             ///< minimise the largest F_iI over eq. 16 and eq. 20 (GLPK; allocates)
  kCentroid,       ///< F_iI = s |p_i - O| for every n (always admissible)
};

/// Why a problem has no force distribution.
enum class Infeasibility {
  kNone,
  kTwoContactMoment,   ///< n = 2: the load has a moment about the line joining the contacts
  kCollinearContacts,  ///< all contacts on one line: no moment about it can be resisted
  kContactAtCentroid,  ///< a contact coincides with the centroid: e_i is undefined
  kNotEquilibrated,    ///< any other load the contacts cannot balance
  /// A near-singular grasp: some finger's force would exceed kMaxForceRatio times
  /// the load's size |F| + |M|/L (M about the centroid, L the contacts' RMS distance
  /// from it), e.g. three fingers on one face of a box.
  kNearSingular,
};
/// A sentence a user can read, e.g. for JSON's "reason".
const char* describe(Infeasibility reason);
const char* to_string(Method m);
const char* to_string(Interaction i);

struct SolveOptions {
  Method method{Method::kI};
  Interaction interaction{Interaction::kPaper};
  /// Relative equilibrium residual above which the problem is reported infeasible.
  double feasibility_tolerance{1e-9};
  /// Compute the diagnostic fields: the equilibrium residual (residual_*), and per
  /// contact interaction_magnitude and normal_force_predicted. The fast path
  /// (Method I, n >= 3) balances the load by construction, so a caller that reports
  /// none of them (the planner) can skip them; they are then NaN. Two contacts, and
  /// the general path, always compute them (the residual decides feasibility).
  bool diagnostics{true};
};

/// The solved forces at one contact, all in the object frame O, forces on the object.
struct ContactForces {
  Eigen::Vector3d equilibrating_force_O{kNaN, kNaN, kNaN};  ///< [N]
  Eigen::Vector3d interaction_force_O{kNaN, kNaN, kNaN};    ///< -F_iI e_i [N]
  Eigen::Vector3d force_O{kNaN, kNaN, kNaN};                ///< their sum [N]
  /// F_iI >= 0 means squeezing [N]; NaN without SolveOptions::diagnostics (fast path)
  double interaction_magnitude{kNaN};
  /// Force component along -e_i [N]; NaN without SolveOptions::diagnostics (fast path)
  double normal_force_predicted{kNaN};
  double normal_force_actual{kNaN};  ///< along the inward true normal; NaN if no normal [N]
  double tan_phi_predicted{kNaN};    ///< NaN: the finger would have to pull
  double tan_phi_actual{kNaN};       ///< NaN: no normal given, or the finger would pull
  double mu{kNaN};
  /// Slips against the true normal: tan_phi_actual > mu (1 + 1e-9), or the finger
  /// would have to pull. False when no normal is given (check has_normal).
  bool slips{false};
  bool has_normal{false};
};

/// The full answer for one grasp.
struct ForceDistribution {
  bool feasible{false};
  Infeasibility reason{Infeasibility::kNotEquilibrated};
  int n{0};
  Eigen::Vector3d centroid_O{kNaN, kNaN, kNaN};  ///< contact centroid [m]
  /// The axis used for the body frame. For a pure couple it runs along the couple
  /// through the centroid; for a zero load it is all NaN and the forces are zero.
  WrenchAxis axis;
  Eigen::Matrix3d R_OB{Eigen::Matrix3d::Constant(kNaN)};  ///< body frame, Z_B along the axis
  double f{kNaN};                                         ///< |force| [N]
  double c{kNaN};                       ///< axis component of the moment about the centroid [N m]
  Eigen::Vector2d p_BA_xy{kNaN, kNaN};  ///< (x$, y$): where the axis meets X_B-Y_B [m]
  double scale{kNaN};                   ///< interaction scale s (kPaper / kCentroid: F_iI = s d_i)
  Interaction interaction_used{Interaction::kPaper};
  // NaN when SolveOptions::diagnostics was false on the fast path:
  double residual_force{kNaN};     ///< |sum F_i - force| [N]
  double residual_moment{kNaN};    ///< |sum (p_i - O) x F_i - M_O| [N m]
  double residual_relative{kNaN};  ///< (res_force + res_moment/L) / (|f| + |M_O|/L + sum |F_i|)
  std::array<ContactForces, kMaxContacts> contacts{};

  double max_normal_force_predicted() const;
  /// Largest normal force along the true normals; NaN if any contact lacks one.
  double max_normal_force_actual() const;
};
std::ostream& operator<<(std::ostream& os, const ForceDistribution& d);

/// Throws std::invalid_argument naming the offending field ("contacts[2].mu") when
/// the problem is malformed: n < 2 or > kMaxContacts, non-finite values, mu <= 0,
/// coincident contacts, a normal that is not of unit length (within 1e-6).
void validate_problem(const Contact* contacts, int n, const Wrench& load);

/// Solves one grasp. Allocation-free for every Interaction but kLp (and the
/// kCombinatorial / kPaper search for n > 4, which stays on the stack too).
/// Precondition: validate_problem passed. Never throws for valid input: a load the
/// contacts cannot carry comes back with feasible = false and the reason.
void solve_force_distribution(const Contact* contacts, int n, const Wrench& load,
                              const SolveOptions& options, ForceDistribution* out);

/// Convenience overload that validates first (throws std::invalid_argument).
ForceDistribution solve_force_distribution(const std::vector<Contact>& contacts, const Wrench& load,
                                           const SolveOptions& options = {});

}  // namespace grasp

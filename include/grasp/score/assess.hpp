#pragma once
/// @file
/// The refinement of one grasp, independent of the paper's solver: the least
/// largest normal force that applies the load inside the true friction cones (an
/// LP over inscribed pyramids, so its forces are inside the true cones), whether
/// the grasp holds within the hand's finger-force limit, its load capacity, force
/// closure and the Ferrari-Canny epsilon.

#include <Eigen/Core>

#include "grasp/score/quality.hpp"
#include "grasp/score/ranking.hpp"
#include "grasp/solve/optimal.hpp"

namespace grasp {

struct AssessOptions {
  double mu{0.5};                 ///< the true friction coefficient, > 0
  double safety_factor{1.0};      ///< the forces stay inside the cones of mu / safety_factor, >= 1
  double max_finger_force{20.0};  ///< the hand's normal-force limit per finger [N], > 0
  /// Soft-finger patch radius [m] (HandModel::contact_radius); 0 for point contacts.
  /// The torsion limit is soft_contact_torsion(mu', contact_radius) for the cone's mu'.
  double contact_radius{0.0};
  /// Sides of the LP's inscribed pyramids. 16 keeps the optimum within
  /// 1/cos(pi/16) = 1.02 of the true cones' (at worst; usually far closer).
  int lp_pyramid_sides{16};
  /// Sides of the pyramids for force closure and epsilon (at the true mu).
  int quality_pyramid_sides{8};
  /// Also compute epsilon (a 6-D hull: milliseconds); else only force closure
  /// (is_force_closure, an LP) and epsilon is left 0.
  bool with_epsilon{true};
  /// Epsilon's torques are divided by this [m], > 0 (the planner: half the
  /// diagonal of the object's bounding box).
  double torque_length{kNaN};
};

/// What the refinement found, with the forces to apply.
struct Refinement {
  GraspAssessment assessment;
  /// The least-largest-normal-force distribution inside the cones of mu/safety
  /// (inscribed pyramids); feasible = false when the load cannot be applied there.
  OptimalSolution applied;
};

/// Refines one grasp: contacts with positions [m] and outward normals (their mu
/// is ignored: options.mu is used), the load they must apply together, and the
/// reference point of the torques for epsilon (the centre of mass).
/// holds = applied.feasible and applied.max_normal_force <= max_finger_force;
/// capacity = max_finger_force / applied.max_normal_force (the LP is linear in the
/// load, so the grasp applies capacity times the load within the limit), 0 when
/// infeasible, +inf for a zero load.
/// @throws std::invalid_argument for bad options or contacts (see solve_optimal_lp
///   and grasp_quality).
Refinement assess_grasp(const Contact* contacts, int n, const Wrench& load,
                        const Eigen::Vector3d& p_Oref, const AssessOptions& options);

}  // namespace grasp

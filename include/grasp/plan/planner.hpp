#pragma once
/// @file
/// One mesh to ranked grasps: candidates, reachability, the paper's fast force
/// solve and posture heuristic over every candidate, then a refinement of the best
/// `refine` by posture (score/assess.hpp: forces inside the true cones, holds,
/// capacity, force closure, epsilon) and the final ranking (score/ranking.hpp).
/// No I/O here.

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/reach/hand.hpp"
#include "grasp/reach/hand_collision.hpp"
#include "grasp/sample/sampler.hpp"
#include "grasp/score/assess.hpp"
#include "grasp/score/heuristic.hpp"
#include "grasp/score/ranking.hpp"
#include "grasp/solve/force_distribution.hpp"
#include "grasp/surface/surface.hpp"

namespace grasp {

struct PlanOptions {
  SamplerOptions sampler;
  HeuristicWeights weights;  ///< the posture heuristic's terms
  RankingWeights ranking;    ///< the final score's terms within a tier
  SolveOptions solve;
  /// The solver scales the squeeze for mu / safety_factor (the paper's "desired"
  /// friction coefficient), while slipping is judged against the true mu: a margin
  /// for normals that are not quite concurrent. 1 reproduces the paper exactly.
  double safety_factor{1.25};
  int top{10};  ///< how many grasps to keep
  /// How many candidates, best posture first, the refinement takes (>= 1; at
  /// least `top` are taken). Only refined grasps are returned.
  int refine{100};
  /// Sides of the refinement LP's inscribed friction pyramids (>= 3).
  int lp_pyramid_sides{16};
  /// Sides of the pyramids of force closure and epsilon (>= 3). Epsilon's 6-D
  /// hull is computed for the returned grasps only; it costs about 0.2 ms per
  /// 3-finger point-contact grasp at 4 sides and several ms at 8 (BM_GraspQuality).
  int quality_pyramid_sides{4};
  int threads{0};  ///< 0: all hardware threads
};

/// The hand frame H of a grasp: origin at the contact centroid. For n >= 3, z_H is
/// the normal of the contacts' best-fit plane and x_H points at contact 0 within
/// it; for n = 2, y_H runs from contact 0 to contact 1 (the closing direction) and
/// z_H is perpendicular to it. z_H points away from the centre of mass (for a
/// centroid at the centre of mass: against gravity, i.e. along the load force);
/// the palm sits along +z_H.
struct HandPose {
  Eigen::Vector3d p_OH{kNaN, kNaN, kNaN};                   ///< [m]
  Eigen::Matrix3d R_OH{Eigen::Matrix3d::Constant(kNaN)};    ///< columns x_H, y_H, z_H
  Eigen::Quaterniond q_OH{Eigen::Quaterniond::Identity()};  ///< w >= 0
};

/// Where a robot puts the hand for a grasp, in the object frame O (the README's
/// "Frames"). The TCP frame T has its origin at the contact centroid, z_T along
/// the approach (into the object, = -z_H), y_T = y_H (for two fingers the closing
/// direction, contact 0 to contact 1) and x_T = -x_H. The flange frame F has T's
/// orientation, its origin tcp_to_flange back along -z_T (behind the palm).
struct GraspFrames {
  HandPose tcp;
  HandPose flange;
  Eigen::Vector3d approach_O{kNaN, kNaN, kNaN};  ///< unit: the way the hand moves in (z_T)
  double pregrasp_distance{kNaN};                ///< [m]
  /// The TCP before closing: pregrasp_distance back along the approach [m].
  Eigen::Vector3d pregrasp_tcp_O{kNaN, kNaN, kNaN};
  Eigen::Vector3d pregrasp_flange_O{kNaN, kNaN, kNaN};  ///< [m]
  double retreat_distance{kNaN};                        ///< [m]
  /// Unit: along the load force (lifting a held object against gravity), or back
  /// out along -approach when the load has no force.
  Eigen::Vector3d retreat_direction_O{kNaN, kNaN, kNaN};
  /// Two fingers: the jaw opening at the grasp (the contacts' distance) and at the
  /// pre-grasp (plus the margin per side, capped at the aperture) [m]; else NaN.
  double opening{kNaN};
  double pregrasp_opening{kNaN};
};

/// A kinematic hand's grasp (HandModel::kinematic): the palm pose and joint values
/// that put each fingertip on its contact, and the joint efforts of the forces.
struct KinematicGrasp {
  bool valid{false};
  Eigen::Isometry3d X_OR{Eigen::Isometry3d::Identity()};  ///< the URDF root link in O
  Eigen::VectorXd q;           ///< per degree of freedom, at the grasp
  Eigen::VectorXd q_pregrasp;  ///< per degree of freedom, opened
  std::array<int, kMaxFingers> finger{};  ///< the hand finger on each contact
  /// Each contact's normal-force limit from its finger's joint efforts [N].
  std::array<double, kMaxFingers> force_limit{};
  Eigen::VectorXd effort;  ///< per URDF joint at the forces to apply [N m or N]
  int limiting_joint{-1};  ///< the joint nearest its effort limit
  double effort_ratio{kNaN};  ///< |effort| / limit of that joint
};

struct PlannedGrasp {
  int candidate{-1};  ///< index in the candidate list (the tie-break of the ranking)
  Strategy strategy{Strategy::kRandom};
  int n{0};
  std::array<FingerPlacement, kMaxFingers> fingers{};
  ForceDistribution forces;  ///< the paper's solution at mu / safety_factor
  HeuristicTerms terms;
  double posture{0.0};  ///< posture_score of the terms, in [0, 1]
  GraspAssessment assessment;
  /// The forces to apply: the least largest normal force inside the cones of
  /// mu / safety_factor (feasible = false when there is none).
  OptimalSolution applied;
  /// The paper's largest normal force over applied's; NaN unless both are feasible.
  double suboptimality{kNaN};
  double score{0.0};  ///< ranking_score: tier first, in [0, 1]
  HandPose pose;
  GraspFrames frames;  ///< set for the returned grasps
  KinematicGrasp kinematic;  ///< kinematic hands only

  /// Whether force_to_apply is the refinement's optimum (else the paper's forces).
  bool applies_optimal() const { return applied.feasible; }
  /// The force finger i applies to the object [N], frame O: the refinement's
  /// optimum when it found one, else the paper's solution.
  Eigen::Vector3d force_to_apply(int i) const {
    return applies_optimal() ? applied.force_O[i] : forces.contacts[i].force_O;
  }
  /// The torque finger i applies about its outward normal [N m] (soft fingers).
  double torsion_to_apply(int i) const { return applies_optimal() ? applied.torsion[i] : 0.0; }
};

struct PlanStats {
  int candidates{0};
  std::array<int, kRejectionCount> rejected{};  ///< by Rejection (index 0 unused)
  int infeasible{0};                            ///< the paper's solver found no force distribution
  int solved{0};                                ///< reachable and solved by the paper's solver
  int paper_slip_free{0};  ///< solved, and no finger of the paper's solution slips or pulls
  int refined{0};          ///< assessed by the refinement
  int holding{0};          ///< refined and holds (GraspAssessment::holds)
  SamplerStats sampler;
  double seconds_sampling{0};
  double seconds_reachability{0};  ///< summed over threads
  double seconds_solve{0};         ///< summed over threads
  double seconds_scoring{0};       ///< summed over threads
  double seconds_refine{0};        ///< summed over threads
  int threads{1};
};

struct PlanResult {
  std::vector<PlannedGrasp> grasps;  ///< best first
  PlanStats stats;
};

/// The pose with position p_O and rotation R_O, its quaternion normalised with w >= 0.
HandPose make_pose(const Eigen::Vector3d& p_O, const Eigen::Matrix3d& R_O);

/// Sets the pre-grasp (pregrasp_distance back along the approach) and the retreat
/// (along the load force, or back out without one) of frames whose tcp, flange and
/// approach_O are set.
void add_pregrasp_and_retreat(double pregrasp_distance, double retreat_distance, const Wrench& load,
                              GraspFrames* frames);

/// The hand frame for contacts with a given centre of mass and load.
HandPose hand_pose(const FingerPlacement* fingers, int n, const Eigen::Vector3d& p_Ocom,
                   const Wrench& load);

/// The TCP, flange, pre-grasp and retreat of a grasp whose hand frame is `pose`.
GraspFrames grasp_frames(const HandPose& pose, const FingerPlacement* fingers, int n,
                         const HandModel& hand, const Wrench& load);

/// Plans grasps with reach.hand()'s finger-force limit and contact model. The
/// result is the same for every thread count.
/// A kinematic hand (reach.hand().kinematic) needs `collision`, its links against
/// the object.
PlanResult plan_grasps(const Surface& surface, const Reachability& reach, const Wrench& load,
                       const Eigen::Vector3d& p_Ocom, const PlanOptions& options,
                       const HandCollision* collision = nullptr);

}  // namespace grasp

#pragma once
/// @file
/// The final ranking of refined grasps: tiers first (holds, then force closure),
/// then a score from the paper's posture heuristic, the Ferrari-Canny epsilon and
/// the force the grasp needs.

#include <iosfwd>

#include "grasp/solve/wrench.hpp"

namespace grasp {

/// What the refinement found for one grasp.
struct GraspAssessment {
  /// A force distribution applies the load inside every finger's cone of
  /// mu / safety_factor (about the true normal) with no normal force above the
  /// hand's max_finger_force.
  bool holds{false};
  bool force_closure{false};
  double epsilon{0.0};  ///< Ferrari-Canny L1 [N/N], 0 unless force closure
  double max_normal_force{
      kNaN};  ///< the least largest normal force that applies the load [N]; NaN if none
  /// The largest multiple of the load the grasp applies within max_finger_force:
  /// max_finger_force / max_normal_force. 0 when no distribution exists.
  double capacity{0.0};
};
std::ostream& operator<<(std::ostream& os, const GraspAssessment& a);

/// Weights of the score's terms within a tier (non-negative, not all zero).
struct RankingWeights {
  double posture{0.2};  ///< the paper's heuristic: the weighted mean of HeuristicWeights' terms
  double epsilon{0.4};  ///< epsilon / (epsilon + 0.05)
  /// t_ref / max_normal_force, t_ref the least max_normal_force among the grasps
  /// ranked together (the planner: every refined grasp), so the grasp that needs
  /// the least squeeze, i.e. has the largest capacity, scores 1.
  double force{0.4};
};

/// 2 for a grasp that holds, plus 1 for force closure.
int tier(const GraspAssessment& a);

/// The score in [0, 1]: (tier + s) / 4, with s the weighted mean of the terms of
/// RankingWeights, so that sorting by score sorts by tier first. `posture` in
/// [0, 1]; `force_reference` t_ref > 0 [N] (see RankingWeights::force).
double ranking_score(const GraspAssessment& a, double posture, const RankingWeights& w,
                     double force_reference);

}  // namespace grasp

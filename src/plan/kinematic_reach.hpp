#pragma once
// The planner's steps for a kinematic hand (HandModel::kinematic): inverse
// kinematics onto a candidate's contacts, the pre-grasp posture, the FCL checks,
// the per-finger force limits and joint efforts, and the frames a robot needs.

#include <cstdint>
#include <vector>

#include "grasp/plan/planner.hpp"

namespace grasp {

/// Two flat pads close along one line, so they lie flat only on faces square to
/// it: contact 1 becomes the first surface point the closing line along contact
/// 0's normal meets, with its normal there. False when that line meets nothing.
/// (Sphere fingertips keep the sampled contacts.)
bool snap_jaw_contacts(const KinematicHand& hand, const Surface& surface, PlannedGrasp* g);

/// A candidate the hand made itself (Strategy::kClosing): the contacts where its
/// fingertips came to rest, finger k on contact k, and the palm pose and posture
/// that put them there (the inverse kinematics starts from it).
struct ClosingCandidate {
  CandidateSet set;
  Eigen::Isometry3d X_OR{Eigen::Isometry3d::Identity()};
  Eigen::VectorXd q;
};

/// Whether the hand can make closing candidates: 3 or more fingers, each closing
/// through joints of its own (the joints that differ between the open and closed
/// postures; the others, a spread say, are drawn at random per candidate).
bool can_close(const KinematicHand& hand);

/// Up to `count` closing candidates, from at most 2 * count attempts: a surface point and
/// its normal; the approach along the inward normal tilted by up to 20 degrees; the
/// TCP 20-60 % of the object's thickness along the approach beyond the point; a
/// random roll and random values of the joints that do not close; then each finger
/// closes from the open towards the closed posture until its tip is `clearance`
/// off the surface (conservative advancement along the tip's path, then bisection). An attempt
/// where a finger closes on nothing gives no candidate. Attempt i draws from its
/// own stream of `seed`, so the result is the same at any thread count.
std::vector<ClosingCandidate> closing_candidates(const KinematicHand& hand, const Surface& surface,
                                                 int count, std::uint64_t seed, int threads,
                                                 int* attempts);

/// reach_contacts from a closing candidate's own posture, finger k on contact k.
Rejection reach_from(const KinematicHand& hand, const ClosingCandidate& start, PlannedGrasp* g);

/// Puts the hand's fingertips on g's contacts: tries the finger-to-contact
/// assignments in the cyclic order of both around the approach (both directions),
/// starting from the TCP on the contact centroid along `tcp_guess`, and keeps the
/// first posture within the limits whose tips face their surface normals.
/// kUnreachable or kTipMisaligned when there is none; fills g->kinematic.
Rejection reach_contacts(const KinematicHand& hand, const HandPose& tcp_guess, PlannedGrasp* g);

/// The pre-grasp posture (opened until every fingertip is pregrasp_opening_margin
/// off its contact, or fully open) and the FCL checks of HandCollision::check_grasp.
Rejection check_links(const KinematicHand& hand, const HandCollision& collision, PlannedGrasp* g);

/// The normal-force limit of every contact from its finger's joints.
void add_force_limits(const KinematicHand& hand, PlannedGrasp* g);

/// The joint efforts of the forces to apply, and the joint nearest its limit.
void add_efforts(const KinematicHand& hand, PlannedGrasp* g);

/// The TCP and flange from the hand's posture (TCP z along the approach).
GraspFrames kinematic_frames(const KinematicHand& hand, const PlannedGrasp& g, const Wrench& load);

}  // namespace grasp

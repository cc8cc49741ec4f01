#pragma once
/// @file
/// The hand model and the reachability checks of a fingertip placement, made on
/// the object's Surface (grasp/surface/surface.hpp). Hand files are read and
/// written by io/hand_json.hpp.
///
/// Geometry of a placement (all in the object frame O, metres). For finger i with
/// contact p_i, outward unit normal n_i and unit approach a_i (away from the object):
///  - the finger is a capsule of radius r = finger_radius whose tip-sphere centre is
///    c_i = p_i + (r + clearance) n_i, so the tip clears its own contact by
///    `clearance` (a tip that merely touches the surface at its contact is not a
///    collision), and whose axis runs from c_i to c_i + finger_length a_i;
///  - the palm (if has_palm) is a solid cylinder (disc) of radius palm_radius and
///    height palm_thickness, axis palm_axis_O, centred at
///    centroid(p_i) + palm_offset * palm_axis_O.
/// The fingers are not checked against the palm (they are attached to it).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "grasp/mesh/mesh.hpp"
#include "grasp/reach/kinematic_hand.hpp"
#include "grasp/surface/surface.hpp"

namespace grasp {

/// A hand: n identical capsule fingers, an aperture, and an optional palm disc (see
/// the file comment for the geometry). Hand files use these member names.
struct HandModel {
  std::string name{"custom"};
  int min_fingers{2};           ///< 2..5
  int max_fingers{5};           ///< min_fingers..5
  double finger_radius{0.008};  ///< capsule radius [m], > 0
  double finger_length{0.08};   ///< [m], tip-sphere centre to the finger's base-sphere centre, > 0
  double aperture{0.15};        ///< largest allowed distance between two contacts [m], > 0
  /// Offset of the tip sphere off its contact along the normal [m], in
  /// (0, finger_radius]: a tolerance so that the tip touching its own contact is not
  /// reported as a collision. Anything else within `clearance` of the tip is missed.
  double clearance{0.0005};
  bool has_palm{false};
  double palm_radius{0.04};     ///< [m], > 0
  double palm_thickness{0.01};  ///< [m], > 0
  /// Palm disc centre = contact centroid + palm_offset * palm axis (the hand frame's z) [m], > 0.
  double palm_offset{0.09};
  /// The largest normal (squeezing) force one finger can apply [N], > 0. A grasp
  /// holds only if its least largest normal force is within it.
  double max_finger_force{20.0};
  /// Radius of the fingertip's contact patch [m], in [0, finger_radius]. Above 0 the
  /// contacts are soft fingers: each can also resist a torque about its normal of
  /// up to (2/3) mu contact_radius times its normal force. 0: point contacts.
  double contact_radius{0.0};

  // The frame contract (what a robot needs to execute a grasp; see the README's
  // "Frames"): the tool centre point (TCP) is the contact centroid, its z axis the
  // approach direction, into the object; the flange (the robot's mounting face) is
  // behind it along the approach.
  /// Distance from the TCP back to the flange along the approach [m], > 0. Hand
  /// files without it get the back face of the palm: palm_offset + palm_thickness / 2.
  double tcp_to_flange{0.095};
  /// How far back along the approach the TCP waits, opened, before it closes [m], >= 0.
  double pregrasp_distance{0.05};
  /// How far the hand lifts the object after closing, against the load [m], >= 0.
  double retreat_distance{0.05};
  /// Two fingers: how much wider than the contacts' distance each jaw opens at the
  /// pre-grasp, per side [m], >= 0 (the opening is capped at the aperture).
  double pregrasp_opening_margin{0.01};
  /// A real hand (a URDF and its grasp description, io/urdf_hand.hpp): planning
  /// puts its fingertips on the contacts by inverse kinematics and checks every link
  /// with FCL instead of the capsules above; the fields above are then derived from
  /// it (hand_model_of). Null for the parametric fingertip model.
  std::shared_ptr<const KinematicHand> kinematic;
};

/// The HandModel of a kinematic hand: one finger per URDF finger, the fingertip
/// radius (sphere) or half the pad's smaller side as finger_radius, the TCP-flange
/// distance, the description's clearance, distances and contact radius, and as
/// max_finger_force the smallest fingertip normal force any finger can apply at
/// the mid posture within its joints' efforts (planning uses each grasp's own).
HandModel hand_model_of(std::shared_ptr<const KinematicHand> hand);

/// The shipped presets (also in hands/NAME.json, same values):
///  - "three-finger": 3..5 fingers, r 0.008, length 0.08, aperture 0.15, palm
///    radius 0.04, thickness 0.01, offset 0.11, max_finger_force 40 N, point
///    contacts (contact_radius 0);
///  - "parallel-jaw": 2 fingers, r 0.006, length 0.05, aperture 0.085, palm radius
///    0.03, thickness 0.01, offset 0.07, max_finger_force 70 N, soft pads
///    (contact_radius 0.005).
/// Both keep clearance 0.0005; tcp_to_flange is the back face of the palm (0.115 and
/// 0.075), pregrasp_distance and retreat_distance 0.05, pregrasp_opening_margin
/// 0.01. @throws std::invalid_argument for other names, listing the presets.
HandModel hand_preset(const std::string& name);
/// Names of the shipped presets.
std::vector<std::string> hand_preset_names();
/// Checks every field (positive lengths, 2 <= min_fingers <= max_fingers <= 5,
/// 0 < clearance <= finger_radius, max_finger_force > 0, 0 <= contact_radius <=
/// finger_radius, tcp_to_flange > 0, the pre-grasp and retreat distances and the
/// opening margin >= 0, a non-empty name).
/// @throws std::invalid_argument "SOURCE: field: what is wrong, how to fix".
void validate_hand(const HandModel& hand, const std::string& source);
/// Why a placement was rejected.
enum class Rejection {
  kNone,
  kOutOfSpan,         ///< two contacts farther apart than the aperture
  kFingerHitsObject,  ///< a finger capsule meets the object
  kFingersCollide,    ///< two finger capsules intersect
  kPalmHitsObject,    ///< the palm disc meets the object (or lies inside it)
  /// The fingertip sphere, touching its contact (centre p + r n), cuts into the
  /// object elsewhere by more than 5% of the clearance: a concave spot too tight
  /// for the fingertip, which would touch somewhere else first.
  kTipCutsSurface,
  /// Kinematic hands: no palm pose and posture within the joint limits puts every
  /// fingertip on its contact.
  kUnreachable,
  /// A fingertip reaches its contact, but its pad or tip faces the surface more
  /// than its max_angle off.
  kTipMisaligned,
  kLinkHitsObject,      ///< a link cuts into the object at the grasp posture
  kPregraspHitsObject,  ///< a link meets the object at the pre-grasp posture
  kApproachHitsObject,  ///< a link meets the object on the approach to the grasp
  kClosingHitsObject,   ///< a link meets the object while the fingers close
};
inline constexpr int kRejectionCount = 12;
/// "none", "out_of_span", "finger_hits_object", "fingers_collide", "palm_hits_object",
/// "tip_cuts_surface", "unreachable", "tip_misaligned", "link_hits_object",
/// "pregrasp_hits_object", "approach_hits_object", "closing_hits_object".
const char* to_string(Rejection r);

/// One finger's placement, in the object frame.
struct FingerPlacement {
  Eigen::Vector3d p_OC{0.0, 0.0, 0.0};        ///< contact point [m]
  Eigen::Vector3d normal_O{0.0, 0.0, 1.0};    ///< outward unit surface normal
  Eigen::Vector3d approach_O{0.0, 0.0, 1.0};  ///< unit, finger axis direction away from the object
};

/// Checks placements against one object with one hand, on the object's Surface
/// (its one face tree: no index of its own; check() is const and safe to call from
/// several threads at once).
///
/// The tests are exact up to rounding, on the surface's non-degenerate triangles: a
/// finger meets the object when some triangle is closer than finger_radius to its
/// axis segment; the palm when some triangle comes inside its cylinder, or when its
/// centre lies inside the closed surface (Surface::contains: a palm wholly inside the
/// solid crosses no triangle). A finger always has its tip outside the object, so a
/// finger that enters the solid crosses the surface and is found.
class Reachability {
 public:
  /// Checks against `surface`, which must outlive this object.
  /// @throws std::invalid_argument for a hand validate_hand rejects.
  Reachability(const Surface& surface, const HandModel& hand);
  /// Builds a Surface of its own from the mesh.
  /// @throws std::invalid_argument for a mesh without triangles, bad vertex indices
  /// or non-finite vertices, or a hand validate_hand rejects.
  Reachability(const TriangleMesh& mesh, const HandModel& hand);
  ~Reachability();
  Reachability(const Reachability&) = delete;
  Reachability& operator=(const Reachability&) = delete;

  /// The first failed check, in the order: (1) span (largest pairwise contact
  /// distance <= aperture), (2) each finger capsule vs the object, (3) every pair of
  /// finger capsules (exact segment distance < 2 r), (4) the palm vs the object (only
  /// if has_palm); kNone when the hand can take this grasp. check_tips (below) is
  /// the fifth check.
  /// `palm_axis_O` is the unit hand-frame z (from the contacts towards the palm); it
  /// is unused without a palm. Directions are normalized here.
  /// @throws std::invalid_argument if n is outside [min_fingers, max_fingers],
  ///   fingers is null, or a direction is zero or non-finite.
  Rejection check(const FingerPlacement* fingers, int n, const Eigen::Vector3d& palm_axis_O) const;

  /// Smallest distance from any finger capsule (tip sphere included, placed as in
  /// check()) to the object mesh [m]; 0 when one touches or penetrates, never
  /// negative. A finger touching nothing but its own contact gives about
  /// `clearance`. @throws std::invalid_argument as check() does, for any n >= 1.
  double finger_clearance(const FingerPlacement* fingers, int n) const;

  const HandModel& hand() const { return hand_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  HandModel hand_;
};

/// The fifth check: kTipCutsSurface when some fingertip sphere placed touching its
/// contact (centre c = p + r n) comes closer to the surface than r less 5 % of the
/// clearance, i.e. cuts into the object beside its contact; else kNone. One
/// closest-point query per finger on the surface's AABB tree (microseconds).
/// @throws std::invalid_argument for a null `fingers` or a zero or non-finite normal.
Rejection check_tips(const Surface& surface, const HandModel& hand, const FingerPlacement* fingers,
                     int n);

}  // namespace grasp

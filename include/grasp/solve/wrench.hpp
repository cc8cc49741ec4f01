#pragma once
/// @file
/// The task load as a wrench, and its screw axis (the paper's body frame about that
/// axis is frame_with_z, in grasp/common/frames.hpp).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <iosfwd>

#include "grasp/common/math.hpp"

namespace grasp {

/// The wrench the fingers must apply to the object, in the object frame O:
/// a force `force_O` [N] whose line of action passes through `p_OP` [m],
/// plus a free couple `couple_O` [N m]. For a held object this is minus its weight,
/// acting through the centre of mass.
struct Wrench {
  Eigen::Vector3d force_O{kNaN, kNaN, kNaN};  ///< [N]
  Eigen::Vector3d p_OP{0.0, 0.0, 0.0};        ///< point of application [m]
  Eigen::Vector3d couple_O{0.0, 0.0, 0.0};    ///< free couple [N m]

  /// Moment of the wrench about the point p_OQ [N m].
  Eigen::Vector3d moment_about(const Eigen::Vector3d& p_OQ) const {
    return (p_OP - p_OQ).cross(force_O) + couple_O;
  }
  friend bool operator==(const Wrench& a, const Wrench& b) {
    return a.force_O == b.force_O && a.p_OP == b.p_OP && a.couple_O == b.couple_O;
  }
};
std::ostream& operator<<(std::ostream& os, const Wrench& w);

/// What kind of screw a wrench is.
enum class WrenchKind {
  kScrew,       ///< non-zero force: a finite-pitch axis
  kPureCouple,  ///< zero force, non-zero couple: the axis direction is the couple's
  kZero,        ///< no load at all
};

/// The screw axis of a wrench (Hunt's dyname), in the object frame.
/// For a pure couple the direction is the couple's, the pitch is infinite and
/// the point is left NaN (the solver places the axis through the contact centroid).
/// For a zero wrench everything but `kind` is NaN.
struct WrenchAxis {
  WrenchKind kind{WrenchKind::kZero};
  Eigen::Vector3d direction_O{kNaN, kNaN, kNaN};  ///< unit vector
  Eigen::Vector3d p_OA{kNaN, kNaN, kNaN};         ///< axis point nearest the origin [m]
  double pitch{kNaN};                             ///< [m]; +inf for a pure couple
};

/// Computes the wrench axis: u = F/|F|, h = F.M_O/|F|^2, point F x M_O/|F|^2.
WrenchAxis wrench_axis(const Wrench& w);

}  // namespace grasp

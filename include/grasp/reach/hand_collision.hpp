#pragma once
/// @file
/// Every link of a kinematic hand against the object, and the fingers against
/// each other, with FCL (src/reach/hand_collision.cpp only): one BVH for the
/// object, built once, and one FCL shape per URDF collision shape. The checks of a
/// grasp: the grasp posture, the pre-grasp posture, the straight approach between
/// them and the closing of the fingers, each path in steps no longer than `step`.

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/mesh/mesh.hpp"
#include "grasp/reach/hand.hpp"
#include "grasp/reach/kinematic_hand.hpp"

namespace grasp {

/// A hand posture in the object frame.
struct HandPostureO {
  Eigen::Isometry3d X_OR{Eigen::Isometry3d::Identity()};  ///< the root link's pose
  Eigen::VectorXd q;                                      ///< per degree of freedom
};

class HandCollision {
 public:
  /// `object` is copied into FCL's BVH; the hand must outlive this object.
  HandCollision(const TriangleMesh& object, const KinematicHand& hand);
  ~HandCollision();
  HandCollision(const HandCollision&) = delete;
  HandCollision& operator=(const HandCollision&) = delete;

  /// The first link (by index) whose shapes meet the object, or -1.
  int link_hitting_object(const HandPostureO& posture) const;
  /// Whether two links of different fingers meet.
  bool fingers_collide(const HandPostureO& posture) const;
  /// The grasp's checks in order: fingers, grasp posture, pre-grasp posture, the
  /// approach (the pre-grasp posture moved along `approach_O` by `distance` to the
  /// grasp pose), then the closing (pre-grasp to grasp posture at the grasp pose,
  /// interpolated in the joints). Paths in steps of at most `step` [m] for every
  /// fingertip. Returns the first failure: kFingersCollide, kLinkHitsObject,
  /// kPregraspHitsObject, kApproachHitsObject, kClosingHitsObject, else kNone;
  /// `link` receives the link that hit (or -1).
  Rejection check_grasp(const HandPostureO& grasp, const Eigen::VectorXd& q_pregrasp,
                      const Eigen::Vector3d& approach_O, double distance, double step,
                      int* link = nullptr) const;
  /// The least distance from any link to the object [m] (0 when one touches).
  double object_distance(const HandPostureO& posture) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace grasp

#pragma once
/// @file
/// A kinematic hand: the links, joints and collision shapes of a URDF, with the
/// grasp description that names its palm, TCP, flange, fingers and fingertips
/// (io/urdf_hand.hpp reads both). Forward kinematics, fingertip Jacobians and the
/// whole-hand inverse kinematics that puts every fingertip on its contact.
///
/// Frames: R is the URDF's root link, L a link, O the object. A posture is a palm
/// pose X_OR and one value per degree of freedom (an independent joint; mimic
/// joints follow their master: q_joint = multiplier q_master + offset), in the
/// URDF's units (radians, metres).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/common/math.hpp"
#include "grasp/mesh/mesh.hpp"

namespace grasp {

/// One collision shape of a link, in the link frame.
struct LinkShape {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind{Kind::kBox};
  Eigen::Isometry3d X_LS{Eigen::Isometry3d::Identity()};  ///< the shape's frame in its link's
  Eigen::Vector3d size{kNaN, kNaN, kNaN};  ///< box: full side lengths [m]; mesh: scale
  double radius{kNaN};                     ///< cylinder and sphere [m]
  double length{kNaN};                     ///< cylinder, along the shape's z [m]
  std::shared_ptr<const TriangleMesh> mesh;  ///< kMesh: vertices in the shape frame, scaled [m]
  std::string mesh_file;                     ///< kMesh: the resolved file
};

struct HandLink {
  std::string name;
  int parent_joint{-1};  ///< -1 for the root
  int finger{-1};        ///< the finger whose chain holds it, -1 for palm links
  std::vector<LinkShape> shapes;
};

enum class JointType { kFixed, kRevolute, kPrismatic };

struct HandJoint {
  std::string name;
  JointType type{JointType::kFixed};
  int parent_link{-1};
  int child_link{-1};
  Eigen::Isometry3d X_PJ{Eigen::Isometry3d::Identity()};  ///< joint frame in the parent link's
  Eigen::Vector3d axis_J{0.0, 0.0, 1.0};                   ///< unit, in the joint frame
  double lower{kNaN}, upper{kNaN};  ///< [rad] or [m]
  double effort{kNaN};              ///< [N m] or [N]
  int dof{-1};                      ///< the degree of freedom that drives it; -1 when fixed
  double multiplier{1.0};           ///< q = multiplier q[dof] + offset
  double offset{0.0};
  bool mimic{false};  ///< driven by another joint (URDF <mimic>)
};

/// The part of a fingertip that touches the object, in the tip link's frame.
struct FingertipGeometry {
  enum class Kind { kSphere, kPad };
  Kind kind{Kind::kSphere};
  /// Sphere: its centre; pad: the centre of its contact face [m].
  Eigen::Vector3d center_L{kNaN, kNaN, kNaN};
  /// Unit: the way the contact face looks (towards the object).
  Eigen::Vector3d normal_L{kNaN, kNaN, kNaN};
  double radius{0.0};                       ///< sphere [m]
  Eigen::Vector2d pad_size{0.0, 0.0};       ///< pad: width and height of its face [m]
  double max_angle{kNaN};  ///< how far the surface normal may be from opposing normal_L [rad]
};

struct KinematicFinger {
  std::string name;
  int base_link{-1};
  int tip_link{-1};
  std::vector<int> joints;  ///< the chain's moving joints, base to tip
  FingertipGeometry tip;
};

/// A hand as planning reads it: built and checked once (io/urdf_hand.hpp), then
/// immutable.
struct KinematicHand {
  std::string name;
  std::string urdf_path;    ///< as resolved
  std::string urdf_sha256;  ///< of the URDF's bytes
  std::string description_path;
  std::vector<HandLink> links;    ///< links[0] is the root; a parent comes before its children
  std::vector<HandJoint> joints;  ///< ordered so that a joint's parent link is already placed
  std::vector<int> dof_joint;     ///< per degree of freedom: its (master) joint
  int palm_link{0};
  Eigen::Isometry3d X_RT{Eigen::Isometry3d::Identity()};  ///< TCP in the root frame, z = approach
  Eigen::Isometry3d X_RF{Eigen::Isometry3d::Identity()};  ///< flange in the root frame
  std::vector<KinematicFinger> fingers;
  Eigen::VectorXd q_open;    ///< per dof
  Eigen::VectorXd q_closed;  ///< per dof
  double clearance{0.0003};  ///< fingertip stand-off from its contact [m]
  double pregrasp_distance{0.05};
  double retreat_distance{0.05};
  double pregrasp_opening_margin{0.01};  ///< how far each fingertip backs off at the pre-grasp [m]
  /// Soft-contact patch radius of the fingertips [m] (0: point contacts).
  double contact_radius{0.0};

  int dofs() const { return static_cast<int>(dof_joint.size()); }
  int link_index(const std::string& name) const;  ///< -1 when absent
  /// Every degree of freedom's lower and upper limit.
  Eigen::VectorXd lower() const;
  Eigen::VectorXd upper() const;
};

/// Every joint's value for the degrees of freedom q (mimic joints follow).
Eigen::VectorXd joint_values(const KinematicHand& hand, const Eigen::VectorXd& q);

/// The pose of every link in the root frame, X_RL[link], for posture q.
void forward_kinematics(const KinematicHand& hand, const Eigen::VectorXd& q,
                        std::vector<Eigen::Isometry3d>* X_RL);

/// Every collision shape of the hand at posture q with the root at X_OR: pairs of
/// (link, shape index) with the shape frame's pose X_OS, links in order.
struct PlacedShape {
  int link{-1};
  int shape{-1};  ///< index into hand.links[link].shapes
  Eigen::Isometry3d X_OS{Eigen::Isometry3d::Identity()};
};
std::vector<PlacedShape> placed_shapes(const KinematicHand& hand, const Eigen::Isometry3d& X_OR,
                                       const Eigen::VectorXd& q);

/// The degrees of freedom from every moving joint's value by name (as a plan's
/// grasp.joints lists them): each dof takes its master joint's value.
/// @throws std::invalid_argument naming a master joint that `names` lacks.
Eigen::VectorXd dofs_from_joint_values(const KinematicHand& hand,
                                       const std::vector<std::string>& names,
                                       const std::vector<double>& values);

/// Where finger f's tip reference point (sphere centre or pad face centre) is in
/// the root frame, its contact normal there, and d p / d q (3 x dofs).
struct FingertipState {
  Eigen::Vector3d p_R{kNaN, kNaN, kNaN};
  Eigen::Vector3d normal_R{kNaN, kNaN, kNaN};
  Eigen::MatrixXd J;  ///< 3 x dofs [m/rad or m/m]
};
FingertipState fingertip_state(const KinematicHand& hand, const std::vector<Eigen::Isometry3d>& X_RL,
                               int finger);

/// The largest force finger f's tip can push along unit direction d_R (root
/// frame) within its chain's joint efforts: min over the joints j of
/// effort_j / |c_j . d_R|, c_j the joint's column of the tip's Jacobian (tau = J^T f);
/// +inf when no joint resists that direction.
double finger_force_limit(const KinematicHand& hand, const std::vector<Eigen::Isometry3d>& X_RL,
                          int finger, const Eigen::Vector3d& d_R);

/// Adds to tau (one entry per URDF joint, hand.joints' order) the torques or forces
/// finger f's chain needs for its tip to apply force F_R (root frame): tau_j = c_j . F_R.
void add_finger_efforts(const KinematicHand& hand, const std::vector<Eigen::Isometry3d>& X_RL,
                        int finger, const Eigen::Vector3d& F_R, Eigen::VectorXd* tau);

/// Where finger f's tip reference point must be to touch contact p_O with outward
/// normal n_O, the hand's clearance off the surface.
Eigen::Vector3d fingertip_target(const KinematicHand& hand, int finger, const Eigen::Vector3d& p_O,
                                 const Eigen::Vector3d& n_O);

/// The inverse kinematics of the whole hand: a palm pose and a posture that put
/// fingertip assignment[k]'s reference point on target k (damped least squares on
/// the palm's twist and the degrees of freedom together, with the joints held in
/// their limits).
struct HandIkResult {
  Eigen::Isometry3d X_OR{Eigen::Isometry3d::Identity()};
  Eigen::VectorXd q;
  double max_error{kNaN};  ///< largest fingertip distance from its target [m]
  int iterations{0};
  bool converged{false};  ///< max_error <= tolerance
};
struct HandIkOptions {
  int max_iterations{60};
  /// Give up when the error has not fallen by a tenth over this many steps.
  int stall_iterations{8};
  double tolerance{1e-6};  ///< [m]
  double damping{1e-3};    ///< lambda of the damped least squares [m]
  double rotation_scale{0.1};  ///< [m]: a palm rotation of 1 rad counts like this translation
};
HandIkResult solve_hand_ik(const KinematicHand& hand, const Eigen::Vector3d* targets_O,
                           const int* assignment, int n, const Eigen::Isometry3d& X_OR_guess,
                           const Eigen::VectorXd& q_guess, const HandIkOptions& options = {});

}  // namespace grasp

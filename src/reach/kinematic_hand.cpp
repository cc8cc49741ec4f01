// Forward kinematics, fingertip Jacobians and whole-hand inverse kinematics of a
// KinematicHand (grasp/reach/kinematic_hand.hpp), in plain Eigen.

#include "grasp/reach/kinematic_hand.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>

namespace grasp {
namespace {

using Eigen::Isometry3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

// The joint's motion for value q, in its own frame.
Isometry3d joint_motion(const HandJoint& j, double q) {
  Isometry3d X = Isometry3d::Identity();
  if (j.type == JointType::kRevolute)
    X.linear() = Eigen::AngleAxisd(q, j.axis_J).toRotationMatrix();
  else if (j.type == JointType::kPrismatic)
    X.translation() = q * j.axis_J;
  return X;
}

// Joint j's column of the Jacobian of point p_R, per unit of the joint's own value.
Vector3d joint_column(const std::vector<Isometry3d>& X_RL, const HandJoint& j, const Vector3d& p_R) {
  const Isometry3d X_RJ = X_RL[j.parent_link] * j.X_PJ;
  const Vector3d axis_R = X_RJ.linear() * j.axis_J;
  return j.type == JointType::kRevolute ? Vector3d(axis_R.cross(p_R - X_RJ.translation())) : axis_R;
}


Eigen::Matrix3d skew(const Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

}  // namespace

int KinematicHand::link_index(const std::string& link_name) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == link_name) return static_cast<int>(i);
  return -1;
}

VectorXd KinematicHand::lower() const {
  VectorXd v(dofs());
  for (int d = 0; d < dofs(); ++d) v[d] = joints[dof_joint[d]].lower;
  return v;
}

VectorXd KinematicHand::upper() const {
  VectorXd v(dofs());
  for (int d = 0; d < dofs(); ++d) v[d] = joints[dof_joint[d]].upper;
  return v;
}

VectorXd joint_values(const KinematicHand& hand, const VectorXd& q) {
  VectorXd v = VectorXd::Zero(static_cast<int>(hand.joints.size()));
  for (size_t i = 0; i < hand.joints.size(); ++i) {
    const HandJoint& j = hand.joints[i];
    if (j.dof >= 0) v[static_cast<int>(i)] = j.multiplier * q[j.dof] + j.offset;
  }
  return v;
}

void forward_kinematics(const KinematicHand& hand, const VectorXd& q, std::vector<Isometry3d>* X_RL) {
  X_RL->assign(hand.links.size(), Isometry3d::Identity());
  for (const HandJoint& j : hand.joints) {
    const double value = j.dof >= 0 ? j.multiplier * q[j.dof] + j.offset : 0.0;
    (*X_RL)[j.child_link] = (*X_RL)[j.parent_link] * j.X_PJ * joint_motion(j, value);
  }
}

std::vector<PlacedShape> placed_shapes(const KinematicHand& hand, const Isometry3d& X_OR,
                                       const VectorXd& q) {
  std::vector<Isometry3d> X_RL;
  forward_kinematics(hand, q, &X_RL);
  std::vector<PlacedShape> out;
  for (size_t l = 0; l < hand.links.size(); ++l)
    for (size_t s = 0; s < hand.links[l].shapes.size(); ++s)
      out.push_back({static_cast<int>(l), static_cast<int>(s), X_OR * X_RL[l] * hand.links[l].shapes[s].X_LS});
  return out;
}

VectorXd dofs_from_joint_values(const KinematicHand& hand, const std::vector<std::string>& names,
                                const std::vector<double>& values) {
  VectorXd q(hand.dofs());
  for (int d = 0; d < hand.dofs(); ++d) {
    const std::string& name = hand.joints[hand.dof_joint[d]].name;
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end() || static_cast<size_t>(it - names.begin()) >= values.size())
      throw std::invalid_argument("joints: no value for joint '" + name + "' of hand '" + hand.name + "'");
    q[d] = values[it - names.begin()];
  }
  return q;
}

FingertipState fingertip_state(const KinematicHand& hand, const std::vector<Isometry3d>& X_RL,
                               int finger) {
  const KinematicFinger& f = hand.fingers[finger];
  FingertipState s;
  s.p_R = X_RL[f.tip_link] * f.tip.center_L;
  s.normal_R = X_RL[f.tip_link].linear() * f.tip.normal_L;
  s.J = MatrixXd::Zero(3, hand.dofs());
  // Every moving joint between the root and the tip moves the tip.
  for (int link = f.tip_link; hand.links[link].parent_joint >= 0;) {
    const HandJoint& j = hand.joints[hand.links[link].parent_joint];
    if (j.dof >= 0) {
      s.J.col(j.dof) += j.multiplier * joint_column(X_RL, j, s.p_R);
    }
    link = j.parent_link;
  }
  return s;
}

double finger_force_limit(const KinematicHand& hand, const std::vector<Isometry3d>& X_RL, int finger,
                          const Vector3d& d_R) {
  const KinematicFinger& f = hand.fingers[finger];
  const Vector3d p_R = X_RL[f.tip_link] * f.tip.center_L;
  double limit = std::numeric_limits<double>::infinity();
  for (int ji : f.joints) {
    const HandJoint& j = hand.joints[ji];
    const double lever = std::abs(joint_column(X_RL, j, p_R).dot(d_R));
    if (lever > 1e-12) limit = std::min(limit, j.effort / lever);
  }
  return limit;
}

void add_finger_efforts(const KinematicHand& hand, const std::vector<Isometry3d>& X_RL, int finger,
                        const Vector3d& F_R, VectorXd* tau) {
  const KinematicFinger& f = hand.fingers[finger];
  const Vector3d p_R = X_RL[f.tip_link] * f.tip.center_L;
  for (int ji : f.joints) (*tau)[ji] += joint_column(X_RL, hand.joints[ji], p_R).dot(F_R);
}

Vector3d fingertip_target(const KinematicHand& hand, int finger, const Vector3d& p_O,
                          const Vector3d& n_O) {
  const FingertipGeometry& tip = hand.fingers[finger].tip;
  const double standoff =
      hand.clearance + (tip.kind == FingertipGeometry::Kind::kSphere ? tip.radius : 0.0);
  return p_O + standoff * n_O.normalized();
}

namespace {

// The rows of one damped-least-squares step: errors e (3n) and Jacobian J (3n x
// 6 + dofs) of the fingertips in O, the palm's twist first (rotation scaled).
struct IkSystem {
  VectorXd e;
  MatrixXd J;
  double max_error{0.0};
};

IkSystem ik_system(const KinematicHand& hand, const Vector3d* targets_O, const int* assignment,
                   int n, const Isometry3d& X_OR, const VectorXd& q, double rotation_scale) {
  std::vector<Isometry3d> X_RL;
  forward_kinematics(hand, q, &X_RL);
  IkSystem s;
  s.e.resize(3 * n);
  s.J = MatrixXd::Zero(3 * n, 6 + hand.dofs());
  const Eigen::Matrix3d R = X_OR.linear();
  for (int k = 0; k < n; ++k) {
    const FingertipState tip = fingertip_state(hand, X_RL, assignment[k]);
    const Vector3d p_O = X_OR * tip.p_R;
    const Vector3d error = targets_O[k] - p_O;
    s.max_error = std::max(s.max_error, error.norm());
    s.e.segment<3>(3 * k) = error;
    s.J.block<3, 3>(3 * k, 0).setIdentity();
    s.J.block<3, 3>(3 * k, 3) = -skew(p_O - X_OR.translation()) * rotation_scale;
    s.J.block(3 * k, 6, 3, hand.dofs()) = R * tip.J;
  }
  return s;
}

// The damped least-squares step J^T (J J^T + lambda^2 I)^-1 e, with the columns
// in `locked` left out.
VectorXd dls_step(const IkSystem& s, const std::vector<bool>& locked, double damping) {
  MatrixXd J = s.J;
  for (size_t c = 0; c < locked.size(); ++c)
    if (locked[c]) J.col(static_cast<int>(c)).setZero();
  MatrixXd A = J * J.transpose();
  A.diagonal().array() += damping * damping;
  return J.transpose() * A.ldlt().solve(s.e);
}

}  // namespace

HandIkResult solve_hand_ik(const KinematicHand& hand, const Vector3d* targets_O,
                           const int* assignment, int n, const Isometry3d& X_OR_guess,
                           const VectorXd& q_guess, const HandIkOptions& options) {
  const VectorXd lo = hand.lower(), hi = hand.upper();
  HandIkResult r;
  r.X_OR = X_OR_guess;
  r.q = q_guess.cwiseMax(lo).cwiseMin(hi);
  const int dofs = hand.dofs();
  std::vector<bool> locked(6 + dofs, false);
  std::vector<double> history;  // the error at each iteration
  for (r.iterations = 0;; ++r.iterations) {
    IkSystem s = ik_system(hand, targets_O, assignment, n, r.X_OR, r.q, 1.0 / options.rotation_scale);
    r.max_error = s.max_error;
    if (s.max_error <= options.tolerance || r.iterations >= options.max_iterations) break;
    // Stalled: the error has not fallen by a tenth in the last `stall` steps.
    history.push_back(s.max_error);
    const size_t stall = static_cast<size_t>(std::max(1, options.stall_iterations));
    if (history.size() > stall && s.max_error > 0.9 * history[history.size() - 1 - stall]) break;
    // Far from the targets, a step of at most 2 cm per fingertip keeps the
    // linearisation honest.
    const double cap = 0.02;
    if (s.max_error > cap) s.e *= cap / s.max_error;
    std::fill(locked.begin(), locked.end(), false);
    VectorXd step = dls_step(s, locked, options.damping);
    // A joint at its limit that the step pushes further out is held there.
    bool any = false;
    for (int d = 0; d < dofs; ++d) {
      const double v = r.q[d] + step[6 + d];
      if ((v <= lo[d] && r.q[d] <= lo[d] + 1e-12) || (v >= hi[d] && r.q[d] >= hi[d] - 1e-12)) {
        locked[6 + d] = true;
        any = true;
      }
    }
    if (any) step = dls_step(s, locked, options.damping);
    r.q = (r.q + step.tail(dofs)).cwiseMax(lo).cwiseMin(hi);
    const Vector3d dtheta = step.segment<3>(3) / options.rotation_scale;
    const double angle = dtheta.norm();
    const Eigen::Matrix3d dR = angle > 0 ? Eigen::AngleAxisd(angle, dtheta / angle).toRotationMatrix()
                                         : Eigen::Matrix3d::Identity();
    Isometry3d X = Isometry3d::Identity();
    X.linear() = dR * r.X_OR.linear();
    X.translation() = r.X_OR.translation() + step.head<3>();
    // Keep the rotation orthonormal over many steps.
    X.linear() = Eigen::Quaterniond(X.linear()).normalized().toRotationMatrix();
    r.X_OR = X;
  }
  r.converged = r.max_error <= options.tolerance;
  return r;
}

}  // namespace grasp

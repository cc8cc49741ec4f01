// The planner's steps for a kinematic hand: see kinematic_reach.hpp.

#include "plan/kinematic_reach.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <random>

#include "grasp/common/frames.hpp"
#include "grasp/common/math.hpp"
#include "grasp/common/parallel.hpp"
#include "grasp/common/random.hpp"

namespace grasp {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

Isometry3d isometry(const HandPose& p) {
  Isometry3d X = Isometry3d::Identity();
  X.linear() = p.R_OH;
  X.translation() = p.p_OH;
  return X;
}

HandPose pose_of(const Isometry3d& X) { return make_pose(X.translation(), X.linear()); }

// Indices 0..n-1 sorted by angle.
std::vector<int> by_angle(const std::vector<double>& angle) {
  std::vector<int> order(angle.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return angle[a] < angle[b]; });
  return order;
}

// The finger-to-contact assignments to try: the fingers' cyclic order around the
// TCP's z matched to the contacts', every rotation, both directions.
std::vector<std::vector<int>> assignments(const std::vector<double>& finger_angle,
                                          const std::vector<double>& contact_angle) {
  const int n = static_cast<int>(contact_angle.size());
  const std::vector<int> fo = by_angle(finger_angle), co = by_angle(contact_angle);
  std::vector<std::vector<int>> out;
  for (int direction : {1, -1})
    for (int shift = 0; shift < n; ++shift) {
      std::vector<int> a(n);
      for (int k = 0; k < n; ++k) a[co[k]] = fo[((direction * k + shift) % n + n) % n];
      if (std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
    }
  return out;
}

// The roll about the TCP's z that brings the fingers' angles onto the contacts'.
double roll_for(const std::vector<int>& a, const std::vector<double>& finger_angle,
                const std::vector<double>& contact_angle) {
  double s = 0, c = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    const double d = contact_angle[k] - finger_angle[a[k]];
    s += std::sin(d);
    c += std::cos(d);
  }
  return std::atan2(s, c);
}

bool tips_face_surface(const KinematicHand& hand, const PlannedGrasp& g, const std::vector<int>& a,
                       const HandIkResult& ik) {
  std::vector<Isometry3d> X_RL;
  forward_kinematics(hand, ik.q, &X_RL);
  for (int k = 0; k < g.n; ++k) {
    const FingertipState s = fingertip_state(hand, X_RL, a[k]);
    const Vector3d facing = ik.X_OR.linear() * s.normal_R;
    const double c = -facing.dot(g.fingers[k].normal_O.normalized());
    if (!(c >= std::cos(hand.fingers[a[k]].tip.max_angle))) return false;
  }
  return true;
}

}  // namespace

bool snap_jaw_contacts(const KinematicHand& hand, const Surface& surface, PlannedGrasp* g) {
  for (const KinematicFinger& f : hand.fingers)
    if (f.tip.kind != FingertipGeometry::Kind::kPad) return true;
  const Vector3d n0 = g->fingers[0].normal_O.normalized();
  const std::optional<SurfacePoint> hit = surface.cast_ray(g->fingers[0].p_OC, -n0, 1e-4);
  if (!hit) return false;
  g->fingers[1].p_OC = hit->p_OS;
  g->fingers[1].normal_O = hit->normal_O;
  g->fingers[1].approach_O = hit->normal_O;
  return true;
}

Rejection reach_contacts(const KinematicHand& hand, const HandPose& tcp_guess, PlannedGrasp* g) {
  const int n = g->n;
  if (n != static_cast<int>(hand.fingers.size())) return Rejection::kUnreachable;
  const Isometry3d X_OT = isometry(tcp_guess);
  const VectorXd q_mid = 0.5 * (hand.q_open + hand.q_closed);
  std::vector<Isometry3d> X_RL;
  forward_kinematics(hand, q_mid, &X_RL);
  std::vector<double> finger_angle(n), contact_angle(n);
  for (int f = 0; f < n; ++f) {
    const Vector3d p_T = hand.X_RT.inverse() * fingertip_state(hand, X_RL, f).p_R;
    finger_angle[f] = std::atan2(p_T.y(), p_T.x());
  }
  for (int k = 0; k < n; ++k) {
    const Vector3d p_T = X_OT.inverse() * g->fingers[k].p_OC;
    contact_angle[k] = std::atan2(p_T.y(), p_T.x());
  }
  // The assignments by how far the rolled mid posture starts from its targets;
  // the first few are tried.
  struct Try {
    std::vector<int> a;
    Isometry3d X_OR;
    std::array<Vector3d, kMaxFingers> targets;
    double error;
  };
  std::vector<Try> tries;
  for (const std::vector<int>& a : assignments(finger_angle, contact_angle)) {
    Try t{a, X_OT * Eigen::AngleAxisd(roll_for(a, finger_angle, contact_angle), Vector3d::UnitZ()) *
                 hand.X_RT.inverse(), {}, 0.0};
    for (int k = 0; k < n; ++k) {
      t.targets[k] = fingertip_target(hand, a[k], g->fingers[k].p_OC, g->fingers[k].normal_O);
      t.error += (t.X_OR * fingertip_state(hand, X_RL, a[k]).p_R - t.targets[k]).squaredNorm();
    }
    tries.push_back(std::move(t));
  }
  std::stable_sort(tries.begin(), tries.end(), [](const Try& x, const Try& y) { return x.error < y.error; });
  constexpr size_t kTries = 3;
  if (tries.size() > kTries) tries.resize(kTries);
  bool misaligned = false;
  for (const Try& t : tries) {
    const std::vector<int>& a = t.a;
    const HandIkResult ik = solve_hand_ik(hand, t.targets.data(), a.data(), n, t.X_OR, q_mid);
    if (!ik.converged) continue;
    if (!tips_face_surface(hand, *g, a, ik)) {
      misaligned = true;
      continue;
    }
    KinematicGrasp& kg = g->kinematic;
    kg.valid = true;
    kg.X_OR = ik.X_OR;
    kg.q = ik.q;
    for (int k = 0; k < n; ++k) kg.finger[k] = a[k];
    return Rejection::kNone;
  }
  return misaligned ? Rejection::kTipMisaligned : Rejection::kUnreachable;
}

namespace {

// Opens the grasp posture towards the open one until every fingertip is `margin`
// away from where it grasps (or the hand is fully open).
VectorXd pregrasp_posture(const KinematicHand& hand, const VectorXd& q) {
  std::vector<Isometry3d> X_grasp, X_open;
  forward_kinematics(hand, q, &X_grasp);
  VectorXd q_pre = hand.q_open;
  for (double s : {0.25, 0.5, 0.75}) {
    const VectorXd candidate = q + s * (hand.q_open - q);
    forward_kinematics(hand, candidate, &X_open);
    bool far = true;
    for (size_t f = 0; f < hand.fingers.size(); ++f) {
      const Vector3d& c = hand.fingers[f].tip.center_L;
      far = far && (X_open[hand.fingers[f].tip_link] * c - X_grasp[hand.fingers[f].tip_link] * c)
                           .norm() >= hand.pregrasp_opening_margin;
    }
    if (far) {
      q_pre = candidate;
      break;
    }
  }
  return q_pre;
}

}  // namespace

Rejection check_links(const KinematicHand& hand, const HandCollision& collision, PlannedGrasp* g) {
  KinematicGrasp& kg = g->kinematic;
  kg.q_pregrasp = pregrasp_posture(hand, kg.q);
  // Paths in steps of the smallest fingertip radius (a pad's: half its smaller
  // side), so that no fingertip jumps over a surface it would cross.
  double step = 0.05;  // [m]
  for (const KinematicFinger& f : hand.fingers)
    step = std::min(step, f.tip.kind == FingertipGeometry::Kind::kSphere ? f.tip.radius
                                                                         : 0.5 * f.tip.pad_size.minCoeff());
  // Two fingertips leave the hand free to turn about the line through the
  // contacts: try the turns nearest the planned approach first, in 30-degree steps.
  const int turns = g->n == 2 ? 12 : 1;
  const Vector3d c = 0.5 * (g->fingers[0].p_OC + g->fingers[1].p_OC);
  const Vector3d axis = (g->fingers[1].p_OC - g->fingers[0].p_OC).normalized();
  Rejection first = Rejection::kNone;
  for (int t = 0; t < turns; ++t) {
    const double angle = (t % 2 == 1 ? 1 : -1) * ((t + 1) / 2) * kPi / 6;
    Isometry3d X_OR = kg.X_OR;
    if (t > 0) {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      X_OR.linear() = R * kg.X_OR.linear();
      X_OR.translation() = c + R * (kg.X_OR.translation() - c);
    }
    const Vector3d approach_O = (X_OR * hand.X_RT).linear().col(2);
    const Rejection r =
        collision.check_grasp({X_OR, kg.q}, kg.q_pregrasp, approach_O, hand.pregrasp_distance, step);
    if (r == Rejection::kNone) {
      kg.X_OR = X_OR;
      return r;
    }
    if (t == 0) first = r;
  }
  return first;
}

void add_force_limits(const KinematicHand& hand, PlannedGrasp* g) {
  KinematicGrasp& kg = g->kinematic;
  std::vector<Isometry3d> X_RL;
  forward_kinematics(hand, kg.q, &X_RL);
  const Eigen::Matrix3d R_RO = kg.X_OR.linear().transpose();
  for (int k = 0; k < g->n; ++k)
    kg.force_limit[k] =
        finger_force_limit(hand, X_RL, kg.finger[k], R_RO * -g->fingers[k].normal_O.normalized());
}

void add_efforts(const KinematicHand& hand, PlannedGrasp* g) {
  KinematicGrasp& kg = g->kinematic;
  std::vector<Isometry3d> X_RL;
  forward_kinematics(hand, kg.q, &X_RL);
  const Eigen::Matrix3d R_RO = kg.X_OR.linear().transpose();
  kg.effort = VectorXd::Zero(static_cast<int>(hand.joints.size()));
  for (int k = 0; k < g->n; ++k)
    add_finger_efforts(hand, X_RL, kg.finger[k], R_RO * g->force_to_apply(k), &kg.effort);
  kg.limiting_joint = -1;
  kg.effort_ratio = 0.0;
  for (size_t j = 0; j < hand.joints.size(); ++j) {
    const HandJoint& joint = hand.joints[j];
    if (joint.dof < 0) continue;
    const double ratio = std::abs(kg.effort[static_cast<int>(j)]) / joint.effort;
    if (ratio > kg.effort_ratio || kg.limiting_joint < 0) {
      kg.effort_ratio = ratio;
      kg.limiting_joint = static_cast<int>(j);
    }
  }
}

GraspFrames kinematic_frames(const KinematicHand& hand, const PlannedGrasp& g, const Wrench& load) {
  const KinematicGrasp& kg = g.kinematic;
  GraspFrames f;
  const Isometry3d X_OT = kg.X_OR * hand.X_RT, X_OF = kg.X_OR * hand.X_RF;
  f.tcp = pose_of(X_OT);
  f.flange = pose_of(X_OF);
  f.approach_O = X_OT.linear().col(2);
  add_pregrasp_and_retreat(hand.pregrasp_distance, hand.retreat_distance, load, &f);
  if (g.n == 2) {
    f.opening = (g.fingers[1].p_OC - g.fingers[0].p_OC).norm();
    std::vector<Isometry3d> X_pre;
    forward_kinematics(hand, kg.q_pregrasp, &X_pre);
    const Vector3d a = X_pre[hand.fingers[0].tip_link] * hand.fingers[0].tip.center_L;
    const Vector3d b = X_pre[hand.fingers[1].tip_link] * hand.fingers[1].tip.center_L;
    f.pregrasp_opening = (a - b).norm();
  }
  return f;
}

}  // namespace grasp

namespace grasp {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

// The degrees of freedom each finger closes with (open != closed, on its own
// chain), or empty when a closing dof is shared between fingers.
std::vector<std::vector<int>> closing_dofs(const KinematicHand& hand) {
  std::vector<std::vector<int>> out(hand.fingers.size());
  std::vector<int> owner(hand.dofs(), -1);
  for (size_t f = 0; f < hand.fingers.size(); ++f)
    for (int j : hand.fingers[f].joints) {
      const int d = hand.joints[j].dof;
      if (d < 0 || hand.q_open[d] == hand.q_closed[d]) continue;
      if (owner[d] >= 0 && owner[d] != static_cast<int>(f)) return {};
      if (owner[d] < 0) out[f].push_back(d);
      owner[d] = static_cast<int>(f);
    }
  for (const auto& dofs : out)
    if (dofs.empty()) return {};
  return out;
}

// Finger f's tip reference point in the root frame at posture q: its chain alone,
// allocation-free (the closing's inner loop).
Vector3d tip_at(const KinematicHand& hand, int f, const VectorXd& q) {
  const KinematicFinger& finger = hand.fingers[f];
  Vector3d p = finger.tip.center_L;
  for (int link = finger.tip_link; hand.links[link].parent_joint >= 0;) {
    const HandJoint& j = hand.joints[hand.links[link].parent_joint];
    if (j.dof >= 0) {
      const double v = j.multiplier * q[j.dof] + j.offset;
      p = j.type == JointType::kRevolute ? Vector3d(Eigen::AngleAxisd(v, j.axis_J) * p)
                                         : Vector3d(p + v * j.axis_J);
    }
    p = j.X_PJ * p;
    link = j.parent_link;
  }
  return p;
}

// Closes finger f (its dofs `mine`) from q until its tip is within 0.1 mm of
// `clearance` off the surface, by conservative advancement along the tip's path:
// from a point whose gap to the surface is d, the tip travels d - clearance along
// the path (its length interpolated between 16 samples) without touching, and the
// next distance query is there. False when it closes fully without touching, or
// starts touching.
bool close_finger(const KinematicHand& hand, const Surface& surface, const Isometry3d& X_OR,
                  const std::vector<int>& mine, int f, VectorXd* q) {
  const auto at = [&](double t) {
    VectorXd v = *q;
    for (int d : mine) v[d] = hand.q_open[d] + t * (hand.q_closed[d] - hand.q_open[d]);
    return v;
  };
  const FingertipGeometry& tip = hand.fingers[f].tip;
  const double r = tip.kind == FingertipGeometry::Kind::kSphere ? tip.radius : 0.0;
  const auto gap = [&](double t) {
    return std::sqrt(surface.squared_distance(X_OR * tip_at(hand, f, at(t)))) - r;
  };
  constexpr int kSamples = 16;
  std::array<double, kSamples + 1> arc{};  // the path's length up to each sample [m]
  Vector3d before = tip_at(hand, f, at(0.0));
  for (int k = 1; k <= kSamples; ++k) {
    const Vector3d p = tip_at(hand, f, at(static_cast<double>(k) / kSamples));
    arc[k] = arc[k - 1] + (p - before).norm();
    before = p;
  }
  // t at which the path has length s (linear between samples).
  const auto t_at = [&](double length) {
    int k = 0;
    while (k < kSamples && arc[k + 1] < length) ++k;
    if (k == kSamples) return 1.0;
    const double span = arc[k + 1] - arc[k];
    return (k + (span > 0 ? (length - arc[k]) / span : 0.0)) / kSamples;
  };
  const auto length_at = [&](double t) {
    const int k = std::min(kSamples - 1, static_cast<int>(t * kSamples));
    return arc[k] + (t * kSamples - k) * (arc[k + 1] - arc[k]);
  };
  double t = 0.0, d = gap(0.0);
  if (d <= hand.clearance) return false;
  for (int i = 0; i < 40; ++i) {
    if (d - hand.clearance < 1e-4) {
      *q = at(t);
      return true;
    }
    if (t >= 1.0) return false;
    // 0.95 of the free travel, so that the chords' shortfall from the arc and the
    // facets never carry the tip past the clearance.
    t = t_at(length_at(t) + 0.95 * (d - hand.clearance));
    d = gap(t);
    if (d <= hand.clearance) return false;  // cannot happen on the path's chords; be safe
  }
  return false;
}

std::optional<ClosingCandidate> closing_attempt(const KinematicHand& hand, const Surface& surface,
                                                const std::vector<std::vector<int>>& closing,
                                                const SurfacePoint& start, std::mt19937_64& rng) {
  const Vector3d n = start.normal_O.normalized();
  // The approach: the inward normal tilted up to 20 degrees about a random axis.
  const Eigen::Matrix3d frame = frame_with_z(-n);
  const double tilt = (20.0 * kPi / 180.0) * std::sqrt(uniform01(rng));
  const double azimuth = 2 * kPi * uniform01(rng);
  const Vector3d a = (std::cos(tilt) * frame.col(2) + std::sin(tilt) * (std::cos(azimuth) * frame.col(0) +
                                                                       std::sin(azimuth) * frame.col(1)))
                         .normalized();
  const std::optional<SurfacePoint> far = surface.cast_ray(start.p_OS, a, 1e-4);
  if (!far) return std::nullopt;
  const double thickness = (far->p_OS - start.p_OS).norm();
  Isometry3d X_OT = Isometry3d::Identity();
  X_OT.linear() = frame_with_z(a) * Eigen::AngleAxisd(2 * kPi * uniform01(rng), Vector3d::UnitZ());
  X_OT.translation() = start.p_OS + (0.2 + 0.4 * uniform01(rng)) * thickness * a;
  ClosingCandidate c;
  c.X_OR = X_OT * hand.X_RT.inverse();
  c.q = hand.q_open;
  const VectorXd lo = hand.lower(), hi = hand.upper();
  for (int d = 0; d < hand.dofs(); ++d)
    if (hand.q_open[d] == hand.q_closed[d]) c.q[d] = lo[d] + uniform01(rng) * (hi[d] - lo[d]);
  const int n_fingers = static_cast<int>(hand.fingers.size());
  for (int f = 0; f < n_fingers; ++f)
    if (!close_finger(hand, surface, c.X_OR, closing[f], f, &c.q)) return std::nullopt;
  c.set.strategy = Strategy::kClosing;
  c.set.n = n_fingers;
  for (int f = 0; f < n_fingers; ++f) c.set.points[f] = surface.closest_point(c.X_OR * tip_at(hand, f, c.q));
  return c;
}

}  // namespace

bool can_close(const KinematicHand& hand) {
  return hand.fingers.size() >= 3 && !closing_dofs(hand).empty();
}

std::vector<ClosingCandidate> closing_candidates(const KinematicHand& hand, const Surface& surface,
                                                 int count, std::uint64_t seed, int threads,
                                                 int* attempts) {
  std::vector<ClosingCandidate> out;
  const std::vector<std::vector<int>> closing = closing_dofs(hand);
  if (count <= 0 || closing.empty()) return out;
  // Every attempt's surface point from one stream (one pass over the areas), the
  // rest of attempt i from its own stream; batches of attempts, each sized for what
  // is still missing, until `count` are made or 2 * count tried, taken in order, so
  // the result does not depend on the threads.
  std::mt19937_64 points_rng(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull);
  const std::vector<SurfacePoint> starts = surface.sample(2 * count, points_rng);
  if (starts.empty()) return out;
  for (int tried = 0; static_cast<int>(out.size()) < count && tried < 2 * count;) {
    const int missing = count - static_cast<int>(out.size());
    const int batch = std::min(2 * count - tried, missing + missing / 4 + 1);
    std::vector<std::optional<ClosingCandidate>> made(batch);
    parallel_for(batch, threads, [&](size_t b) {
      const std::uint64_t i = static_cast<std::uint64_t>(tried) + b;
      std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 0xC2B2AE3D27D4EB4Full * (i + 1) + 77);
      made[b] = closing_attempt(hand, surface, closing, starts[i], rng);
    });
    for (int b = 0; b < batch && static_cast<int>(out.size()) < count; ++b) {
      ++*attempts;
      if (made[b]) out.push_back(std::move(*made[b]));
    }
    tried += batch;
  }
  return out;
}

Rejection reach_from(const KinematicHand& hand, const ClosingCandidate& start, PlannedGrasp* g) {
  const int n = g->n;
  std::array<Vector3d, kMaxFingers> targets;
  std::array<int, kMaxFingers> a{};
  for (int k = 0; k < n; ++k) {
    a[k] = k;
    targets[k] = fingertip_target(hand, k, g->fingers[k].p_OC, g->fingers[k].normal_O);
  }
  const HandIkResult ik = solve_hand_ik(hand, targets.data(), a.data(), n, start.X_OR, start.q);
  if (!ik.converged) return Rejection::kUnreachable;
  std::vector<int> assignment(a.begin(), a.begin() + n);
  if (!tips_face_surface(hand, *g, assignment, ik)) return Rejection::kTipMisaligned;
  KinematicGrasp& kg = g->kinematic;
  kg.valid = true;
  kg.X_OR = ik.X_OR;
  kg.q = ik.q;
  for (int k = 0; k < n; ++k) kg.finger[k] = k;
  return Rejection::kNone;
}

}  // namespace grasp

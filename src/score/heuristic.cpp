#include "grasp/score/heuristic.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

#include <Eigen/Dense>

#include "grasp/common/math.hpp"

namespace grasp {

std::ostream& operator<<(std::ostream& os, const HeuristicTerms& t) {
  return os << "HeuristicTerms{concurrency_deg=" << t.normal_concurrency_deg
            << ", axis_offset=" << t.axis_offset
            << ", worst_friction_ratio=" << t.worst_friction_ratio
            << ", max_finger_force=" << t.max_finger_force
            << ", sigma_min=" << t.grasp_matrix_min_singular_value
            << ", sigma_max=" << t.grasp_matrix_max_singular_value << "}";
}

HeuristicTerms heuristic_terms(const Contact* contacts, int n, const ForceDistribution& d) {
  HeuristicTerms t;
  const Eigen::Vector3d O = d.centroid_O;
  double L2 = 0.0, worst_angle = 0.0, worst_ratio = 0.0, max_force = 0.0;
  bool pulls = false;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d r = contacts[i].p_OC - O;
    L2 += r.squaredNorm();
    const double cosine = std::clamp(contacts[i].normal_O.dot(r.normalized()), -1.0, 1.0);
    worst_angle = std::max(worst_angle, std::acos(cosine) * 180.0 / kPi);
    const ContactForces& c = d.contacts[i];
    if (std::isnan(c.tan_phi_actual))
      pulls = true;
    else
      worst_ratio = std::max(worst_ratio, c.tan_phi_actual / contacts[i].mu);
    max_force = std::max(max_force, c.force_O.norm());
  }
  const double L = std::sqrt(L2 / n);
  t.normal_concurrency_deg = worst_angle;
  t.worst_friction_ratio = pulls ? kNaN : worst_ratio;
  t.max_finger_force = max_force;

  // Distance from the centroid to the wrench axis (through the centroid for a pure couple).
  if (d.axis.kind == WrenchKind::kZero) {
    t.axis_offset = 0.0;
  } else {
    const Eigen::Vector3d w = O - d.axis.p_OA;
    t.axis_offset = (w - w.dot(d.axis.direction_O) * d.axis.direction_O).norm() / L;
  }

  // Grasp matrix of point contacts with moments scaled by 1/L; its singular values
  // are the square roots of the eigenvalues of G G^T (6 x 6).
  Eigen::Matrix<double, 6, 6> GGt = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix<double, 6, 3> Gi;
    Gi.topRows<3>().setIdentity();
    const Eigen::Vector3d r = (contacts[i].p_OC - O) / L;
    Gi.bottomRows<3>() << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    GGt += Gi * Gi.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(GGt, Eigen::EigenvaluesOnly);
  t.grasp_matrix_min_singular_value = std::sqrt(std::max(eig.eigenvalues()(0), 0.0));
  t.grasp_matrix_max_singular_value = std::sqrt(std::max(eig.eigenvalues()(5), 0.0));
  return t;
}

// The same margin as ContactForces::slips: a finger the scaling put exactly on its
// cone holds.
bool holds(const HeuristicTerms& t) { return t.worst_friction_ratio <= 1.0 + 1e-9; }

double posture_score(const HeuristicTerms& t, const HeuristicWeights& w, double load_magnitude) {
  const double s_conc = std::clamp(1.0 - t.normal_concurrency_deg / 90.0, 0.0, 1.0);
  const double s_axis = 1.0 / (1.0 + t.axis_offset);
  const double s_fric = holds(t) ? std::max(0.0, 1.0 - t.worst_friction_ratio) : 0.0;
  const double s_force = !std::isfinite(t.max_finger_force) ? 0.0
                         : load_magnitude > 0.0
                             ? load_magnitude / (load_magnitude + t.max_finger_force)
                             : 1.0;
  const double s_iso = t.grasp_matrix_max_singular_value > 0.0
                           ? t.grasp_matrix_min_singular_value / t.grasp_matrix_max_singular_value
                           : 0.0;
  const double total = w.concurrency + w.axis + w.friction + w.force + w.isotropy;
  const double m = (w.concurrency * s_conc + w.axis * s_axis + w.friction * s_fric +
                    w.force * s_force + w.isotropy * s_iso) /
                   total;
  return std::isfinite(m) ? m : 0.0;
}

double heuristic_score(const HeuristicTerms& t, const HeuristicWeights& w, double load_magnitude) {
  const double m = posture_score(t, w, load_magnitude);
  return holds(t) ? 0.5 + 0.5 * m : 0.5 * m;
}

}  // namespace grasp

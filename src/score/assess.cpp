#include "grasp/score/assess.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace grasp {
namespace {

void validate_assess_options(const AssessOptions& o, int n) {
  if (n < 1 || n > kMaxContacts)
    throw std::invalid_argument("assess_grasp: n must be in 1.." + std::to_string(kMaxContacts) +
                                ", got " + std::to_string(n));
  if (!(std::isfinite(o.mu) && o.mu > 0.0))
    throw std::invalid_argument("assess_grasp: mu must be finite and > 0");
  if (!(std::isfinite(o.safety_factor) && o.safety_factor >= 1.0))
    throw std::invalid_argument("assess_grasp: safety_factor must be finite and >= 1");
  if (!(std::isfinite(o.max_finger_force) && o.max_finger_force > 0.0))
    throw std::invalid_argument("assess_grasp: max_finger_force must be finite and > 0");
  if (!(std::isfinite(o.contact_radius) && o.contact_radius >= 0.0))
    throw std::invalid_argument("assess_grasp: contact_radius must be finite and >= 0");
}

}  // namespace

Refinement assess_grasp(const Contact* contacts, int n, const Wrench& load,
                        const Eigen::Vector3d& p_Oref, const AssessOptions& options) {
  validate_assess_options(options, n);
  std::array<Contact, kMaxContacts> cs;
  const double mu_margin = options.mu / options.safety_factor;
  for (int i = 0; i < n; ++i) {
    cs[i] = contacts[i];
    cs[i].mu = mu_margin;
  }
  OptimalOptions lp;
  lp.pyramid_sides = options.lp_pyramid_sides;
  lp.torsion = soft_contact_torsion(mu_margin, options.contact_radius);
  lp.circumscribed = false;
  Refinement r;
  r.applied = solve_optimal_lp(cs.data(), n, load, lp).inscribed;

  GraspAssessment& a = r.assessment;
  if (r.applied.feasible) {
    const double t = r.applied.max_normal_force;
    a.max_normal_force = t;
    a.holds = t <= options.max_finger_force * (1.0 + 1e-9);
    a.capacity = t > 0.0 ? options.max_finger_force / t : std::numeric_limits<double>::infinity();
  }

  for (int i = 0; i < n; ++i) cs[i].mu = options.mu;
  QualityOptions q;
  q.pyramid_sides = options.quality_pyramid_sides;
  q.torque_length = options.torque_length;
  q.torsion = soft_contact_torsion(options.mu, options.contact_radius);
  a.force_closure = is_force_closure(cs.data(), n, p_Oref, q);
  if (options.with_epsilon && a.force_closure) {
    const GraspQuality quality = grasp_quality(cs.data(), n, p_Oref, q);
    // The two tests agree but for round-off at the boundary; the LP's verdict stands.
    a.epsilon = quality.epsilon;
  }
  return r;
}

}  // namespace grasp

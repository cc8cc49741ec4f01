#include "grasp/score/ranking.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

namespace grasp {

std::ostream& operator<<(std::ostream& os, const GraspAssessment& a) {
  return os << "GraspAssessment{holds=" << a.holds << ", force_closure=" << a.force_closure
            << ", epsilon=" << a.epsilon << ", max_normal_force=" << a.max_normal_force
            << ", capacity=" << a.capacity << "}";
}

int tier(const GraspAssessment& a) {
  return 2 * static_cast<int>(a.holds) + static_cast<int>(a.force_closure);
}

double ranking_score(const GraspAssessment& a, double posture, const RankingWeights& w,
                     double force_reference) {
  constexpr double kEpsilonHalf = 0.05;  // the epsilon that scores one half
  const double s_posture = std::clamp(std::isfinite(posture) ? posture : 0.0, 0.0, 1.0);
  const double s_epsilon = a.epsilon > 0.0 ? a.epsilon / (a.epsilon + kEpsilonHalf) : 0.0;
  const double t = a.max_normal_force;
  const double s_force = !std::isfinite(t) ? 0.0
                         : t <= 0.0        ? 1.0
                                           : std::min(1.0, force_reference / t);
  const double total = w.posture + w.epsilon + w.force;
  const double s = total > 0.0
                       ? (w.posture * s_posture + w.epsilon * s_epsilon + w.force * s_force) / total
                       : 0.0;
  return (tier(a) + s) / 4.0;
}

}  // namespace grasp

#include <cmath>
#include <stdexcept>

#include "grasp/reach/hand.hpp"

namespace grasp {

Rejection check_tips(const Surface& surface, const HandModel& hand, const FingerPlacement* fingers,
                     int n) {
  if (fingers == nullptr) throw std::invalid_argument("check_tips: fingers is null");
  const double r = hand.finger_radius;
  const double reach = r - 0.05 * hand.clearance;  // how close the surface may come
  for (int i = 0; i < n; ++i) {
    const double length = fingers[i].normal_O.norm();
    if (!std::isfinite(length) || length < 1e-12)
      throw std::invalid_argument("check_tips: fingers[" + std::to_string(i) +
                                  "].normal_O must be a finite non-zero vector");
    const Eigen::Vector3d centre = fingers[i].p_OC + (r / length) * fingers[i].normal_O;
    if (surface.squared_distance(centre) < reach * reach) return Rejection::kTipCutsSurface;
  }
  return Rejection::kNone;
}

}  // namespace grasp

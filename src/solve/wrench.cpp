#include "grasp/solve/wrench.hpp"

#include <cmath>
#include <limits>
#include <ostream>

namespace grasp {

std::ostream& operator<<(std::ostream& os, const Wrench& w) {
  return os << "Wrench{force=[" << w.force_O.transpose() << "], point=[" << w.p_OP.transpose()
            << "], couple=[" << w.couple_O.transpose() << "]}";
}

WrenchAxis wrench_axis(const Wrench& w) {
  WrenchAxis axis;
  const Eigen::Vector3d M_O = w.moment_about(Eigen::Vector3d::Zero());
  const double f2 = w.force_O.squaredNorm();
  if (f2 > 0.0) {
    axis.kind = WrenchKind::kScrew;
    axis.direction_O = w.force_O / std::sqrt(f2);
    axis.pitch = w.force_O.dot(M_O) / f2;
    axis.p_OA = w.force_O.cross(M_O) / f2;
  } else if (M_O.squaredNorm() > 0.0) {
    axis.kind = WrenchKind::kPureCouple;
    axis.direction_O = M_O.normalized();
    axis.pitch = std::numeric_limits<double>::infinity();
  }
  return axis;
}

}  // namespace grasp

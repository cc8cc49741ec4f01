#include "grasp/common/frames.hpp"

#include <cmath>

namespace grasp {

Eigen::Matrix3d frame_with_z(const Eigen::Vector3d& z) {
  const double sign = std::copysign(1.0, z.z());
  const double a = -1.0 / (sign + z.z());
  const double b = z.x() * z.y() * a;
  Eigen::Matrix3d R;
  R.col(0) << 1.0 + sign * z.x() * z.x() * a, sign * b, -sign * z.x();
  R.col(1) << b, sign + z.y() * z.y() * a, -z.y();
  R.col(2) = z;
  return R;
}

}  // namespace grasp

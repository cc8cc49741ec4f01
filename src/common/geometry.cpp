#include "grasp/common/geometry.hpp"

namespace grasp {

Eigen::AlignedBox3d bounding_box(const std::vector<Eigen::Vector3d>& points) {
  Eigen::AlignedBox3d box;  // empty
  for (const Eigen::Vector3d& p : points) box.extend(p);
  return box;
}

Eigen::AlignedBox3d bounding_box(const std::vector<Eigen::Vector3d>& vertices,
                                 const std::vector<std::array<int, 3>>& triangles) {
  Eigen::AlignedBox3d box;  // empty
  for (const auto& t : triangles)
    for (int k : t) box.extend(vertices[k]);
  return box;
}

}  // namespace grasp

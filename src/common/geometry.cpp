#include "grasp/common/geometry.hpp"

#include <cmath>

#include "grasp/common/math.hpp"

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

double winding_number(const std::vector<Eigen::Vector3d>& vertices,
                      const std::vector<std::array<int, 3>>& triangles, const Eigen::Vector3d& p) {
  double sum = 0.0;
  for (const auto& t : triangles) {
    const Eigen::Vector3d a = vertices[t[0]] - p, b = vertices[t[1]] - p, c = vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    sum += 2.0 * std::atan2(num, den);  // the solid angle of triangle t
  }
  return sum / (4.0 * kPi);
}

bool winding_inside(const std::vector<Eigen::Vector3d>& vertices,
                    const std::vector<std::array<int, 3>>& triangles,
                    const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p) {
  return box.contains(p) && std::abs(winding_number(vertices, triangles, p)) > 0.5;
}

}  // namespace grasp

// Welding a triangle soup by exact position, with CGAL: see weld.hpp.

#include "mesh/weld.hpp"

#include <array>
#include <cstddef>

#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Simple_cartesian.h>

namespace grasp::mesh_detail {

TriangleMesh weld_corners(const std::vector<Eigen::Vector3d>& p_OC) {
  // Simple_cartesian<double>: Less_xyz_3 compares the doubles exactly.
  using Point = CGAL::Simple_cartesian<double>::Point_3;
  std::vector<Point> points;
  points.reserve(p_OC.size());
  for (const Eigen::Vector3d& p : p_OC) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::array<std::size_t, 3>> soup(p_OC.size() / 3);
  for (std::size_t i = 0; i < soup.size(); ++i) soup[i] = {3 * i, 3 * i + 1, 3 * i + 2};

  CGAL::Polygon_mesh_processing::merge_duplicate_points_in_polygon_soup(points, soup);

  TriangleMesh out;
  out.vertices.reserve(points.size());
  for (const Point& p : points) out.vertices.emplace_back(p.x(), p.y(), p.z());
  out.triangles.reserve(soup.size());
  for (const auto& t : soup)
    out.triangles.push_back(
        {static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2])});
  return out;
}

}  // namespace grasp::mesh_detail

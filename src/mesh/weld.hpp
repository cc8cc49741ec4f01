#pragma once
/// @file
/// Welding a triangle soup by exact position (private to src/mesh/; CGAL, in
/// weld.cpp only, which CMakeLists.txt compiles with CGAL's flags).

#include <vector>

#include <Eigen/Core>

#include "grasp/mesh/mesh.hpp"

namespace grasp::mesh_detail {

/// Merges the corners at exactly the same position into one vertex (CGAL's
/// merge_duplicate_points_in_polygon_soup), in order of first occurrence.
/// @param p_OC  the corners of n triangles, three per triangle in order [m];
///   none NaN, and no -0.0 (it compares equal to +0.0 and would be kept as is).
/// @return vertices: the distinct positions in order of first occurrence;
///   triangles: n, triangle i the vertices of corners 3i, 3i+1, 3i+2.
TriangleMesh weld_corners(const std::vector<Eigen::Vector3d>& p_OC);

}  // namespace grasp::mesh_detail

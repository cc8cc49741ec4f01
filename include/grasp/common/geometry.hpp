#pragma once
/// @file
/// Pure geometry of point sets and indexed triangle sets, in the frame their points
/// are expressed in (the object frame O throughout grasp): the one bounding-box
/// helper and the one inside test.

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace grasp {

/// The smallest axis-aligned box holding every point [m]; an empty box
/// (isEmpty()) for no points. Meant for finite points.
Eigen::AlignedBox3d bounding_box(const std::vector<Eigen::Vector3d>& points);

/// The smallest axis-aligned box holding every vertex some triangle uses [m]
/// (vertices no triangle names do not count); empty for no triangles.
/// Precondition: every index names a vertex (not checked).
Eigen::AlignedBox3d bounding_box(const std::vector<Eigen::Vector3d>& vertices,
                                 const std::vector<std::array<int, 3>>& triangles);

/// Generalized winding number of the triangles about the point p (Jacobson et al.
/// 2013: the sum of the triangles' signed solid angles, each by Van Oosterom and
/// Strackee's formula, over 4 pi). 1 inside a closed outward-oriented mesh, 0
/// outside, -1 inside an inward one, k inside k nested outward shells; fractional
/// near the holes of an open mesh; meaningless on the surface itself.
/// O(triangles). Precondition: every index names a vertex (not checked).
double winding_number(const std::vector<Eigen::Vector3d>& vertices,
                      const std::vector<std::array<int, 3>>& triangles, const Eigen::Vector3d& p);

/// The inside test: p lies in `box` (the triangles' bounding box, so the
/// O(triangles) winding number is computed only there) and |winding_number| > 1/2.
/// Points on the surface may go either way.
bool winding_inside(const std::vector<Eigen::Vector3d>& vertices,
                    const std::vector<std::array<int, 3>>& triangles,
                    const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p);

}  // namespace grasp

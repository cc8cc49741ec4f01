#pragma once
/// @file
/// Pure geometry of point sets and indexed triangle sets, in the frame their points
/// are expressed in (the object frame O throughout grasp): the one bounding-box
/// helper.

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

}  // namespace grasp

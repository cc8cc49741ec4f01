#pragma once
/// @file
/// Pure geometry of point sets and indexed triangle sets, in the frame their points
/// are expressed in (the object frame O throughout grasp): the one bounding-box
/// helper, the one inside test, and the exact distance and overlap tests of the
/// hand's shapes (segments, capsules, a solid cylinder) against one triangle.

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

/// Squared distance between the segments [p0, p1] and [q0, q1] (Ericson, Real-Time
/// Collision Detection 5.1.9); either may be a point.
double segment_segment_distance_sq(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                   const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

/// The point of triangle abc nearest p (Ericson 5.1.5, by Voronoi regions).
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Squared distance between the segment [p0, p1] and the triangle abc: 0 when the
/// segment crosses the triangle, else the least of its endpoints' distances to the
/// triangle and its distances to the three edges (where a segment and a triangle
/// that do not meet come closest). A capsule of radius r about the segment meets
/// the triangle iff this is below r^2.
double segment_triangle_distance_sq(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                    const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c);

/// A solid circular cylinder: centre, unit axis, radius and half its height [m].
struct Cylinder {
  Eigen::Vector3d centre_O{0.0, 0.0, 0.0};
  Eigen::Vector3d axis_O{0.0, 0.0, 1.0};  ///< unit
  double radius{0.0};
  double half_height{0.0};

  /// The axis-aligned box around it (tight along each coordinate axis).
  Eigen::AlignedBox3d bounding_box() const;
};

/// Whether the triangle abc comes strictly inside the solid cylinder: the part of
/// the triangle between the two cap planes (a convex polygon, clipped exactly) comes
/// closer than the radius to the axis line. That polygon's distance to the line is
/// 0 where the line pierces it, else the least over its edges of the segment-to-line
/// distance (the distance is convex over the polygon).
bool cylinder_meets_triangle(const Cylinder& cylinder, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace grasp

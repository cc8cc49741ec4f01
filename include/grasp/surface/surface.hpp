#pragma once
/// @file
/// Surface geometry of a closed triangle mesh: checks and orientation, mass
/// properties, area-weighted sampling, ray casts, slices and distance queries.
/// CGAL lives behind this interface, in src/surface/surface.cpp only (hole
/// filling: grasp/surface/hole_filling.hpp).
///
/// Normals: a triangle's normal is its unit face normal by winding,
/// (b - a) x (c - a) / |.|, which is outward for a mesh that check_and_orient
/// has oriented.

#include <memory>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "grasp/common/geometry.hpp"
#include "grasp/common/random.hpp"
#include "grasp/mesh/mesh.hpp"

namespace grasp {

/// Topology of a mesh, and what check_and_orient did to it. Triangles with a
/// repeated vertex index are left out of the analysis (and left as they are).
struct MeshCheck {
  bool closed{false};    ///< every edge shared by exactly two triangles (false if none)
  bool manifold{false};  ///< no non-manifold edges (> 2 triangles) or pinch vertices
  /// The input, before any flipping: no two triangles traverse an edge in the same direction.
  bool consistently_oriented{false};
  bool reoriented{false};  ///< faces were flipped so that normals point outward
  /// The mesh now bounds a solid: closed, and every component consistently
  /// oriented outward (false when not closed, or closed but not orientable).
  bool outward{false};
  /// Connected components, triangles joined across edges shared by exactly two
  /// triangles (a pinch vertex or a non-manifold edge does not join).
  std::size_t components{0};
};

/// Checks the mesh; if it is closed, orients every component outward (flipping
/// faces as needed, in place): first consistently within each component, then the
/// whole component if its signed volume is negative. A flip swaps two indices of a
/// triangle; vertices, their indices and the triangle order are kept. A mesh that
/// is not closed is only reported on, never changed. Note that each component is
/// made outward on its own, so the inner shell of a hollow solid (a cavity) also
/// ends up facing away from its own inside, and mass_properties then adds it.
/// A closed mesh with pinch vertices (closed but not manifold) is oriented too.
/// @throws std::invalid_argument for a null mesh or a vertex index out of range.
MeshCheck check_and_orient(TriangleMesh* mesh);

/// Volume and centre of mass of the solid a closed, outward-oriented mesh bounds,
/// at uniform density.
struct MassProperties {
  double volume{0.0};                               ///< [m^3], > 0 when outward
  Eigen::Vector3d center_of_mass_O{0.0, 0.0, 0.0};  ///< [m]
};
/// By the divergence theorem (signed tetrahedra from the bounding-box centre):
/// exact up to rounding for a closed outward mesh. For an open mesh the numbers
/// depend on that reference point and mean little. With zero volume the centre of
/// mass is the bounding-box centre.
/// @throws std::invalid_argument for a vertex index out of range.
MassProperties mass_properties(const TriangleMesh& mesh);

/// A point on the surface with its outward face normal.
struct SurfacePoint {
  Eigen::Vector3d p_OS{0.0, 0.0, 0.0};      ///< [m]
  Eigen::Vector3d normal_O{0.0, 0.0, 1.0};  ///< outward unit normal of the face
  int triangle{-1};                         ///< index into mesh().triangles; -1 if none
};

/// Spatial queries over a fixed mesh (an AABB tree built once). Degenerate
/// (zero-area) triangles take no part in any query. Meant for a closed mesh that
/// check_and_orient has oriented; any mesh works (a triangle that does not fit the
/// halfedge structure is kept as a separate piece), but contains() and slice()
/// only mean something for a closed one (contains() degrades gracefully: near the
/// holes of an open mesh the winding number is fractional).
/// Every const member may be called concurrently from several threads: the face
/// tree is built in the constructor and queries only read it; the slicer's tree of
/// edges is built once, on the first slice() (std::call_once).
class Surface {
 public:
  /// Copies the mesh and builds the trees.
  /// @throws std::invalid_argument for a vertex index out of range.
  explicit Surface(const TriangleMesh& mesh);
  ~Surface();
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;

  /// `count` points, uniformly distributed by area; deterministic for the generator state.
  /// Each point takes exactly three draws of `rng` (triangle by cumulative area, then
  /// two barycentric coordinates, uniform with the square-root map), each draw made a
  /// double in [0, 1) by uniform01 (grasp/common/random.hpp), so the same seed gives
  /// the same points on every platform. Empty (and no draws) if count <= 0 or the area
  /// is zero.
  std::vector<SurfacePoint> sample(int count, std::mt19937_64& rng) const;
  /// The first surface hit along the ray origin + t dir, t > t_min (strictly; t in
  /// units of |dir|, dir need not be unit); nullopt if none, or if dir is zero or an
  /// input is not finite. From a point on the surface, t_min = 0 finds the next
  /// surface, not the start. A ray running inside a face hits it at its nearer end.
  std::optional<SurfacePoint> cast_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                       double t_min = 0.0) const;
  /// The polylines where the plane {x : n.x = offset} cuts the surface (n need not be
  /// unit; empty if n is zero). A closed polyline repeats its first point at the end;
  /// open ones arise only where the mesh has a boundary. Of faces lying in the plane
  /// only the boundary of the coplanar region is reported.
  std::vector<std::vector<Eigen::Vector3d>> slice(const Eigen::Vector3d& n, double offset) const;
  /// The nearest surface point to p (triangle -1 on an empty surface).
  SurfacePoint closest_point(const Eigen::Vector3d& p) const;
  /// Squared distance from p to the surface [m^2]; +inf on an empty surface.
  double squared_distance(const Eigen::Vector3d& p) const;
  /// Whether the capsule of radius r about the segment [p0, p1] meets the surface:
  /// some triangle is closer than r to the segment (segment_triangle_distance_sq,
  /// grasp/common/geometry.hpp: exact up to rounding). The same face tree as every
  /// other query; the walk stops at the first such triangle.
  bool capsule_hits(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double r) const;
  /// Distance from the segment [p0, p1] to the surface [m]; +inf on an empty surface.
  double segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) const;
  /// Whether the solid cylinder meets the surface: some triangle comes strictly
  /// inside it (cylinder_meets_triangle). A cylinder wholly inside a closed surface
  /// meets no triangle: test contains() for that.
  bool cylinder_hits(const Cylinder& cylinder) const;
  /// Whether p is inside the closed surface or on it: on it when squared_distance(p)
  /// is 0, else inside by the generalized winding number of the non-degenerate
  /// triangles (winding_inside, grasp/common/geometry.hpp: the one inside test, which
  /// Reachability's palm check uses too). O(triangles) for a p inside the bounding
  /// box. Inside nested outward shells counts as inside, so the cavity of a hollow
  /// solid that check_and_orient oriented is inside, as mass_properties counts it.
  /// False on an empty surface or for a non-finite p.
  bool contains(const Eigen::Vector3d& p) const;
  /// The mesh the queries answer about.
  const TriangleMesh& mesh() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace grasp

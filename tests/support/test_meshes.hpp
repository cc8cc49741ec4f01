#pragma once
/// @file
/// Small closed, outward-oriented meshes (counter-clockwise seen from outside) for
/// the tests and the benchmarks, so that expected values are analytic. All in
/// metres, in the object frame O.

#include <vector>

#include <Eigen/Core>

#include "grasp/mesh/mesh.hpp"

namespace grasp::testing {

/// A closed prism over a regular k-gon of circumradius r [m], z in [-h/2, h/2].
/// The first vertex sits at angle `phase` [rad]. Vertices: the bottom ring, the top
/// ring, then the bottom and top cap centres; 4 k triangles (side quads split along
/// bottom i to top i + 1, caps as fans). Large k makes a cylinder.
TriangleMesh make_prism(int k, double r, double h, double phase = 0.0);

/// UV sphere of the given radius [m] about `centre`: `slices` longitudes around z,
/// `stacks` latitude bands from pole to pole (even stacks put a vertex ring on the
/// equator). The poles are single vertices, vertex 0 the north pole. Every vertex
/// lies on the sphere, so the mesh is inscribed: its facets are at most
/// radius (1 - cos(pi / slices) cos(pi / (2 stacks))) inside it.
/// 2 slices (stacks - 1) triangles.
TriangleMesh uv_sphere(double radius, int slices, int stacks,
                       const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

/// The axis-aligned box [lo, hi] [m], 8 vertices (vertex i has x = hi.x iff bit 0 of
/// i is set, y by bit 1, z by bit 2) and 12 triangles: triangles 2k and 2k + 1 form
/// face k, in the order -x, +x, -y, +y, -z, +z.
TriangleMesh make_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

/// The boxes [lo, corner] and [corner, hi] [m], touching at the one vertex
/// `corner`, which both use by the same index (vertex 7 of the first box): a closed
/// mesh, every edge shared by two triangles, with a pinch vertex. Vertices 0-7 and
/// triangles 0-11 are make_box(lo, corner); then the second box's 7 other
/// vertices and its 12 triangles, in make_box's order.
TriangleMesh boxes_sharing_a_corner(const Eigen::Vector3d& lo, const Eigen::Vector3d& corner,
                                    const Eigen::Vector3d& hi);

/// The mesh without the triangles whose indices are listed (vertices kept).
TriangleMesh without_triangles(TriangleMesh mesh, std::vector<int> removed);

/// Swaps two indices of each listed triangle, turning it inside out.
void flip_triangles(TriangleMesh* mesh, const std::vector<int>& flipped);

/// make_box centred on the origin with full extents `size` [m].
TriangleMesh centered_box(const Eigen::Vector3d& size);

/// The paper's hex nut of example (a) as a solid: a hexagonal prism whose flats
/// are 25 mm from the z axis (corners 25 / cos(30 deg) mm), 10 mm high, z in
/// [-5, 5] mm, a corner on +x. (meshes/hex_nut.obj also has a hole.)
TriangleMesh hex_nut();

/// Signed volume by tetrahedra from the origin [m^3]: positive for a closed
/// outward mesh. Independent of mass_properties.
double signed_volume(const TriangleMesh& mesh);

}  // namespace grasp::testing

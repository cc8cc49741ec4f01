#pragma once
/// @file
/// Hole filling for an open mesh, to estimate the mass properties of the solid
/// it nearly bounds (a scan with holes). CGAL lives in src/surface/hole_filling.cpp
/// only. The patches are invented surface: use the filled mesh for mass
/// properties, never for placing fingers.

#include <cstddef>
#include <iosfwd>

#include "grasp/mesh/mesh.hpp"
#include "grasp/surface/surface.hpp"

namespace grasp {

/// A mesh with its holes patched, and how many there were.
struct HoleFilling {
  /// The input's vertices (copies appended where orienting split a pinch vertex or
  /// a non-manifold edge) and its triangles with distinct indices (some flipped
  /// so that each component is consistently oriented, not necessarily outward),
  /// then the patch triangles, which add no vertices.
  TriangleMesh mesh;
  std::size_t holes{0};         ///< boundary cycles found
  std::size_t holes_filled{0};  ///< of those, the ones patched
};

/// Fills every hole (boundary cycle) of the mesh with CGAL's triangulate_hole: a
/// 2D constrained Delaunay triangulation for a nearly planar hole, else the
/// minimum-area triangulation over the 3D Delaunay search space (the cubic
/// search too for a hole of at most 300 edges). The mesh is first made a
/// consistently oriented halfedge mesh by CGAL's orient_polygon_soup. A closed
/// mesh comes back with holes == 0.
/// @throws std::invalid_argument for a vertex index out of range.
HoleFilling fill_holes(const TriangleMesh& mesh);

/// Mass properties of an open mesh estimated from the filled solid.
struct FilledMassProperties {
  MassProperties mass;          ///< of the filled solid; meaningful only when closed
  std::size_t holes{0};         ///< boundary cycles found
  std::size_t holes_filled{0};  ///< of those, the ones patched
  /// Every hole was patched and the result is closed and oriented outward
  /// (check_and_orient: each component by its signed volume).
  bool closed{false};
};
bool operator==(const FilledMassProperties& a, const FilledMassProperties& b);
std::ostream& operator<<(std::ostream& os, const FilledMassProperties& f);

/// fill_holes, then check_and_orient and mass_properties of the result. The volume
/// may still be zero (a flat sheet's two sides cancel): the caller judges it.
/// @throws std::invalid_argument for a vertex index out of range.
FilledMassProperties filled_mass_properties(const TriangleMesh& mesh);

}  // namespace grasp

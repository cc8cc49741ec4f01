/// @file
/// CGAL's hole filling behind grasp/surface/hole_filling.hpp.

#include "grasp/surface/hole_filling.hpp"

#include "surface/mesh_indices.hpp"

#include <array>
#include <iterator>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

namespace grasp {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using HIndex = Mesh::Halfedge_index;
using FIndex = Mesh::Face_index;
using Polygons = std::vector<std::array<std::size_t, 3>>;

/// Holes with more edges than this skip CGAL's O(n^3) fallback search.
constexpr std::size_t kMaxCubicHole = 300;

/// The triangles with three distinct indices, as a consistently oriented soup
/// that is a valid halfedge mesh (orient_polygon_soup splits what does not fit).
void oriented_soup(const TriangleMesh& mesh, std::vector<Point>* points, Polygons* polys) {
  points->reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) points->emplace_back(v.x(), v.y(), v.z());
  for (const auto& t : mesh.triangles) {
    if (detail::repeats_index(t)) continue;
    polys->push_back({static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                      static_cast<std::size_t>(t[2])});
  }
  PMP::orient_polygon_soup(*points, *polys);
}

/// Patches the hole bordered by h; false (and the mesh untouched) if CGAL finds
/// no triangulation.
bool fill_hole(Mesh* sm, HIndex h) {
  const auto boundary = CGAL::halfedges_around_face(h, *sm);
  const auto edges = static_cast<std::size_t>(std::distance(boundary.begin(), boundary.end()));
  std::vector<FIndex> patch;
  PMP::triangulate_hole(
      *sm, h, std::back_inserter(patch),
      CGAL::parameters::use_2d_constrained_delaunay_triangulation(true).do_not_use_cubic_algorithm(
          edges > kMaxCubicHole));
  return !patch.empty();
}

/// The halfedge mesh back as a TriangleMesh (its vertices are never removed, so
/// vertex i is index i).
TriangleMesh triangle_mesh(const Mesh& sm) {
  TriangleMesh out;
  out.vertices.reserve(sm.number_of_vertices());
  for (const auto v : sm.vertices()) {
    const Point& p = sm.point(v);
    out.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  out.triangles.reserve(sm.number_of_faces());
  for (const auto f : sm.faces()) {
    std::array<int, 3> tri{};
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(sm.halfedge(f), sm))
      if (k < 3) tri[k++] = static_cast<int>(static_cast<std::size_t>(v));
    out.triangles.push_back(tri);
  }
  return out;
}

}  // namespace

HoleFilling fill_holes(const TriangleMesh& mesh) {
  detail::validate_indices(mesh, "fill_holes");
  std::vector<Point> points;
  Polygons polys;
  oriented_soup(mesh, &points, &polys);
  Mesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polys, sm);

  std::vector<HIndex> borders;
  PMP::extract_boundary_cycles(sm, std::back_inserter(borders));
  HoleFilling result;
  result.holes = borders.size();
  for (const HIndex h : borders)
    if (fill_hole(&sm, h)) ++result.holes_filled;
  result.mesh = triangle_mesh(sm);
  return result;
}

FilledMassProperties filled_mass_properties(const TriangleMesh& mesh) {
  HoleFilling filling = fill_holes(mesh);
  FilledMassProperties result;
  result.holes = filling.holes;
  result.holes_filled = filling.holes_filled;
  const MeshCheck check = check_and_orient(&filling.mesh);
  result.closed = check.closed && check.outward;
  if (result.closed) result.mass = mass_properties(filling.mesh);
  return result;
}

bool operator==(const FilledMassProperties& a, const FilledMassProperties& b) {
  return a.mass.volume == b.mass.volume && a.mass.center_of_mass_O == b.mass.center_of_mass_O &&
         a.holes == b.holes && a.holes_filled == b.holes_filled && a.closed == b.closed;
}

std::ostream& operator<<(std::ostream& os, const FilledMassProperties& f) {
  return os << "{holes " << f.holes << ", filled " << f.holes_filled << ", closed " << f.closed
            << ", volume " << f.mass.volume << ", com (" << f.mass.center_of_mass_O.transpose()
            << ")}";
}

}  // namespace grasp

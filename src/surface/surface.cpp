/// @file
/// CGAL behind grasp/surface.hpp (hole filling is in hole_filling.cpp).
///
/// Kernel: Exact_predicates_inexact_constructions_kernel, so the predicates the
/// AABB traversals and the slicer decide with (orientation, do_intersect) are
/// exact; constructed points are doubles.

#include "grasp/surface/surface.hpp"

#include "surface/mesh_indices.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_halfedge_graph_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_slicer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include "grasp/common/geometry.hpp"

namespace grasp {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using VIndex = Mesh::Vertex_index;
using FIndex = Mesh::Face_index;

using FacePrimitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using FaceTree = CGAL::AABB_tree<CGAL::AABB_traits<K, FacePrimitive>>;
using EdgePrimitive = CGAL::AABB_halfedge_graph_segment_primitive<Mesh>;
using EdgeTree = CGAL::AABB_tree<CGAL::AABB_traits<K, EdgePrimitive>>;
using VertexPointMap = boost::property_map<Mesh, CGAL::vertex_point_t>::type;
using Slicer = CGAL::Polygon_mesh_slicer<Mesh, K, VertexPointMap, EdgeTree>;

Point to_cgal(const Eigen::Vector3d& p) { return Point(p.x(), p.y(), p.z()); }
Eigen::Vector3d to_eigen(const Point& p) { return {p.x(), p.y(), p.z()}; }

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

using detail::repeats_index;
using detail::validate_indices;

/// Topology of an indexed triangle soup, from one sort of its directed edges.
struct SoupStats {
  std::size_t boundary_edges{0};         // undirected edges with one triangle
  std::size_t non_manifold_edges{0};     // undirected edges with more than two triangles
  std::size_t non_manifold_vertices{0};  // vertices whose triangles form several fans
  bool consistent{true};                 // no directed edge used twice
};

/// Union-find with path halving.
struct DisjointSets {
  std::vector<std::uint32_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) {
    for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<std::uint32_t>(i);
  }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

SoupStats soup_stats(const std::vector<std::array<std::size_t, 3>>& polys, std::size_t num_points) {
  struct E {
    std::uint32_t lo, hi, tri;
    std::uint8_t k;  // polys[tri][k] -> polys[tri][k + 1] is this edge
    bool forward;    // polys[tri][k] == lo
  };
  std::vector<E> edges;
  edges.reserve(3 * polys.size());
  for (std::size_t f = 0; f < polys.size(); ++f)
    for (std::uint8_t k = 0; k < 3; ++k) {
      const auto a = static_cast<std::uint32_t>(polys[f][k]);
      const auto b = static_cast<std::uint32_t>(polys[f][(k + 1) % 3]);
      const auto t = static_cast<std::uint32_t>(f);
      edges.push_back(a < b ? E{a, b, t, k, true} : E{b, a, t, k, false});
    }
  std::sort(edges.begin(), edges.end(),
            [](const E& x, const E& y) { return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi; });

  // Corners (3 f + k) around one vertex are joined across every edge with exactly
  // two triangles; a vertex whose corners end in more than one set is a pinch.
  DisjointSets corners(3 * polys.size());
  const auto corner_of = [&](const E& e, std::uint32_t v) {
    const std::uint32_t k = static_cast<std::size_t>(polys[e.tri][e.k]) == v ? e.k : (e.k + 1) % 3;
    return 3 * e.tri + k;
  };
  SoupStats s;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i, fwd = 0;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) {
      fwd += edges[j].forward ? 1 : 0;
      ++j;
    }
    const std::size_t count = j - i, bwd = count - fwd;
    if (count == 1) ++s.boundary_edges;
    if (count > 2) ++s.non_manifold_edges;
    if (fwd > 1 || bwd > 1) s.consistent = false;
    if (count == 2) {
      corners.unite(corner_of(edges[i], edges[i].lo), corner_of(edges[i + 1], edges[i].lo));
      corners.unite(corner_of(edges[i], edges[i].hi), corner_of(edges[i + 1], edges[i].hi));
    }
    i = j;
  }
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> fan(num_points, kNone);
  std::vector<char> pinched(num_points, 0);
  for (std::uint32_t c = 0; c < 3 * polys.size(); ++c) {
    const std::size_t v = polys[c / 3][c % 3];
    const std::uint32_t root = corners.find(c);
    if (fan[v] == kNone) {
      fan[v] = root;
    } else if (fan[v] != root && !pinched[v]) {
      pinched[v] = 1;
      ++s.non_manifold_vertices;
    }
  }
  return s;
}

/// Records which polygons PMP::orient_polygon_soup reversed. The soup orienter
/// copies its visitor, so the state lives outside and the visitor points at it.
struct SoupVisitor : PMP::Default_orientation_visitor {
  std::vector<char>* reversed{nullptr};
  void polygon_orientation_reversed(std::size_t p) { reversed->at(p) ^= 1; }
};

}  // namespace

// ---------------------------------------------------------------------------------
// check_and_orient

namespace {

/// The triangles with three distinct indices as a polygon soup. Triangles with a
/// repeated index have no edges to speak of: left out of the analysis and left
/// untouched.
struct Soup {
  std::vector<std::array<std::size_t, 3>> polys;
  std::vector<std::size_t> triangle;  // polygon -> index into mesh.triangles
};

Soup edge_soup(const TriangleMesh& mesh) {
  Soup soup;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    if (repeats_index(tri)) continue;
    soup.triangle.push_back(t);
    soup.polys.push_back({static_cast<std::size_t>(tri[0]), static_cast<std::size_t>(tri[1]),
                          static_cast<std::size_t>(tri[2])});
  }
  return soup;
}

/// The halfedge mesh whose vertex i is points[i] and face f is polys[f]; false
/// (and sm partly built) when some polygon does not fit.
bool build_halfedge_mesh(const std::vector<Point>& points,
                         const std::vector<std::array<std::size_t, 3>>& polys, Mesh* sm) {
  sm->reserve(static_cast<Mesh::size_type>(points.size()),
              static_cast<Mesh::size_type>(3 * polys.size() / 2),
              static_cast<Mesh::size_type>(polys.size()));
  for (const Point& p : points) sm->add_vertex(p);
  for (const auto& p : polys) {
    const FIndex f = sm->add_face(VIndex(static_cast<Mesh::size_type>(p[0])),
                                  VIndex(static_cast<Mesh::size_type>(p[1])),
                                  VIndex(static_cast<Mesh::size_type>(p[2])));
    if (f == Mesh::null_face()) return false;
  }
  return true;
}

using ComponentMap = Mesh::Property_map<FIndex, std::size_t>;

/// Six times the signed volume of each connected component, by tetrahedra from
/// the reference point ref_O. Positive iff the closed component's faces point
/// outward (whatever the reference point; the bounding-box centre keeps the sum
/// well conditioned). Unlike an extreme-vertex test it also gives the majority
/// answer on a slightly self-intersecting shell.
std::vector<double> component_volumes(const std::vector<Point>& points,
                                      const std::vector<std::array<std::size_t, 3>>& polys,
                                      const ComponentMap& fcc, std::size_t components,
                                      const Eigen::Vector3d& ref_O) {
  std::vector<double> signed_volume(components, 0.0);
  for (std::size_t f = 0; f < polys.size(); ++f) {
    const Eigen::Vector3d a = to_eigen(points[polys[f][0]]) - ref_O;
    const Eigen::Vector3d b = to_eigen(points[polys[f][1]]) - ref_O;
    const Eigen::Vector3d c = to_eigen(points[polys[f][2]]) - ref_O;
    signed_volume[fcc[FIndex(static_cast<Mesh::size_type>(f))]] += a.dot(b.cross(c));
  }
  return signed_volume;
}

/// Orients *mesh outward by flipping input triangles (vertex indices never
/// change): polygon f ends up flipped iff orient_polygon_soup reversed it or its
/// component has negative volume, not both. Returns whether any triangle flipped.
bool write_back_orientation(const Soup& soup, const std::vector<char>& reversed,
                            const ComponentMap& fcc, const std::vector<double>& signed_volume,
                            TriangleMesh* mesh) {
  bool flipped = false;
  for (std::size_t f = 0; f < soup.polys.size(); ++f) {
    const bool flip_component = signed_volume[fcc[FIndex(static_cast<Mesh::size_type>(f))]] < 0.0;
    if ((reversed[f] != 0) == flip_component) continue;
    auto& tri = mesh->triangles[soup.triangle[f]];
    std::swap(tri[1], tri[2]);
    flipped = true;
  }
  return flipped;
}

}  // namespace

MeshCheck check_and_orient(TriangleMesh* mesh) {
  if (mesh == nullptr) throw std::invalid_argument("check_and_orient: null mesh");
  validate_indices(*mesh, "check_and_orient");
  MeshCheck result;
  Soup soup = edge_soup(*mesh);
  if (soup.polys.empty()) {
    result.manifold = true;
    result.consistently_oriented = true;
    return result;
  }

  const SoupStats stats = soup_stats(soup.polys, mesh->vertices.size());
  result.consistently_oriented = stats.consistent;
  result.closed = stats.boundary_edges == 0 && stats.non_manifold_edges == 0;
  result.manifold = stats.non_manifold_edges == 0 && stats.non_manifold_vertices == 0;

  std::vector<Point> points;
  points.reserve(mesh->vertices.size());
  for (const auto& v : mesh->vertices) points.push_back(to_cgal(v));

  // A soup that is a valid halfedge mesh goes in as it is. Anything else is first
  // made one by orient_polygon_soup: consistent orientation per component (the
  // reversals are logged), vertices at pinches and non-manifold edges duplicated
  // (appended; their positions are copies, so the geometry below is unchanged).
  std::vector<char> reversed(soup.polys.size(), 0);
  if (!(result.manifold && result.consistently_oriented)) {
    SoupVisitor visitor;
    visitor.reversed = &reversed;
    PMP::orient_polygon_soup(points, soup.polys, CGAL::parameters::visitor(visitor));
  }

  Mesh sm;
  if (!build_halfedge_mesh(points, soup.polys, &sm)) {
    // Not expected after orient_polygon_soup; report what we know, touch nothing.
    result.components = 0;
    return result;
  }
  const ComponentMap fcc = sm.add_property_map<FIndex, std::size_t>("f:grasp_cc", 0).first;
  result.components = PMP::connected_components(sm, fcc);
  if (!result.closed || !CGAL::is_closed(sm)) return result;

  const Eigen::AlignedBox3d box = bounding_box(mesh->vertices);
  const Eigen::Vector3d ref = 0.5 * (box.min() + box.max());
  const std::vector<double> signed_volume =
      component_volumes(points, soup.polys, fcc, result.components, ref);
  result.reoriented = write_back_orientation(soup, reversed, fcc, signed_volume, mesh);
  result.outward = true;
  return result;
}

// ---------------------------------------------------------------------------------
// mass_properties

MassProperties mass_properties(const TriangleMesh& mesh) {
  validate_indices(mesh, "mass_properties");
  MassProperties mp;
  if (mesh.triangles.empty()) return mp;
  // Signed tetrahedra from a reference point r near the mesh (the bounding-box
  // centre): V = sum det(a, b, c) / 6, V c = sum det(a, b, c) / 6 (a + b + c) / 4,
  // with a, b, c relative to r. Exact for a closed outward mesh.
  const Eigen::AlignedBox3d box = bounding_box(mesh.vertices, mesh.triangles);
  const Eigen::Vector3d ref = 0.5 * (box.min() + box.max());
  double six_volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // 24 x first moment about ref
  for (const auto& tri : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[tri[0]] - ref;
    const Eigen::Vector3d b = mesh.vertices[tri[1]] - ref;
    const Eigen::Vector3d c = mesh.vertices[tri[2]] - ref;
    const double det = a.dot(b.cross(c));
    six_volume += det;
    moment += det * (a + b + c);
  }
  mp.volume = six_volume / 6.0;
  mp.center_of_mass_O =
      six_volume != 0.0 ? Eigen::Vector3d(ref + moment / (4.0 * six_volume)) : ref;
  return mp;
}

// ---------------------------------------------------------------------------------
// Surface

struct Surface::Impl {
  TriangleMesh mesh;
  std::vector<Eigen::Vector3d> normals;  // per triangle; zero when degenerate
  std::vector<double> cumulative_area;   // per triangle
  std::size_t last_positive{0};          // last triangle with positive area
  Mesh sm;
  std::vector<int> face_triangle;                   // sm face index -> triangle index
  std::vector<std::array<int, 3>> solid_triangles;  // the non-degenerate ones, for contains()
  Eigen::AlignedBox3d solid_box;                    // of their vertices
  FaceTree face_tree;
  // The slicer's tree of edges, built on the first slice() only: strategies that
  // never slice do not pay for it.
  mutable std::once_flag slicer_once;
  mutable EdgeTree edge_tree;
  mutable std::unique_ptr<Slicer> slicer;

  SurfacePoint make_point(const Point& p, FIndex f) const {
    SurfacePoint s;
    s.p_OS = to_eigen(p);
    s.triangle = face_triangle[static_cast<std::size_t>(f)];
    s.normal_O = normals[static_cast<std::size_t>(s.triangle)];
    return s;
  }
};

Surface::Surface(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  validate_indices(mesh, "Surface");
  Impl& m = *impl_;
  m.mesh = mesh;

  const std::size_t nt = mesh.triangles.size();
  m.normals.assign(nt, Eigen::Vector3d::Zero());
  m.cumulative_area.assign(nt, 0.0);
  double total = 0.0;
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d cross = (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                                      .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
    const double norm = cross.norm();
    if (norm > 0.0 && std::isfinite(norm)) {
      m.normals[t] = cross / norm;
      total += 0.5 * norm;
      m.last_positive = t;
    }
    m.cumulative_area[t] = total;
  }

  // The halfedge mesh over the same vertices. A triangle that does not fit
  // (non-manifold or inconsistently oriented there) gets its own copies of its
  // vertices, so every non-degenerate triangle is in the trees.
  m.sm.reserve(static_cast<Mesh::size_type>(mesh.vertices.size()),
               static_cast<Mesh::size_type>(3 * nt / 2), static_cast<Mesh::size_type>(nt));
  for (const auto& v : mesh.vertices) m.sm.add_vertex(to_cgal(v));
  m.face_triangle.reserve(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    if (m.normals[t].isZero()) continue;  // degenerate: no area, no normal
    const auto& tri = mesh.triangles[t];
    FIndex f = m.sm.add_face(VIndex(static_cast<Mesh::size_type>(tri[0])),
                             VIndex(static_cast<Mesh::size_type>(tri[1])),
                             VIndex(static_cast<Mesh::size_type>(tri[2])));
    if (f == Mesh::null_face()) {
      const VIndex a = m.sm.add_vertex(to_cgal(mesh.vertices[tri[0]]));
      const VIndex b = m.sm.add_vertex(to_cgal(mesh.vertices[tri[1]]));
      const VIndex c = m.sm.add_vertex(to_cgal(mesh.vertices[tri[2]]));
      f = m.sm.add_face(a, b, c);
    }
    if (static_cast<std::size_t>(f) != m.face_triangle.size())
      throw std::logic_error("Surface: unexpected face index");
    m.face_triangle.push_back(static_cast<int>(t));
    m.solid_triangles.push_back(tri);
  }
  m.solid_box = bounding_box(mesh.vertices, m.solid_triangles);

  if (m.sm.number_of_faces() == 0) return;
  // Build the face tree now, so that the const queries only read.
  m.face_tree.insert(faces(m.sm).first, faces(m.sm).second, m.sm);
  m.face_tree.build();
  m.face_tree.accelerate_distance_queries();
}

Surface::~Surface() = default;

const TriangleMesh& Surface::mesh() const { return impl_->mesh; }

std::vector<SurfacePoint> Surface::sample(int count, std::mt19937_64& rng) const {
  const Impl& m = *impl_;
  std::vector<SurfacePoint> out;
  if (count <= 0 || m.cumulative_area.empty() || !(m.cumulative_area.back() > 0.0)) return out;
  const double total = m.cumulative_area.back();
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double u = uniform01(rng) * total;
    const double r1 = uniform01(rng);
    const double r2 = uniform01(rng);
    // The first triangle whose cumulative area exceeds u: zero-area triangles
    // have empty intervals and are never chosen.
    auto it = std::upper_bound(m.cumulative_area.begin(), m.cumulative_area.end(), u);
    std::size_t t = static_cast<std::size_t>(it - m.cumulative_area.begin());
    if (t >= m.cumulative_area.size()) t = m.last_positive;  // u rounded up to total
    const auto& tri = m.mesh.triangles[t];
    const Eigen::Vector3d& a = m.mesh.vertices[tri[0]];
    const Eigen::Vector3d& b = m.mesh.vertices[tri[1]];
    const Eigen::Vector3d& c = m.mesh.vertices[tri[2]];
    const double s = std::sqrt(r1);
    SurfacePoint p;
    p.p_OS = (1.0 - s) * a + (s * (1.0 - r2)) * b + (s * r2) * c;
    p.normal_O = m.normals[t];
    p.triangle = static_cast<int>(t);
    out.push_back(p);
  }
  return out;
}

std::optional<SurfacePoint> Surface::cast_ray(const Eigen::Vector3d& origin,
                                              const Eigen::Vector3d& dir, double t_min) const {
  const Impl& m = *impl_;
  const double dd = dir.squaredNorm();
  if (m.sm.number_of_faces() == 0 || !finite(origin) || !finite(dir) || !(dd > 0.0) ||
      !std::isfinite(dd) || !std::isfinite(t_min))
    return std::nullopt;
  const auto param = [&](const Point& p) { return (to_eigen(p) - origin).dot(dir) / dd; };
  const Eigen::Vector3d source = origin + t_min * dir;
  const K::Ray_3 ray(to_cgal(source), Vector(dir.x(), dir.y(), dir.z()));

  // The hit nearest the source; a ray along a face hits it in a segment, whose
  // nearer end counts. Returns the parameter of the chosen point, or -inf.
  const auto nearest_point = [&](const auto& variant, Point* point) -> double {
    if (const Point* p = boost::get<Point>(&variant)) {
      *point = *p;
      return param(*p);
    }
    if (const K::Segment_3* s = boost::get<K::Segment_3>(&variant)) {
      const double t0 = param(s->source()), t1 = param(s->target());
      const bool first = (t0 > t_min && t0 <= t1) || !(t1 > t_min);
      *point = first ? s->source() : s->target();
      return first ? t0 : t1;
    }
    return -std::numeric_limits<double>::infinity();
  };

  if (const auto hit = m.face_tree.first_intersection(ray)) {
    Point p;
    if (nearest_point(hit->first, &p) > t_min) return m.make_point(p, hit->second);
  } else {
    return std::nullopt;
  }
  // The first hit is at the source itself (t == t_min, e.g. a ray leaving the
  // surface with t_min = 0): take the nearest hit strictly beyond it.
  using Hit = FaceTree::Intersection_and_primitive_id<K::Ray_3>::Type;
  std::vector<Hit> hits;
  m.face_tree.all_intersections(ray, std::back_inserter(hits));
  double best_t = std::numeric_limits<double>::infinity();
  std::optional<SurfacePoint> best;
  for (const Hit& h : hits) {
    Point p;
    const double t = nearest_point(h.first, &p);
    if (t > t_min && t < best_t) {
      best_t = t;
      best = m.make_point(p, h.second);
    }
  }
  return best;
}

std::vector<std::vector<Eigen::Vector3d>> Surface::slice(const Eigen::Vector3d& n,
                                                         double offset) const {
  const Impl& m = *impl_;
  std::vector<std::vector<Eigen::Vector3d>> out;
  if (m.sm.number_of_faces() == 0 || !finite(n) || !std::isfinite(offset) || n.isZero())
    return out;
  std::call_once(m.slicer_once, [&m] {
    Mesh& sm = const_cast<Mesh&>(m.sm);  // the tree and the slicer only read it
    m.edge_tree.insert(edges(sm).first, edges(sm).second, sm);
    m.edge_tree.build();
    m.slicer = std::make_unique<Slicer>(sm, m.edge_tree);
  });
  std::vector<std::vector<Point>> polylines;
  (*m.slicer)(K::Plane_3(n.x(), n.y(), n.z(), -offset), std::back_inserter(polylines));
  out.reserve(polylines.size());
  for (const auto& pl : polylines) {
    std::vector<Eigen::Vector3d> line;
    line.reserve(pl.size());
    for (const Point& p : pl) line.push_back(to_eigen(p));
    out.push_back(std::move(line));
  }
  return out;
}

SurfacePoint Surface::closest_point(const Eigen::Vector3d& p) const {
  const Impl& m = *impl_;
  if (m.sm.number_of_faces() == 0 || !finite(p)) return SurfacePoint{};
  const auto cp = m.face_tree.closest_point_and_primitive(to_cgal(p));
  return m.make_point(cp.first, cp.second);
}

double Surface::squared_distance(const Eigen::Vector3d& p) const {
  const Impl& m = *impl_;
  if (m.sm.number_of_faces() == 0 || !finite(p)) return std::numeric_limits<double>::infinity();
  return m.face_tree.squared_distance(to_cgal(p));
}

namespace {

// Whether the segment [p0, p1] meets the box [lo, hi] (slab test).
bool segment_meets_box(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const double* lo,
                       const double* hi) {
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double d = p1(k) - p0(k);
    if (d == 0.0) {
      if (p0(k) < lo[k] || p0(k) > hi[k]) return false;
      continue;
    }
    double a = (lo[k] - p0(k)) / d, b = (hi[k] - p0(k)) / d;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

// Squared distance between two boxes: a lower bound on the distance between
// anything inside them.
double box_distance_sq(const CGAL::Bbox_3& a, const Eigen::AlignedBox3d& b) {
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double gap = std::max({a.min(k) - b.max()(k), b.min()(k) - a.max(k), 0.0});
    d2 += gap * gap;
  }
  return d2;
}

// The queries of the hand's shapes, as CGAL face-tree traversals (the tree's
// internal traversal interface: go_further, intersection, do_intersect).
struct ShapeWalk {
  const std::vector<Eigen::Vector3d>& vertices;
  const std::vector<std::array<int, 3>>& triangles;
  const std::vector<int>& face_triangle;
  const std::vector<Eigen::Vector3d>& normals;  // unit, per triangle

  template <class Primitive>
  std::size_t triangle_index(const Primitive& primitive) const {
    return static_cast<std::size_t>(face_triangle[static_cast<std::size_t>(primitive.id())]);
  }
  template <class Primitive>
  const std::array<int, 3>& triangle_of(const Primitive& primitive) const {
    return triangles[triangle_index(primitive)];
  }
};

// Stops at the first triangle closer than r to the segment.
struct CapsuleWalk : ShapeWalk {
  Eigen::Vector3d p0, p1;
  double r{0.0}, r2{0.0};
  double lo[3], hi[3];  // the segment's box grown by r: nodes outside it are skipped
  bool found{false};

  bool go_further() const { return !found; }
  template <class Query, class Primitive>
  void intersection(const Query&, const Primitive& primitive) {
    const std::size_t index = triangle_index(primitive);
    const auto& t = triangles[index];
    const Eigen::Vector3d& a = vertices[t[0]];
    // Both ends farther than r from the triangle's plane, on the same side: so is
    // the segment (a cheap exit for most triangles the box test lets through; the
    // margin keeps it from deciding anything the exact test would not).
    const Eigen::Vector3d& n = normals[index];
    const double h0 = n.dot(p0 - a), h1 = n.dot(p1 - a), far = r * (1.0 + 1e-9);
    if ((h0 > far && h1 > far) || (h0 < -far && h1 < -far)) return;
    found = segment_triangle_distance_sq(p0, p1, a, vertices[t[1]], vertices[t[2]]) < r2;
  }
  template <class Query, class Node>
  bool do_intersect(const Query&, const Node& node) const {
    const CGAL::Bbox_3& b = node.bbox();
    for (int k = 0; k < 3; ++k)
      if (b.max(k) < lo[k] || b.min(k) > hi[k]) return false;
    const double blo[3] = {b.xmin() - r, b.ymin() - r, b.zmin() - r};
    const double bhi[3] = {b.xmax() + r, b.ymax() + r, b.zmax() + r};
    return segment_meets_box(p0, p1, blo, bhi);
  }
};

// The least distance from the segment, pruning nodes no nearer than the best so far.
struct SegmentDistanceWalk : ShapeWalk {
  Eigen::Vector3d p0, p1;
  Eigen::AlignedBox3d box;  // of the segment
  double best2{std::numeric_limits<double>::infinity()};

  bool go_further() const { return best2 > 0.0; }
  template <class Query, class Primitive>
  void intersection(const Query&, const Primitive& primitive) {
    const auto& t = triangle_of(primitive);
    best2 = std::min(best2, segment_triangle_distance_sq(p0, p1, vertices[t[0]], vertices[t[1]],
                                                         vertices[t[2]]));
  }
  template <class Query, class Node>
  bool do_intersect(const Query&, const Node& node) const {
    return box_distance_sq(node.bbox(), box) < best2;
  }
};

// Stops at the first triangle that comes inside the cylinder.
struct CylinderWalk : ShapeWalk {
  Cylinder cylinder;
  Eigen::AlignedBox3d box;  // around the cylinder
  bool found{false};

  bool go_further() const { return !found; }
  template <class Query, class Primitive>
  void intersection(const Query&, const Primitive& primitive) {
    const auto& t = triangle_of(primitive);
    found = cylinder_meets_triangle(cylinder, vertices[t[0]], vertices[t[1]], vertices[t[2]]);
  }
  template <class Query, class Node>
  bool do_intersect(const Query&, const Node& node) const {
    return box_distance_sq(node.bbox(), box) == 0.0;
  }
};

}  // namespace

bool Surface::capsule_hits(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double r) const {
  const Impl& m = *impl_;
  if (m.sm.number_of_faces() == 0 || !finite(p0) || !finite(p1) || !(r > 0.0)) return false;
  CapsuleWalk walk{
      {m.mesh.vertices, m.mesh.triangles, m.face_triangle, m.normals}, p0, p1, r, r * r, {}, {}};
  for (int k = 0; k < 3; ++k) {
    walk.lo[k] = std::min(p0(k), p1(k)) - r;
    walk.hi[k] = std::max(p0(k), p1(k)) + r;
  }
  m.face_tree.traversal(0, walk);
  return walk.found;
}

double Surface::segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) const {
  const Impl& m = *impl_;
  if (m.sm.number_of_faces() == 0 || !finite(p0) || !finite(p1))
    return std::numeric_limits<double>::infinity();
  SegmentDistanceWalk walk{
      {m.mesh.vertices, m.mesh.triangles, m.face_triangle, m.normals}, p0, p1, {}};
  walk.box = Eigen::AlignedBox3d(p0.cwiseMin(p1), p0.cwiseMax(p1));
  m.face_tree.traversal(0, walk);
  return std::sqrt(walk.best2);
}

bool Surface::cylinder_hits(const Cylinder& cylinder) const {
  const Impl& m = *impl_;
  if (m.sm.number_of_faces() == 0 || !finite(cylinder.centre_O) || !finite(cylinder.axis_O))
    return false;
  CylinderWalk walk{{m.mesh.vertices, m.mesh.triangles, m.face_triangle, m.normals}, cylinder, {}};
  walk.box = cylinder.bounding_box();
  m.face_tree.traversal(0, walk);
  return walk.found;
}

bool Surface::contains(const Eigen::Vector3d& p) const {
  const Impl& m = *impl_;
  if (m.sm.number_of_faces() == 0 || !finite(p)) return false;
  // Outside the box of the triangles it is neither on nor inside them: no query.
  if (!m.solid_box.contains(p)) return false;
  return squared_distance(p) == 0.0 ||
         winding_inside(m.mesh.vertices, m.solid_triangles, m.solid_box, p);
}

namespace detail {

void validate_indices(const TriangleMesh& mesh, const char* where) {
  const auto n = static_cast<long long>(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.triangles[t][k];
      if (i < 0 || i >= n)
        throw std::invalid_argument(std::string(where) + ": triangle " + std::to_string(t) +
                                    " has vertex index " + std::to_string(i) + " outside [0, " +
                                    std::to_string(n) + ")");
    }
}

}  // namespace detail

}  // namespace grasp

// Tests of grasp/surface.hpp: mesh checks and orientation, mass properties,
// sampling, ray casts, slices, distance and inside queries. The meshes are built
// here, so the expected values are analytic.

#include "grasp/surface/surface.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "grasp/common/math.hpp"
#include "support/test_meshes.hpp"

namespace grasp {
namespace {

using testing::make_box;
using testing::make_prism;
using testing::uv_sphere;

/// The 0.06 x 0.04 x 0.1 m box centred at the origin.
TriangleMesh centered_box() { return testing::centered_box(Eigen::Vector3d(0.06, 0.04, 0.1)); }

void flip_all(TriangleMesh* m) {
  for (auto& t : m->triangles) std::swap(t[1], t[2]);
}

/// Distance from the origin-centred sphere centre to the nearest face plane: the
/// polyhedron contains the ball of this radius and lies in the circumscribed ball.
double inradius(const TriangleMesh& m, const Eigen::Vector3d& centre) {
  double r = 1e300;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    r = std::min(r, std::abs(n.dot(a - centre)));
  }
  return r;
}

/// Volume by pyramids from an interior point: sum area * height / 3. A formula
/// independent of mass_properties' signed tetrahedra, exact for a convex polyhedron.
double pyramid_volume(const TriangleMesh& m, const Eigen::Vector3d& apex) {
  double v = 0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const Eigen::Vector3d cr = (b - a).cross(c - a);
    const double area = 0.5 * cr.norm();
    v += area * cr.normalized().dot(a - apex) / 3.0;
  }
  return v;
}

// ----------------------------------------------------------------------------- checks

TEST(SurfaceCheck, BoxIsClosedManifoldOutward) {
  TriangleMesh box = centered_box();
  const TriangleMesh before = box;
  const MeshCheck c = check_and_orient(&box);
  EXPECT_TRUE(c.closed);
  EXPECT_TRUE(c.manifold);
  EXPECT_TRUE(c.consistently_oriented);
  EXPECT_FALSE(c.reoriented);
  EXPECT_TRUE(c.outward);
  EXPECT_EQ(c.components, 1u);
  EXPECT_EQ(box.triangles, before.triangles);
}

TEST(SurfaceCheck, InvertedBoxIsReoriented) {
  TriangleMesh box = centered_box();
  flip_all(&box);
  EXPECT_LT(mass_properties(box).volume, 0.0);
  const MeshCheck c = check_and_orient(&box);
  EXPECT_TRUE(c.closed);
  EXPECT_TRUE(c.manifold);
  EXPECT_TRUE(c.consistently_oriented);  // consistently, but inward
  EXPECT_TRUE(c.reoriented);
  EXPECT_EQ(c.components, 1u);
  EXPECT_EQ(box.vertices, centered_box().vertices);
  EXPECT_EQ(box.triangles.size(), 12u);
  EXPECT_NEAR(mass_properties(box).volume, 0.06 * 0.04 * 0.1, 1e-12 * 2.4e-4);
  // A second pass finds nothing to do.
  EXPECT_FALSE(check_and_orient(&box).reoriented);
}

TEST(SurfaceCheck, PartlyFlippedBoxIsMadeConsistentAndOutward) {
  TriangleMesh box = centered_box();
  std::swap(box.triangles[3][1], box.triangles[3][2]);
  std::swap(box.triangles[8][1], box.triangles[8][2]);
  const MeshCheck c = check_and_orient(&box);
  EXPECT_TRUE(c.closed);
  EXPECT_TRUE(c.manifold);
  EXPECT_FALSE(c.consistently_oriented);
  EXPECT_TRUE(c.reoriented);
  EXPECT_EQ(c.components, 1u);
  EXPECT_EQ(box.triangles, centered_box().triangles);
}

TEST(SurfaceCheck, OpenBoxIsReportedAndLeftAlone) {
  TriangleMesh box = centered_box();
  box.triangles.erase(box.triangles.begin() + 10, box.triangles.end());  // no +z face
  flip_all(&box);
  const TriangleMesh before = box;
  const MeshCheck c = check_and_orient(&box);
  EXPECT_FALSE(c.closed);
  EXPECT_TRUE(c.manifold);
  EXPECT_TRUE(c.consistently_oriented);
  EXPECT_FALSE(c.reoriented);
  EXPECT_FALSE(c.outward);
  EXPECT_EQ(c.components, 1u);
  EXPECT_EQ(box.triangles, before.triangles);
  // The other queries do not crash on it either.
  const Surface s(box);
  std::mt19937_64 rng(1);
  EXPECT_EQ(s.sample(100, rng).size(), 100u);
  EXPECT_FALSE(s.slice(Eigen::Vector3d::UnitZ(), 0.0).empty());
  (void)s.contains(Eigen::Vector3d::Zero());
}

TEST(SurfaceCheck, BoxesSharingACornerAreOrientedPerComponent) {
  // Closed (every edge has two triangles) but not manifold at the shared vertex.
  TriangleMesh m =
      testing::boxes_sharing_a_corner(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.01, 0.02, 0.03),
                                      Eigen::Vector3d(0.05, 0.04, 0.04));
  for (std::size_t t = 12; t < m.triangles.size(); ++t)
    std::swap(m.triangles[t][1], m.triangles[t][2]);
  const MeshCheck c = check_and_orient(&m);
  EXPECT_TRUE(c.closed);
  EXPECT_FALSE(c.manifold);
  EXPECT_TRUE(c.consistently_oriented);
  EXPECT_TRUE(c.reoriented);
  EXPECT_TRUE(c.outward);
  EXPECT_EQ(c.components, 2u);
  EXPECT_EQ(m.vertices.size(), 15u);  // vertex positions and indices kept
  EXPECT_NEAR(mass_properties(m).volume, 0.01 * 0.02 * 0.03 + 0.04 * 0.02 * 0.01, 1e-18);
}

TEST(SurfaceCheck, PinchedBoxesWithFlippedFacesComeOutExact) {
  // Some faces of the first box flipped, most of the second's (so that making it
  // consistent alone would turn it inward): check_and_orient must undo every flip.
  const Eigen::Vector3d lo(-0.02, -0.01, 0.0), corner(0.01, 0.02, 0.03), hi(0.05, 0.04, 0.07);
  const TriangleMesh expected = testing::boxes_sharing_a_corner(lo, corner, hi);
  TriangleMesh m = expected;
  testing::flip_triangles(&m, {1, 4, 9, 12, 13, 14, 15, 16, 17, 18, 20});
  const MeshCheck c = check_and_orient(&m);
  EXPECT_TRUE(c.closed);
  EXPECT_FALSE(c.manifold);
  EXPECT_FALSE(c.consistently_oriented);
  EXPECT_TRUE(c.reoriented);
  EXPECT_TRUE(c.outward);
  EXPECT_EQ(c.components, 2u);
  EXPECT_EQ(m.triangles, expected.triangles);
  const double v1 = (corner - lo).prod(), v2 = (hi - corner).prod();
  const Eigen::Vector3d com = (v1 * 0.5 * (lo + corner) + v2 * 0.5 * (corner + hi)) / (v1 + v2);
  const MassProperties mp = mass_properties(m);
  EXPECT_NEAR(mp.volume, v1 + v2, 1e-12 * (v1 + v2));
  EXPECT_LT((mp.center_of_mass_O - com).norm(), 1e-12 * 0.1) << mp.center_of_mass_O.transpose();
}

TEST(SurfaceCheck, ClosedButNonOrientableIsNotOutward) {
  // The 6-vertex projective plane: every edge in two triangles, every vertex a
  // disc, and no consistent orientation exists.
  TriangleMesh m;
  m.vertices = {{0, 0, 1}, {1, 0, 0}, {0.3, 1, 0}, {-0.8, 0.6, 0}, {-0.8, -0.6, 0}, {0.3, -1, 0.2}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 1},
                 {1, 2, 4}, {2, 3, 5}, {3, 4, 1}, {4, 5, 2}, {5, 1, 3}};
  const MeshCheck c = check_and_orient(&m);
  EXPECT_TRUE(c.closed);
  EXPECT_TRUE(c.manifold);
  EXPECT_FALSE(c.consistently_oriented);
  EXPECT_FALSE(c.outward);
}

TEST(SurfaceCheck, NonManifoldEdgeDoesNotCrash) {
  // Three triangles on the edge (0, 1), plus an isolated vertex and a degenerate triangle.
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {5, 5, 5}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {2, 2, 4}};
  const TriangleMesh before = m;
  const MeshCheck c = check_and_orient(&m);
  EXPECT_FALSE(c.closed);
  EXPECT_FALSE(c.manifold);
  EXPECT_FALSE(c.consistently_oriented);
  EXPECT_FALSE(c.reoriented);
  EXPECT_EQ(m.triangles, before.triangles);
  const Surface s(m);
  EXPECT_NEAR(s.squared_distance(Eigen::Vector3d(0.2, 0.2, -1)), 1.0, 1e-15);
}

TEST(SurfaceCheck, TwoSpheresAreTwoComponents) {
  TriangleMesh m = uv_sphere(0.01, 12, 8);
  const TriangleMesh other = uv_sphere(0.02, 12, 8, Eigen::Vector3d(0.1, 0, 0));
  const int n = static_cast<int>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (auto t : other.triangles) {
    for (int& i : t) i += n;
    std::swap(t[1], t[2]);
    m.triangles.push_back(t);
  }
  const MeshCheck c = check_and_orient(&m);
  EXPECT_TRUE(c.closed);
  EXPECT_TRUE(c.manifold);
  EXPECT_TRUE(c.consistently_oriented);
  EXPECT_TRUE(c.reoriented);
  EXPECT_EQ(c.components, 2u);
  EXPECT_GT(mass_properties(m).volume, 0.0);
}

TEST(SurfaceCheck, BadIndicesThrow) {
  TriangleMesh m = centered_box();
  m.triangles[4][2] = 8;
  EXPECT_THROW(check_and_orient(&m), std::invalid_argument);
  EXPECT_THROW(mass_properties(m), std::invalid_argument);
  EXPECT_THROW(Surface{m}, std::invalid_argument);
  EXPECT_THROW(check_and_orient(nullptr), std::invalid_argument);
}

TEST(SurfaceCheck, EmptyMesh) {
  TriangleMesh m;
  const MeshCheck c = check_and_orient(&m);
  EXPECT_FALSE(c.closed);
  EXPECT_EQ(c.components, 0u);
  const Surface s(m);
  std::mt19937_64 rng(1);
  EXPECT_TRUE(s.sample(10, rng).empty());
  EXPECT_FALSE(s.cast_ray(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(s.slice(Eigen::Vector3d::UnitZ(), 0).empty());
  EXPECT_FALSE(s.contains(Eigen::Vector3d::Zero()));
  EXPECT_EQ(s.closest_point(Eigen::Vector3d::Zero()).triangle, -1);
  EXPECT_TRUE(std::isinf(s.squared_distance(Eigen::Vector3d::Zero())));
}

// ----------------------------------------------------------------------------- mass

TEST(SurfaceMass, BoxIsExact) {
  const Eigen::Vector3d lo(0.01, -0.02, 0.03), size(0.06, 0.04, 0.1);
  const MassProperties mp = mass_properties(make_box(lo, lo + size));
  const double v = size.prod();
  EXPECT_NEAR(mp.volume, v, 1e-12 * v);
  EXPECT_NEAR((mp.center_of_mass_O - (lo + 0.5 * size)).norm(), 0.0, 1e-12 * 0.1);
}

TEST(SurfaceMass, SphereWithinDiscretisationBounds) {
  const Eigen::Vector3d centre(0.1, -0.2, 0.05);
  const double r = 0.04;
  const TriangleMesh s = uv_sphere(r, 44, 24, centre);
  ASSERT_EQ(s.triangles.size(), 2024u);
  const MassProperties mp = mass_properties(s);
  // The polyhedron's own volume, by a different formula.
  EXPECT_NEAR(mp.volume, pyramid_volume(s, centre), 1e-13 * mp.volume);
  // Inscribed in the ball of radius r, containing the ball of the inradius.
  const double ri = inradius(s, centre);
  EXPECT_LT(mp.volume, 4.0 / 3.0 * kPi * r * r * r);
  EXPECT_GT(mp.volume, 4.0 / 3.0 * kPi * ri * ri * ri);
  EXPECT_LT((mp.center_of_mass_O - centre).norm(), 1e-15);
  std::printf("    sphere: V = %.9e, 4/3 pi r^3 = %.9e, inradius bound %.9e\n", mp.volume,
              4.0 / 3.0 * kPi * r * r * r, 4.0 / 3.0 * kPi * ri * ri * ri);
}

TEST(SurfaceMass, CylinderIsThePrismVolume) {
  const double r = 0.03, h = 0.08;
  const int n = 64;
  const MassProperties mp = mass_properties(make_prism(n, r, h));
  const double prism = 0.5 * n * r * r * std::sin(2 * kPi / n) * h;  // regular n-gon prism
  EXPECT_NEAR(mp.volume, prism, 1e-12 * prism);
  EXPECT_LT(mp.volume, kPi * r * r * h);
  EXPECT_LT(mp.center_of_mass_O.norm(), 1e-15);
}

// ----------------------------------------------------------------------------- sampling

TEST(SurfaceSample, BoxSamplesAreOnTheSurfaceWithOutwardNormals) {
  const TriangleMesh box = centered_box();
  const Surface s(box);
  std::mt19937_64 rng(7);
  const auto samples = s.sample(2000, rng);
  ASSERT_EQ(samples.size(), 2000u);
  const Eigen::Vector3d half(0.03, 0.02, 0.05);
  for (const SurfacePoint& p : samples) {
    EXPECT_LT(s.squared_distance(p.p_OS), 1e-20);
    EXPECT_NEAR(p.normal_O.norm(), 1.0, 1e-15);
    ASSERT_GE(p.triangle, 0);
    ASSERT_LT(p.triangle, 12);
    // The normal is the axis of its face, and the point lies on that face's plane.
    const int face = p.triangle / 2, axis = face / 2;
    const double sign = face % 2 ? 1.0 : -1.0;
    EXPECT_EQ(p.normal_O, sign * Eigen::Vector3d::Unit(axis));
    EXPECT_NEAR(p.p_OS[axis], sign * half[axis], 1e-16);
    EXPECT_TRUE((p.p_OS.cwiseAbs().array() <= half.array() + 1e-16).all());
  }
}

TEST(SurfaceSample, BoxFacesAreHitInProportionToArea) {
  const Surface s(centered_box());
  std::mt19937_64 rng(12345);
  const int n = 20000;
  const auto samples = s.sample(n, rng);
  std::array<int, 6> count{};
  for (const SurfacePoint& p : samples) ++count[static_cast<std::size_t>(p.triangle / 2)];
  const double ax = 0.04 * 0.1, ay = 0.06 * 0.1, az = 0.06 * 0.04;
  const double total = 2 * (ax + ay + az);
  const std::array<double, 6> share{ax / total, ax / total, ay / total,
                                    ay / total, az / total, az / total};
  for (int f = 0; f < 6; ++f) {
    const double expected = n * share[f];
    const double sigma = std::sqrt(n * share[f] * (1 - share[f]));
    EXPECT_LT(std::abs(count[f] - expected), 3 * sigma) << "face " << f;
    std::printf("    face %d: %5d samples, expected %.1f +- %.1f\n", f, count[f], expected, sigma);
  }
}

TEST(SurfaceSample, SphereNormalsPointOutward) {
  const Surface s(uv_sphere(0.04, 44, 24));
  std::mt19937_64 rng(99);
  double worst = 1.0;
  for (const SurfacePoint& p : s.sample(5000, rng)) {
    EXPECT_LT(s.squared_distance(p.p_OS), 1e-20);
    EXPECT_NEAR(p.normal_O.norm(), 1.0, 1e-15);
    worst = std::min(worst, p.normal_O.dot(p.p_OS.normalized()));
  }
  EXPECT_GT(worst, 0.99);
  std::printf("    min normal . p/|p| = %.6f\n", worst);
}

TEST(SurfaceSample, SameSeedSameSamplesOtherSeedOtherSamples) {
  const Surface s(uv_sphere(0.04, 44, 24));
  std::mt19937_64 a(2024), b(2024), c(2025);
  const auto sa = s.sample(500, a), sb = s.sample(500, b), sc = s.sample(500, c);
  ASSERT_EQ(sa.size(), sb.size());
  int differ = 0;
  for (std::size_t i = 0; i < sa.size(); ++i) {
    EXPECT_EQ(sa[i].p_OS, sb[i].p_OS);  // bitwise
    EXPECT_EQ(sa[i].normal_O, sb[i].normal_O);
    EXPECT_EQ(sa[i].triangle, sb[i].triangle);
    differ += sa[i].p_OS != sc[i].p_OS ? 1 : 0;
  }
  EXPECT_EQ(differ, 500);
  // Exactly three draws per sample, and nothing else.
  std::mt19937_64 fresh(2024);
  fresh.discard(3 * 500);
  EXPECT_EQ(a, fresh);
  // Zero or negative counts draw nothing.
  EXPECT_TRUE(s.sample(0, a).empty());
  EXPECT_TRUE(s.sample(-3, a).empty());
  EXPECT_EQ(a, fresh);
}

// ----------------------------------------------------------------------------- rays

TEST(SurfaceRay, FromTheBoxCentreAlongX) {
  const Surface s(centered_box());
  const auto hit = s.cast_ray(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->p_OS.x(), 0.03, 1e-17);
  EXPECT_NEAR(hit->p_OS.y(), 0.0, 1e-17);
  EXPECT_NEAR(hit->p_OS.z(), 0.0, 1e-17);
  EXPECT_EQ(hit->normal_O, Eigen::Vector3d::UnitX());
  EXPECT_EQ(hit->triangle / 2, 1);  // the +x face
  // An unnormalised direction: t is in its units, the hit is the same.
  const auto hit2 = s.cast_ray(Eigen::Vector3d::Zero(), Eigen::Vector3d(5, 0, 0));
  ASSERT_TRUE(hit2);
  EXPECT_NEAR(hit2->p_OS.x(), 0.03, 1e-17);
}

TEST(SurfaceRay, FromOutsideAndTMin) {
  const Surface s(centered_box());
  const Eigen::Vector3d o(-1, 0.001, 0.002), d = Eigen::Vector3d::UnitX();
  auto hit = s.cast_ray(o, d);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->p_OS.x(), -0.03, 1e-16);
  EXPECT_EQ(hit->normal_O, -Eigen::Vector3d::UnitX());
  // Skipping the entry (t = 0.97) finds the exit.
  hit = s.cast_ray(o, d, 0.98);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->p_OS.x(), 0.03, 1e-16);
  EXPECT_EQ(hit->normal_O, Eigen::Vector3d::UnitX());
  EXPECT_FALSE(s.cast_ray(o, d, 1.04));
  // From a point on the surface, t > 0 strictly: the far side, not the start.
  hit = s.cast_ray(Eigen::Vector3d(0.03, 0.001, 0.002), -d);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->p_OS.x(), -0.03, 1e-16);
  // Misses, and degenerate directions.
  EXPECT_FALSE(s.cast_ray(o, -d));
  EXPECT_FALSE(s.cast_ray(Eigen::Vector3d(-1, 0.5, 0), d));
  EXPECT_FALSE(s.cast_ray(o, Eigen::Vector3d::Zero()));
}

TEST(SurfaceRay, SphereHitsAreOnTheSphere) {
  const double r = 0.04;
  const Surface s(uv_sphere(r, 44, 24));
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;  // only to pick test directions
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d d(g(rng), g(rng), g(rng));
    const auto hit = s.cast_ray(Eigen::Vector3d::Zero(), d);
    ASSERT_TRUE(hit);
    EXPECT_LT(s.squared_distance(hit->p_OS), 1e-20);
    EXPECT_GT(hit->normal_O.dot(d.normalized()), 0.99);
    EXPECT_LE(hit->p_OS.norm(), r * (1 + 1e-12));
    EXPECT_GE(hit->p_OS.norm(), inradius(s.mesh(), Eigen::Vector3d::Zero()) * (1 - 1e-12));
  }
}

// ----------------------------------------------------------------------------- slices

TEST(SurfaceSlice, CylinderAtZeroIsOneClosedPolyline) {
  const double r = 0.03;
  const int n = 64;
  const Surface s(make_prism(n, r, 0.08));
  const auto lines = s.slice(Eigen::Vector3d::UnitZ(), 0.0);
  ASSERT_EQ(lines.size(), 1u);
  const auto& l = lines[0];
  ASSERT_GE(l.size(), static_cast<std::size_t>(n) + 1);
  EXPECT_EQ(l.front(), l.back());  // closed
  double rmin = 1, rmax = 0;
  for (const auto& p : l) {
    EXPECT_NEAR(p.z(), 0.0, 1e-17);
    rmin = std::min(rmin, p.head<2>().norm());
    rmax = std::max(rmax, p.head<2>().norm());
  }
  // Each point is on a vertical edge (radius r) or on a diagonal's midpoint
  // (radius r cos(pi / n)).
  EXPECT_LE(rmax, r * (1 + 1e-12));
  EXPECT_GE(rmin, r * std::cos(kPi / n) * (1 - 1e-12));
  std::printf("    %zu points, radius in [%.9f, %.9f], r = %.3f\n", l.size(), rmin, rmax, r);
}

TEST(SurfaceSlice, TiltedAndMissingPlanes) {
  const Surface s(uv_sphere(0.04, 44, 24));
  // n need not be unit: 2 (x + y) = 0.02 is the plane at distance 0.01 / sqrt(2).
  const auto lines = s.slice(Eigen::Vector3d(2, 2, 0), 0.02);
  ASSERT_EQ(lines.size(), 1u);
  for (const auto& p : lines[0]) EXPECT_NEAR(2 * (p.x() + p.y()), 0.02, 1e-15);
  EXPECT_TRUE(s.slice(Eigen::Vector3d::UnitZ(), 0.05).empty());
  EXPECT_TRUE(s.slice(Eigen::Vector3d::Zero(), 0.0).empty());
}

// ----------------------------------------------------------------------------- distance

TEST(SurfaceDistance, ClosestPointOnTheBox) {
  const Surface s(centered_box());
  const SurfacePoint c = s.closest_point(Eigen::Vector3d(0.1, 0.01, -0.02));
  EXPECT_NEAR((c.p_OS - Eigen::Vector3d(0.03, 0.01, -0.02)).norm(), 0.0, 1e-16);
  EXPECT_EQ(c.normal_O, Eigen::Vector3d::UnitX());
  EXPECT_EQ(c.triangle / 2, 1);
  EXPECT_NEAR(s.squared_distance(Eigen::Vector3d(0.1, 0.01, -0.02)), 0.07 * 0.07, 1e-17);
  // From inside: the nearest face.
  EXPECT_NEAR(s.squared_distance(Eigen::Vector3d(0, 0.015, 0)), 0.005 * 0.005, 1e-18);
  // To a corner.
  EXPECT_NEAR(s.squared_distance(Eigen::Vector3d(0.04, 0.03, 0.06)), 3e-4, 1e-17);
}

TEST(SurfaceContains, BoxAndSphere) {
  const Surface box(centered_box());
  EXPECT_TRUE(box.contains(Eigen::Vector3d::Zero()));
  EXPECT_TRUE(box.contains(Eigen::Vector3d(0.029, 0.019, 0.049)));
  EXPECT_TRUE(box.contains(Eigen::Vector3d(-0.029, -0.019, -0.049)));
  EXPECT_FALSE(box.contains(Eigen::Vector3d(0.031, 0, 0)));
  EXPECT_FALSE(box.contains(Eigen::Vector3d(0, 0, 0.051)));
  EXPECT_FALSE(box.contains(Eigen::Vector3d(1, 1, 1)));
  EXPECT_TRUE(box.contains(Eigen::Vector3d(0.03, 0, 0)));  // on the boundary counts
  // Through a vertex and along edges, where the vertical ray is ambiguous.
  EXPECT_TRUE(box.contains(Eigen::Vector3d(0, 0, 0.01)));
  EXPECT_TRUE(box.contains(Eigen::Vector3d(-0.03 + 1e-9, 0.02 - 1e-9, 0)));

  const Surface sphere(uv_sphere(0.04, 44, 24));
  EXPECT_TRUE(sphere.contains(Eigen::Vector3d::Zero()));
  EXPECT_TRUE(sphere.contains(Eigen::Vector3d(0.02, -0.02, 0.02)));
  EXPECT_FALSE(sphere.contains(Eigen::Vector3d(0.05, 0, 0)));
  EXPECT_FALSE(sphere.contains(Eigen::Vector3d(0.03, 0.03, 0.0)));
}

// contains() is the winding-number test: a shell counts once per turn around p.
TEST(SurfaceContains, NestedShellsCountByWindingNumber) {
  const TriangleMesh outer =
      make_box(Eigen::Vector3d::Constant(-0.03), Eigen::Vector3d::Constant(0.03));
  const TriangleMesh inner =
      make_box(Eigen::Vector3d::Constant(-0.01), Eigen::Vector3d::Constant(0.01));
  TriangleMesh hollow = outer;
  const int offset = static_cast<int>(hollow.vertices.size());
  hollow.vertices.insert(hollow.vertices.end(), inner.vertices.begin(), inner.vertices.end());
  for (auto t : inner.triangles)
    hollow.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const Eigen::Vector3d in_cavity(0.001, 0.002, 0.003), in_wall(0.02, 0.001, 0.002);
  // Both shells outward (check_and_orient orients each component so): the cavity
  // has winding number 2 and counts as inside, as mass_properties adds its volume.
  const Surface both_outward(hollow);
  EXPECT_TRUE(both_outward.contains(in_cavity));
  EXPECT_TRUE(both_outward.contains(in_wall));
  EXPECT_FALSE(both_outward.contains(Eigen::Vector3d(0.04, 0, 0)));
  // The inner shell facing into the cavity: a true hollow, winding number 0 there.
  for (std::size_t t = outer.triangles.size(); t < hollow.triangles.size(); ++t)
    std::swap(hollow.triangles[t][1], hollow.triangles[t][2]);
  const Surface hollowed(hollow);
  EXPECT_FALSE(hollowed.contains(in_cavity));
  EXPECT_TRUE(hollowed.contains(in_wall));
}

TEST(SurfaceThreads, ConcurrentQueriesMatchSerial) {
  const Surface s(uv_sphere(0.04, 44, 24));
  std::mt19937_64 rng(3);
  std::vector<Eigen::Vector3d> pts;
  for (const SurfacePoint& p : s.sample(400, rng)) pts.push_back(p.p_OS * 1.3);
  const auto work = [&](std::vector<double>* out) {
    for (const auto& p : pts) {
      const auto hit = s.cast_ray(Eigen::Vector3d::Zero(), p);
      out->push_back(hit ? hit->p_OS.norm() : -1.0);
      out->push_back(s.squared_distance(p * 0.5));
      out->push_back(s.closest_point(p).p_OS.x());
      out->push_back(s.contains(p * 0.7) ? 1.0 : 0.0);
      out->push_back(static_cast<double>(s.slice(p, 0.001).size()));
      std::mt19937_64 local(static_cast<unsigned>(out->size()));
      out->push_back(s.sample(3, local)[2].p_OS.y());
    }
  };
  std::vector<double> serial;
  work(&serial);
  std::vector<std::vector<double>> results(4);
  std::vector<std::thread> threads;
  for (auto& r : results) threads.emplace_back(work, &r);
  for (auto& t : threads) t.join();
  for (const auto& r : results) EXPECT_EQ(r, serial);
}

}  // namespace
}  // namespace grasp

// Tests of grasp/common/geometry.hpp, random.hpp and math.hpp against analytic
// answers on the shared meshes.
#include "grasp/common/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

#include <gtest/gtest.h>

#include "grasp/common/math.hpp"
#include "grasp/common/random.hpp"
#include "support/test_meshes.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;

TEST(Math, PiIsTheNearestDouble) { EXPECT_EQ(kPi, std::acos(-1.0)); }

TEST(Random, Uniform01IsTheTop53BitsOfOneDraw) {
  std::mt19937_64 a(123), b(123);
  for (int k = 0; k < 1000; ++k) {
    const double u = uniform01(a);
    ASSERT_EQ(u, static_cast<double>(b() >> 11) / 9007199254740992.0);  // 2^53
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(BoundingBox, OfPointsAndOfTheVerticesTrianglesUse) {
  TriangleMesh m = testing::make_box(Vector3d(-0.01, 0.02, -0.03), Vector3d(0.04, 0.05, 0.06));
  const Eigen::AlignedBox3d all = bounding_box(m.vertices);
  EXPECT_EQ(all.min(), Vector3d(-0.01, 0.02, -0.03));
  EXPECT_EQ(all.max(), Vector3d(0.04, 0.05, 0.06));
  m.vertices.emplace_back(1.0, -1.0, 1.0);  // used by no triangle
  EXPECT_EQ(bounding_box(m.vertices).max().x(), 1.0);
  const Eigen::AlignedBox3d used = bounding_box(m.vertices, m.triangles);
  EXPECT_EQ(used.min(), all.min());
  EXPECT_EQ(used.max(), all.max());
  EXPECT_TRUE(bounding_box({}).isEmpty());
  EXPECT_TRUE(bounding_box(m.vertices, {}).isEmpty());
}

TEST(WindingNumber, CountsTheTurnsOfEachShell) {
  const TriangleMesh s = testing::uv_sphere(0.04, 32, 32);
  EXPECT_NEAR(winding_number(s.vertices, s.triangles, Vector3d::Zero()), 1.0, 1e-12);
  EXPECT_NEAR(winding_number(s.vertices, s.triangles, Vector3d(0.01, -0.02, 0.03)), 1.0, 1e-12);
  EXPECT_NEAR(winding_number(s.vertices, s.triangles, Vector3d(0.05, 0.0, 0.0)), 0.0, 1e-12);
  TriangleMesh inward = s;
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(winding_number(inward.vertices, inward.triangles, Vector3d::Zero()), -1.0, 1e-12);
  // A sphere inside the sphere, both outward: 2 in the middle.
  TriangleMesh nested = s;
  const TriangleMesh inner = testing::uv_sphere(0.01, 16, 16);
  const int offset = static_cast<int>(nested.vertices.size());
  nested.vertices.insert(nested.vertices.end(), inner.vertices.begin(), inner.vertices.end());
  for (auto t : inner.triangles)
    nested.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  EXPECT_NEAR(winding_number(nested.vertices, nested.triangles, Vector3d::Zero()), 2.0, 1e-12);
  EXPECT_NEAR(winding_number(nested.vertices, nested.triangles, Vector3d(0.02, 0, 0)), 1.0, 1e-12);
}

TEST(WindingNumber, IsHalfAtTheCentreOfAnOpenHemisphere) {
  // The upper half of the UV sphere (stacks even: the equator is a vertex ring)
  // subtends half the sphere at its centre.
  TriangleMesh s = testing::uv_sphere(0.04, 32, 32);
  TriangleMesh upper = s;
  upper.triangles.clear();
  for (const auto& t : s.triangles)
    if (s.vertices[t[0]].z() + s.vertices[t[1]].z() + s.vertices[t[2]].z() > 0)
      upper.triangles.push_back(t);
  EXPECT_NEAR(winding_number(upper.vertices, upper.triangles, Vector3d::Zero()), 0.5, 1e-12);
}

// Differential against the analytic sphere: inside the inscribed mesh's inradius
// is inside, beyond the sphere is outside; zero disagreements.
TEST(WindingInside, AgreesWithTheAnalyticSphere) {
  const double r = 0.04;
  const int slices = 32, stacks = 32;
  const TriangleMesh s = testing::uv_sphere(r, slices, stacks);
  const Eigen::AlignedBox3d box = bounding_box(s.vertices, s.triangles);
  const double facet_depth = r * (1.0 - std::cos(kPi / slices) * std::cos(kPi / (2 * stacks)));
  std::mt19937_64 rng(5);
  int checked = 0, disagreements = 0;
  for (int k = 0; k < 4000; ++k) {
    const Vector3d p(0.1 * (2 * uniform01(rng) - 1), 0.1 * (2 * uniform01(rng) - 1),
                     0.1 * (2 * uniform01(rng) - 1));
    const double d = p.norm();
    if (d > r - facet_depth - 1e-6 && d < r + 1e-6) continue;  // between mesh and sphere
    ++checked;
    if (winding_inside(s.vertices, s.triangles, box, p) != (d < r)) ++disagreements;
  }
  EXPECT_GT(checked, 3900);
  EXPECT_EQ(disagreements, 0);
  // Outside the box it does not even look.
  EXPECT_FALSE(winding_inside(s.vertices, s.triangles, Eigen::AlignedBox3d(), Vector3d::Zero()));
}

// The hand's shape tests against an independent computation: the distance from a
// point moving along the segment to the triangle is convex in the segment
// parameter, so a ternary search over closest_point_on_triangle finds the segment's
// distance; and the triangle is inside the cylinder where a dense sample says so.
Vector3d random_point(std::mt19937_64& rng, double half) {
  return Vector3d(half * (2 * uniform01(rng) - 1), half * (2 * uniform01(rng) - 1),
                  half * (2 * uniform01(rng) - 1));
}

double searched_distance_sq(const Vector3d& p0, const Vector3d& p1, const Vector3d& a,
                            const Vector3d& b, const Vector3d& c) {
  auto f = [&](double s) {
    const Vector3d p = p0 + s * (p1 - p0);
    return (closest_point_on_triangle(p, a, b, c) - p).squaredNorm();
  };
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    (f(m1) < f(m2) ? hi : lo) = f(m1) < f(m2) ? m2 : m1;
  }
  return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))});
}

TEST(SegmentTriangleDistance, MatchesASearchAlongTheSegment) {
  std::mt19937_64 rng(3);
  int crossing = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vector3d a = random_point(rng, 1), b = random_point(rng, 1), c = random_point(rng, 1);
    const Vector3d p0 = random_point(rng, 1.5), p1 = random_point(rng, 1.5);
    const double exact = segment_triangle_distance_sq(p0, p1, a, b, c);
    const double searched = searched_distance_sq(p0, p1, a, b, c);
    crossing += exact == 0.0;
    ASSERT_NEAR(std::sqrt(exact), std::sqrt(searched), 1e-7) << "trial " << k;
  }
  EXPECT_GT(crossing, 100);  // both kinds of configuration are exercised
}

TEST(SegmentTriangleDistance, PointsParallelAndInPlaneSegments) {
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_DOUBLE_EQ(
      segment_triangle_distance_sq(Vector3d(0.2, 0.2, 2), Vector3d(0.2, 0.2, 2), a, b, c), 4.0);
  EXPECT_DOUBLE_EQ(
      segment_triangle_distance_sq(Vector3d(-1, 0.2, 0.5), Vector3d(2, 0.2, 0.5), a, b, c), 0.25);
  EXPECT_EQ(segment_triangle_distance_sq(Vector3d(0.1, 0.1, 0), Vector3d(0.2, 0.2, 0), a, b, c),
            0.0);
  EXPECT_EQ(segment_triangle_distance_sq(Vector3d(0.2, 0.2, -1), Vector3d(0.2, 0.2, 1), a, b, c),
            0.0);
  EXPECT_DOUBLE_EQ(segment_triangle_distance_sq(Vector3d(2, 2, 0), Vector3d(3, 3, 0), a, b, c),
                   4.5);
}

TEST(CylinderMeetsTriangle, AgreesWithADenseSampleOfTheTriangle) {
  std::mt19937_64 rng(4);
  int hits = 0, misses = 0, unclear = 0;
  for (int k = 0; k < 1500; ++k) {
    Cylinder cyl;
    cyl.axis_O = random_point(rng, 1).normalized();
    cyl.radius = 0.2 + 0.5 * uniform01(rng);
    cyl.half_height = 0.05 + 0.4 * uniform01(rng);
    const Vector3d a = random_point(rng, 1), b = random_point(rng, 1), c = random_point(rng, 1);
    // The sample's verdict, and whether it is clear of the boundary by 1e-3.
    bool inside = false, near = false;
    const int m = 120;
    for (int i = 0; i <= m; ++i)
      for (int j = 0; i + j <= m; ++j) {
        const Vector3d p = a + (double(i) / m) * (b - a) + (double(j) / m) * (c - a);
        const Vector3d q = p - cyl.centre_O;
        const double h = std::abs(q.dot(cyl.axis_O));
        const double radial = (q - q.dot(cyl.axis_O) * cyl.axis_O).norm();
        inside |= h < cyl.half_height && radial < cyl.radius;
        near |= h < cyl.half_height + 2e-2 && radial < cyl.radius + 2e-2;
      }
    const bool got = cylinder_meets_triangle(cyl, a, b, c);
    if (inside) {
      ASSERT_TRUE(got) << "trial " << k;
      ++hits;
    } else if (!near) {
      ASSERT_FALSE(got) << "trial " << k;
      ++misses;
    } else {
      ++unclear;  // within the sample's resolution of the boundary
    }
  }
  EXPECT_GT(hits, 200);
  EXPECT_GT(misses, 200);
  EXPECT_LT(unclear, 300);
}

TEST(CylinderMeetsTriangle, ABigTriangleThroughTheMiddleAndOnePastTheCap) {
  Cylinder cyl;
  cyl.radius = 0.1;
  cyl.half_height = 0.05;  // axis z through the origin
  // A large triangle across the axis: none of its edges comes near, but the axis pierces it.
  EXPECT_TRUE(cylinder_meets_triangle(cyl, Vector3d(-10, -10, 0), Vector3d(10, -10, 0),
                                      Vector3d(0, 10, 0)));
  // The same just above the cap, and just beside the rim.
  EXPECT_FALSE(cylinder_meets_triangle(cyl, Vector3d(-10, -10, 0.051), Vector3d(10, -10, 0.051),
                                       Vector3d(0, 10, 0.051)));
  EXPECT_FALSE(cylinder_meets_triangle(cyl, Vector3d(0.101, -1, -1), Vector3d(0.101, 1, -1),
                                       Vector3d(0.101, 0, 1)));
  EXPECT_TRUE(cylinder_meets_triangle(cyl, Vector3d(0.099, -1, -1), Vector3d(0.099, 1, -1),
                                      Vector3d(0.099, 0, 1)));
  const Eigen::AlignedBox3d box = cyl.bounding_box();
  EXPECT_DOUBLE_EQ(box.max().x(), 0.1);
  EXPECT_DOUBLE_EQ(box.max().z(), 0.05);
}

}  // namespace
}  // namespace grasp

// Tests of grasp/common/geometry.hpp, random.hpp and math.hpp against analytic
// answers on the shared meshes.
#include "grasp/common/geometry.hpp"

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

}  // namespace
}  // namespace grasp

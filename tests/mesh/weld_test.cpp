// Welding by exact position (src/mesh/weld.cpp, a hash of exact coordinates):
// first-occurrence order, exact comparison, and agreement with an obvious quadratic weld.

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "mesh/weld.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;
using mesh_detail::weld_corners;

/// The obvious weld: each corner becomes the first earlier vertex at its position.
TriangleMesh slow_weld(const std::vector<Vector3d>& p_OC) {
  TriangleMesh out;
  for (std::size_t i = 0; i < p_OC.size(); i += 3) {
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      const Vector3d& p = p_OC[i + static_cast<std::size_t>(k)];
      std::size_t v = 0;
      while (v < out.vertices.size() && out.vertices[v] != p) ++v;
      if (v == out.vertices.size()) out.vertices.push_back(p);
      t[static_cast<std::size_t>(k)] = static_cast<int>(v);
    }
    out.triangles.push_back(t);
  }
  return out;
}

TEST(Weld, KeepsTheOrderOfFirstOccurrence) {
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(1, 1, 0);
  const TriangleMesh m = weld_corners({c, a, b, b, d, a, c, a, b});
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[0], c);
  EXPECT_EQ(m.vertices[1], a);
  EXPECT_EQ(m.vertices[2], b);
  EXPECT_EQ(m.vertices[3], d);
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{2, 3, 1}));
  EXPECT_EQ(m.triangles[2], (std::array<int, 3>{0, 1, 2}));
}

TEST(Weld, ComparesPositionsExactly) {
  const Vector3d a(1, 0, 0), b(std::nextafter(1.0, 2.0), 0, 0), c(0, 1e-300, 0);
  const TriangleMesh m = weld_corners({a, b, c, c, b, a});
  EXPECT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{2, 1, 0}));
  EXPECT_TRUE(weld_corners({}).vertices.empty());
}

TEST(Weld, AgreesWithTheObviousWeldOnRandomSoups) {
  std::mt19937_64 rng(20240607);
  std::uniform_int_distribution<int> grid(-2, 2), triangles(1, 60);
  int disagreements = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vector3d> p_OC(3 * static_cast<std::size_t>(triangles(rng)));
    for (Vector3d& p : p_OC) p = 0.01 * Vector3d(grid(rng), grid(rng), grid(rng));
    const TriangleMesh fast = weld_corners(p_OC), slow = slow_weld(p_OC);
    if (fast.vertices != slow.vertices || fast.triangles != slow.triangles) ++disagreements;
  }
  EXPECT_EQ(disagreements, 0);
}

}  // namespace
}  // namespace grasp

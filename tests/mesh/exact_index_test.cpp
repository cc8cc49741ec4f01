// The exact-position hash index of src/mesh/weld.hpp against a std::map by exact
// coordinates (what CGAL's merge_duplicate_points_in_polygon_soup uses).

#include "mesh/weld.hpp"

#include <map>
#include <random>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

namespace grasp::mesh_detail {
namespace {

TEST(ExactIndex, WeldNumbersPositionsInOrderOfFirstOccurrenceLikeAnOrderedMap) {
  std::mt19937_64 rng(9);
  // Corners drawn from a small pool, so most repeat; some differ in the last bit only.
  std::vector<Eigen::Vector3d> pool;
  for (int k = 0; k < 500; ++k) {
    Eigen::Vector3d p(double(rng() % 1000) / 7.0, double(rng() % 1000) / 3.0, 0.25);
    pool.push_back(p);
    if (k % 10 == 0) pool.push_back(Eigen::Vector3d(std::nextafter(p.x(), 1e9), p.y(), p.z()));
  }
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 3 * 4000; ++k) corners.push_back(pool[rng() % pool.size()]);

  const TriangleMesh mesh = weld_corners(corners);
  std::map<std::tuple<double, double, double>, int> reference;
  std::vector<Eigen::Vector3d> order;
  ASSERT_EQ(mesh.triangles.size(), 4000u);
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector3d& p = corners[i];
    const auto key = std::make_tuple(p.x(), p.y(), p.z());
    auto it = reference.find(key);
    if (it == reference.end()) {
      it = reference.emplace(key, static_cast<int>(order.size())).first;
      order.push_back(p);
    }
    EXPECT_EQ(mesh.triangles[i / 3][i % 3], it->second) << "corner " << i;
  }
  ASSERT_EQ(mesh.vertices.size(), order.size());
  for (std::size_t v = 0; v < order.size(); ++v) EXPECT_EQ(mesh.vertices[v], order[v]);
}

TEST(ExactIndex, GrowsPastItsExpectedSize) {
  ExactIndex<float> index(1);  // far too small: it must grow and keep every number
  for (int k = 0; k < 10000; ++k) {
    bool added = false;
    EXPECT_EQ(index.insert({float(k), 0.5f, -1.0f}, &added), k);
    EXPECT_TRUE(added);
  }
  for (int k = 0; k < 10000; k += 7) {
    bool added = true;
    EXPECT_EQ(index.insert({float(k), 0.5f, -1.0f}, &added), k);
    EXPECT_FALSE(added);
  }
  EXPECT_EQ(index.keys().size(), 10000u);
}

}  // namespace
}  // namespace grasp::mesh_detail

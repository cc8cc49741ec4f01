// Tests of grasp/surface/hole_filling.hpp: open meshes whose filled solid is
// known analytically (a box missing whole faces, a UV sphere missing its polar
// caps), and holes with curved rims, which may only come close to the closed mesh.

#include "grasp/surface/hole_filling.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "grasp/common/math.hpp"
#include "support/test_meshes.hpp"

namespace grasp {
namespace {

using testing::flip_triangles;
using testing::without_triangles;

const Eigen::Vector3d kLo(0.01, -0.02, 0.03), kSize(0.06, 0.04, 0.1);

TriangleMesh box() { return testing::make_box(kLo, kLo + kSize); }

/// Expects the box's exact volume and centre.
void expect_box(const FilledMassProperties& f) {
  EXPECT_TRUE(f.closed) << f;
  EXPECT_NEAR(f.mass.volume, kSize.prod(), 1e-12 * kSize.prod()) << f;
  EXPECT_LT((f.mass.center_of_mass_O - (kLo + 0.5 * kSize)).norm(), 1e-12 * 0.1) << f;
}

TEST(HoleFilling, ClosedMeshHasNoHoles) {
  const HoleFilling h = fill_holes(box());
  EXPECT_EQ(h.holes, 0u);
  EXPECT_EQ(h.holes_filled, 0u);
  EXPECT_EQ(h.mesh.triangles.size(), 12u);
  const FilledMassProperties f = filled_mass_properties(box());
  EXPECT_EQ(f.holes, 0u);
  expect_box(f);
}

TEST(HoleFilling, BoxMissingAnyOneFaceIsRefilledExactly) {
  for (int face = 0; face < 6; ++face) {
    SCOPED_TRACE(face);
    const TriangleMesh open = without_triangles(box(), {2 * face, 2 * face + 1});
    const HoleFilling h = fill_holes(open);
    EXPECT_EQ(h.holes, 1u);
    EXPECT_EQ(h.holes_filled, 1u);
    EXPECT_EQ(h.mesh.triangles.size(), 12u);
    EXPECT_EQ(h.mesh.vertices.size(), 8u);
    const FilledMassProperties f = filled_mass_properties(open);
    EXPECT_EQ(f.holes, 1u);
    EXPECT_EQ(f.holes_filled, 1u);
    expect_box(f);
  }
}

TEST(HoleFilling, InconsistentlyOrientedOpenBoxComesOutPositive) {
  // -z and +z missing: two holes. Inverted, then three faces turned back: the
  // first triangle and most others face inward.
  TriangleMesh open = without_triangles(box(), {8, 9, 10, 11});
  for (auto& t : open.triangles) std::swap(t[1], t[2]);
  flip_triangles(&open, {3, 5, 6});
  const FilledMassProperties f = filled_mass_properties(open);
  EXPECT_EQ(f.holes, 2u);
  EXPECT_EQ(f.holes_filled, 2u);
  expect_box(f);
}

// A UV sphere of radius kR about kCentre, 24 slices, 12 stacks. Removing the
// fan at a pole leaves a planar rim: the filled solid is the polyhedron less the
// pyramid from the pole over the rim polygon.
constexpr double kR = 0.05;
const Eigen::Vector3d kCentre(0.01, 0.02, -0.03);
constexpr int kSlices = 24, kStacks = 12;

TriangleMesh sphere() { return testing::uv_sphere(kR, kSlices, kStacks, kCentre); }

struct Pyramid {
  double volume;
  double centroid_height;  // above the centre, for the north pole
};
Pyramid polar_pyramid() {
  const double theta = kPi / kStacks;
  const double rho = kR * std::sin(theta), z = kR * std::cos(theta), h = kR - z;
  const double base = 0.5 * kSlices * rho * rho * std::sin(2 * kPi / kSlices);
  return {base * h / 3.0, z + h / 4.0};
}

TEST(HoleFilling, SphereMissingItsPolarCapsIsThePolyhedronLessTwoPyramids) {
  const MassProperties closed = mass_properties(sphere());
  std::vector<int> north, both;
  const int last = static_cast<int>(sphere().triangles.size()) - 1;
  for (int j = 0; j < kSlices; ++j) {
    north.push_back(j);
    both.push_back(j);
    both.push_back(last - j);
  }
  const Pyramid p = polar_pyramid();

  const FilledMassProperties one = filled_mass_properties(without_triangles(sphere(), north));
  EXPECT_EQ(one.holes, 1u);
  EXPECT_TRUE(one.closed) << one;
  const double v1 = closed.volume - p.volume;
  const Eigen::Vector3d com1 =
      kCentre - Eigen::Vector3d::UnitZ() * p.volume * p.centroid_height / v1;
  EXPECT_NEAR(one.mass.volume, v1, 1e-12 * v1) << one;
  EXPECT_LT((one.mass.center_of_mass_O - com1).norm(), 1e-12 * kR) << one;
  // Stated closeness to the closed mesh: 0.1 % of the volume, 0.1 % of the radius.
  EXPECT_NEAR(one.mass.volume, closed.volume, 1e-3 * closed.volume);
  EXPECT_LT((one.mass.center_of_mass_O - closed.center_of_mass_O).norm(), 1e-3 * kR);

  const FilledMassProperties two = filled_mass_properties(without_triangles(sphere(), both));
  EXPECT_EQ(two.holes, 2u);
  EXPECT_EQ(two.holes_filled, 2u);
  EXPECT_TRUE(two.closed) << two;
  EXPECT_NEAR(two.mass.volume, closed.volume - 2 * p.volume, 1e-12 * closed.volume) << two;
  EXPECT_LT((two.mass.center_of_mass_O - kCentre).norm(), 1e-12 * kR) << two;
}

TEST(HoleFilling, CurvedRimsComeCloseToTheClosedSphere) {
  // Two holes on the side, each 3 x 2 quads (12 triangles) of the UV grid: their
  // rims are not planar. Stated tolerance: 0.5 % of the volume, 0.5 % of the radius.
  const MassProperties closed = mass_properties(sphere());
  std::vector<int> removed;
  const auto quad = [&](int band, int j) {  // triangles of band i (1-based), column j
    const int t = kSlices + 2 * ((band - 1) * kSlices + j);
    removed.push_back(t);
    removed.push_back(t + 1);
  };
  for (int band : {5, 6})
    for (int j : {2, 3, 4}) quad(band, j);
  for (int band : {3, 4})
    for (int j : {14, 15, 16}) quad(band, j);
  TriangleMesh open = without_triangles(sphere(), removed);
  for (auto& t : open.triangles) std::swap(t[1], t[2]);  // inward, but for three
  flip_triangles(&open, {30, 31, 200});
  const FilledMassProperties f = filled_mass_properties(open);
  EXPECT_EQ(f.holes, 2u);
  EXPECT_EQ(f.holes_filled, 2u);
  EXPECT_TRUE(f.closed) << f;
  EXPECT_NEAR(f.mass.volume, closed.volume, 5e-3 * closed.volume) << f;
  EXPECT_LT((f.mass.center_of_mass_O - closed.center_of_mass_O).norm(), 5e-3 * kR) << f;
  std::printf("    curved rims: volume %.3e relative, centre of mass %.3e radii off\n",
              f.mass.volume / closed.volume - 1,
              (f.mass.center_of_mass_O - closed.center_of_mass_O).norm() / kR);
  // The holes lose volume on their side: the estimate is below the closed mesh's.
  EXPECT_LT(f.mass.volume, closed.volume) << f;
}

TEST(HoleFilling, AFlatSheetFillsToZeroVolume) {
  TriangleMesh square;
  square.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  const FilledMassProperties f = filled_mass_properties(square);
  EXPECT_EQ(f.holes, 1u);
  EXPECT_NEAR(f.mass.volume, 0.0, 1e-15) << f;
}

TEST(HoleFilling, EmptyMeshAndBadIndices) {
  const FilledMassProperties f = filled_mass_properties(TriangleMesh{});
  EXPECT_EQ(f.holes, 0u);
  EXPECT_FALSE(f.closed);
  TriangleMesh bad = box();
  bad.triangles[3][0] = 9;
  EXPECT_THROW(fill_holes(bad), std::invalid_argument);
  EXPECT_THROW(filled_mass_properties(bad), std::invalid_argument);
}

}  // namespace
}  // namespace grasp

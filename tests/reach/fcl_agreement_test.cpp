// The hand's collision tests (exact segment/cylinder-to-triangle tests on the
// Surface's face tree) decide like FCL 0.7's capsule and cylinder against an OBBRSS
// mesh model, which grasp used before it had one spatial index per mesh. FCL is a
// reference here; the library uses it only for URDF hands' links (src/reach/hand_collision.cpp).
//
// FCL's GJK/MPR decides touching to about 1e-6 m, so a disagreement is allowed only
// for a shape that is borderline: one our own test decides differently when its
// radius grows or shrinks by 1e-6 m. Every other placement must agree exactly.

#include <cmath>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>

#include "grasp/common/frames.hpp"
#include "grasp/common/geometry.hpp"
#include "grasp/mesh/mesh.hpp"
#include "grasp/surface/surface.hpp"
#include "support/test_meshes.hpp"
#include "support/test_problems.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;
constexpr double kBand = 1e-6;  // FCL's touching tolerance, about

class FclReference {
 public:
  explicit FclReference(const TriangleMesh& mesh) : bvh_(std::make_shared<Bvh>()) {
    std::vector<fcl::Triangle> tris;
    for (const auto& t : mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
    bvh_->beginModel(static_cast<int>(tris.size()), static_cast<int>(mesh.vertices.size()));
    bvh_->addSubModel(mesh.vertices, tris);
    bvh_->endModel();
    bvh_->computeLocalAABB();
  }
  // The capsule of radius r about the segment [a, b].
  bool capsule(const Vector3d& a, const Vector3d& b, double r) const {
    fcl::Capsuled shape(r, (b - a).norm());
    return hits(shape, pose((b - a).normalized(), 0.5 * (a + b)));
  }
  bool cylinder(const Cylinder& c) const {
    fcl::Cylinderd shape(c.radius, 2.0 * c.half_height);
    return hits(shape, pose(c.axis_O, c.centre_O));
  }

 private:
  using Bvh = fcl::BVHModel<fcl::OBBRSSd>;
  static fcl::Transform3d pose(const Vector3d& z, const Vector3d& centre) {
    fcl::Transform3d X = fcl::Transform3d::Identity();
    X.linear() = frame_with_z(z);
    X.translation() = centre;
    return X;
  }
  bool hits(fcl::CollisionGeometryd& shape, const fcl::Transform3d& X) const {
    shape.computeLocalAABB();
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    return fcl::collide(&shape, X, bvh_.get(), fcl::Transform3d::Identity(), request, result) > 0;
  }
  std::shared_ptr<Bvh> bvh_;
};

struct Tally {
  int hits{0}, misses{0}, borderline{0};
};

// Random capsules and palm discs near the surface: centred on surface points, pushed
// out along the normal by -r..2r, in random directions.
Tally compare(const TriangleMesh& mesh, double scale, int trials, std::uint64_t seed) {
  const Surface surface(mesh);
  const FclReference fcl(mesh);
  std::mt19937_64 rng(seed);
  const std::vector<SurfacePoint> at = surface.sample(trials, rng);
  Tally tally;
  for (int k = 0; k < trials; ++k) {
    const SurfacePoint& s = at[static_cast<std::size_t>(k)];
    const double r = scale * testing::uniform(rng, 0.05, 0.3);
    const Vector3d a = s.p_OS + testing::uniform(rng, -1.0, 2.0) * r * s.normal_O;
    const Vector3d b =
        a + scale * testing::uniform(rng, 0.2, 1.5) * testing::random_unit_vector(rng);
    const bool ours = surface.capsule_hits(a, b, r);
    const bool theirs = fcl.capsule(a, b, r);
    const bool border =
        surface.capsule_hits(a, b, r + kBand) != surface.capsule_hits(a, b, r - kBand);
    SCOPED_TRACE("capsule trial " + std::to_string(k) +
                 ", distance - r = " + std::to_string(surface.segment_distance(a, b) - r));
    if (border) {
      ++tally.borderline;
    } else {
      EXPECT_EQ(ours, theirs);
    }
    (ours ? tally.hits : tally.misses)++;

    Cylinder c;
    c.axis_O = testing::random_unit_vector(rng);
    c.radius = scale * testing::uniform(rng, 0.1, 0.6);
    c.half_height = scale * testing::uniform(rng, 0.02, 0.2);
    c.centre_O = s.p_OS + testing::uniform(rng, -0.5, 1.5) * c.radius * s.normal_O;
    const bool ours_c = surface.cylinder_hits(c);
    Cylinder grown = c, shrunk = c;
    grown.radius += kBand;
    grown.half_height += kBand;
    shrunk.radius -= kBand;
    shrunk.half_height -= kBand;
    const bool border_c = surface.cylinder_hits(grown) != surface.cylinder_hits(shrunk);
    SCOPED_TRACE("cylinder trial " + std::to_string(k));
    if (border_c) {
      ++tally.borderline;
    } else {
      EXPECT_EQ(ours_c, fcl.cylinder(c));
    }
    (ours_c ? tally.hits : tally.misses)++;
  }
  return tally;
}

void expect_both_outcomes(const Tally& t, int trials) {
  // Both outcomes well represented, and few borderline placements.
  EXPECT_GT(t.hits, trials / 10);
  EXPECT_GT(t.misses, trials / 10);
  EXPECT_LT(t.borderline, trials / 50 + 2);
}

TEST(FclAgreement, Sphere) {
  const Tally t = compare(testing::uv_sphere(0.04, 48, 24), 0.04, 2000, 1);
  expect_both_outcomes(t, 4000);
}

TEST(FclAgreement, Box) {
  const Tally t = compare(testing::centered_box(Vector3d(0.06, 0.04, 0.1)), 0.04, 2000, 2);
  expect_both_outcomes(t, 4000);
}

TEST(FclAgreement, Mug) {
  // Concave: the cup's inside and the handle's hole.
  TriangleMesh mug = load_mesh(std::string(GRASP_SOURCE_DIR) + "/meshes/mug.obj");
  check_and_orient(&mug);
  const Tally t = compare(mug, 0.03, 2000, 3);
  expect_both_outcomes(t, 4000);
}

TEST(FclAgreement, HexNut) {
  const Tally t = compare(testing::hex_nut(), 0.01, 2000, 4);
  expect_both_outcomes(t, 4000);
}

TEST(FclAgreement, YcbObjects) {
  const std::string dir = std::string(GRASP_SOURCE_DIR) + "/../shared/datasets/ycb/";
  int compared = 0;
  for (const char* name : {"power_drill", "mustard_bottle", "scissors"}) {
    TriangleMesh mesh;
    try {
      mesh = load_mesh(dir + name + ".obj");
    } catch (const std::exception&) {
      continue;  // the dataset is optional
    }
    check_and_orient(&mesh);
    SCOPED_TRACE(name);
    const Tally t = compare(mesh, 0.03, 1000, 5);
    expect_both_outcomes(t, 2000);
    ++compared;
  }
  if (compared == 0) GTEST_SKIP() << "no YCB objects under " << dir;
}

}  // namespace
}  // namespace grasp

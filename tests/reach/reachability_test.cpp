// Reachability (FCL) tests on analytic shapes: the sphere, the box and a concave
// corner from tests/support.

#include "grasp/reach/hand.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "grasp/common/math.hpp"
#include "support/test_meshes.hpp"

namespace grasp {
namespace {

using testing::signed_volume;
using testing::uv_sphere;

// ---------------------------------------------------------------------------
// Hands and placements.

HandModel test_hand(bool palm = false) {
  HandModel h;
  h.name = "test";
  h.min_fingers = 2;
  h.max_fingers = 5;
  h.finger_radius = 0.008;
  h.finger_length = 0.08;
  h.aperture = 0.15;
  h.clearance = 0.0005;
  h.has_palm = palm;
  return h;
}

Eigen::Vector3d equator(double deg) {
  const double a = deg * kPi / 180.0;
  return {std::cos(a), std::sin(a), 0.0};
}

/// A contact on the sphere of radius R at direction d, with approach = normal.
FingerPlacement on_sphere(double R, const Eigen::Vector3d& d) {
  FingerPlacement f;
  f.normal_O = d.normalized();
  f.p_OC = R * f.normal_O;
  f.approach_O = f.normal_O;
  return f;
}

std::vector<FingerPlacement> equator_grasp(double R) {
  return {on_sphere(R, equator(0)), on_sphere(R, equator(120)), on_sphere(R, equator(240))};
}

FingerPlacement on_face(const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                        const Eigen::Vector3d& a) {
  FingerPlacement f;
  f.p_OC = p;
  f.normal_O = n;
  f.approach_O = a.normalized();
  return f;
}

Rejection check(const Reachability& r, const std::vector<FingerPlacement>& f,
                const Eigen::Vector3d& palm_axis = Eigen::Vector3d::UnitZ()) {
  return r.check(f.data(), static_cast<int>(f.size()), palm_axis);
}

double clearance(const Reachability& r, const std::vector<FingerPlacement>& f) {
  return r.finger_clearance(f.data(), static_cast<int>(f.size()));
}

// Readable failures: EXPECT_EQ prints the rejection's name.
std::string S(Rejection r) { return to_string(r); }

constexpr double kR = 0.04;  // sphere radius
constexpr int kSlices = 32, kStacks = 32;
/// How far the UV sphere's facets lie inside the true sphere, at most.
const double kFacetDepth = kR * (1.0 - std::cos(kPi / kSlices) * std::cos(kPi / (2 * kStacks)));

// ---------------------------------------------------------------------------
// Meshes used below are what they claim.

TEST(ReachabilityMeshes, SphereAndBoxAreClosedOutwardShapes) {
  const TriangleMesh s = uv_sphere(kR, kSlices, kStacks);
  EXPECT_EQ(s.triangles.size(), 1984u);
  const double ideal = 4.0 / 3.0 * kPi * kR * kR * kR;
  EXPECT_GT(signed_volume(s), 0.97 * ideal);
  EXPECT_LT(signed_volume(s), ideal);
  EXPECT_NEAR(signed_volume(testing::centered_box(Eigen::Vector3d(0.06, 0.04, 0.1))),
              0.06 * 0.04 * 0.1, 1e-15);
  EXPECT_LT(kFacetDepth, 5e-4);
}

// ---------------------------------------------------------------------------
// Sphere.

class ReachabilitySphere : public ::testing::Test {
 protected:
  TriangleMesh mesh_ = uv_sphere(kR, kSlices, kStacks);
  HandModel hand_ = test_hand(false);
};

TEST_F(ReachabilitySphere, EquatorGraspWithRadialFingersIsReachable) {
  const Reachability r(mesh_, hand_);
  EXPECT_EQ(S(check(r, equator_grasp(kR))), "none");
}

TEST_F(ReachabilitySphere, FingerClearanceOfEquatorGraspIsTheClearance) {
  const Reachability r(mesh_, hand_);
  const double c = clearance(r, equator_grasp(kR));
  // The tip sphere is clearance off the true sphere; the mesh is inscribed, so the
  // distance to it is in [clearance, clearance + facet depth].
  EXPECT_GE(c, hand_.clearance - 1e-6);
  EXPECT_LE(c, hand_.clearance + kFacetDepth + 1e-6);
  EXPECT_NEAR(c, hand_.clearance, 1e-3);
}

TEST_F(ReachabilitySphere, FingerPointingBackIntoTheObjectHitsIt) {
  const Reachability r(mesh_, hand_);
  auto f = equator_grasp(kR);
  // approach = -normal rotated 30 deg about z: into the sphere.
  f[1].approach_O = Eigen::AngleAxisd(kPi / 6, Eigen::Vector3d::UnitZ()) * (-f[1].normal_O);
  EXPECT_EQ(S(check(r, f)), "finger_hits_object");
  EXPECT_EQ(clearance(r, f), 0.0);
}

TEST_F(ReachabilitySphere, TangentFingerIsClearAndOneTiltedPastTangentHits) {
  const Reachability r(mesh_, hand_);
  auto f = equator_grasp(kR);
  // Along +z (tangent at the equator): the axis stays R + r + clearance from the
  // sphere's centre for z >= 0, so the capsule clears the sphere by `clearance`.
  f[0].approach_O = Eigen::Vector3d::UnitZ();
  EXPECT_EQ(S(check(r, f)), "none");
  EXPECT_GE(clearance(r, f), hand_.clearance - 1e-6);
  EXPECT_LE(clearance(r, f), hand_.clearance + kFacetDepth + 1e-6);
  // 120 deg from the normal: the axis passes |c| sin(120 deg) = 0.042 m from the
  // centre, less than R + r = 0.048 m, 6 mm deep.
  f[0].approach_O = -0.5 * f[0].normal_O + std::sqrt(0.75) * Eigen::Vector3d::UnitZ();
  EXPECT_EQ(S(check(r, f)), "finger_hits_object");
}

TEST_F(ReachabilitySphere, ContactsFartherApartThanTheApertureAreOutOfSpan) {
  const TriangleMesh big = uv_sphere(0.1, kSlices, kStacks);
  const std::vector<FingerPlacement> f = {on_sphere(0.1, equator(0)), on_sphere(0.1, equator(180))};
  ASSERT_NEAR((f[0].p_OC - f[1].p_OC).norm(), 0.2, 1e-12);
  EXPECT_EQ(S(check(Reachability(big, hand_), f)), "out_of_span");  // aperture 0.15
  HandModel wide = hand_;
  wide.aperture = 0.25;
  EXPECT_EQ(S(check(Reachability(big, wide), f)), "none");
  // Span comes first: a finger that would also hit the object still reports the span.
  auto g = f;
  g[0].approach_O = -g[0].normal_O;
  EXPECT_EQ(S(check(Reachability(big, hand_), g)), "out_of_span");
}

TEST_F(ReachabilitySphere, CrossingTangentFingersCollide) {
  const Reachability r(mesh_, hand_);
  std::vector<FingerPlacement> f = {on_sphere(kR, equator(0)), on_sphere(kR, equator(90))};
  // Finger 0 runs along +y from (0.0485, 0, 0), finger 1 along +x from (0, 0.0485, 0):
  // their axes cross at (0.0485, 0.0485, 0); both clear the sphere.
  f[0].approach_O = Eigen::Vector3d::UnitY();
  f[1].approach_O = Eigen::Vector3d::UnitX();
  EXPECT_EQ(S(check(r, f)), "fingers_collide");
  EXPECT_GE(clearance(r, f), hand_.clearance - 1e-6);
}

TEST_F(ReachabilitySphere, PalmHitsTheObjectWhenCloseAndClearsItWhenFar) {
  HandModel h = test_hand(true);
  h.palm_radius = 0.04;
  h.palm_thickness = 0.01;
  const auto f = equator_grasp(kR);  // centroid at the sphere's centre
  auto with_offset = [&](double offset) {
    h.palm_offset = offset;
    return S(check(Reachability(mesh_, h), f, Eigen::Vector3d::UnitZ()));
  };
  // The disc's lower face is at offset - 0.005; the mesh's top is the pole at z = R,
  // its first ring at R cos(pi/32) = 0.03981.
  EXPECT_EQ(with_offset(0.03), "palm_hits_object");
  EXPECT_EQ(with_offset(0.0445), "palm_hits_object");  // lower face at 0.0395
  EXPECT_EQ(with_offset(0.0455), "none");              // lower face at 0.0405
  EXPECT_EQ(with_offset(0.06), "none");
  // The palm axis sets the direction: along +x the palm at 0.06 is also clear,
  // at 0.03 it hits.
  h.palm_offset = 0.03;
  EXPECT_EQ(S(check(Reachability(mesh_, h), f, Eigen::Vector3d::UnitX())), "palm_hits_object");
}

TEST_F(ReachabilitySphere, PalmWhollyInsideTheObjectHitsIt) {
  // A disc of radius 1 cm at the centre touches no triangle: FCL alone says clear.
  HandModel h = test_hand(true);
  h.palm_radius = 0.01;
  h.palm_offset = 0.001;
  EXPECT_EQ(S(check(Reachability(mesh_, h), equator_grasp(kR))), "palm_hits_object");
}

TEST_F(ReachabilitySphere, ChecksAreThreadSafeAndDeterministic) {
  const Reachability r(mesh_, test_hand(true));
  std::mt19937_64 rng(7);
  std::normal_distribution<double> N;
  auto dir = [&] { return Eigen::Vector3d(N(rng), N(rng), N(rng)).normalized(); };
  std::vector<std::vector<FingerPlacement>> grasps;
  for (int k = 0; k < 400; ++k) {
    std::vector<FingerPlacement> g(3);
    for (auto& f : g) {
      f = on_sphere(kR, dir());
      f.approach_O = (f.normal_O + 1.5 * dir()).normalized();
    }
    grasps.push_back(g);
  }
  std::vector<Rejection> serial;
  for (const auto& g : grasps) serial.push_back(check(r, g));
  int counts[kRejectionCount] = {};
  for (Rejection x : serial) ++counts[static_cast<int>(x)];
  EXPECT_GT(counts[static_cast<int>(Rejection::kNone)], 0);
  EXPECT_GT(counts[static_cast<int>(Rejection::kFingerHitsObject)], 0);

  std::vector<std::vector<Rejection>> out(4, std::vector<Rejection>(grasps.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int rep = 0; rep < 3; ++rep)
        for (std::size_t k = 0; k < grasps.size(); ++k) out[t][k] = check(r, grasps[k]);
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(out[t], serial) << "thread " << t;
}

TEST_F(ReachabilitySphere, RandomFingersAgreeWithTheAnalyticSphere) {
  // For a finger with tip centre c and axis c + t L a (t in [0, 1]), the capsule's
  // distance to the true sphere is margin = dist(origin, segment) - r - R; the
  // inscribed mesh is between 0 and kFacetDepth farther. FCL must agree outside that band.
  const Reachability r(mesh_, hand_);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> N;
  auto dir = [&] { return Eigen::Vector3d(N(rng), N(rng), N(rng)).normalized(); };
  const double rad = hand_.finger_radius, L = hand_.finger_length;
  int hit = 0, clear = 0;
  for (int k = 0; k < 500; ++k) {
    FingerPlacement f = on_sphere(kR, dir());
    f.approach_O = dir();
    const Eigen::Vector3d c = f.p_OC + (rad + hand_.clearance) * f.normal_O;
    const double t = std::clamp(-c.dot(f.approach_O) / L, 0.0, 1.0);
    const double margin = (c + t * L * f.approach_O).norm() - rad - kR;
    // A second finger, radial at the antipode: clear of the object.
    const FingerPlacement other = on_sphere(kR, -f.normal_O);
    const Rejection got = check(r, {f, other});
    const double d = r.finger_clearance(&f, 1);
    SCOPED_TRACE("placement " + std::to_string(k) + ", analytic margin " + std::to_string(margin));
    if (margin > 1e-6) {
      ++clear;
      EXPECT_NE(S(got), "finger_hits_object");
      EXPECT_GE(d, margin - 1e-6);
      EXPECT_LE(d, margin + kFacetDepth + 1e-6);
    } else if (margin < -kFacetDepth - 1e-6) {
      ++hit;
      EXPECT_EQ(S(got), "finger_hits_object");
      EXPECT_EQ(d, 0.0);
    }
  }
  EXPECT_GT(hit, 100);
  EXPECT_GT(clear, 100);
}

TEST_F(ReachabilitySphere, RejectsBadArguments) {
  const Reachability r(mesh_, hand_);
  const auto f = equator_grasp(kR);
  EXPECT_THROW(r.check(f.data(), 1, Eigen::Vector3d::UnitZ()), std::invalid_argument);
  EXPECT_THROW(r.check(nullptr, 3, Eigen::Vector3d::UnitZ()), std::invalid_argument);
  std::vector<FingerPlacement> six(6, f[0]);
  EXPECT_THROW(check(r, six), std::invalid_argument);
  auto g = f;
  g[0].approach_O = Eigen::Vector3d::Zero();
  EXPECT_THROW(check(r, g), std::invalid_argument);
  EXPECT_THROW(r.finger_clearance(f.data(), 0), std::invalid_argument);
  EXPECT_THROW(Reachability(TriangleMesh{}, hand_), std::invalid_argument);
  TriangleMesh bad = mesh_;
  bad.triangles[0][1] = 100000;
  EXPECT_THROW(Reachability(bad, hand_), std::invalid_argument);
  HandModel bad_hand = hand_;
  bad_hand.finger_radius = 0.0;
  EXPECT_THROW(Reachability(mesh_, bad_hand), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Box 0.06 x 0.04 x 0.1 about the origin: top face at z = 0.05.

class ReachabilityBox : public ::testing::Test {
 protected:
  TriangleMesh mesh_ = testing::centered_box(Eigen::Vector3d(0.06, 0.04, 0.1));
  HandModel hand_ = test_hand(false);
  const Eigen::Vector3d z_ = Eigen::Vector3d::UnitZ();
  FingerPlacement bottom_ = on_face({0, 0, -0.05}, -z_, -z_);  // a clear second finger
};

TEST_F(ReachabilityBox, FingerNormalToTheTopFaceIsClearByTheClearance) {
  const Reachability r(mesh_, hand_);
  const std::vector<FingerPlacement> f = {on_face({0, 0, 0.05}, z_, z_), bottom_};
  EXPECT_EQ(S(check(r, f)), "none");
  EXPECT_NEAR(clearance(r, f), hand_.clearance, 1e-6);
}

TEST_F(ReachabilityBox, FingerLyingAlongTheTopFaceIsClearAndTiltedIntoItHits) {
  const Reachability r(mesh_, hand_);
  // Approach +x, tangent to the face: the capsule's underside runs at z = 0.05 +
  // clearance over the face and past its edge at x = 0.03, `clearance` above it.
  std::vector<FingerPlacement> f = {on_face({0, 0, 0.05}, z_, Eigen::Vector3d::UnitX()), bottom_};
  EXPECT_EQ(S(check(r, f)), "none");
  EXPECT_NEAR(clearance(r, f), hand_.clearance, 1e-6);
  // Tilted 5 deg down into the face: the axis drops by the clearance after 5.7 mm,
  // well inside the face.
  const double a = 5.0 * kPi / 180.0;
  f[0].approach_O = Eigen::Vector3d(std::cos(a), 0.0, -std::sin(a));
  EXPECT_EQ(S(check(r, f)), "finger_hits_object");
  EXPECT_EQ(clearance(r, f), 0.0);
  // Tilted 5 deg up: clear again, still by the clearance at the tip.
  f[0].approach_O = Eigen::Vector3d(std::cos(a), 0.0, std::sin(a));
  EXPECT_EQ(S(check(r, f)), "none");
  EXPECT_NEAR(clearance(r, f), hand_.clearance, 1e-6);
}

TEST_F(ReachabilityBox, ParallelFingersOneMillimetreApartCollide) {
  const Reachability r(mesh_, hand_);
  std::vector<FingerPlacement> f = {on_face({-0.0005, 0, 0.05}, z_, z_),
                                    on_face({0.0005, 0, 0.05}, z_, z_)};
  EXPECT_EQ(S(check(r, f)), "fingers_collide");
  // Axes 2 r + 1 mm apart: clear.
  f[0].p_OC.x() = -0.0085;
  f[1].p_OC.x() = 0.0085;
  EXPECT_EQ(S(check(r, f)), "none");
  // 2 r - 1 mm apart: collide.
  f[0].p_OC.x() = -0.0075;
  f[1].p_OC.x() = 0.0075;
  EXPECT_EQ(S(check(r, f)), "fingers_collide");
}

TEST_F(ReachabilityBox, FingerOnASideFacePointingUpAlongItIsClear) {
  const Reachability r(mesh_, hand_);
  // Contact on the +x face, approach +z: the capsule runs parallel to the face, past
  // the top edge, `clearance` from the face.
  const std::vector<FingerPlacement> f = {on_face({0.03, 0, 0}, Eigen::Vector3d::UnitX(), z_),
                                          on_face({-0.03, 0, 0}, -Eigen::Vector3d::UnitX(), z_)};
  EXPECT_EQ(S(check(r, f)), "none");
  EXPECT_NEAR(clearance(r, f), hand_.clearance, 1e-6);
}

// ---------------------------------------------------------------------------
// A concave corner: an open mesh of a floor (z = 0, x in [0, 0.1]) and a wall
// (x = 0, z in [0, 0.1]).

TEST(ReachabilityCorner, FingerNearTheWallHitsItAndOneFartherOutIsClear) {
  TriangleMesh m;
  m.vertices = {{0, -0.1, 0}, {0.1, -0.1, 0}, {0.1, 0.1, 0},
                {0, 0.1, 0},  {0, -0.1, 0.1}, {0, 0.1, 0.1}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {0, 5, 4}};
  const Reachability r(m, test_hand(false));
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  std::vector<FingerPlacement> f = {on_face({0.005, 0, 0}, z, z), on_face({0.06, 0.05, 0}, z, z)};
  EXPECT_EQ(S(check(r, f)), "finger_hits_object");  // capsule reaches x = -0.003
  const Surface surface(m);
  EXPECT_EQ(S(check_tips(surface, r.hand(), f.data(), 2)), "tip_cuts_surface");  // so does the tip
  f[0].p_OC.x() = 0.0095;  // capsule reaches x = 0.0015
  EXPECT_EQ(S(check(r, f)), "none");
  EXPECT_NEAR(clearance(r, f), 0.0005, 1e-6);  // the floor, not the wall (1.5 mm)
  // The same finger leaning towards the wall at 45 deg reaches it.
  f[0].approach_O = Eigen::Vector3d(-1, 0, 1).normalized();
  EXPECT_EQ(S(check(r, f)), "finger_hits_object");
  // Leaning away from it, still clear.
  f[0].approach_O = Eigen::Vector3d(1, 0, 1).normalized();
  EXPECT_EQ(S(check(r, f)), "none");
}

// ---------------------------------------------------------------------------
// A V-groove whose walls meet at 120 degrees (each 30 degrees off horizontal),
// 10 cm long in y. A fingertip of radius r touching wall A at a distance s from the
// groove's bottom has its centre s sin 60 + r cos 60 from wall B, so it cuts into
// B when s < r tan 30 = 4.62 mm (r = 8 mm). With the tip offset by the 0.5 mm
// clearance the old capsule test only noticed s < 4.33 mm.
TriangleMesh v_groove(double beta) {
  const double W = 0.05, H = 0.03, D = 0.05;
  const double top = W * std::tan(beta);
  // Cross-section in x-z, counter-clockwise seen from +y... as (x, z) pairs.
  const std::vector<std::array<double, 2>> xz = {{-W, -H}, {W, -H}, {W, top}, {0, 0}, {-W, top}};
  TriangleMesh m;
  for (const double y : {-D, D})
    for (const auto& p : xz) m.vertices.emplace_back(p[0], y, p[1]);
  const int k = 5;
  // Caps (y = -D faces -y, y = +D faces +y), triangulated around the reflex vertex 3.
  const std::vector<std::array<int, 3>> cap = {{0, 1, 3}, {1, 2, 3}, {0, 3, 4}};
  for (const auto& t : cap) {
    m.triangles.push_back({t[0], t[1], t[2]});
    m.triangles.push_back({t[0] + k, t[2] + k, t[1] + k});
  }
  for (int i = 0; i < k; ++i) {
    const int j = (i + 1) % k;
    m.triangles.push_back({i, i + k, j + k});
    m.triangles.push_back({i, j + k, j});
  }
  return m;
}

TEST(Reachability, AFingertipThatCutsIntoAGrooveIsRejected) {
  const double beta = 30.0 * kPi / 180.0;
  TriangleMesh m = v_groove(beta);
  ASSERT_GT(signed_volume(m), 0.0) << "the groove block must face outward";
  const Reachability r(m, test_hand());
  const Surface surface(m);
  const Eigen::Vector3d wall_dir(std::cos(beta), 0, std::sin(beta));
  const Eigen::Vector3d normal(-std::sin(beta), 0, std::cos(beta));
  const double limit = 0.008 * std::tan(beta);  // 4.62 mm
  auto at = [&](double s) {
    FingerPlacement f[2];
    f[0].p_OC = s * wall_dir;
    f[0].normal_O = normal;
    f[0].approach_O = normal;
    // A second finger on the block's far end, clear of everything.
    f[1].p_OC = Eigen::Vector3d(0.03, 0, -0.03);
    f[1].normal_O = Eigen::Vector3d(0, 0, -1);
    f[1].approach_O = Eigen::Vector3d(0, 0, -1);
    f[1].p_OC.z() = -0.03;
    // The capsule, offset by the clearance, misses what the touching tip cuts
    // from 4.33 mm on.
    if (s > 0.0044) {
      EXPECT_EQ(S(r.check(f, 2, Eigen::Vector3d::UnitZ())), "none") << s;
    }
    return check_tips(surface, r.hand(), f, 2);
  };
  EXPECT_EQ(S(at(0.9 * limit)), "tip_cuts_surface");  // hidden by the clearance before
  EXPECT_EQ(S(at(0.5 * limit)), "tip_cuts_surface");
  EXPECT_EQ(S(at(1.1 * limit)), "none");
  EXPECT_EQ(S(at(3.0 * limit)), "none");
}

}  // namespace
}  // namespace grasp

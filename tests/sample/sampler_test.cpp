// Tests of grasp/sample/sampler.hpp on the shared fixtures (sphere, box, hex nut):
// determinism, what each strategy claims to make, and the statistics.

#include "grasp/sample/sampler.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "grasp/common/math.hpp"
#include "grasp/surface/surface.hpp"
#include "support/test_meshes.hpp"
#include "support/test_problems.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;

/// Sampled and cast points lie this close to the surface [m] (observed: up to 1e-16).
constexpr double kOnSurface = 1e-15;

/// A test object: its surface, the load on it and its centre of mass.
struct World {
  std::unique_ptr<Surface> surface;
  Wrench load;
  Vector3d p_Ocom{Vector3d::Zero()};
};

/// Holding the object against gravity: 1 kg's weight reversed, through the origin.
Wrench lift() {
  Wrench w;
  w.force_O = Vector3d(0, 0, 9.81);
  w.p_OP = Vector3d::Zero();
  w.couple_O = Vector3d::Zero();
  return w;
}

World sphere() { return {std::make_unique<Surface>(testing::uv_sphere(0.04, 32, 32)), lift()}; }
World box() {
  return {std::make_unique<Surface>(testing::centered_box(Vector3d(0.06, 0.04, 0.1))), lift()};
}
/// The paper's example (a): the hex nut under a twist (a screw of pitch 0.1 m).
World hex_nut() { return {std::make_unique<Surface>(testing::hex_nut()), testing::hex_nut_load()}; }

SamplerOptions only(Strategy strategy, int fingers, int candidates, std::uint64_t seed = 1) {
  SamplerOptions o;
  o.fingers = fingers;
  o.candidates = candidates;
  o.seed = seed;
  o.strategies = {strategy};
  return o;
}

std::vector<CandidateSet> sample(const World& w, const SamplerOptions& o, SamplerStats* stats) {
  return make_candidates(*w.surface, w.load, w.p_Ocom, o, stats);
}

bool same_point(const SurfacePoint& a, const SurfacePoint& b) {
  return a.p_OS == b.p_OS && a.normal_O == b.normal_O && a.triangle == b.triangle;
}

bool same_sets(const std::vector<CandidateSet>& a, const std::vector<CandidateSet>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t c = 0; c < a.size(); ++c) {
    if (a[c].strategy != b[c].strategy || a[c].n != b[c].n) return false;
    for (int i = 0; i < a[c].n; ++i)
      if (!same_point(a[c].points[i], b[c].points[i])) return false;
  }
  return true;
}

/// The unit face normal of triangle t, by its winding, computed here.
Vector3d face_normal(const TriangleMesh& m, int t) {
  const auto& tri = m.triangles[static_cast<std::size_t>(t)];
  const Vector3d& a = m.vertices[tri[0]];
  return (m.vertices[tri[1]] - a).cross(m.vertices[tri[2]] - a).normalized();
}

/// Every point is finite, on the surface, on its own triangle, with that triangle's
/// outward unit normal (the fixtures are convex about the origin).
void expect_on_surface_with_outward_normals(const World& w, const std::vector<CandidateSet>& sets) {
  const TriangleMesh& mesh = w.surface->mesh();
  for (std::size_t c = 0; c < sets.size(); ++c)
    for (int i = 0; i < sets[c].n; ++i) {
      const SurfacePoint& p = sets[c].points[i];
      SCOPED_TRACE("set " + std::to_string(c) + " point " + std::to_string(i) + " (" +
                   to_string(sets[c].strategy) + ")");
      ASSERT_TRUE(p.p_OS.allFinite());
      ASSERT_TRUE(p.normal_O.allFinite());
      ASSERT_GE(p.triangle, 0);
      ASSERT_LT(p.triangle, static_cast<int>(mesh.triangles.size()));
      EXPECT_LT(std::sqrt(w.surface->squared_distance(p.p_OS)), kOnSurface);
      EXPECT_NEAR(p.normal_O.norm(), 1.0, 1e-12);
      EXPECT_LT((p.normal_O - face_normal(mesh, p.triangle)).norm(), 1e-12);
      EXPECT_GT(p.normal_O.dot(p.p_OS), 0.0);  // outward: the fixtures are convex about O
    }
}

/// The stats of one call add up: per strategy, every attempt made a set or failed
/// for a counted reason, and the sets made are the sets returned.
void expect_stats_add_up(const SamplerStats& s, const std::vector<CandidateSet>& sets) {
  const int kRandom = static_cast<int>(Strategy::kRandom);
  const int kAntipodal = static_cast<int>(Strategy::kAntipodal);
  const int kSymmetric = static_cast<int>(Strategy::kSymmetric);
  EXPECT_EQ(s.made[kRandom], s.attempts[kRandom]);  // a random set never fails
  EXPECT_EQ(s.attempts[kAntipodal] + s.attempts[kSymmetric],
            s.made[kAntipodal] + s.made[kSymmetric] + s.antipodal_outside_cone + s.ray_missed);
  EXPECT_GE(s.slice_missed, 0);
  EXPECT_LE(s.slice_missed, 16);
  for (int k = 0; k < 3; ++k) {
    const auto count = std::count_if(sets.begin(), sets.end(), [&](const CandidateSet& c) {
      return static_cast<int>(c.strategy) == k;
    });
    EXPECT_EQ(s.made[k], count) << "strategy " << k;
  }
}

// ----------------------------------------------------------------------------- determinism

TEST(Sampler, SameSeedGivesTheSameCandidatesAndOtherSeedsOthers) {
  const World w = sphere();
  SamplerOptions o;
  o.fingers = 2;  // all three strategies
  o.candidates = 300;
  o.seed = 42;
  SamplerStats s1, s2, s3;
  const auto a = sample(w, o, &s1);
  const auto b = sample(w, o, &s2);
  ASSERT_EQ(a.size(), 300u);
  EXPECT_TRUE(same_sets(a, b));
  EXPECT_EQ(s1.attempts, s2.attempts);
  o.seed = 43;
  const auto c = sample(w, o, &s3);
  ASSERT_EQ(c.size(), a.size());
  // Every strategy's stream depends on the seed: each position differs.
  int differing = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    differing += same_point(a[k].points[0], c[k].points[0]) ? 0 : 1;
  EXPECT_EQ(differing, static_cast<int>(a.size()));
}

TEST(Sampler, EachStrategyKeepsItsOwnStream) {
  // Enabling other strategies does not shift a strategy's draws: with the same
  // quota, the random strategy makes the same sets alone or among the others.
  const World w = box();
  SamplerStats s1, s2;
  const auto alone = sample(w, only(Strategy::kRandom, 2, 100, 9), &s1);
  SamplerOptions all;
  all.fingers = 2;
  all.candidates = 300;  // 100 each
  all.seed = 9;
  const auto mixed = sample(w, all, &s2);
  std::vector<CandidateSet> random_part;
  for (const CandidateSet& c : mixed)
    if (c.strategy == Strategy::kRandom) random_part.push_back(c);
  EXPECT_TRUE(same_sets(alone, random_part));
}

TEST(Sampler, CandidatesComeStrategyByStrategyInTheOrderGiven) {
  const World w = sphere();
  SamplerOptions o;
  o.fingers = 2;
  o.candidates = 90;
  o.strategies = {Strategy::kSymmetric, Strategy::kRandom, Strategy::kAntipodal};
  SamplerStats s;
  const auto sets = sample(w, o, &s);
  ASSERT_EQ(sets.size(), 90u);  // the sphere never refuses
  for (std::size_t k = 0; k < sets.size(); ++k)
    EXPECT_EQ(sets[k].strategy, o.strategies[k / 30]) << "candidate " << k;
  expect_stats_add_up(s, sets);
}

// ----------------------------------------------------------------------------- random

TEST(SamplerRandom, MakesItsQuotaOfSurfacePointsWithOutwardNormals) {
  for (const World& w : {sphere(), box(), hex_nut()}) {
    for (int fingers = 2; fingers <= kMaxFingers; ++fingers) {
      SamplerStats s;
      const auto sets = sample(w, only(Strategy::kRandom, fingers, 200), &s);
      ASSERT_EQ(sets.size(), 200u);
      for (const CandidateSet& c : sets) ASSERT_EQ(c.n, fingers);
      expect_on_surface_with_outward_normals(w, sets);
      expect_stats_add_up(s, sets);
    }
  }
}

// ----------------------------------------------------------------------------- antipodal

/// Distance between the line through p and q and the axis line through a with unit
/// direction u [m].
double line_to_axis(const Vector3d& p, const Vector3d& q, const Vector3d& a, const Vector3d& u) {
  const Vector3d d = (q - p).normalized();
  const Vector3d n = d.cross(u);
  if (n.norm() < 1e-12) return (p - a - (p - a).dot(u) * u).norm();  // parallel
  return std::abs((p - a).dot(n.normalized()));
}

void expect_antipodal(const World& w, const std::vector<CandidateSet>& sets, double mu,
                      const Vector3d& p_OA, const Vector3d& u_O, bool perpendicular) {
  const double cone = std::atan(mu);
  for (std::size_t c = 0; c < sets.size(); ++c) {
    SCOPED_TRACE("set " + std::to_string(c));
    ASSERT_EQ(sets[c].n, 2);
    const SurfacePoint& p = sets[c].points[0];
    const SurfacePoint& q = sets[c].points[1];
    const Vector3d pq = (q.p_OS - p.p_OS).normalized();
    // Each contact's inward normal within the friction cone of the line to the other.
    EXPECT_LE(std::acos(std::clamp(-p.normal_O.dot(pq), -1.0, 1.0)), cone * (1 + 1e-12));
    EXPECT_LE(std::acos(std::clamp(q.normal_O.dot(pq), -1.0, 1.0)), cone * (1 + 1e-12));
    // The line runs through the wrench axis (across it, for a screw with a pitch).
    EXPECT_LT(line_to_axis(p.p_OS, q.p_OS, p_OA, u_O), 1e-12);
    if (perpendicular) {
      EXPECT_LT(std::abs(pq.dot(u_O)), 1e-12);
    }
  }
  expect_on_surface_with_outward_normals(w, sets);
}

TEST(SamplerAntipodal, PairsLieInEachOthersConeOnALineThroughTheAxis) {
  {
    // A weight through the centre: the axis is z through the origin.
    const World w = box();
    SamplerStats s;
    const auto sets = sample(w, only(Strategy::kAntipodal, 2, 100), &s);
    ASSERT_GT(sets.size(), 20u);
    expect_antipodal(w, sets, 0.5, Vector3d::Zero(), Vector3d::UnitZ(), false);
    expect_stats_add_up(s, sets);
    EXPECT_GT(s.antipodal_outside_cone, 0);  // a box has lines that leave the cones
  }
  {
    // The twist on the hex nut is a screw of pitch 0.1 m: lines cross the axis at
    // right angles. Off the centre, they also meet flats that are not opposite
    // (60 deg apart), where each contact's cone must be checked on its own.
    World w = hex_nut();
    const Vector3d p_OA(0.008, 0.003, 0.0);
    w.load.p_OP = p_OA;
    SamplerStats s;
    const auto sets = sample(w, only(Strategy::kAntipodal, 2, 200), &s);
    ASSERT_GT(sets.size(), 20u);
    expect_antipodal(w, sets, 0.5, p_OA, Vector3d::UnitZ(), true);
    expect_stats_add_up(s, sets);
    EXPECT_GT(s.antipodal_outside_cone, 0);
  }
}

TEST(SamplerAntipodal, AppliesOnlyToTwoFingers) {
  const World w = sphere();
  SamplerStats s;
  const auto sets = sample(w, only(Strategy::kAntipodal, 3, 100), &s);
  EXPECT_TRUE(sets.empty());
  EXPECT_EQ(s.attempts[static_cast<int>(Strategy::kAntipodal)], 0);
}

TEST(SamplerAntipodal, ANarrowConeKeepsOnlyPairsOnOppositeFaces) {
  // mu = 0.05 (2.9 deg): of the lines through the box's vertical axis only those
  // nearly straight across two opposite faces survive.
  const World w = box();
  SamplerStats s;
  SamplerOptions o = only(Strategy::kAntipodal, 2, 20);
  o.mu = 0.05;
  const auto sets = sample(w, o, &s);
  ASSERT_FALSE(sets.empty());
  for (const CandidateSet& c : sets)
    EXPECT_LT((c.points[0].normal_O + c.points[1].normal_O).norm(), 1e-12);
  expect_antipodal(w, sets, o.mu, Vector3d::Zero(), Vector3d::UnitZ(), false);
  expect_stats_add_up(s, sets);
  EXPECT_GT(s.antipodal_outside_cone, 10 * static_cast<int>(sets.size()));
}

// ----------------------------------------------------------------------------- symmetric

/// Every set lies on one cross-section perpendicular to the axis (p_OA, u_O), in
/// the middle 60 % of the object's extent along it, at evenly spaced angles about
/// the axis.
void expect_symmetric(const World& w, const std::vector<CandidateSet>& sets, int n,
                      const Vector3d& p_OA, const Vector3d& u_O) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Vector3d& v : w.surface->mesh().vertices) {
    lo = std::min(lo, (v - p_OA).dot(u_O));
    hi = std::max(hi, (v - p_OA).dot(u_O));
  }
  for (std::size_t c = 0; c < sets.size(); ++c) {
    SCOPED_TRACE("set " + std::to_string(c));
    ASSERT_EQ(sets[c].n, n);
    const double t = (sets[c].points[0].p_OS - p_OA).dot(u_O);
    EXPECT_GE(t, lo + 0.2 * (hi - lo) - 1e-12);
    EXPECT_LE(t, lo + 0.8 * (hi - lo) + 1e-12);
    const Vector3d a = p_OA + t * u_O;  // where the slice meets the axis
    const Vector3d x = (sets[c].points[0].p_OS - a).normalized();
    const Vector3d y = u_O.cross(x);
    for (int i = 0; i < n; ++i) {
      const Vector3d r = sets[c].points[i].p_OS - a;
      EXPECT_NEAR(r.dot(u_O), 0.0, 1e-12) << "point " << i;  // on the slice
      const double angle = std::atan2(r.dot(y), r.dot(x));
      const double want = std::remainder(2 * kPi * i / n, 2 * kPi);
      EXPECT_NEAR(std::remainder(angle - want, 2 * kPi), 0.0, 1e-9) << "point " << i;
    }
  }
  expect_on_surface_with_outward_normals(w, sets);
}

TEST(SamplerSymmetric, SetsLieOnOneSliceAtEvenlySpacedAngles) {
  for (int n = 2; n <= kMaxFingers; ++n) {
    SCOPED_TRACE("n = " + std::to_string(n));
    {
      const World w = box();
      SamplerStats s;
      const auto sets = sample(w, only(Strategy::kSymmetric, n, 60), &s);
      ASSERT_EQ(sets.size(), 60u);  // every slice of the box encloses its axis
      EXPECT_EQ(s.slice_missed, 0);
      expect_symmetric(w, sets, n, Vector3d::Zero(), Vector3d::UnitZ());
      expect_stats_add_up(s, sets);
    }
    {
      const World w = hex_nut();
      SamplerStats s;
      const auto sets = sample(w, only(Strategy::kSymmetric, n, 60), &s);
      ASSERT_EQ(sets.size(), 60u);
      expect_symmetric(w, sets, n, Vector3d::Zero(), Vector3d::UnitZ());
      expect_stats_add_up(s, sets);
    }
  }
}

// ----------------------------------------------------------------------------- counts

TEST(Sampler, AnAxisBesideTheObjectMissesAndSaysWhy) {
  // A weight whose line of action passes beside the box: no slice encloses the
  // axis, and most lines through it miss the box.
  World w = box();
  w.load.p_OP = Vector3d(0.05, 0, 0);
  w.p_Ocom = w.load.p_OP;
  SamplerStats s;
  const auto symmetric = sample(w, only(Strategy::kSymmetric, 3, 50), &s);
  EXPECT_TRUE(symmetric.empty());
  EXPECT_EQ(s.slice_missed, 16);
  EXPECT_EQ(s.attempts[static_cast<int>(Strategy::kSymmetric)], 0);
  SamplerStats a;
  const auto antipodal = sample(w, only(Strategy::kAntipodal, 2, 50), &a);
  EXPECT_GT(a.ray_missed, 0);
  expect_stats_add_up(a, antipodal);
  expect_antipodal(w, antipodal, 0.5, w.load.p_OP, Vector3d::UnitZ(), false);
}

TEST(Sampler, QuotasSplitEvenlyAndStatsAccumulate) {
  const World w = sphere();
  SamplerOptions o;
  o.fingers = 2;
  o.candidates = 100;  // 34 + 33 + 33: the remainder goes to the first strategies
  SamplerStats s;
  const auto first = sample(w, o, &s);
  ASSERT_EQ(first.size(), 100u);
  EXPECT_EQ(s.made, (std::array<int, kStrategyCount>{34, 33, 33, 0}));  // closing: the planner's
  expect_stats_add_up(s, first);
  const auto second = sample(w, o, &s);  // added to, not reset
  EXPECT_EQ(s.made, (std::array<int, kStrategyCount>{68, 66, 66, 0}));
  o.candidates = 0;
  SamplerStats none;
  EXPECT_TRUE(sample(w, o, &none).empty());
  EXPECT_EQ(none.attempts, (std::array<int, kStrategyCount>{0, 0, 0, 0}));
}

}  // namespace
}  // namespace grasp

// The planner end to end on meshes built here: determinism, surface and
// clearance checks by an independent path, and the paper's hex nut.
#include "grasp/plan/planner.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "grasp/surface/surface.hpp"
#include "support/test_meshes.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;

struct World {
  TriangleMesh mesh;
  std::unique_ptr<Surface> surface;
  std::unique_ptr<Reachability> reach;
  HandModel hand;
  World(TriangleMesh m, const HandModel& h) : mesh(std::move(m)), hand(h) {
    check_and_orient(&mesh);
    surface = std::make_unique<Surface>(mesh);
    reach = std::make_unique<Reachability>(mesh, hand);
  }
};

Wrench weight_at(double mass, const Vector3d& com) {
  Wrench w;
  w.force_O = Vector3d(0, 0, 9.81 * mass);
  w.p_OP = com;
  return w;
}

PlanOptions options(int fingers, int candidates, int threads) {
  PlanOptions o;
  o.sampler.fingers = fingers;
  o.sampler.candidates = candidates;
  o.sampler.seed = 42;
  o.threads = threads;
  o.top = 25;
  return o;
}

TEST(Planner, SameSeedSameGraspsAtAnyThreadCount) {
  World w(testing::make_prism(48, 0.03, 0.1), hand_preset("fingertips"));
  const Wrench load = weight_at(0.3, Vector3d::Zero());
  const PlanResult one =
      plan_grasps(*w.surface, *w.reach, load, Vector3d::Zero(), options(3, 400, 1));
  const PlanResult two =
      plan_grasps(*w.surface, *w.reach, load, Vector3d::Zero(), options(3, 400, 2));
  const PlanResult again =
      plan_grasps(*w.surface, *w.reach, load, Vector3d::Zero(), options(3, 400, 2));
  ASSERT_FALSE(one.grasps.empty());
  ASSERT_EQ(one.grasps.size(), two.grasps.size());
  ASSERT_EQ(one.stats.rejected, two.stats.rejected);
  for (size_t g = 0; g < one.grasps.size(); ++g) {
    EXPECT_EQ(one.grasps[g].candidate, two.grasps[g].candidate);
    EXPECT_EQ(one.grasps[g].score, two.grasps[g].score);
    EXPECT_EQ(two.grasps[g].score, again.grasps[g].score);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(one.grasps[g].fingers[i].p_OC, two.grasps[g].fingers[i].p_OC);
      EXPECT_EQ(one.grasps[g].forces.contacts[i].force_O, two.grasps[g].forces.contacts[i].force_O);
    }
  }
}

TEST(Planner, ContactsLieOnTheSurfaceAndFingersClearTheObject) {
  World w(testing::make_prism(32, 0.035, 0.09), hand_preset("fingertips"));
  const PlanResult r = plan_grasps(*w.surface, *w.reach, weight_at(0.4, Vector3d::Zero()),
                                   Vector3d::Zero(), options(3, 600, 2));
  ASSERT_GT(r.grasps.size(), 5u);
  const double radius = w.hand.finger_radius;
  for (const PlannedGrasp& g : r.grasps) {
    for (int i = 0; i < g.n; ++i) {
      const FingerPlacement& f = g.fingers[i];
      EXPECT_LT(w.surface->squared_distance(f.p_OC), 1e-18);
      // Independent of FCL: points along each capsule axis keep at least the
      // finger radius from the surface (CGAL distance) and stay outside.
      const Vector3d tip = f.p_OC + (radius + w.hand.clearance) * f.normal_O;
      for (int k = 0; k <= 20; ++k) {
        const Vector3d q = tip + (w.hand.finger_length * k / 20.0) * f.approach_O;
        EXPECT_GE(std::sqrt(w.surface->squared_distance(q)), radius - 1e-6)
            << "grasp " << g.candidate;
        EXPECT_FALSE(w.surface->contains(q));
      }
    }
    EXPECT_TRUE(g.forces.feasible);
    EXPECT_GE(g.score, 0.0);
    EXPECT_LE(g.score, 1.0);
  }
  for (size_t g = 1; g < r.grasps.size(); ++g) EXPECT_GE(r.grasps[g - 1].score, r.grasps[g].score);
}

TEST(Planner, SymmetricStrategyBeatsTheRandomBaseline) {
  World w(testing::make_prism(48, 0.03, 0.1), hand_preset("fingertips"));
  const Wrench load = weight_at(0.3, Vector3d::Zero());
  PlanOptions random_only = options(3, 300, 2), symmetric_only = options(3, 300, 2);
  random_only.sampler.strategies = {Strategy::kRandom};
  symmetric_only.sampler.strategies = {Strategy::kSymmetric};
  const PlanResult a = plan_grasps(*w.surface, *w.reach, load, Vector3d::Zero(), random_only);
  const PlanResult b = plan_grasps(*w.surface, *w.reach, load, Vector3d::Zero(), symmetric_only);
  ASSERT_FALSE(b.grasps.empty());
  EXPECT_GT(b.stats.holding, a.stats.holding);
  if (!a.grasps.empty()) {
    EXPECT_GT(b.grasps[0].score, a.grasps[0].score);
  }
  EXPECT_LT(b.grasps[0].terms.axis_offset, 0.05);
  EXPECT_LT(b.grasps[0].terms.normal_concurrency_deg, 5.0);
}

TEST(Planner, TwoFingersUseLinesThatCarryTheLoad) {
  World w(testing::make_prism(48, 0.025, 0.08), hand_preset("fingertips-2"));
  PlanOptions o = options(2, 300, 2);
  const PlanResult r =
      plan_grasps(*w.surface, *w.reach, weight_at(0.2, Vector3d::Zero()), Vector3d::Zero(), o);
  ASSERT_FALSE(r.grasps.empty());
  EXPECT_GT(r.stats.sampler.made[static_cast<int>(Strategy::kAntipodal)], 0);
  EXPECT_NE(r.grasps[0].strategy, Strategy::kRandom);
  EXPECT_TRUE(holds(r.grasps[0].terms));
}

// The paper's example (a) from a mesh: a hex nut under a twisting load gives
// three contacts on its flats, centred on the axis, normals concurrent, and the
// paper's forces (NOTES.md: equilibrating 13.33 N in-plane, 3.33 N along z;
// interaction 54.97 N; tan(phi) = mu = 0.25).
TEST(Planner, HexNutUnderATwistGivesThePapersGrasp) {
  // NOTES.md: the contacts sit 25 mm from the centre at the flats' centres, so the
  // flats are 25 mm out (the apothem) and the corners 25 / cos(30 deg) mm.
  HandModel strong = hand_preset("fingertips");
  strong.max_finger_force = 200.0;  // the paper's grasp squeezes with 55 N
  World w(testing::make_prism(6, 0.025 / std::cos(kPi / 6), 0.01), strong);
  Wrench twist;
  twist.force_O = Vector3d(0, 0, 10);
  twist.p_OP = Vector3d::Zero();
  twist.couple_O = Vector3d(0, 0, 1);
  PlanOptions o = options(3, 900, 2);
  o.sampler.mu = 0.25;
  o.safety_factor = 1.0;  // the paper's own numbers
  // The paper's heuristic alone: concurrent normals and a grip centred on the axis.
  // (The default weights also reward friction margin, and on a hexagon they
  // prefer contacts off the flats' centres whose tilted normals resist the twist.)
  o.weights = HeuristicWeights{1.0, 1.0, 0.0, 0.0, 0.0};
  o.ranking = RankingWeights{1.0, 0.0, 0.0};  // and it alone within the tier
  const PlanResult r = plan_grasps(*w.surface, *w.reach, twist, Vector3d::Zero(), o);
  ASSERT_FALSE(r.grasps.empty());
  const PlannedGrasp& best = r.grasps[0];
  EXPECT_TRUE(holds(best.terms)) << best.terms;
  EXPECT_TRUE(best.assessment.holds) << best.assessment;
  EXPECT_TRUE(best.assessment.force_closure) << best.assessment;
  EXPECT_LT(best.terms.normal_concurrency_deg, 1.0) << best.terms;
  EXPECT_LT(best.terms.axis_offset, 0.01) << best.terms;
  for (int i = 0; i < 3; ++i) {
    const Vector3d& p = best.fingers[i].p_OC;
    // On a flat, 25 mm out, near its centre.
    EXPECT_NEAR(p.head<2>().dot(best.fingers[i].normal_O.head<2>()), 0.025, 1e-9);
    EXPECT_NEAR(p.head<2>().norm(), 0.025, 2e-4);
    const ContactForces& c = best.forces.contacts[i];
    EXPECT_NEAR(c.equilibrating_force_O.head<2>().norm(), 13.333, 0.4);
    EXPECT_NEAR(c.equilibrating_force_O.z(), 3.333, 0.05);
    EXPECT_NEAR(c.interaction_magnitude, 54.97, 0.03 * 54.97);
    EXPECT_NEAR(c.tan_phi_predicted, 0.25, 1e-6);
    EXPECT_NEAR(c.tan_phi_actual, 0.25, 0.01);
  }
}

}  // namespace
}  // namespace grasp

namespace grasp {
namespace {

// ---------------------------------------------------------------------------
// The refinement and the ranking.

// Every returned grasp that holds comes before every one that does not, the
// returned forces of a holding grasp are inside the cones of mu/safety and within
// the finger-force limit, and the scores fall.
void expect_tiers_and_forces(const PlanResult& r, const PlanOptions& o, const HandModel& hand) {
  ASSERT_FALSE(r.grasps.empty());
  bool seen_slipping = false;
  for (size_t k = 0; k < r.grasps.size(); ++k) {
    const PlannedGrasp& g = r.grasps[k];
    if (k > 0) {
      EXPECT_LE(g.score, r.grasps[k - 1].score);
    }
    if (!g.assessment.holds) seen_slipping = true;
    EXPECT_FALSE(seen_slipping && g.assessment.holds) << "a holding grasp at rank " << k + 1;
    if (!g.assessment.holds) continue;
    ASSERT_TRUE(g.applies_optimal());
    for (int i = 0; i < g.n; ++i) {
      const Vector3d f = g.force_to_apply(i);
      const Vector3d& n = g.fingers[i].normal_O;
      const double fn = -f.dot(n);
      EXPECT_GE(fn, -1e-9);
      EXPECT_LE(fn, hand.max_finger_force * (1 + 1e-9));
      EXPECT_LE((f + fn * n).norm(), o.sampler.mu / o.safety_factor * fn * (1 + 1e-7) + 1e-12);
      const double gamma =
          soft_contact_torsion(o.sampler.mu / o.safety_factor, hand.contact_radius);
      EXPECT_LE(std::abs(g.torsion_to_apply(i)), gamma * fn * (1 + 1e-7) + 1e-12);
    }
  }
  if (r.stats.holding > 0) {
    EXPECT_TRUE(r.grasps[0].assessment.holds);
  }
}

TEST(Planner, HoldingGraspsComeFirstWithForcesInsideTheCones) {
  World w(testing::make_prism(32, 0.035, 0.09), hand_preset("fingertips"));
  const PlanOptions o = options(3, 600, 2);
  const PlanResult r =
      plan_grasps(*w.surface, *w.reach, weight_at(0.4, Vector3d::Zero()), Vector3d::Zero(), o);
  EXPECT_GT(r.stats.holding, 0);
  expect_tiers_and_forces(r, o, w.hand);
  EXPECT_TRUE(r.grasps[0].assessment.force_closure);
}

TEST(Planner, AWeakHandHoldsNothingAndSaysSoInTheAssessment) {
  HandModel weak = hand_preset("fingertips");
  weak.max_finger_force = 0.05;  // 5 g of squeeze for a 400 g object
  World w(testing::make_prism(32, 0.035, 0.09), weak);
  const PlanOptions o = options(3, 300, 2);
  const PlanResult r =
      plan_grasps(*w.surface, *w.reach, weight_at(0.4, Vector3d::Zero()), Vector3d::Zero(), o);
  ASSERT_FALSE(r.grasps.empty());
  EXPECT_EQ(r.stats.holding, 0);
  for (const PlannedGrasp& g : r.grasps) {
    EXPECT_FALSE(g.assessment.holds);
    EXPECT_LT(g.assessment.capacity, 1.0);
  }
}

// A pinch across a box whose load has a moment about the closing line: point
// contacts cannot hold it, soft pads can.
TEST(Planner, SoftPadsLetAPinchResistTheMomentAboutItsLine) {
  const Vector3d com(0.0, 0.0, 0.0);
  Wrench load = weight_at(0.2, com);
  // A twist with a component along every pinch line a box face pair gives.
  load.couple_O = Vector3d(0.003, 0.003, 0.003);
  HandModel hard = hand_preset("fingertips-2");
  hard.contact_radius = 0.0;
  HandModel soft = hand_preset("fingertips-2");
  soft.contact_radius = 0.008 * 0.75;
  PlanOptions o = options(2, 400, 2);
  o.sampler.strategies = {Strategy::kRandom};  // antipodal lines carry no moment about them
  World hard_world(testing::centered_box(Vector3d(0.06, 0.04, 0.04)), hard);
  World soft_world(testing::centered_box(Vector3d(0.06, 0.04, 0.04)), soft);
  const PlanResult rh = plan_grasps(*hard_world.surface, *hard_world.reach, load, com, o);
  const PlanResult rs = plan_grasps(*soft_world.surface, *soft_world.reach, load, com, o);
  EXPECT_EQ(rh.stats.holding, 0);
  for (const PlannedGrasp& g : rh.grasps) EXPECT_FALSE(g.assessment.force_closure);
  ASSERT_GT(rs.stats.holding, 0);
  expect_tiers_and_forces(rs, o, soft);
  const PlannedGrasp& best = rs.grasps[0];
  EXPECT_TRUE(best.assessment.force_closure);
  double twist = 0;
  for (int i = 0; i < 2; ++i) twist += std::abs(best.torsion_to_apply(i));
  EXPECT_GT(twist, 0.0);  // the pads' torsion carries part of the twist
}

// The frame contract: the TCP at the contact centroid with z along the approach
// (into the object), the flange behind it, the pre-grasp backed off along the
// approach, the retreat against the weight, and for two fingers the jaw opening.
void expect_frames(const PlanResult& r, const HandModel& hand, const Surface& surface) {
  ASSERT_FALSE(r.grasps.empty());
  for (const PlannedGrasp& g : r.grasps) {
    const GraspFrames& f = g.frames;
    const Eigen::Matrix3d& R = f.tcp.R_OH;
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_LT((f.tcp.q_OH.toRotationMatrix() - R).norm(), 1e-12);
    EXPECT_GE(f.tcp.q_OH.w(), 0.0);
    // TCP at the centroid, z_T = -z_H, y_T = y_H.
    Vector3d centroid = Vector3d::Zero();
    for (int i = 0; i < g.n; ++i) centroid += g.fingers[i].p_OC / g.n;
    EXPECT_LT((f.tcp.p_OH - centroid).norm(), 1e-12);
    EXPECT_LT((f.approach_O - R.col(2)).norm(), 1e-15);
    EXPECT_LT((f.approach_O + g.pose.R_OH.col(2)).norm(), 1e-15);
    EXPECT_LT((R.col(1) - g.pose.R_OH.col(1)).norm(), 1e-15);
    // The flange: same orientation, tcp_to_flange back; it and the pre-grasp TCP
    // are outside the object.
    EXPECT_EQ(f.flange.R_OH, R);
    EXPECT_NEAR((f.flange.p_OH - f.tcp.p_OH).dot(-f.approach_O), hand.tcp_to_flange, 1e-12);
    EXPECT_LT((f.flange.p_OH - f.tcp.p_OH).cross(f.approach_O).norm(), 1e-12);
    EXPECT_NEAR((f.pregrasp_tcp_O - f.tcp.p_OH).dot(-f.approach_O), hand.pregrasp_distance, 1e-12);
    EXPECT_FALSE(surface.contains(f.flange.p_OH));
    EXPECT_FALSE(surface.contains(f.pregrasp_flange_O));
    // A weight along -z: lift along +z.
    EXPECT_LT((f.retreat_direction_O - Vector3d::UnitZ()).norm(), 1e-15);
    EXPECT_EQ(f.retreat_distance, hand.retreat_distance);
    if (g.n == 2) {
      EXPECT_NEAR(f.opening, (g.fingers[1].p_OC - g.fingers[0].p_OC).norm(), 1e-15);
      EXPECT_LE(f.opening, hand.aperture);
      EXPECT_GE(f.pregrasp_opening, f.opening);
      EXPECT_LE(f.pregrasp_opening, hand.aperture);
      // The closing direction: y_T from contact 0 to contact 1.
      EXPECT_GT(R.col(1).dot(g.fingers[1].p_OC - g.fingers[0].p_OC), 0.0);
    } else {
      EXPECT_TRUE(std::isnan(f.opening));
    }
  }
}

TEST(Planner, EveryReturnedGraspHasATcpFlangePregraspAndRetreat) {
  World three(testing::centered_box(Vector3d(0.06, 0.05, 0.08)), hand_preset("fingertips"));
  const PlanResult r3 = plan_grasps(*three.surface, *three.reach, weight_at(0.3, Vector3d::Zero()),
                                    Vector3d::Zero(), options(3, 300, 2));
  expect_frames(r3, three.hand, *three.surface);
  World jaw(testing::make_prism(48, 0.025, 0.08), hand_preset("fingertips-2"));
  const PlanResult r2 = plan_grasps(*jaw.surface, *jaw.reach, weight_at(0.2, Vector3d::Zero()),
                                    Vector3d::Zero(), options(2, 300, 2));
  expect_frames(r2, jaw.hand, *jaw.surface);
}

}  // namespace
}  // namespace grasp

// Golden tests from the paper's worked examples, and the degenerate cases.
#include "grasp/solve/force_distribution.hpp"
#include "grasp/solve/force_distribution_batch.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/test_problems.hpp"
#include "support/test_util.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;
using testing::CompareVectors;
using testing::hex_nut_contacts;
using testing::hex_nut_load;
using testing::sphere_contacts;
using testing::sphere_load;

Contact make_contact(const Vector3d& p, const Vector3d& n, double mu) {
  Contact c;
  c.p_OC = p;
  c.normal_O = n;
  c.mu = mu;
  return c;
}

Wrench make_load(const Vector3d& f, const Vector3d& p, const Vector3d& c) {
  Wrench w;
  w.force_O = f;
  w.p_OP = p;
  w.couple_O = c;
  return w;
}

TEST(ForceDistribution, HexNutExactHexagonGivesThePapersForces) {
  const ForceDistribution d = solve_force_distribution(hex_nut_contacts(), hex_nut_load());
  ASSERT_TRUE(d.feasible) << d;
  // Closed forms: F_it = c/(n I) * 25 mm = 13.33 N, F_z = 10/3 N, and
  // |F_iI| = |F_i,eq| / mu since F_i,eq is perpendicular to e_i.
  const double planar = 1.0 / (3 * 0.025 * 0.025) * 0.025;
  const double fz = 10.0 / 3.0;
  const double FI = std::sqrt(planar * planar + fz * fz) / 0.25;
  EXPECT_TRUE(CompareVectors(d.contacts[0].equilibrating_force_O,
                             Vector3d(planar * 0.5, planar * std::sqrt(3.0) / 2, fz), 1e-12));
  EXPECT_TRUE(CompareVectors(d.contacts[1].equilibrating_force_O,
                             Vector3d(planar * 0.5, -planar * std::sqrt(3.0) / 2, fz), 1e-12));
  EXPECT_TRUE(CompareVectors(d.contacts[2].equilibrating_force_O, Vector3d(-planar, 0, fz), 1e-12));
  // The paper's printed values (NOTES.md: 6.66 and 27.48 are truncations).
  EXPECT_TRUE(
      CompareVectors(d.contacts[0].equilibrating_force_O, Vector3d(6.667, 11.547, 3.333), 1e-3));
  EXPECT_TRUE(
      CompareVectors(d.contacts[0].interaction_force_O, Vector3d(-47.61, 27.49, 0.0), 5e-3));
  EXPECT_TRUE(CompareVectors(d.contacts[1].interaction_force_O, Vector3d(47.61, 27.49, 0.0), 5e-3));
  EXPECT_TRUE(CompareVectors(d.contacts[2].interaction_force_O, Vector3d(0.0, -54.97, 0.0), 5e-3));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(d.contacts[i].interaction_magnitude, FI, 1e-9);
    EXPECT_NEAR(d.contacts[i].interaction_magnitude, 54.975, 1e-3);
    EXPECT_NEAR(d.contacts[i].tan_phi_predicted, 0.25, 1e-12);
    EXPECT_NEAR(d.contacts[i].tan_phi_actual, 0.25, 1e-12);
    EXPECT_FALSE(d.contacts[i].slips);
  }
  EXPECT_NEAR(d.axis.pitch, 0.1, 1e-15);
  EXPECT_NEAR(d.c, 1.0, 1e-15);
  EXPECT_NEAR(d.f, 10.0, 1e-15);
}

// The printed coordinates are rounded to 0.1 mm (0.3 % of the radius), so the
// answers agree with the printed table to that rounding, not to its last digit.
TEST(ForceDistribution, HexNutPrintedCoordinatesMatchThePrintedTable) {
  std::vector<Contact> cs = {
      make_contact(Vector3d(0.0216, -0.0125, 0.0), Vector3d(0.866, -0.5, 0).normalized(), 0.25),
      make_contact(Vector3d(-0.0216, -0.0125, 0.0), Vector3d(-0.866, -0.5, 0).normalized(), 0.25),
      make_contact(Vector3d(0.0, 0.025, 0.0), Vector3d(0, 1, 0), 0.25)};
  const ForceDistribution d = solve_force_distribution(cs, hex_nut_load());
  ASSERT_TRUE(d.feasible) << d;
  EXPECT_TRUE(
      CompareVectors(d.contacts[0].equilibrating_force_O, Vector3d(6.66, 11.55, 3.33), 0.05));
  EXPECT_TRUE(
      CompareVectors(d.contacts[1].equilibrating_force_O, Vector3d(6.66, -11.55, 3.33), 0.05));
  EXPECT_TRUE(
      CompareVectors(d.contacts[2].equilibrating_force_O, Vector3d(-13.33, 0.0, 3.33), 0.05));
  EXPECT_TRUE(CompareVectors(d.contacts[0].interaction_force_O, Vector3d(-47.61, 27.48, 0.0), 0.2));
  EXPECT_TRUE(CompareVectors(d.contacts[2].interaction_force_O, Vector3d(0.0, -54.98, 0.0), 0.2));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(d.contacts[i].tan_phi_predicted, 0.25, 1e-3);
}

TEST(ForceDistribution, SphereExampleMatchesThePaperAndNotes) {
  const ForceDistribution d = solve_force_distribution(sphere_contacts(), sphere_load());
  ASSERT_TRUE(d.feasible) << d;
  // Intermediate values from NOTES.md.
  EXPECT_TRUE(CompareVectors(d.axis.direction_O, Vector3d(1, 1, 1).normalized(), 1e-12));
  EXPECT_NEAR(d.axis.pitch, 1.0 / 3.0, 1e-12);
  EXPECT_TRUE(CompareVectors(d.axis.p_OA, Vector3d(1.0 / 6, 0, -1.0 / 6), 1e-12));
  EXPECT_TRUE(CompareVectors(d.centroid_O, Vector3d::Constant(0.1057), 1e-4));
  EXPECT_NEAR(d.c, 0.5774, 5e-5);
  EXPECT_NEAR(d.scale, 3.396, 5e-4);
  // Friction angles: the paper's 0.08 for finger 3 is a misprint for 0.089.
  const double predicted[] = {0.250, 0.158, 0.089, 0.000};
  const double actual[] = {0.428, 0.320, 0.226, 0.000};
  const bool slips[] = {true, true, false, false};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(d.contacts[i].tan_phi_predicted, predicted[i], 5e-4) << "finger " << i + 1;
    EXPECT_NEAR(d.contacts[i].tan_phi_actual, actual[i], 5e-4) << "finger " << i + 1;
    EXPECT_EQ(d.contacts[i].slips, slips[i]) << "finger " << i + 1;
  }
  EXPECT_NEAR(d.max_normal_force_actual(), 4.45, 5e-3);
}

TEST(ForceDistribution, MethodIIEqualsMethodIForPlanarGrips) {
  SolveOptions o2;
  o2.method = Method::kII;
  const ForceDistribution d1 = solve_force_distribution(hex_nut_contacts(), hex_nut_load());
  const ForceDistribution d2 = solve_force_distribution(hex_nut_contacts(), hex_nut_load(), o2);
  ASSERT_TRUE(d2.feasible);
  for (int i = 0; i < 3; ++i)
    EXPECT_TRUE(CompareVectors(d1.contacts[i].force_O, d2.contacts[i].force_O, 1e-12));
}

TEST(ForceDistribution, TwoContactsCannotResistAMomentAboutTheirLine) {
  std::vector<Contact> cs = {make_contact(Vector3d(0, 0, 0), Vector3d(-1, 0, 0), 0.5),
                             make_contact(Vector3d(1, 0, 0), Vector3d(1, 0, 0), 0.5)};
  const Wrench twist = make_load(Vector3d(0, 0, 1), Vector3d(0.5, 0, 0), Vector3d(1, 0, 0));
  const ForceDistribution d = solve_force_distribution(cs, twist);
  EXPECT_FALSE(d.feasible);
  EXPECT_EQ(d.reason, Infeasibility::kTwoContactMoment);
  EXPECT_GT(d.residual_relative, 1e-3);
}

TEST(ForceDistribution, TwoContactsCarryALoadThroughTheirLineOrAcrossIt) {
  std::vector<Contact> cs = {make_contact(Vector3d(-1, 0, 0), Vector3d(-1, 0, 0), 0.5),
                             make_contact(Vector3d(1, 0, 0), Vector3d(1, 0, 0), 0.5)};
  // A weight through the midpoint: zero moment about the joining line.
  const Wrench lift = make_load(Vector3d(0, 0, 2), Vector3d(0.3, 0, 0), Vector3d::Zero());
  const ForceDistribution d = solve_force_distribution(cs, lift);
  ASSERT_TRUE(d.feasible) << d;
  EXPECT_LT(d.residual_relative, 1e-12);
  // Off-centre, the nearer finger carries more weight: it is the one on its cone.
  EXPECT_NEAR(d.contacts[1].tan_phi_predicted, 0.5, 1e-12);
  EXPECT_LT(d.contacts[0].tan_phi_predicted, 0.5);
  EXPECT_NEAR(d.contacts[0].force_O.z() + d.contacts[1].force_O.z(), 2.0, 1e-12);
  EXPECT_NEAR(d.contacts[1].force_O.z(), 1.3, 1e-12);  // lever rule: (1 + 0.3) / 2 * 2
}

TEST(ForceDistribution, CollinearContactsAreReportedNotLeastSquared) {
  std::vector<Contact> cs = {make_contact(Vector3d(0, 0, 0), Vector3d(0, 1, 0), 0.5),
                             make_contact(Vector3d(1, 0, 0), Vector3d(0, 1, 0), 0.5),
                             make_contact(Vector3d(3, 0, 0), Vector3d(0, 1, 0), 0.5)};
  const Wrench twist = make_load(Vector3d(0, 0, 1), Vector3d(1, 0, 0), Vector3d(1, 0, 0));
  const ForceDistribution d = solve_force_distribution(cs, twist);
  EXPECT_FALSE(d.feasible);
  EXPECT_EQ(d.reason, Infeasibility::kCollinearContacts);
}

TEST(ForceDistribution, ContactAtTheCentroidIsInfeasible) {
  std::vector<Contact> cs = {make_contact(Vector3d(1, 0, 0), Vector3d(1, 0, 0), 0.5),
                             make_contact(Vector3d(-0.5, 0.866, 0), Vector3d(0, 1, 0), 0.5),
                             make_contact(Vector3d(-0.5, -0.866, 0), Vector3d(0, -1, 0), 0.5),
                             make_contact(Vector3d(0, 0, 0), Vector3d(0, 0, 1), 0.5)};
  const ForceDistribution d = solve_force_distribution(
      cs, make_load(Vector3d(0, 0, 1), Vector3d::Zero(), Vector3d::Zero()));
  EXPECT_FALSE(d.feasible);
  EXPECT_EQ(d.reason, Infeasibility::kContactAtCentroid);
}

TEST(ForceDistribution, PureCoupleRunsTheAxisThroughTheCentroid) {
  std::vector<Contact> cs = hex_nut_contacts();
  const Wrench twist = make_load(Vector3d::Zero(), Vector3d(5, 5, 5), Vector3d(0.3, -0.2, 1.0));
  const ForceDistribution d = solve_force_distribution(cs, twist);
  ASSERT_TRUE(d.feasible) << d;
  EXPECT_EQ(d.axis.kind, WrenchKind::kPureCouple);
  EXPECT_TRUE(std::isinf(d.axis.pitch));
  EXPECT_TRUE(CompareVectors(d.axis.direction_O, Vector3d(0.3, -0.2, 1.0).normalized(), 1e-15));
  EXPECT_TRUE(CompareVectors(d.axis.p_OA, d.centroid_O, 1e-15));
  EXPECT_LT(d.residual_relative, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_LE(d.contacts[i].tan_phi_predicted, 0.25 * (1 + 1e-12));
}

TEST(ForceDistribution, ZeroLoadNeedsNoForce) {
  const ForceDistribution d = solve_force_distribution(
      hex_nut_contacts(), make_load(Vector3d::Zero(), Vector3d(1, 2, 3), Vector3d::Zero()));
  ASSERT_TRUE(d.feasible);
  EXPECT_EQ(d.axis.kind, WrenchKind::kZero);
  EXPECT_EQ(d.scale, 0.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(d.contacts[i].force_O, Vector3d::Zero());
    EXPECT_EQ(d.contacts[i].tan_phi_predicted, 0.0);
    EXPECT_FALSE(d.contacts[i].slips);
  }
}

TEST(ForceDistribution, MissingNormalLeavesActualFrictionUnknown) {
  std::vector<Contact> cs = hex_nut_contacts();
  cs[1].normal_O = Vector3d::Constant(kNaN);
  const ForceDistribution d = solve_force_distribution(cs, hex_nut_load());
  ASSERT_TRUE(d.feasible);
  EXPECT_FALSE(d.contacts[1].has_normal);
  EXPECT_TRUE(std::isnan(d.contacts[1].tan_phi_actual));
  EXPECT_TRUE(std::isnan(d.max_normal_force_actual()));
  EXPECT_NEAR(d.contacts[0].tan_phi_actual, 0.25, 1e-12);
}

TEST(ForceDistribution, FingerThatMustPullHasNoFrictionAngle) {
  // The true normal points the wrong way: the finger would have to pull.
  std::vector<Contact> cs = hex_nut_contacts();
  cs[0].normal_O = -cs[0].normal_O;
  const ForceDistribution d = solve_force_distribution(cs, hex_nut_load());
  ASSERT_TRUE(d.feasible);
  EXPECT_TRUE(std::isnan(d.contacts[0].tan_phi_actual));
  EXPECT_LT(d.contacts[0].normal_force_actual, 0.0);
  EXPECT_TRUE(d.contacts[0].slips);
}

TEST(ForceDistribution, CoplanarFourFingersCombinatorialSearchBeatsTheCentroidRule) {
  // A planar rectangle grip has two interaction degrees of freedom.
  std::vector<Contact> cs = {make_contact(Vector3d(2, 1, 0), Vector3d(1, 0, 0), 0.3),
                             make_contact(Vector3d(-2, 1, 0), Vector3d(-1, 0, 0), 0.3),
                             make_contact(Vector3d(-2, -1, 0), Vector3d(-1, 0, 0), 0.3),
                             make_contact(Vector3d(2, -1, 0), Vector3d(1, 0, 0), 0.3)};
  const Wrench w = make_load(Vector3d(0, 0, 3), Vector3d(0.5, 0.2, 0), Vector3d(0, 0, 1));
  SolveOptions comb;
  comb.interaction = Interaction::kCombinatorial;
  const ForceDistribution dc = solve_force_distribution(cs, w, comb);
  const ForceDistribution dp = solve_force_distribution(cs, w);
  ASSERT_TRUE(dc.feasible && dp.feasible);
  double max_c = 0, max_p = 0;
  for (int i = 0; i < 4; ++i) {
    max_c = std::max(max_c, dc.contacts[i].interaction_magnitude);
    max_p = std::max(max_p, dp.contacts[i].interaction_magnitude);
    EXPECT_LE(dc.contacts[i].tan_phi_predicted, 0.3 * (1 + 1e-9));
  }
  EXPECT_LE(max_c, max_p * (1 + 1e-12));
  EXPECT_EQ(dc.interaction_used, Interaction::kCombinatorial);
  EXPECT_LT(dc.residual_relative, 1e-12);
}

TEST(ForceDistribution, InteractionVariantsForFiveOrMoreFingersMeetEq20) {
  std::mt19937_64 rng(20261214);
  int lp_better_or_equal = 0, trials = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 5 + trial % 4;
    const testing::Problem p = testing::random_problem(rng, n);
    double largest[4] = {0, 0, 0, 0};
    int k = 0;
    for (Interaction in : {Interaction::kPaper, Interaction::kCombinatorial, Interaction::kLp,
                           Interaction::kCentroid}) {
      SolveOptions o;
      o.interaction = in;
      const ForceDistribution d = solve_force_distribution(p.contacts, p.load, o);
      ASSERT_TRUE(d.feasible) << "trial " << trial << " " << to_string(in) << "\n" << d;
      for (int i = 0; i < n; ++i) {
        EXPECT_LE(d.contacts[i].tan_phi_predicted, p.contacts[i].mu * (1 + 1e-9))
            << "trial " << trial << " " << to_string(in) << " finger " << i;
        largest[k] = std::max(largest[k], d.contacts[i].interaction_magnitude);
      }
      ++k;
    }
    // The LP is optimal over the same constraints; combinatorial visits vertices.
    EXPECT_LE(largest[2], largest[1] * (1 + 1e-7) + 1e-9) << "trial " << trial;
    EXPECT_LE(largest[2], largest[3] * (1 + 1e-7) + 1e-9) << "trial " << trial;
    EXPECT_LE(largest[2], largest[0] * (1 + 1e-7) + 1e-9) << "trial " << trial;
    lp_better_or_equal += largest[2] <= largest[3] * (1 + 1e-7) + 1e-9;
    ++trials;
  }
  EXPECT_EQ(lp_better_or_equal, trials);
}

TEST(ForceDistribution, ValidateNamesTheOffendingField) {
  std::vector<Contact> cs = hex_nut_contacts();
  auto expect_message = [&](const std::vector<Contact>& c, const Wrench& w, const char* needle) {
    try {
      validate_problem(c.data(), static_cast<int>(c.size()), w);
      ADD_FAILURE() << "no exception; expected one mentioning " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  auto bad = cs;
  bad[2].mu = 0.0;
  expect_message(bad, hex_nut_load(), "contacts[2].mu");
  bad = cs;
  bad[1].mu = -1.0;
  expect_message(bad, hex_nut_load(), "contacts[1].mu");
  bad = cs;
  bad[1].p_OC = bad[0].p_OC;
  expect_message(bad, hex_nut_load(), "contacts[1].position: coincides with contacts[0]");
  bad = cs;
  bad[0].normal_O = Vector3d::Zero();
  expect_message(bad, hex_nut_load(), "contacts[0].normal");
  bad = cs;
  bad[0].p_OC.x() = std::numeric_limits<double>::infinity();
  expect_message(bad, hex_nut_load(), "contacts[0].position");
  bad.assign(cs.begin(), cs.begin() + 1);
  expect_message(bad, hex_nut_load(), "at least 2");
  Wrench w = hex_nut_load();
  w.couple_O.y() = kNaN;
  expect_message(cs, w, "load.couple");
  // Magnitudes that would overflow the arithmetic are out of range, not "coincident"
  // or silently infinite.
  bad = cs;
  bad[0].p_OC.x() = 1e300;
  expect_message(bad, hex_nut_load(), "contacts[0].position: out of range");
  bad = cs;
  bad[2].p_OC.z() = -2e6;
  expect_message(bad, hex_nut_load(), "within +-1e+06 m");
  w = hex_nut_load();
  w.force_O.z() = 1e300;
  expect_message(cs, w, "load.force: out of range");
  w = hex_nut_load();
  w.p_OP.x() = 1e7;
  expect_message(cs, w, "load.point: out of range");
  w = hex_nut_load();
  w.couple_O.x() = -1e13;
  expect_message(cs, w, "load.couple: out of range");
  w = hex_nut_load();
  w.force_O.z() = kMaxLoad;  // the limits themselves are taken
  bad = cs;
  bad[0].p_OC.x() = kMaxCoordinate;
  validate_problem(bad.data(), 3, w);
  std::vector<Contact> many(kMaxContacts + 1, cs[0]);
  for (int i = 0; i <= kMaxContacts; ++i) many[i].p_OC.z() = i;
  expect_message(many, hex_nut_load(), "at most");
}

// Skipping the diagnostics changes nothing else, bit for bit; two contacts still
// measure it (it decides their feasibility).
TEST(ForceDistribution, SkippingTheDiagnosticsLeavesEveryOtherFieldAlone) {
  for (int n = 2; n <= 8; ++n) {
    const auto pool = testing::random_problems(n, 200, 13, testing::kOnSphere);
    SolveOptions full, lean;
    full.interaction = lean.interaction = Interaction::kCentroid;
    lean.diagnostics = false;
    int fast = 0;
    for (const auto& p : pool) {
      ForceDistribution a, b;
      solve_force_distribution(p.contacts.data(), n, p.load, full, &a);
      solve_force_distribution(p.contacts.data(), n, p.load, lean, &b);
      ASSERT_EQ(a.feasible, b.feasible);
      EXPECT_EQ(a.scale, b.scale);
      for (int i = 0; i < n; ++i) {
        EXPECT_EQ(a.contacts[i].force_O, b.contacts[i].force_O);
        const double ta = a.contacts[i].tan_phi_actual, tb = b.contacts[i].tan_phi_actual;
        EXPECT_TRUE(ta == tb || (std::isnan(ta) && std::isnan(tb)));  // NaN: would pull
      }
      EXPECT_LE(a.residual_relative, 1e-9);
      if (n == 2) {
        EXPECT_EQ(a.residual_relative, b.residual_relative);
      } else if (std::isnan(b.residual_relative)) {
        ++fast;
      }
    }
    if (n > 2) {
      EXPECT_GT(fast, 150) << "n = " << n;  // the fast path took most of them
    }
  }
}

}  // namespace
}  // namespace grasp

namespace grasp {
namespace {

// Three fingers on one face, and a load whose axis nearly lies in that face: the
// planar system is close to singular and the forces grow as 1/tilt. Past a million
// times the load the grasp is infeasible (kNearSingular) on every path, rather than
// "solved" with meganewton forces.
TEST(ForceDistribution, NearSingularGraspsAreInfeasibleWithAReason) {
  const Vector3d up(0, 0, 1);
  const std::vector<Contact> cs = {make_contact(Vector3d(0.02, 0, 0), up, 0.5),
                                   make_contact(Vector3d(-0.01, 0.017, 0), up, 0.5),
                                   make_contact(Vector3d(-0.01, -0.017, 0), up, 0.5)};
  auto load = [](double tilt) {
    Wrench w;
    w.force_O = Vector3d(1, 0, tilt);
    w.p_OP = Vector3d(0, 0, 0.01);
    return w;
  };
  const ForceDistribution mild = solve_force_distribution(cs, load(1e-3));
  ASSERT_TRUE(mild.feasible) << mild;
  EXPECT_GT(mild.contacts[0].force_O.norm(), 100.0);  // large, yet under the bound
  for (const Interaction in : {Interaction::kPaper, Interaction::kCentroid, Interaction::kLp}) {
    for (const Method m : {Method::kI, Method::kII}) {
      SolveOptions o;
      o.method = m;
      o.interaction = in;
      const ForceDistribution d = solve_force_distribution(cs, load(1e-7), o);
      EXPECT_FALSE(d.feasible) << to_string(m) << " " << to_string(in) << " " << d;
      if (!d.feasible && m == Method::kI) {
        EXPECT_EQ(d.reason, Infeasibility::kNearSingular);
      }
    }
  }
  // The planner's path (no diagnostics) says the same.
  SolveOptions quick;
  quick.diagnostics = false;
  EXPECT_EQ(solve_force_distribution(cs, load(1e-7), quick).reason, Infeasibility::kNearSingular);
  // And the batched solver, which re-solves what its kernel declines.
  GraspBatch batch;
  batch.resize(3, 2);
  batch.set(0, cs.data(), load(1e-3));
  batch.set(1, cs.data(), load(1e-7));
  GraspBatchResult r;
  solve_batch(batch, &r);
  EXPECT_EQ(r.feasible[0], 1);
  EXPECT_EQ(r.feasible[1], 0);
  EXPECT_EQ(r.reason[1], static_cast<std::uint8_t>(Infeasibility::kNearSingular));
}

// A force whose axis would lie 1e10 grasp sizes away is a pure couple (the pitch
// against the contacts' span), not a screw of pitch 1e9 m.
TEST(ForceDistribution, ANegligibleForceBesideACoupleIsAPureCouple) {
  Wrench w;
  w.force_O = Vector3d(1e-9, 0, 0);
  w.couple_O = Vector3d(0, 0, 1);
  const ForceDistribution d = solve_force_distribution(hex_nut_contacts(), w);
  EXPECT_EQ(d.axis.kind, WrenchKind::kPureCouple) << d;
  EXPECT_TRUE(d.feasible) << d;
  EXPECT_LE(d.residual_relative, 1e-9);
  w.force_O = Vector3d(1e-6, 0, 0);  // 1e-6 N against 1 N m over 25 mm: still a screw
  EXPECT_EQ(solve_force_distribution(hex_nut_contacts(), w).axis.kind, WrenchKind::kScrew);
}

}  // namespace
}  // namespace grasp

#include "grasp/solve/optimal.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "grasp/common/math.hpp"
#include "support/test_problems.hpp"

namespace grasp {
namespace {

/// NOTES.md: the optimum of example (a) over finely linearised cones [N]. The exact
/// value is 4 sqrt((1/0.075)^2 + (10/3)^2) = 54.9747... (symmetric solution).
constexpr double kHexNutOptimum = 54.975;
/// NOTES.md: the optimum of example (b) is "about 3.26" [N].
constexpr double kSphereOptimum = 3.26;

using testing::hex_nut_contacts;
using testing::hex_nut_load;
using testing::sphere_contacts;
using testing::sphere_load;

/// Relative equilibrium residual about the contact centroid, as in
/// ForceDistribution::residual_relative.
double relative_residual(const std::vector<Contact>& contacts, const Wrench& load,
                         const std::vector<Eigen::Vector3d>& force_O) {
  const int n = static_cast<int>(contacts.size());
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Contact& c : contacts) centroid += c.p_OC;
  centroid /= n;
  double sum_sq = 0.0;
  for (const Contact& c : contacts) sum_sq += (c.p_OC - centroid).squaredNorm();
  double length = std::sqrt(sum_sq / n);
  if (length == 0.0) length = 1.0;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    force += force_O[i];
    moment += (contacts[i].p_OC - centroid).cross(force_O[i]);
  }
  const Eigen::Vector3d M = load.moment_about(centroid);
  const double numerator = (force - load.force_O).norm() + (moment - M).norm() / length;
  const double denominator = load.force_O.norm() + M.norm() / length;
  return denominator > 0.0 ? numerator / denominator : numerator;
}

/// Checks the properties every feasible solution must have.
void expect_valid(const std::vector<Contact>& contacts, const Wrench& load,
                  const OptimalSolution& s, bool inside_true_cone) {
  ASSERT_TRUE(s.feasible);
  const size_t n = contacts.size();
  ASSERT_EQ(s.force_O.size(), n);
  ASSERT_EQ(s.normal_force.size(), n);
  ASSERT_EQ(s.tan_phi.size(), n);
  EXPECT_LT(relative_residual(contacts, load, s.force_O), 1e-7);
  const double tol = 1e-7 * std::max(1.0, s.max_normal_force);
  double largest = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d unit_n = contacts[i].normal_O.normalized();
    EXPECT_NEAR(s.normal_force[i], -s.force_O[i].dot(unit_n), 1e-9 * (1.0 + largest));
    EXPECT_LE(s.normal_force[i], s.max_normal_force + tol) << "contact " << i;
    EXPECT_GE(s.normal_force[i], -tol) << "contact " << i;
    largest = std::max(largest, s.normal_force[i]);
    if (inside_true_cone && s.normal_force[i] > tol) {
      EXPECT_LE(s.tan_phi[i], contacts[i].mu + 1e-7) << "contact " << i;
    }
  }
  // The optimum is attained by some contact.
  EXPECT_NEAR(largest, s.max_normal_force, tol);
}

TEST(OptimalLp, HexNut) {
  const std::vector<Contact> contacts = hex_nut_contacts();
  const Wrench load = hex_nut_load();
  const OptimalResult r = solve_optimal_lp(contacts, load);
  EXPECT_EQ(r.pyramid_sides, 8);
  expect_valid(contacts, load, r.inscribed, true);
  expect_valid(contacts, load, r.circumscribed, false);
  EXPECT_LE(r.circumscribed.max_normal_force, kHexNutOptimum + 1e-3);
  EXPECT_GE(r.inscribed.max_normal_force, kHexNutOptimum - 1e-3);
  EXPECT_GE(r.inscribed.max_normal_force, r.circumscribed.max_normal_force);
}

TEST(OptimalLp, HexNutFinePyramidsConverge) {
  const std::vector<Contact> contacts = hex_nut_contacts();
  const Wrench load = hex_nut_load();
  OptimalOptions options;
  options.pyramid_sides = 256;
  const OptimalResult r = solve_optimal_lp(contacts, load, options);
  EXPECT_EQ(r.pyramid_sides, 256);
  expect_valid(contacts, load, r.inscribed, true);
  expect_valid(contacts, load, r.circumscribed, false);
  EXPECT_NEAR(r.inscribed.max_normal_force, kHexNutOptimum, 0.05);
  EXPECT_NEAR(r.circumscribed.max_normal_force, kHexNutOptimum, 0.05);
  EXPECT_LE(r.circumscribed.max_normal_force, kHexNutOptimum + 1e-3);
  EXPECT_GE(r.inscribed.max_normal_force, kHexNutOptimum - 1e-3);
  EXPECT_GE(r.inscribed.max_normal_force, r.circumscribed.max_normal_force);
}

TEST(OptimalLp, Sphere) {
  const std::vector<Contact> contacts = sphere_contacts();
  const Wrench load = sphere_load();
  for (int m : {8, 256}) {
    SCOPED_TRACE("pyramid_sides = " + std::to_string(m));
    OptimalOptions options;
    options.pyramid_sides = m;
    const OptimalResult r = solve_optimal_lp(contacts, load, options);
    expect_valid(contacts, load, r.inscribed, true);
    expect_valid(contacts, load, r.circumscribed, false);
    EXPECT_GE(r.inscribed.max_normal_force, r.circumscribed.max_normal_force);
    if (m == 256) {
      EXPECT_NEAR(r.inscribed.max_normal_force, kSphereOptimum, 0.03);
      EXPECT_NEAR(r.circumscribed.max_normal_force, kSphereOptimum, 0.03);
    }
  }
}

TEST(OptimalLp, MoreInscribedEdgesNeverHurt) {
  // With theta_j = 2 pi j / m, the 8 edges are a subset of the 64 edges, so the
  // 64-sided inscribed pyramid contains the 8-sided one.
  const std::vector<Contact> contacts = sphere_contacts();
  const Wrench load = sphere_load();
  OptimalOptions coarse;
  coarse.pyramid_sides = 8;
  OptimalOptions fine;
  fine.pyramid_sides = 64;
  const double t8 = solve_optimal_lp(contacts, load, coarse).inscribed.max_normal_force;
  const double t64 = solve_optimal_lp(contacts, load, fine).inscribed.max_normal_force;
  EXPECT_LE(t64, t8 + 1e-9 * t8);
}

TEST(OptimalLp, TrianglePyramidsWork) {
  const std::vector<Contact> contacts = sphere_contacts();
  const Wrench load = sphere_load();
  OptimalOptions options;
  options.pyramid_sides = 3;
  const OptimalResult r = solve_optimal_lp(contacts, load, options);
  ASSERT_TRUE(r.inscribed.feasible);
  expect_valid(contacts, load, r.inscribed, true);
  if (r.circumscribed.feasible) {
    expect_valid(contacts, load, r.circumscribed, false);
    EXPECT_GE(r.inscribed.max_normal_force, r.circumscribed.max_normal_force);
  }
}

TEST(OptimalLp, UnitLengthOfNormalsDoesNotMatter) {
  std::vector<Contact> contacts = sphere_contacts();
  const Wrench load = sphere_load();
  const OptimalResult unit = solve_optimal_lp(contacts, load);
  for (size_t i = 0; i < contacts.size(); ++i) contacts[i].normal_O *= 3.0 + i;
  const OptimalResult scaled = solve_optimal_lp(contacts, load);
  EXPECT_NEAR(scaled.inscribed.max_normal_force, unit.inscribed.max_normal_force, 1e-9);
  EXPECT_NEAR(scaled.circumscribed.max_normal_force, unit.circumscribed.max_normal_force, 1e-9);
}

TEST(OptimalLp, MillimetreAndMetreProblemsAgree) {
  // The same grasp in metres and in millimetres: the forces are identical, and the
  // couple scales with the length unit.
  std::vector<Contact> metres = hex_nut_contacts();
  Wrench load_m = hex_nut_load();
  load_m.p_OP = Eigen::Vector3d(0.003, -0.002, 0.004);
  std::vector<Contact> millimetres = metres;
  for (Contact& c : millimetres) c.p_OC *= 1000.0;
  Wrench load_mm = load_m;
  load_mm.p_OP *= 1000.0;
  load_mm.couple_O *= 1000.0;
  const OptimalResult rm = solve_optimal_lp(metres, load_m);
  const OptimalResult rmm = solve_optimal_lp(millimetres, load_mm);
  expect_valid(metres, load_m, rm.inscribed, true);
  expect_valid(millimetres, load_mm, rmm.inscribed, true);
  const double t = rm.inscribed.max_normal_force;
  EXPECT_NEAR(rmm.inscribed.max_normal_force, t, 1e-8 * t);
  EXPECT_NEAR(rmm.circumscribed.max_normal_force, rm.circumscribed.max_normal_force, 1e-8 * t);
}

TEST(OptimalLp, RandomGraspsBracketAndBalance) {
  std::mt19937 rng(12345);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.3, 0.8);
  int feasible = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 3 + trial % 4;
    std::vector<Contact> contacts(n);
    for (Contact& c : contacts) {
      const Eigen::Vector3d p(gauss(rng), gauss(rng), gauss(rng));
      c.p_OC = 0.05 * p.normalized();  // on a sphere of radius 5 cm
      c.normal_O = p.normalized();
      c.mu = uniform(rng);
    }
    Wrench load;
    load.force_O = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
    load.p_OP = 0.01 * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
    load.couple_O = 0.02 * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
    const OptimalResult r = solve_optimal_lp(contacts, load);
    SCOPED_TRACE("trial " + std::to_string(trial));
    // A feasible inscribed problem implies a feasible circumscribed one.
    if (r.inscribed.feasible) {
      EXPECT_TRUE(r.circumscribed.feasible);
    }
    if (r.circumscribed.feasible) expect_valid(contacts, load, r.circumscribed, false);
    if (!r.inscribed.feasible) continue;
    ++feasible;
    expect_valid(contacts, load, r.inscribed, true);
    EXPECT_GE(r.inscribed.max_normal_force, r.circumscribed.max_normal_force * (1.0 - 1e-9));
  }
  EXPECT_GT(feasible, 10);
}

TEST(OptimalLp, ZeroLoadNeedsNoForce) {
  const std::vector<Contact> contacts = hex_nut_contacts();
  Wrench load;
  load.force_O.setZero();
  load.couple_O.setZero();
  const OptimalResult r = solve_optimal_lp(contacts, load);
  for (const OptimalSolution* s : {&r.inscribed, &r.circumscribed}) {
    EXPECT_TRUE(s->feasible);
    EXPECT_EQ(s->max_normal_force, 0.0);
    ASSERT_EQ(s->force_O.size(), contacts.size());
    for (const Eigen::Vector3d& F : s->force_O) EXPECT_EQ(F, Eigen::Vector3d::Zero());
    for (double fn : s->normal_force) EXPECT_EQ(fn, 0.0);
    for (double tp : s->tan_phi) EXPECT_TRUE(std::isnan(tp));
  }
}

TEST(OptimalLp, TwoContactsCannotResistMomentAboutTheirLine) {
  std::vector<Contact> contacts(2);
  contacts[0].p_OC = Eigen::Vector3d(0.03, 0.0, 0.0);
  contacts[1].p_OC = Eigen::Vector3d(-0.03, 0.0, 0.0);
  for (Contact& c : contacts) {
    c.normal_O = c.p_OC.normalized();
    c.mu = 0.5;
  }
  Wrench load;
  load.force_O = Eigen::Vector3d(0.0, 0.0, 1.0);
  load.p_OP = Eigen::Vector3d(0.0, 0.01, 0.0);  // moment about the x axis
  load.couple_O.setZero();
  const OptimalResult r = solve_optimal_lp(contacts, load);
  EXPECT_FALSE(r.inscribed.feasible);
  EXPECT_FALSE(r.circumscribed.feasible);
  EXPECT_TRUE(std::isnan(r.inscribed.max_normal_force));

  // The same pair carries the load through the line: feasible.
  load.p_OP.setZero();
  const OptimalResult ok = solve_optimal_lp(contacts, load);
  expect_valid(contacts, load, ok.inscribed, true);
  // Each finger carries 0.5 N of shear at tan(phi) = 0.5: normal force 1 N.
  EXPECT_NEAR(ok.inscribed.max_normal_force, 1.0, 1e-6);
}

TEST(OptimalLp, TwoContactsCarryLoadThroughTheirSkewLine) {
  // A pinch along a skew line; the load's line of action meets it, so the moment
  // about the line is zero up to round-off, which must not make the LP infeasible.
  const Eigen::Vector3d u = Eigen::Vector3d(1.0, 2.0, 0.5).normalized();
  const Eigen::Vector3d centre(0.011, -0.023, 0.037);
  std::vector<Contact> contacts(2);
  contacts[0].p_OC = centre - 0.03 * u;
  contacts[0].normal_O = -u;
  contacts[1].p_OC = centre + 0.03 * u;
  contacts[1].normal_O = u;
  for (Contact& c : contacts) c.mu = 0.7;
  Wrench load;
  load.force_O = Eigen::Vector3d(0.3, -0.2, 4.0);
  load.p_OP = contacts[0].p_OC + 0.3 * (contacts[1].p_OC - contacts[0].p_OC);
  // A couple perpendicular to the line is resisted by opposite shear forces.
  load.couple_O = 0.05 * u.cross(Eigen::Vector3d::UnitZ()).normalized();
  for (int m : {8, 64}) {
    SCOPED_TRACE("pyramid_sides = " + std::to_string(m));
    OptimalOptions options;
    options.pyramid_sides = m;
    const OptimalResult r = solve_optimal_lp(contacts, load, options);
    expect_valid(contacts, load, r.inscribed, true);
    expect_valid(contacts, load, r.circumscribed, false);
    EXPECT_GE(r.inscribed.max_normal_force, r.circumscribed.max_normal_force);
  }
  // A twist about the line itself cannot be resisted by two point contacts.
  load.couple_O = 0.05 * u;
  const OptimalResult twist = solve_optimal_lp(contacts, load);
  EXPECT_FALSE(twist.inscribed.feasible);
  EXPECT_FALSE(twist.circumscribed.feasible);
}

TEST(OptimalLp, MissingNormalThrows) {
  std::vector<Contact> contacts = hex_nut_contacts();
  contacts[1].normal_O = Eigen::Vector3d::Constant(kNaN);
  try {
    solve_optimal_lp(contacts, hex_nut_load());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("normal"), std::string::npos) << what;
    EXPECT_NE(what.find("contacts[1]"), std::string::npos) << what;
  }
}

TEST(OptimalLp, BadInputThrows) {
  std::vector<Contact> contacts = hex_nut_contacts();
  OptimalOptions options;
  options.pyramid_sides = 2;
  EXPECT_THROW(solve_optimal_lp(contacts, hex_nut_load(), options), std::invalid_argument);
  EXPECT_THROW(solve_optimal_lp(contacts.data(), 0, hex_nut_load()), std::invalid_argument);
  contacts[0].normal_O.setZero();
  EXPECT_THROW(solve_optimal_lp(contacts, hex_nut_load()), std::invalid_argument);
  contacts = hex_nut_contacts();
  contacts[2].mu = 0.0;
  EXPECT_THROW(solve_optimal_lp(contacts, hex_nut_load()), std::invalid_argument);
  contacts = hex_nut_contacts();
  EXPECT_THROW(solve_optimal_lp(contacts, Wrench{}), std::invalid_argument);  // NaN force
}

TEST(MinMaxInteractionLp, EquilateralTriangle) {
  std::vector<Eigen::Vector3d> e;
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0 * kPi * i / 3.0;
    e.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  const double lower[3] = {1.0, 2.0, 3.0};
  double F_I[3] = {-1.0, -1.0, -1.0};
  ASSERT_TRUE(min_max_interaction_lp(e.data(), lower, 3, F_I));
  for (double f : F_I) EXPECT_NEAR(f, 3.0, 1e-9);
}

TEST(MinMaxInteractionLp, RandomFiveContacts) {
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 5.0);
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    // Directions from a centroid to five contacts: sum_i d_i e_i = 0 is solvable.
    std::vector<Eigen::Vector3d> p(5);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (Eigen::Vector3d& q : p) {
      q = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
      centroid += q;
    }
    centroid /= 5.0;
    std::vector<Eigen::Vector3d> e(5);
    std::vector<double> distance(5);
    for (int i = 0; i < 5; ++i) {
      distance[i] = (p[i] - centroid).norm();
      e[i] = (p[i] - centroid) / distance[i];
    }
    double lower[5];
    for (double& l : lower) l = uniform(rng);
    double F_I[5];
    ASSERT_TRUE(min_max_interaction_lp(e.data(), lower, 5, F_I));
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double largest = 0.0;
    for (int i = 0; i < 5; ++i) {
      EXPECT_GE(F_I[i], lower[i]);
      sum += F_I[i] * e[i];
      largest = std::max(largest, F_I[i]);
    }
    EXPECT_LT(sum.norm(), 1e-8 * largest);
    // Never worse than the always-admissible centroid answer s d_i.
    double s = 0.0;
    for (int i = 0; i < 5; ++i) s = std::max(s, lower[i] / distance[i]);
    double centroid_max = 0.0;
    for (int i = 0; i < 5; ++i) centroid_max = std::max(centroid_max, s * distance[i]);
    EXPECT_LE(largest, centroid_max * (1.0 + 1e-9));
  }
}

TEST(MinMaxInteractionLp, ZeroLowerBoundsGiveZero) {
  const Eigen::Vector3d e[2] = {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0)};
  const double lower[2] = {0.0, 0.0};
  double F_I[2] = {7.0, 7.0};
  ASSERT_TRUE(min_max_interaction_lp(e, lower, 2, F_I));
  EXPECT_EQ(F_I[0], 0.0);
  EXPECT_EQ(F_I[1], 0.0);
}

TEST(MinMaxInteractionLp, InfeasibleLeavesOutputUntouched) {
  // All directions on one side: only F_I = 0 balances, but the bounds are positive.
  const Eigen::Vector3d e[2] = {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)};
  const double lower[2] = {1.0, 1.0};
  double F_I[2] = {7.0, 8.0};
  EXPECT_FALSE(min_max_interaction_lp(e, lower, 2, F_I));
  EXPECT_EQ(F_I[0], 7.0);
  EXPECT_EQ(F_I[1], 8.0);
  const double negative[2] = {-1.0, 1.0};
  EXPECT_FALSE(min_max_interaction_lp(e, negative, 2, F_I));
}

// ---------------------------------------------------------------------------------
// Hand-computed optima: a pinch across a box, x = -a and x = +a, normals -x and +x.

std::vector<Contact> pinch(double a, double mu) {
  std::vector<Contact> c(2);
  c[0].p_OC = Eigen::Vector3d(-a, 0, 0);
  c[0].normal_O = Eigen::Vector3d(-1, 0, 0);
  c[1].p_OC = Eigen::Vector3d(a, 0, 0);
  c[1].normal_O = Eigen::Vector3d(1, 0, 0);
  for (Contact& k : c) k.mu = mu;
  return c;
}

// Lifting W through the centroid: each finger carries W/2 by friction, so the
// least normal force is W / (2 mu); the inscribed pyramid is within 1/cos(pi/m).
TEST(OptimalLp, PinchLiftingItsWeightNeedsHalfTheWeightOverMu) {
  const double W = 9.81, mu = 0.5;
  Wrench load;
  load.force_O = Eigen::Vector3d(0, 0, W);
  load.p_OP = Eigen::Vector3d::Zero();
  load.couple_O.setZero();
  OptimalOptions o;
  o.pyramid_sides = 16;
  const OptimalResult r = solve_optimal_lp(pinch(0.03, mu), load, o);
  ASSERT_TRUE(r.inscribed.feasible);
  ASSERT_TRUE(r.circumscribed.feasible);
  const double exact = W / (2 * mu);
  EXPECT_GE(r.inscribed.max_normal_force, exact * (1 - 1e-9));
  EXPECT_LE(r.inscribed.max_normal_force, exact / std::cos(kPi / 16) * (1 + 1e-9));
  EXPECT_LE(r.circumscribed.max_normal_force, exact * (1 + 1e-9));
  EXPECT_EQ(r.inscribed.torsion, std::vector<double>(2, 0.0));
}

// A couple T about the line through two point contacts cannot be resisted; soft
// fingers resist it by torsion alone: tau_i = T/2 each, |tau| <= gamma N gives
// N = T / (2 gamma) exactly (no tangential force is needed).
TEST(OptimalLp, SoftPinchResistsATorqueAboutItsLine) {
  const double T = 0.2, mu = 0.5, gamma = soft_contact_torsion(mu, 0.006);
  EXPECT_DOUBLE_EQ(gamma, 0.002);
  Wrench load;
  load.force_O.setZero();
  load.p_OP.setZero();
  load.couple_O = Eigen::Vector3d(T, 0, 0);
  EXPECT_FALSE(solve_optimal_lp(pinch(0.03, mu), load).inscribed.feasible);
  OptimalOptions o;
  o.torsion = gamma;
  const OptimalResult r = solve_optimal_lp(pinch(0.03, mu), load, o);
  ASSERT_TRUE(r.inscribed.feasible);
  EXPECT_NEAR(r.inscribed.max_normal_force, T / (2 * gamma), 1e-6 * T / gamma);
  EXPECT_NEAR(r.circumscribed.max_normal_force, T / (2 * gamma), 1e-6 * T / gamma);
  ASSERT_EQ(r.inscribed.torsion.size(), 2u);
  // tau_0 n_0 + tau_1 n_1 = T x, with n_0 = -x and n_1 = +x.
  EXPECT_NEAR(-r.inscribed.torsion[0] + r.inscribed.torsion[1], T, 1e-9);
  for (int i = 0; i < 2; ++i)
    EXPECT_LE(std::abs(r.inscribed.torsion[i]),
              gamma * r.inscribed.normal_force[i] * (1 + 1e-7) + 1e-12);
}

// A weight W hanging a distance d off the pinch line: each finger lifts W/2 and
// twists d W / 2, so N = max(W / (2 mu), d W / (2 gamma)) in the independent model.
TEST(OptimalLp, SoftPinchOfAnOffCentreWeight) {
  const double W = 2.0, mu = 0.6, a = 0.03;
  const double gamma = soft_contact_torsion(mu, 0.01);
  for (const double d : {0.001, 0.004, 0.02}) {
    Wrench load;
    load.force_O = Eigen::Vector3d(0, 0, W);
    load.p_OP = Eigen::Vector3d(0, d, 0);
    load.couple_O.setZero();
    OptimalOptions o;
    o.pyramid_sides = 64;
    o.torsion = gamma;
    const OptimalResult r = solve_optimal_lp(pinch(a, mu), load, o);
    ASSERT_TRUE(r.inscribed.feasible) << d;
    const double exact = std::max(W / (2 * mu), d * W / (2 * gamma));
    EXPECT_GE(r.inscribed.max_normal_force, exact * (1 - 1e-7)) << d;
    EXPECT_LE(r.inscribed.max_normal_force, exact / std::cos(kPi / 64) * (1 + 1e-7)) << d;
    EXPECT_LE(r.circumscribed.max_normal_force, exact * (1 + 1e-7)) << d;
  }
}

TEST(OptimalLp, RejectsABadTorsionAndCanSkipTheBracket) {
  OptimalOptions o;
  o.torsion = -1.0;
  EXPECT_THROW(solve_optimal_lp(pinch(0.03, 0.5), sphere_load(), o), std::invalid_argument);
  o.torsion = kNaN;
  EXPECT_THROW(solve_optimal_lp(pinch(0.03, 0.5), sphere_load(), o), std::invalid_argument);
  OptimalOptions skip;
  skip.circumscribed = false;
  const OptimalResult r = solve_optimal_lp(sphere_contacts(), sphere_load(), skip);
  EXPECT_TRUE(r.inscribed.feasible);
  EXPECT_FALSE(r.circumscribed.feasible);
}

}  // namespace
}  // namespace grasp

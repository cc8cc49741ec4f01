// Property tests over thousands of seeded random grasps.
#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "grasp/solve/force_distribution.hpp"
#include "grasp/solve/optimal.hpp"
#include "support/test_problems.hpp"
#include "support/test_util.hpp"

namespace grasp {
namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using testing::Problem;
using testing::random_problem;

constexpr int kTrials = 2000;

Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> N;
  Eigen::Quaterniond q(N(rng), N(rng), N(rng), N(rng));
  return q.normalized().toRotationMatrix();
}

// Relative equilibrium residual recomputed independently of the solver.
double residual(const Problem& p, const ForceDistribution& d) {
  Vector3d sumF = Vector3d::Zero(), sumM = Vector3d::Zero();
  double L2 = 0;
  for (int i = 0; i < d.n; ++i) {
    sumF += d.contacts[i].force_O;
    sumM += p.contacts[i].p_OC.cross(d.contacts[i].force_O);
    L2 += (p.contacts[i].p_OC - d.centroid_O).squaredNorm();
  }
  const double L = std::sqrt(L2 / d.n);
  const Vector3d M = p.load.moment_about(Vector3d::Zero());
  double force_sum = 0;
  for (int i = 0; i < d.n; ++i) force_sum += d.contacts[i].force_O.norm();
  const double scale =
      p.load.force_O.norm() + p.load.moment_about(d.centroid_O).norm() / L + force_sum;
  return ((sumF - p.load.force_O).norm() + (sumM - M).norm() / L) / scale;
}

// Equal within 1e-9, or both NaN (a finger that would have to pull).
bool same(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || std::abs(a - b) <= 1e-9 * (1 + std::abs(b));
}

class EveryOption : public ::testing::TestWithParam<std::tuple<Method, Interaction>> {};

TEST_P(EveryOption, EquilibriumAndFrictionBoundHoldOnRandomGrasps) {
  const auto [method, interaction] = GetParam();
  SolveOptions o;
  o.method = method;
  o.interaction = interaction;
  std::mt19937_64 rng(1234 + static_cast<int>(method) * 10 + static_cast<int>(interaction));
  const int trials = interaction == Interaction::kLp ? kTrials / 10 : kTrials;
  int at_mu = 0;
  for (int t = 0; t < trials; ++t) {
    const int n = 2 + t % 7;
    Problem p = random_problem(rng, n);
    if (n == 2) {  // two contacts carry only loads with no moment about their line
      p.load.p_OP = 0.5 * (p.contacts[0].p_OC + p.contacts[1].p_OC);
      p.load.couple_O.setZero();
    }
    const ForceDistribution d = solve_force_distribution(p.contacts, p.load, o);
    ASSERT_TRUE(d.feasible) << "trial " << t << "\n" << d;
    ASSERT_LT(residual(p, d), 1e-9) << "trial " << t << "\n" << d;
    double worst = 0;
    for (int i = 0; i < n; ++i) {
      const double ratio = d.contacts[i].tan_phi_predicted / p.contacts[i].mu;
      ASSERT_LE(ratio, 1 + 1e-9) << "trial " << t << " finger " << i << "\n" << d;
      ASSERT_GE(d.contacts[i].interaction_magnitude, 0.0);
      worst = std::max(worst, ratio);
    }
    // After the smallest admissible scaling one finger sits on its cone, unless
    // no finger needs any squeeze (s = 0: eq. 20's max(., 0) binds everywhere).
    if (interaction != Interaction::kCombinatorial && interaction != Interaction::kLp) {
      if (d.scale > 0.0) {
        ASSERT_NEAR(worst, 1.0, 1e-9) << "trial " << t << "\n" << d;
        ++at_mu;
      } else {
        ASSERT_EQ(d.scale, 0.0);
        for (int i = 0; i < n; ++i) ASSERT_EQ(d.contacts[i].interaction_magnitude, 0.0);
      }
    }
  }
  if (interaction == Interaction::kPaper || interaction == Interaction::kCentroid) {
    EXPECT_GT(at_mu, trials * 9 / 10);
  }
}

INSTANTIATE_TEST_SUITE_P(
    ForceDistributionProperty, EveryOption,
    ::testing::Combine(::testing::Values(Method::kI, Method::kII),
                       ::testing::Values(Interaction::kPaper, Interaction::kCombinatorial,
                                         Interaction::kLp, Interaction::kCentroid)),
    [](const auto& info) {
      return std::string("Method") + to_string(std::get<0>(info.param)) + "_" +
             to_string(std::get<1>(info.param));
    });

TEST(ForceDistributionProperty, MethodIPlanarForcesArePseudoInverseOfEq2AndMeetEq3) {
  std::mt19937_64 rng(77);
  for (int t = 0; t < kTrials; ++t) {
    const int n = 3 + t % 6;
    const Problem p = random_problem(rng, n);
    const ForceDistribution d = solve_force_distribution(p.contacts, p.load);
    ASSERT_TRUE(d.feasible);
    const Matrix3d R = d.R_OB;
    MatrixXd G = MatrixXd::Zero(3, 2 * n);
    VectorXd planar(2 * n);
    std::vector<Vector3d> q(n), Fb(n);
    for (int i = 0; i < n; ++i) {
      q[i] = R.transpose() * (p.contacts[i].p_OC - d.centroid_O);
      Fb[i] = R.transpose() * d.contacts[i].equilibrating_force_O;
      G(0, 2 * i) = 1;
      G(1, 2 * i + 1) = 1;
      G(2, 2 * i) = -q[i].y();
      G(2, 2 * i + 1) = q[i].x();
      planar(2 * i) = Fb[i].x();
      planar(2 * i + 1) = Fb[i].y();
    }
    const VectorXd expected =
        G.completeOrthogonalDecomposition().pseudoInverse() * Eigen::Vector3d(0, 0, d.c);
    ASSERT_TRUE(testing::CompareVectors(planar, expected, 1e-9 * (1 + expected.norm())))
        << "trial " << t;
    // Eq. 3: no planar component of any force difference along the joining line.
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) {
        const Eigen::Vector2d dF = Fb[i].head<2>() - Fb[j].head<2>();
        const Eigen::Vector2d dp = q[i].head<2>() - q[j].head<2>();
        ASSERT_NEAR(dF.dot(dp), 0.0, 1e-9 * (1 + dF.norm() * dp.norm())) << "trial " << t;
      }
  }
}

TEST(ForceDistributionProperty, MethodIIIsTheMinimumNormSolutionOfEq9) {
  std::mt19937_64 rng(99);
  SolveOptions o;
  o.method = Method::kII;
  for (int t = 0; t < kTrials; ++t) {
    const int n = 3 + t % 6;
    const Problem p = random_problem(rng, n);
    const ForceDistribution d = solve_force_distribution(p.contacts, p.load, o);
    ASSERT_TRUE(d.feasible);
    MatrixXd G = MatrixXd::Zero(5, 2 * n);
    VectorXd planar(2 * n);
    for (int i = 0; i < n; ++i) {
      const Vector3d q = d.R_OB.transpose() * (p.contacts[i].p_OC - d.centroid_O);
      const Vector3d Fb = d.R_OB.transpose() * d.contacts[i].equilibrating_force_O;
      G(0, 2 * i) = 1;
      G(1, 2 * i + 1) = 1;
      G(2, 2 * i) = -q.y();
      G(2, 2 * i + 1) = q.x();
      G(3, 2 * i) = q.z();
      G(4, 2 * i + 1) = q.z();
      planar(2 * i) = Fb.x();
      planar(2 * i + 1) = Fb.y();
    }
    VectorXd w = VectorXd::Zero(5);
    w(2) = d.c;
    const VectorXd expected = G.completeOrthogonalDecomposition().pseudoInverse() * w;
    ASSERT_TRUE(testing::CompareVectors(planar, expected, 1e-9 * (1 + expected.norm())))
        << "trial " << t;
  }
}

TEST(ForceDistributionProperty, InvariantUnderRigidMotionAndReordering) {
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> U(-1, 1);
  for (Method m : {Method::kI, Method::kII}) {
    SolveOptions o;
    o.method = m;
    for (int t = 0; t < kTrials; ++t) {
      const int n = 3 + t % 6;
      // The paper's n > 4 variant singles out finger 1 (F_1I = 1), so it is not
      // invariant under reordering; the other n > 4 variants are.
      o.interaction = n <= 4 ? Interaction::kPaper
                             : (t % 2 ? Interaction::kCombinatorial : Interaction::kCentroid);
      const Problem p = random_problem(rng, n);
      const ForceDistribution d = solve_force_distribution(p.contacts, p.load, o);
      ASSERT_TRUE(d.feasible);

      // Move the whole problem rigidly: forces rotate with it.
      const Matrix3d Q = random_rotation(rng);
      const Vector3d shift(U(rng), U(rng), U(rng));
      Problem moved = p;
      for (Contact& c : moved.contacts) {
        c.p_OC = Q * c.p_OC + shift;
        c.normal_O = Q * c.normal_O;
      }
      moved.load.force_O = Q * p.load.force_O;
      moved.load.p_OP = Q * p.load.p_OP + shift;
      moved.load.couple_O = Q * p.load.couple_O;
      const ForceDistribution dm = solve_force_distribution(moved.contacts, moved.load, o);
      ASSERT_TRUE(dm.feasible);

      // Reorder the contacts: answers follow their contacts.
      std::vector<int> perm(n);
      std::iota(perm.begin(), perm.end(), 0);
      std::shuffle(perm.begin(), perm.end(), rng);
      Problem shuffled = p;
      for (int i = 0; i < n; ++i) shuffled.contacts[i] = p.contacts[perm[i]];
      const ForceDistribution ds = solve_force_distribution(shuffled.contacts, shuffled.load, o);
      ASSERT_TRUE(ds.feasible);

      double fmax = 0;
      for (int i = 0; i < n; ++i) fmax = std::max(fmax, d.contacts[i].force_O.norm());
      const double tol = 1e-9 * fmax;
      for (int i = 0; i < n; ++i) {
        ASSERT_TRUE(testing::CompareVectors(dm.contacts[i].force_O, Q * d.contacts[i].force_O, tol))
            << "rigid motion, trial " << t << " contact " << i;
        ASSERT_TRUE(same(dm.contacts[i].tan_phi_actual, d.contacts[i].tan_phi_actual));
        ASSERT_TRUE(
            testing::CompareVectors(ds.contacts[i].force_O, d.contacts[perm[i]].force_O, tol))
            << "reordering, trial " << t << " contact " << i;
        ASSERT_TRUE(same(ds.contacts[i].tan_phi_predicted, d.contacts[perm[i]].tan_phi_predicted));
      }
    }
  }
}

TEST(ForceDistributionProperty, LpOptimumNeverExceedsKumarWaldronWhenItMeetsTheTrueCones) {
  std::mt19937_64 rng(31337);
  int compared = 0;
  for (int t = 0; t < 400; ++t) {
    const int n = 3 + t % 4;
    Problem p = random_problem(rng, n);
    if (t % 2 == 0) {
      // Normals through the centroid: the paper's assumption holds exactly.
      Vector3d O = Vector3d::Zero();
      for (const Contact& c : p.contacts) O += c.p_OC / n;
      for (Contact& c : p.contacts) c.normal_O = (c.p_OC - O).normalized();
    }
    const ForceDistribution d = solve_force_distribution(p.contacts, p.load);
    ASSERT_TRUE(d.feasible);
    bool meets = true;
    for (int i = 0; i < n; ++i) meets = meets && !d.contacts[i].slips;
    if (!meets) continue;
    const OptimalResult lp = solve_optimal_lp(p.contacts, p.load);
    ASSERT_TRUE(lp.circumscribed.feasible) << "trial " << t;
    // The circumscribed pyramid's optimum is a lower bound of the true-cone optimum,
    // which cannot exceed any solution inside the true cones.
    EXPECT_LE(lp.circumscribed.max_normal_force, d.max_normal_force_actual() * (1 + 1e-7))
        << "trial " << t;
    ++compared;
  }
  EXPECT_GT(compared, 150);
}

}  // namespace
}  // namespace grasp

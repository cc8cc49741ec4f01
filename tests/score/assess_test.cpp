// The refinement's verdict against a brute-force search over every force
// distribution: holds exactly when some distribution inside the cones stays within
// the finger-force limit, and its optimum is no worse than any the search finds.
#include "grasp/score/assess.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "grasp/common/math.hpp"
#include "support/test_problems.hpp"

namespace grasp {
namespace {

using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

// The grasp map of n contacts: per contact a force (3 columns) and, for soft
// contacts, a torque about the normal (1 column); rows force and moment about the
// origin.
MatrixXd grasp_map(const std::vector<Contact>& cs, bool soft) {
  const int per = soft ? 4 : 3;
  MatrixXd G = MatrixXd::Zero(6, per * static_cast<int>(cs.size()));
  for (size_t i = 0; i < cs.size(); ++i) {
    const Vector3d& p = cs[i].p_OC;
    Eigen::Matrix3d cross;
    cross << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
    G.block<3, 3>(0, per * i).setIdentity();
    G.block<3, 3>(3, per * i) = cross;
    if (soft) G.block<3, 1>(3, per * i + 3) = cs[i].normal_O;
  }
  return G;
}

// The largest normal force of a distribution x, or +inf when a force leaves the
// cone of slope mu or a torsion exceeds gamma times its normal force.
double max_normal_inside(const std::vector<Contact>& cs, const VectorXd& x, bool soft, double mu,
                         double gamma) {
  const int per = soft ? 4 : 3;
  double worst = 0;
  for (size_t i = 0; i < cs.size(); ++i) {
    const Vector3d f = x.segment<3>(per * i);
    const Vector3d& n = cs[i].normal_O;
    const double fn = -f.dot(n);
    if (!(fn >= 0) || (f + fn * n).norm() > mu * fn) return INFINITY;
    if (soft && std::abs(x(per * i + 3)) > gamma * fn) return INFINITY;
    worst = std::max(worst, fn);
  }
  return worst;
}

// The least largest normal force that random search over the null space of the
// grasp map finds inside the cones of mu (+inf when it finds none).
double brute_force(const std::vector<Contact>& cs, const Wrench& load, bool soft, double mu,
                   double gamma, std::mt19937_64& rng) {
  const MatrixXd G = grasp_map(cs, soft);
  Eigen::Matrix<double, 6, 1> w;
  w << load.force_O, load.moment_about(Vector3d::Zero());
  const Eigen::JacobiSVD<MatrixXd> svd(G, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const VectorXd particular = svd.solve(w);
  if ((G * particular - w).norm() > 1e-9 * (1 + w.norm())) return INFINITY;
  const int rank = static_cast<int>(svd.rank());
  const MatrixXd null = svd.matrixV().rightCols(G.cols() - rank);
  const double span = 20 * load.force_O.norm() / mu;
  double best = INFINITY;
  for (int k = 0; k < 40000; ++k) {
    VectorXd c(null.cols());
    for (int j = 0; j < c.size(); ++j) c(j) = testing::uniform(rng, -span, span);
    best = std::min(best, max_normal_inside(cs, particular + null * c, soft, mu, gamma));
  }
  return best;
}

void check_against_brute_force(int fingers, double contact_radius, int trials) {
  std::mt19937_64 rng(21 + fingers);
  const bool soft = contact_radius > 0;
  const double mu = 0.5, safety = 1.25, limit = 12.0;
  const double mu_margin = mu / safety;
  // Strictly inside the 16-sided inscribed pyramid: the LP can do whatever the
  // search does in these cones.
  const double mu_inner = mu_margin * std::cos(kPi / 16);
  const double gamma = soft_contact_torsion(mu_margin, contact_radius);
  int held = 0, not_held = 0, searched = 0;
  for (int t = 0; t < trials; ++t) {
    testing::RandomProblemOptions o;
    o.normal_noise = 0.25;
    testing::Problem p = testing::random_problem(rng, fingers, o);
    p.load.force_O *= 0.1;  // loads a 12 N hand can often, but not always, hold
    p.load.couple_O *= 0.1;
    if (fingers == 2) {
      // A near-antipodal pinch; the load through the contact line plus a twist
      // about it that only torsion resists.
      const Vector3d d = testing::random_unit_vector(rng);
      const double radius = testing::uniform(rng, 0.02, 0.06);
      for (int i = 0; i < 2; ++i) {
        const Vector3d out = i == 0 ? d : Vector3d(-d);
        p.contacts[i].p_OC = radius * out;
        p.contacts[i].normal_O = (out + 0.15 * testing::random_unit_vector(rng)).normalized();
      }
      p.load.force_O = testing::uniform_vector(rng, -2.0, 2.0);
      p.load.p_OP.setZero();
      p.load.couple_O = testing::uniform(rng, -0.08, 0.08) * d;
    }
    AssessOptions a;
    a.mu = mu;
    a.safety_factor = safety;
    a.max_finger_force = limit;
    a.contact_radius = contact_radius;
    a.torque_length = 0.1;
    a.with_epsilon = false;
    const Refinement r = assess_grasp(p.contacts.data(), fingers, p.load, Vector3d::Zero(), a);
    const double found = brute_force(p.contacts, p.load, soft, mu_inner, gamma, rng);
    SCOPED_TRACE("trial " + std::to_string(t));
    if (std::isfinite(found)) {
      ++searched;
      ASSERT_TRUE(r.applied.feasible) << "the search found " << found;
      EXPECT_LE(r.applied.max_normal_force, found * (1 + 1e-7));
      if (found <= limit) {
        EXPECT_TRUE(r.assessment.holds);
      }
    }
    if (r.assessment.holds) {
      // Its forces are inside the true cones of mu/safety, balance the load and
      // stay within the limit.
      VectorXd x(soft ? 4 * fingers : 3 * fingers);
      for (int i = 0; i < fingers; ++i) {
        x.segment<3>((soft ? 4 : 3) * i) = r.applied.force_O[i];
        if (soft) x((4 * i) + 3) = r.applied.torsion[i];
      }
      const double mn = max_normal_inside(p.contacts, x, soft, mu_margin * (1 + 1e-7),
                                          gamma * (1 + 1e-7) + 1e-12);
      EXPECT_LE(mn, limit * (1 + 1e-9));
      Eigen::Matrix<double, 6, 1> w;
      w << p.load.force_O, p.load.moment_about(Vector3d::Zero());
      EXPECT_LT((grasp_map(p.contacts, soft) * x - w).norm(), 1e-7 * (1 + w.norm()));
      EXPECT_NEAR(r.assessment.capacity * r.applied.max_normal_force, limit, 1e-9 * limit);
    }
    (r.assessment.holds ? held : not_held) += 1;
  }
  EXPECT_GT(searched, trials / 10);  // the search has something to compare
  EXPECT_GT(held, trials / 10);      // both verdicts occur
  EXPECT_GT(not_held, trials / 10);
}

TEST(AssessGrasp, HoldsAgreesWithABruteForceSearchAtThreeFingers) {
  check_against_brute_force(3, 0.0, 60);
}

TEST(AssessGrasp, HoldsAgreesWithABruteForceSearchForASoftPinch) {
  check_against_brute_force(2, 0.008, 60);
}

TEST(AssessGrasp, RejectsBadOptions) {
  std::mt19937_64 rng(1);
  const testing::Problem p = testing::random_problem(rng, 3);
  AssessOptions a;
  a.torque_length = 0.1;
  a.max_finger_force = 0;
  EXPECT_THROW(assess_grasp(p.contacts.data(), 3, p.load, Vector3d::Zero(), a),
               std::invalid_argument);
  a.max_finger_force = 10;
  a.safety_factor = 0.5;
  EXPECT_THROW(assess_grasp(p.contacts.data(), 3, p.load, Vector3d::Zero(), a),
               std::invalid_argument);
}

}  // namespace
}  // namespace grasp

#include "grasp/score/heuristic.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "grasp/common/math.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;

std::vector<Contact> ring(int n, double r, double normal_tilt_deg, const Vector3d& shift) {
  std::vector<Contact> cs;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * i / n;
    Contact c;
    c.p_OC = shift + r * Vector3d(std::cos(t), std::sin(t), 0);
    const double tilt = normal_tilt_deg * kPi / 180;
    c.normal_O =
        Vector3d(std::cos(t) * std::cos(tilt), std::sin(t) * std::cos(tilt), std::sin(tilt));
    c.mu = 0.5;
    cs.push_back(c);
  }
  return cs;
}

Wrench lift(double weight, const Vector3d& at) {
  Wrench w;
  w.force_O = Vector3d(0, 0, weight);
  w.p_OP = at;
  return w;
}

TEST(Heuristic, IdealGripOnTheAxisWithConcurrentNormals) {
  const auto cs = ring(3, 0.03, 0.0, Vector3d::Zero());
  const ForceDistribution d = solve_force_distribution(cs, lift(5, Vector3d(0, 0, 0.01)));
  ASSERT_TRUE(d.feasible);
  const HeuristicTerms t = heuristic_terms(cs.data(), 3, d);
  EXPECT_NEAR(t.normal_concurrency_deg, 0.0, 1e-9);
  EXPECT_NEAR(t.axis_offset, 0.0, 1e-12);
  EXPECT_NEAR(t.worst_friction_ratio, 1.0, 1e-9);  // the scaling puts one finger on its cone
  EXPECT_TRUE(holds(t));
  EXPECT_GT(t.grasp_matrix_min_singular_value, 0.1);
  const double s = heuristic_score(t, HeuristicWeights{}, 5.0);
  EXPECT_GE(s, 0.5);
  EXPECT_LE(s, 1.0);
}

TEST(Heuristic, TermsMeasureTiltOffsetAndTwoFingerDegeneracy) {
  const auto tilted = ring(4, 0.03, 20.0, Vector3d::Zero());
  const ForceDistribution d = solve_force_distribution(tilted, lift(5, Vector3d(0.015, 0, 0)));
  ASSERT_TRUE(d.feasible);
  const HeuristicTerms t = heuristic_terms(tilted.data(), 4, d);
  EXPECT_NEAR(t.normal_concurrency_deg, 20.0, 1e-9);
  // Centroid at the origin, axis the vertical through x = 0.015: offset 0.015 / 0.03.
  EXPECT_NEAR(t.axis_offset, 0.5, 1e-12);

  const auto pair = ring(2, 0.03, 0.0, Vector3d::Zero());
  const ForceDistribution d2 = solve_force_distribution(pair, lift(5, Vector3d::Zero()));
  ASSERT_TRUE(d2.feasible);
  const HeuristicTerms t2 = heuristic_terms(pair.data(), 2, d2);
  // No moment about the line joining two point contacts: G is rank-deficient.
  EXPECT_NEAR(t2.grasp_matrix_min_singular_value, 0.0, 1e-9);
}

TEST(Heuristic, HoldingGraspsAlwaysOutscoreSlippingOnes) {
  HeuristicTerms good;  // a poor but holding grasp
  good.normal_concurrency_deg = 89;
  good.axis_offset = 50;
  good.worst_friction_ratio = 0.999;
  good.max_finger_force = 1e6;
  good.grasp_matrix_min_singular_value = 0;
  good.grasp_matrix_max_singular_value = 1;
  HeuristicTerms bad = good;  // a fine-looking grasp that slips
  bad.normal_concurrency_deg = 0;
  bad.axis_offset = 0;
  bad.worst_friction_ratio = 1.001;
  bad.max_finger_force = 1;
  bad.grasp_matrix_min_singular_value = 1;
  HeuristicTerms pulls = bad;
  pulls.worst_friction_ratio = kNaN;
  const HeuristicWeights w;
  EXPECT_GT(heuristic_score(good, w, 1.0), heuristic_score(bad, w, 1.0));
  EXPECT_GT(heuristic_score(good, w, 1.0), heuristic_score(pulls, w, 1.0));
  EXPECT_FALSE(holds(pulls));
  HeuristicWeights only_axis{0, 1, 0, 0, 0};
  bad.worst_friction_ratio = 0.5;
  EXPECT_NEAR(heuristic_score(bad, only_axis, 1.0), 1.0, 1e-15);
}

}  // namespace
}  // namespace grasp

#include "grasp/score/ranking.hpp"

#include <gtest/gtest.h>

namespace grasp {
namespace {

GraspAssessment assessment(bool holds, bool closure, double epsilon, double force) {
  GraspAssessment a;
  a.holds = holds;
  a.force_closure = closure;
  a.epsilon = epsilon;
  a.max_normal_force = force;
  a.capacity = 10.0 / force;
  return a;
}

TEST(Ranking, EveryHoldingGraspOutranksEverySlippingOne) {
  const RankingWeights w;
  // The worst holding grasp (no closure, poor posture, huge force) against the best slipping one.
  const double worst_holding = ranking_score(assessment(true, false, 0.0, 1e6), 0.0, w, 1.0);
  const double best_slipping = ranking_score(assessment(false, true, 1.0, 1e-6), 1.0, w, 1.0);
  EXPECT_GT(worst_holding, best_slipping);
  // Within "holds", force closure comes first.
  EXPECT_GT(ranking_score(assessment(true, true, 0.0, 1e6), 0.0, w, 1.0),
            ranking_score(assessment(true, false, 1.0, 1e-6), 1.0, w, 1.0));
}

TEST(Ranking, WithinATierEpsilonPostureAndForceEachRaiseTheScore) {
  const RankingWeights w;
  const double base = ranking_score(assessment(true, true, 0.05, 2.0), 0.5, w, 1.0);
  EXPECT_GT(ranking_score(assessment(true, true, 0.10, 2.0), 0.5, w, 1.0), base);
  EXPECT_GT(ranking_score(assessment(true, true, 0.05, 1.0), 0.5, w, 1.0), base);
  EXPECT_GT(ranking_score(assessment(true, true, 0.05, 2.0), 0.6, w, 1.0), base);
  EXPECT_GE(base, 0.75);
  EXPECT_LE(base, 1.0);
}

TEST(Ranking, ScoreStaysInItsTierBand) {
  const RankingWeights w;
  for (int t = 0; t < 4; ++t) {
    const GraspAssessment a = assessment(t >= 2, t % 2 == 1, 0.2, 1.0);
    const double s = ranking_score(a, 0.7, w, 1.0);
    EXPECT_EQ(tier(a), t);
    EXPECT_GE(s, t / 4.0);
    EXPECT_LT(s, (t + 1) / 4.0);
  }
}

}  // namespace
}  // namespace grasp

// The batched solver against the one-grasp path, field by field.
#include "grasp/solve/force_distribution_batch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "grasp/solve/force_distribution.hpp"
#include "support/test_problems.hpp"

namespace grasp {
namespace {

struct Compare {
  long values = 0;
  long disagreements = 0;
  std::string first;

  void check(bool ok, const char* field, std::size_t g, int j, double batch, double one,
             double tol) {
    ++values;
    if (ok) return;
    if (disagreements++ == 0) {
      char buf[512];
      std::snprintf(buf, sizeof buf,
                    "grasp %zu contact %d field %s: batch %.17g, one-grasp %.17g, "
                    "|diff| %.17g, tolerance %.17g",
                    g, j, field, batch, one, std::abs(batch - one), tol);
      first = buf;
    }
  }
  // Equal within rel * max(|a|, |b|) + abs; NaN only equals NaN.
  void value(const char* field, std::size_t g, int j, double a, double b, double abs) {
    const double tol = 1e-12 * std::max(std::abs(a), std::abs(b)) + abs;
    const bool ok = (std::isnan(a) && std::isnan(b)) || a == b || std::abs(a - b) <= tol;
    check(ok, field, g, j, a, b, tol);
  }
};

// Solves the batch and compares every field with the one-grasp path.
Compare compare_with_one_grasp(const GraspBatch& batch, Interaction interaction,
                               std::size_t* fallbacks = nullptr) {
  GraspBatchResult r;
  solve_batch(batch, &r);
  if (fallbacks) *fallbacks = r.fallback_count;
  Compare cmp;
  SolveOptions o;
  o.method = Method::kI;
  o.interaction = interaction;
  std::vector<Contact> cs(batch.n);
  ForceDistribution d;
  for (std::size_t g = 0; g < batch.count; ++g) {
    for (int j = 0; j < batch.n; ++j) cs[j] = batch.contact(j, g);
    const Wrench load = batch.load(g);
    solve_force_distribution(cs.data(), batch.n, load, o, &d);
    // Load magnitude as the one-grasp residual measures it: |F| + |M_C| / L.
    double L2 = 0, dmax = 0;
    for (int j = 0; j < batch.n; ++j) {
      const double dj = (cs[j].p_OC - d.centroid_O).norm();
      L2 += dj * dj;
      dmax = std::max(dmax, dj);
    }
    const double L = std::sqrt(L2 / batch.n);
    const double W = load.force_O.norm() + load.moment_about(d.centroid_O).norm() / L;
    const double force_abs = 1e-12 * W;
    const double scale_abs = dmax > 0 ? force_abs / dmax : 0.0;
    cmp.check(r.feasible[g] == (d.feasible ? 1 : 0), "feasible", g, -1, r.feasible[g],
              d.feasible ? 1.0 : 0.0, 0);
    cmp.check(r.reason[g] == static_cast<std::uint8_t>(d.reason), "reason", g, -1, r.reason[g],
              static_cast<double>(d.reason), 0);
    cmp.value("scale", g, -1, r.scale[g], d.scale, scale_abs);
    for (int j = 0; j < batch.n; ++j) {
      const std::size_t k = batch.at(j, g);
      const ContactForces& c = d.contacts[j];
      cmp.value("Fx", g, j, r.Fx[k], c.force_O.x(), force_abs);
      cmp.value("Fy", g, j, r.Fy[k], c.force_O.y(), force_abs);
      cmp.value("Fz", g, j, r.Fz[k], c.force_O.z(), force_abs);
      cmp.value("interaction", g, j, r.interaction[k], c.interaction_magnitude, force_abs);
      cmp.value("tan_phi_predicted", g, j, r.tan_phi_predicted[k], c.tan_phi_predicted, 0.0);
    }
  }
  return cmp;
}

class EveryN : public ::testing::TestWithParam<int> {};

TEST_P(EveryN, MatchesTheOneGraspPathOnRandomAndDegenerateGrasps) {
  const int n = GetParam();
  const GraspBatch batch = testing::make_batch(n, 4000, 900, 1000 + n);
  std::size_t fallbacks = 0;
  const Compare cmp = compare_with_one_grasp(batch, Interaction::kCentroid, &fallbacks);
  EXPECT_EQ(cmp.disagreements, 0) << cmp.disagreements << " of " << cmp.values
                                  << " values disagree; first: " << cmp.first;
  std::printf("[          ] n = %d: %zu grasps, %zu re-solved by the one-grasp path\n", n,
              batch.count, fallbacks);
  if (n >= 3) {
    EXPECT_LT(fallbacks, 900u);  // some of the degenerate ones, hardly any random one
  }
}

// kPaper equals the batch's centroid rule only up to n = 4 (one interaction
// degree of freedom), so this runs for n = 2..4 only.
class UpToFour : public ::testing::TestWithParam<int> {};

TEST_P(UpToFour, MatchesThePaperInteraction) {
  const int n = GetParam();
  const GraspBatch batch = testing::make_batch(n, 2000, 300, 2000 + n);
  const Compare cmp = compare_with_one_grasp(batch, Interaction::kPaper);
  EXPECT_EQ(cmp.disagreements, 0) << cmp.disagreements << " of " << cmp.values
                                  << " values disagree; first: " << cmp.first;
}

INSTANTIATE_TEST_SUITE_P(ForceDistributionBatch, EveryN, ::testing::Range(2, 9),
                         [](const auto& info) { return "n" + std::to_string(info.param); });
INSTANTIATE_TEST_SUITE_P(ForceDistributionBatch, UpToFour, ::testing::Range(2, 5),
                         [](const auto& info) { return "n" + std::to_string(info.param); });

// The two-contact grasps that can be carried: the load through the joining line.
TEST(ForceDistributionBatch, TwoContactsThroughTheirLineAreFeasible) {
  std::mt19937_64 rng(5);
  GraspBatch batch;
  batch.resize(2, 200);
  for (std::size_t g = 0; g < batch.count; ++g) {
    testing::Problem p = testing::random_problem(rng, 2);
    testing::load_through_contact_line(&p);
    batch.set(g, p.contacts.data(), p.load);
  }
  const Compare cmp = compare_with_one_grasp(batch, Interaction::kCentroid);
  EXPECT_EQ(cmp.disagreements, 0) << cmp.first;
  GraspBatchResult r;
  solve_batch(batch, &r);
  int feasible = 0;
  for (std::uint8_t f : r.feasible) feasible += f;
  EXPECT_GT(feasible, 150);
}

TEST(ForceDistributionBatch, PapersHexNutExample) {
  const std::vector<Contact> cs = testing::hex_nut_contacts();
  GraspBatch batch;
  batch.resize(3, 1);
  batch.set(0, cs.data(), testing::hex_nut_load());
  GraspBatchResult r;
  solve_batch(batch, &r);
  ASSERT_EQ(r.feasible[0], 1);
  EXPECT_EQ(r.fallback_count, 0u);
  // NOTES.md: F1 = F_eq (6.67, 11.55, 3.33) + F_I (-47.61, 27.49, 0).
  EXPECT_NEAR(r.Fx[batch.at(0, 0)], 6.667 - 47.61, 5e-3);
  EXPECT_NEAR(r.Fy[batch.at(0, 0)], 11.547 + 27.49, 5e-3);
  EXPECT_NEAR(r.Fz[batch.at(0, 0)], 10.0 / 3.0, 1e-12);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(r.interaction[batch.at(j, 0)], 54.975, 1e-3);
    EXPECT_NEAR(r.tan_phi_predicted[batch.at(j, 0)], 0.25, 1e-12);
  }
}

TEST(ForceDistributionBatch, EmptyBatch) {
  GraspBatch batch;
  batch.resize(5, 0);
  GraspBatchResult r;
  solve_batch(batch, &r);
  EXPECT_TRUE(r.Fx.empty());
  EXPECT_TRUE(r.feasible.empty());
}

TEST(ForceDistributionBatch, RejectsBadSizesAndInvalidGrasps) {
  GraspBatch batch;
  EXPECT_THROW(batch.resize(1, 4), std::invalid_argument);
  EXPECT_THROW(batch.resize(9, 4), std::invalid_argument);
  batch = testing::make_batch(3, 4, 0, 3);
  batch.mu.pop_back();
  GraspBatchResult r;
  EXPECT_THROW(solve_batch(batch, &r), std::invalid_argument);
  batch = testing::make_batch(3, 4, 0, 3);
  EXPECT_NO_THROW(validate_batch(batch));
  batch.mu[batch.at(2, 1)] = -1.0;
  try {
    validate_batch(batch);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("grasps[1]: contacts[2].mu"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace grasp

// The batched solver against the one-grasp path, field by field.
#include "grasp/solve/force_distribution_batch.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "grasp/common/math.hpp"
#include "grasp/solve/force_distribution.hpp"

// Counts heap allocations (every test in this executable goes through these), to check
// that a sized solve_batch allocates nothing.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace
__attribute__((noinline)) void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
__attribute__((noinline)) void operator delete(void* p) noexcept { std::free(p); }
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete[](void* p) noexcept { ::operator delete(p); }
void operator delete(void* p, std::size_t) noexcept { ::operator delete(p); }
void operator delete[](void* p, std::size_t) noexcept { ::operator delete(p); }
// The nothrow forms too (std::stable_sort's buffer uses them), so that every
// allocation and deallocation pairs up (AddressSanitizer checks this).
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& t) noexcept { return ::operator new(size, t); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace grasp {
namespace {

using Eigen::Vector3d;

struct Grasp {
  std::vector<Contact> contacts;
  Wrench load;
};

// n contacts on a sphere of radius 2-10 cm (plus 20 % radial noise) about a random
// centre, mu in [0.2, 1], a random force through a random point plus a random couple.
Grasp random_grasp(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> U(-1.0, 1.0), R(0.02, 0.1), M(0.2, 1.0);
  auto unit = [&] {
    Vector3d v;
    do v = Vector3d(U(rng), U(rng), U(rng));
    while (v.norm() < 0.1 || v.norm() > 1.0);
    return Vector3d(v.normalized());
  };
  Grasp p;
  const double r = R(rng);
  const Vector3d centre = 0.2 * Vector3d(U(rng), U(rng), U(rng));
  for (int i = 0; i < n; ++i) {
    Contact c;
    c.p_OC = centre + r * unit() * (1.0 + 0.2 * U(rng));
    c.mu = M(rng);
    p.contacts.push_back(c);
  }
  p.load.force_O = 10.0 * Vector3d(U(rng), U(rng), U(rng));
  p.load.p_OP = centre + r * Vector3d(U(rng), U(rng), U(rng));
  p.load.couple_O = 5.0 * r * Vector3d(U(rng), U(rng), U(rng));
  return p;
}

// Deliberately degenerate or ill-conditioned grasps, cycling through kinds.
Grasp degenerate_grasp(std::mt19937_64& rng, int n, int kind) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Grasp p = random_grasp(rng, n);
  const Vector3d centre = p.contacts[0].p_OC;
  switch (kind % 9) {
    case 0:  // pure couple
      p.load.force_O.setZero();
      break;
    case 1:  // zero load
      p.load.force_O.setZero();
      p.load.p_OP.setZero();
      p.load.couple_O.setZero();
      break;
    case 2: {  // collinear contacts
      const Vector3d dir = Vector3d(U(rng), U(rng), U(rng)).normalized();
      for (int i = 0; i < n; ++i) p.contacts[i].p_OC = centre + 0.03 * (i + 0.3 * U(rng)) * dir;
      break;
    }
    case 3: {  // collinear contacts, load through their line and along it
      const Vector3d dir = Vector3d(U(rng), U(rng), U(rng)).normalized();
      for (int i = 0; i < n; ++i) p.contacts[i].p_OC = centre + 0.03 * (i + 0.3 * U(rng)) * dir;
      p.load.force_O = 5.0 * dir;
      p.load.p_OP = centre;
      p.load.couple_O = 0.1 * dir;
      break;
    }
    case 4: {  // nearly a pure couple: |F| L ~ 1e-11 |M|
      p.load.force_O *= 1e-11;
      break;
    }
    case 5: {  // the wrench axis nearly in the plane of coplanar contacts (thin projection)
      const Vector3d nrm = Vector3d(U(rng), U(rng), U(rng)).normalized();
      const Vector3d t1 = nrm.unitOrthogonal(), t2 = nrm.cross(t1);
      for (int i = 0; i < n; ++i) {
        const double a = 2 * kPi * (i + 0.3 * U(rng)) / n;
        p.contacts[i].p_OC = centre + 0.05 * (std::cos(a) * t1 + std::sin(a) * t2);
      }
      const double tilt = std::pow(10.0, -1.0 - 11.0 * (0.5 + 0.5 * U(rng)));  // 1e-1..1e-12
      p.load.force_O = 8.0 * (t1 + tilt * nrm);
      break;
    }
    case 6: {  // a contact at the centroid of the others
      Vector3d sum = Vector3d::Zero();
      for (int i = 0; i + 1 < n; ++i) sum += p.contacts[i].p_OC;
      p.contacts[n - 1].p_OC = sum / (n - 1);
      break;
    }
    case 7: {  // a force along one contact's centroid direction (tangential part ~ 0)
      Vector3d O = Vector3d::Zero();
      for (const Contact& c : p.contacts) O += c.p_OC;
      O /= n;
      p.load.force_O = 3.0 * (p.contacts[0].p_OC - O).normalized();
      p.load.p_OP = O;
      p.load.couple_O.setZero();
      break;
    }
    case 8:  // very slippery fingers: large squeeze forces
      for (Contact& c : p.contacts) c.mu = 1e-3 * (1.5 + U(rng));
      break;
  }
  return p;
}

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

GraspBatch make_batch(int n, std::size_t random_count, std::size_t degenerate_count,
                      unsigned seed) {
  std::mt19937_64 rng(seed);
  GraspBatch batch;
  batch.resize(n, random_count + degenerate_count);
  for (std::size_t g = 0; g < batch.count; ++g) {
    Grasp p = g < random_count ? random_grasp(rng, n)
                               : degenerate_grasp(rng, n, static_cast<int>(g - random_count));
    if (n == 2 && g < random_count && g % 2 == 1) {
      // Half the two-contact grasps carry a load through their line: feasible.
      p.load.p_OP = 0.5 * (p.contacts[0].p_OC + p.contacts[1].p_OC);
      p.load.couple_O.setZero();
    }
    batch.set(g, p.contacts.data(), p.load);
  }
  return batch;
}

class EveryN : public ::testing::TestWithParam<int> {};

TEST_P(EveryN, MatchesTheOneGraspPathOnRandomAndDegenerateGrasps) {
  const int n = GetParam();
  const GraspBatch batch = make_batch(n, 4000, 900, 1000 + n);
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
  const GraspBatch batch = make_batch(n, 2000, 300, 2000 + n);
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
    Grasp p = random_grasp(rng, 2);
    p.load.p_OP = 0.5 * (p.contacts[0].p_OC + p.contacts[1].p_OC);
    p.load.couple_O.setZero();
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
  std::vector<Contact> cs;
  for (double deg : {-30.0, 210.0, 90.0}) {
    const double t = deg * kPi / 180.0;
    Contact c;
    c.p_OC = 0.025 * Vector3d(std::cos(t), std::sin(t), 0.0);
    c.mu = 0.25;
    cs.push_back(c);
  }
  Wrench load;
  load.force_O = Vector3d(0, 0, 10);
  load.couple_O = Vector3d(0, 0, 1);
  GraspBatch batch;
  batch.resize(3, 1);
  batch.set(0, cs.data(), load);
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

TEST(ForceDistributionBatch, SizedResultIsReusedWithoutAllocating) {
  const GraspBatch batch = make_batch(4, 500, 20, 77);
  GraspBatchResult r;
  solve_batch(batch, &r);
  const double* fx = r.Fx.data();
  const std::uint8_t* ok = r.feasible.data();
  const long before = g_allocations.load();
  solve_batch(batch, &r);  // includes re-solving the degenerate grasps
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_EQ(r.Fx.data(), fx);
  EXPECT_EQ(r.feasible.data(), ok);
  EXPECT_GT(r.fallback_count, 0u);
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
  batch = make_batch(3, 4, 0, 3);
  batch.mu.pop_back();
  GraspBatchResult r;
  EXPECT_THROW(solve_batch(batch, &r), std::invalid_argument);
  batch = make_batch(3, 4, 0, 3);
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

// Speed of the one-grasp solver and of the GLPK optimal baseline.
//   build/grasp_bench --benchmark_filter='KumarWaldron|BM_OptimalLP'
#include <algorithm>
#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>

#include "grasp/score/quality.hpp"
#include "grasp/solve/force_distribution.hpp"
#include "grasp/solve/optimal.hpp"
#include "plain_kw.hpp"
#include "support/test_problems.hpp"

namespace grasp::bench {
namespace {

using testing::Problem;

// The grasps: seeded (the same pool every run), on a 2-10 cm sphere with exact
// normals; for n = 2 the load runs through the contact line.
constexpr std::uint64_t kSeed = 7;
constexpr int kPool = 1024;

void run_kw(benchmark::State& state, const SolveOptions& options) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<Problem> pool = testing::random_problems(n, kPool, kSeed, testing::kOnSphere);
  ForceDistribution d;
  size_t i = 0;
  for (auto _ : state) {
    const Problem& p = pool[i++ & (kPool - 1)];
    solve_force_distribution(p.contacts.data(), n, p.load, options, &d);
    benchmark::DoNotOptimize(d.contacts[0].force_O);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}

// The fast path as the planner and the batched solver run it: Method I, centroid
// interaction (for n <= 4 the paper's own), no residual (balanced by construction).
SolveOptions fast_options() {
  SolveOptions o;
  o.method = Method::kI;
  o.interaction = Interaction::kCentroid;
  o.diagnostics = false;
  return o;
}

void BM_KumarWaldron(benchmark::State& state) { run_kw(state, fast_options()); }
BENCHMARK(BM_KumarWaldron)->DenseRange(2, 8);

// As `grasp solve` runs it: the default options (the paper's interaction, which for
// n > 4 takes the general path) and the residual measured.
void BM_KumarWaldronDefault(benchmark::State& state) { run_kw(state, SolveOptions{}); }
BENCHMARK(BM_KumarWaldronDefault)->DenseRange(2, 8);

// The plain implementation of bench/plain_kw.hpp, on the same grasps. It must give
// the library's answer first (forces within 1e-6 relative), or the run is refused.
void BM_PlainKumarWaldron(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<Problem> pool = testing::random_problems(n, kPool, kSeed, testing::kOnSphere);
  PlainAnswer plain;
  ForceDistribution d;
  for (const Problem& p : pool) {
    plain_kumar_waldron(p.contacts.data(), n, p.load, &plain);
    solve_force_distribution(p.contacts.data(), n, p.load, fast_options(), &d);
    if (!d.feasible) continue;
    double size = 0.0, diff = 0.0;
    for (int j = 0; j < n; ++j) {
      size = std::max(size, d.contacts[j].force_O.norm());
      diff = std::max(diff, (plain.force[j] - d.contacts[j].force_O).norm());
    }
    if (!(diff <= 1e-6 * size)) {
      state.SkipWithError("the plain implementation disagrees with the library");
      return;
    }
  }
  size_t i = 0;
  for (auto _ : state) {
    const Problem& p = pool[i++ & (kPool - 1)];
    plain_kumar_waldron(p.contacts.data(), n, p.load, &plain);
    benchmark::DoNotOptimize(plain.force[0]);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PlainKumarWaldron)->DenseRange(2, 8);

void BM_KumarWaldronMethodII(benchmark::State& state) {
  SolveOptions o;
  o.method = Method::kII;
  run_kw(state, o);
}
BENCHMARK(BM_KumarWaldronMethodII)->DenseRange(3, 4);

void BM_OptimalLP(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<Problem> pool = testing::random_problems(n, 64, kSeed, testing::kOnSphere);
  size_t i = 0;
  for (auto _ : state) {
    const Problem& p = pool[i++ & 63];
    benchmark::DoNotOptimize(solve_optimal_lp(p.contacts.data(), n, p.load));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OptimalLP)->DenseRange(2, 8)->Unit(benchmark::kMicrosecond);

// The planner's refinement LP: 16-sided inscribed pyramids only.
void BM_RefineLP(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<Problem> pool = testing::random_problems(n, 64, kSeed, testing::kOnSphere);
  OptimalOptions o;
  o.pyramid_sides = 16;
  o.circumscribed = false;
  size_t i = 0;
  for (auto _ : state) {
    const Problem& p = pool[i++ & 63];
    benchmark::DoNotOptimize(solve_optimal_lp(p.contacts.data(), n, p.load, o));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RefineLP)->DenseRange(2, 5)->Unit(benchmark::kMicrosecond);

// Force closure and epsilon (qhull, 8-sided pyramids).
void BM_GraspQuality(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<Problem> pool = testing::random_problems(n, 64, kSeed, testing::kOnSphere);
  QualityOptions o;
  o.torque_length = 0.1;
  o.torsion = state.range(1) ? 0.002 : 0.0;
  o.pyramid_sides = static_cast<int>(state.range(2));
  size_t i = 0;
  for (auto _ : state) {
    const Problem& p = pool[i++ & 63];
    benchmark::DoNotOptimize(grasp_quality(p.contacts.data(), n, Eigen::Vector3d::Zero(), o));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_GraspQuality)
    ->ArgsProduct({{2, 3, 4, 5}, {0, 1}, {4, 8}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace grasp::bench

BENCHMARK_MAIN();

// Speed of the one-grasp solver and of the GLPK optimal baseline.
//   build/grasp_bench --benchmark_filter='BM_KumarWaldron/|BM_OptimalLP'
#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>

#include "grasp/score/quality.hpp"
#include "grasp/solve/force_distribution.hpp"
#include "grasp/solve/optimal.hpp"
#include "support/test_problems.hpp"

namespace grasp::bench {
namespace {

using testing::Problem;

// The grasps: seeded (the same pool every run), on a 2-10 cm sphere with exact
// normals; for n = 2 the load runs through the contact line.
constexpr std::uint64_t kSeed = 7;
constexpr int kPool = 1024;

void run_kw(benchmark::State& state, Method method) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<Problem> pool = testing::random_problems(n, kPool, kSeed, testing::kOnSphere);
  SolveOptions options;
  options.method = method;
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

void BM_KumarWaldron(benchmark::State& state) { run_kw(state, Method::kI); }
BENCHMARK(BM_KumarWaldron)->DenseRange(2, 8);

void BM_KumarWaldronMethodII(benchmark::State& state) { run_kw(state, Method::kII); }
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

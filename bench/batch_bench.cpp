// Speed of the batched solver: ns per grasp for a batch of 4096 random grasps.
//   build/grasp_bench --benchmark_filter=BM_KumarWaldronBatch
// (linked into grasp_bench together with solve_bench.cpp, which has BENCHMARK_MAIN).
#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>

#include "grasp/solve/force_distribution_batch.hpp"
#include "support/test_problems.hpp"

namespace grasp::bench {
namespace {

using testing::Problem;

// The grasps: seeded (the same pool every run), on a 2-10 cm sphere with exact
// normals; for n = 2 the load runs through the contact line.
constexpr std::uint64_t kSeed = 7;
constexpr int kBatchCount = 4096;

void BM_KumarWaldronBatch(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<Problem> pool =
      testing::random_problems(n, kBatchCount, kSeed, testing::kOnSphere);
  GraspBatch batch;
  batch.resize(n, pool.size());
  for (std::size_t g = 0; g < pool.size(); ++g) batch.set(g, pool[g].contacts.data(), pool[g].load);
  GraspBatchResult result;
  solve_batch(batch, &result);  // size the result outside the timed loop
  for (auto _ : state) {
    solve_batch(batch, &result);
    benchmark::DoNotOptimize(result.Fx.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(batch.count));
  state.counters["fallbacks"] = static_cast<double>(result.fallback_count);
  state.counters["time_per_grasp"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(batch.count),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_KumarWaldronBatch)->DenseRange(2, 8);

}  // namespace
}  // namespace grasp::bench

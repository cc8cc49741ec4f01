// Heap allocations of the solvers that promise none. The counting operator new
// below replaces the global one for the whole executable, so these tests live in
// grasp_alloc_tests, apart from grasp_tests.
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "grasp/solve/force_distribution.hpp"
#include "grasp/solve/force_distribution_batch.hpp"
#include "support/test_problems.hpp"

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
void* operator new[](std::size_t size, const std::nothrow_t& t) noexcept {
  return ::operator new(size, t);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace grasp {
namespace {

TEST(SolverAllocations, SizedBatchResultIsReusedWithoutAllocating) {
  const GraspBatch batch = testing::make_batch(4, 500, 20, 77);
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

// force_distribution.hpp: "Allocation-free for every Interaction but kLp", both
// methods, every n, degenerate grasps included.
TEST(SolverAllocations, OneGraspSolverAllocatesNothingButForTheLp) {
  std::mt19937_64 rng(31);
  std::vector<testing::Problem> problems;
  for (int n = 2; n <= kMaxContacts; ++n)
    for (int k = 0; k < 12; ++k)
      problems.push_back(k < 3 ? testing::random_problem(rng, n)
                               : testing::degenerate_problem(rng, n, k - 3));
  ForceDistribution d;
  for (Method method : {Method::kI, Method::kII})
    for (Interaction interaction :
         {Interaction::kPaper, Interaction::kCombinatorial, Interaction::kCentroid}) {
      SolveOptions o;
      o.method = method;
      o.interaction = interaction;
      for (const testing::Problem& p : problems) {
        const int n = static_cast<int>(p.contacts.size());
        const long before = g_allocations.load();
        solve_force_distribution(p.contacts.data(), n, p.load, o, &d);
        const long allocations = g_allocations.load() - before;
        ASSERT_EQ(allocations, 0) << "n = " << n << ", method " << to_string(method)
                                  << ", interaction " << to_string(interaction);
      }
    }
}

}  // namespace
}  // namespace grasp

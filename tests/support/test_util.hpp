#pragma once
/// @file
/// GoogleTest helpers shared by the test suites (header only; the benchmarks do
/// not use it).

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>
#include <Eigen/Core>

namespace grasp::testing {

/// Compares two vectors elementwise; on failure names the element that differs
/// and prints both at %.17g (after Drake's CompareMatrices).
template <typename A, typename B>
::testing::AssertionResult CompareVectors(const A& a, const B& b, double tol) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << "sizes differ: " << a.size() << " vs " << b.size();
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (!(std::abs(a(i) - b(i)) <= tol)) {
      std::ostringstream os;
      os.precision(17);
      os << "element " << i << " differs: " << a(i) << " vs " << b(i) << " (tol " << tol
         << ")\n  a = [" << a.transpose() << "]\n  b = [" << b.transpose() << "]";
      return ::testing::AssertionFailure() << os.str();
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace grasp::testing

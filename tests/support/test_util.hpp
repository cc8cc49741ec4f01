#pragma once
// Shared helpers for the GoogleTest suite.

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "grasp/solve/force_distribution.hpp"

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

/// A random grasp: n contacts near a sphere of radius r about a random centre,
/// outward normals with some noise, mu in [0.2, 1], and a random load.
struct RandomProblem {
  std::vector<Contact> contacts;
  Wrench load;
};

inline RandomProblem random_problem(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_real_distribution<double> R(0.02, 0.1);
  std::uniform_real_distribution<double> M(0.2, 1.0);
  auto unit = [&] {
    Eigen::Vector3d v;
    do v = Eigen::Vector3d(U(rng), U(rng), U(rng));
    while (v.norm() < 0.1 || v.norm() > 1.0);
    return Eigen::Vector3d(v.normalized());
  };
  RandomProblem p;
  const double r = R(rng);
  const Eigen::Vector3d centre = 0.2 * Eigen::Vector3d(U(rng), U(rng), U(rng));
  for (int i = 0; i < n; ++i) {
    Contact c;
    const Eigen::Vector3d d = unit();
    c.p_OC = centre + r * d * (1.0 + 0.2 * U(rng));
    c.normal_O = (d + 0.3 * unit()).normalized();
    c.mu = M(rng);
    p.contacts.push_back(c);
  }
  p.load.force_O = 10.0 * Eigen::Vector3d(U(rng), U(rng), U(rng));
  p.load.p_OP = centre + r * Eigen::Vector3d(U(rng), U(rng), U(rng));
  p.load.couple_O = r * 5.0 * Eigen::Vector3d(U(rng), U(rng), U(rng));
  return p;
}

}  // namespace grasp::testing

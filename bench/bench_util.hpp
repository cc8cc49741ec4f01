#pragma once
// Random grasps for the benchmarks (seeded; the same pool every run).

#include <random>
#include <vector>

#include "grasp/solve/force_distribution.hpp"

namespace grasp::bench {

struct Problem {
  std::vector<Contact> contacts;
  Wrench load;
};

/// `count` feasible random grasps with n contacts on a 2-10 cm sphere, outward
/// normals, mu in [0.2, 1], and a random load (through the joining line for n = 2).
inline std::vector<Problem> random_problems(int n, int count, unsigned seed = 7) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0), R(0.02, 0.1), M(0.2, 1.0);
  std::vector<Problem> out;
  while (static_cast<int>(out.size()) < count) {
    Problem p;
    const double r = R(rng);
    for (int i = 0; i < n; ++i) {
      Eigen::Vector3d d(U(rng), U(rng), U(rng));
      if (d.norm() < 0.1) d = Eigen::Vector3d(1, 0, 0);
      d.normalize();
      Contact c;
      c.p_OC = r * d;
      c.normal_O = d;
      c.mu = M(rng);
      p.contacts.push_back(c);
    }
    p.load.force_O = 10.0 * Eigen::Vector3d(U(rng), U(rng), U(rng));
    if (n == 2) {
      p.load.p_OP = 0.5 * (p.contacts[0].p_OC + p.contacts[1].p_OC);
      p.load.couple_O.setZero();
    } else {
      p.load.p_OP = r * Eigen::Vector3d(U(rng), U(rng), U(rng));
      p.load.couple_O = 5.0 * r * Eigen::Vector3d(U(rng), U(rng), U(rng));
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace grasp::bench

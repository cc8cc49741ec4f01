#pragma once
/// @file
/// Force-distribution problems for the tests and the benchmarks: the paper's two
/// worked examples, and seeded random grasps. Every draw goes through
/// grasp::uniform01, so a seed gives the same problems on every platform.

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "grasp/solve/force_distribution.hpp"
#include "grasp/solve/force_distribution_batch.hpp"

namespace grasp::testing {

/// Contacts and the load the fingers must apply, in the object frame O.
struct Problem {
  std::vector<Contact> contacts;
  Wrench load;
};

/// A double uniform in [lo, hi), by uniform01.
double uniform(std::mt19937_64& rng, double lo, double hi);
/// A vector whose coordinates are uniform in [lo, hi), drawn x, y, z.
Eigen::Vector3d uniform_vector(std::mt19937_64& rng, double lo, double hi);
/// A unit vector, uniform on the sphere (rejection from the cube).
Eigen::Vector3d random_unit_vector(std::mt19937_64& rng);

/// How random_problem places its grasp.
struct RandomProblemOptions {
  double centre_spread{0.2};  ///< the sphere's centre is uniform in [-spread, spread)^3 [m]
  double radial_noise{0.2};   ///< contact i at r_i = r (1 + radial_noise u), u in [-1, 1)
  /// normal_i = (d_i + normal_noise e_i) / |.|, e_i a random unit vector
  double normal_noise{0.3};
};

/// Contacts exactly on a sphere about the origin, with exact radial normals (the
/// benchmarks' grasps).
inline constexpr RandomProblemOptions kOnSphere{0.0, 0.0, 0.0};

/// A random grasp: n contacts at random directions d_i on a sphere of radius
/// r in [2, 10) cm (radius r_i, see the options) about a random centre, outward unit
/// normals near d_i, mu in [0.2, 1); the load a force of up to 10 N per axis
/// through a point within r of the centre per axis, plus a couple of up to 5 r N m
/// per axis. Not necessarily feasible. The options only scale what is drawn, so a
/// seed gives the same directions, radii and mu whatever the options.
Problem random_problem(std::mt19937_64& rng, int n, const RandomProblemOptions& options = {});

/// Moves the load of a two-contact problem onto the line joining the contacts
/// (force through their midpoint, no couple), the loads two contacts can carry.
void load_through_contact_line(Problem* problem);

/// `count` random_problems with n contacts from the seed; for n = 2 every load is
/// moved onto the contact line (so most are feasible).
std::vector<Problem> random_problems(int n, int count, std::uint64_t seed,
                                     const RandomProblemOptions& options = {});

/// A random_problem made degenerate or ill-conditioned, by kind % 9: 0 a pure
/// couple; 1 no load; 2 collinear contacts; 3 collinear contacts with the load
/// along their line; 4 nearly a pure couple (|F| L ~ 1e-11 |M|); 5 coplanar contacts
/// with the wrench axis within 1e-1..1e-12 rad of their plane; 6 a contact at the
/// centroid of the others (for n = 2: both contacts coincide); 7 a force along one
/// contact's centroid direction; 8 very slippery fingers (mu ~ 1e-3).
Problem degenerate_problem(std::mt19937_64& rng, int n, int kind);

/// A batch of n-contact grasps from the seed: random_count random_problems (for
/// n = 2 every second one with its load moved onto the contact line, so feasible),
/// then degenerate_count degenerate_problems of kinds 0, 1, 2, ...
GraspBatch make_batch(int n, std::size_t random_count, std::size_t degenerate_count,
                      std::uint64_t seed);

/// The paper's example (a), a hex nut: three contacts 25 mm from the centre at -30,
/// 210 and 90 deg in the x-y plane, outward radial normals, mu = 0.25.
std::vector<Contact> hex_nut_contacts();
/// Example (a)'s load: 10 N along z through the centre plus a 1 N m couple about z.
Wrench hex_nut_load();
/// The paper's example (b), a sphere: contacts at (1, 0, 0), (0, 1, 0), (0, 0, 1) and
/// (-.5774, -.5774, -.5774) m, outward radial unit normals, mu = 0.25.
std::vector<Contact> sphere_contacts();
/// Example (b)'s load: force (1, 1, 1) N through (0.5, 1, 0.5) m plus a couple
/// (0, 0, 1) N m.
Wrench sphere_load();

}  // namespace grasp::testing

#include "support/test_problems.hpp"

#include <cmath>

#include "grasp/common/math.hpp"
#include "grasp/common/random.hpp"

namespace grasp::testing {

using Eigen::Vector3d;

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}

Vector3d uniform_vector(std::mt19937_64& rng, double lo, double hi) {
  const double x = uniform(rng, lo, hi);
  const double y = uniform(rng, lo, hi);
  const double z = uniform(rng, lo, hi);
  return Vector3d(x, y, z);
}

Vector3d random_unit_vector(std::mt19937_64& rng) {
  Vector3d v;
  do v = uniform_vector(rng, -1.0, 1.0);
  while (v.norm() < 0.1 || v.norm() > 1.0);
  return v.normalized();
}

Problem random_problem(std::mt19937_64& rng, int n, const RandomProblemOptions& options) {
  Problem p;
  const double r = uniform(rng, 0.02, 0.1);
  const Vector3d centre = options.centre_spread * uniform_vector(rng, -1.0, 1.0);
  for (int i = 0; i < n; ++i) {
    Contact c;
    const Vector3d d = random_unit_vector(rng);
    c.p_OC = centre + r * d * (1.0 + options.radial_noise * uniform(rng, -1.0, 1.0));
    c.normal_O = (d + options.normal_noise * random_unit_vector(rng)).normalized();
    c.mu = uniform(rng, 0.2, 1.0);
    p.contacts.push_back(c);
  }
  p.load.force_O = 10.0 * uniform_vector(rng, -1.0, 1.0);
  p.load.p_OP = centre + r * uniform_vector(rng, -1.0, 1.0);
  p.load.couple_O = 5.0 * r * uniform_vector(rng, -1.0, 1.0);
  return p;
}

void load_through_contact_line(Problem* problem) {
  problem->load.p_OP = 0.5 * (problem->contacts[0].p_OC + problem->contacts[1].p_OC);
  problem->load.couple_O.setZero();
}

std::vector<Problem> random_problems(int n, int count, std::uint64_t seed,
                                     const RandomProblemOptions& options) {
  std::mt19937_64 rng(seed);
  std::vector<Problem> out;
  for (int k = 0; k < count; ++k) {
    out.push_back(random_problem(rng, n, options));
    if (n == 2) load_through_contact_line(&out.back());
  }
  return out;
}

Problem degenerate_problem(std::mt19937_64& rng, int n, int kind) {
  Problem p = random_problem(rng, n);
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
      const Vector3d dir = uniform_vector(rng, -1.0, 1.0).normalized();
      for (int i = 0; i < n; ++i)
        p.contacts[i].p_OC = centre + 0.03 * (i + 0.3 * uniform(rng, -1.0, 1.0)) * dir;
      break;
    }
    case 3: {  // collinear contacts, load through their line and along it
      const Vector3d dir = uniform_vector(rng, -1.0, 1.0).normalized();
      for (int i = 0; i < n; ++i)
        p.contacts[i].p_OC = centre + 0.03 * (i + 0.3 * uniform(rng, -1.0, 1.0)) * dir;
      p.load.force_O = 5.0 * dir;
      p.load.p_OP = centre;
      p.load.couple_O = 0.1 * dir;
      break;
    }
    case 4:  // nearly a pure couple: |F| L ~ 1e-11 |M|
      p.load.force_O *= 1e-11;
      break;
    case 5: {  // the wrench axis nearly in the plane of coplanar contacts (thin projection)
      const Vector3d nrm = uniform_vector(rng, -1.0, 1.0).normalized();
      const Vector3d t1 = nrm.unitOrthogonal(), t2 = nrm.cross(t1);
      for (int i = 0; i < n; ++i) {
        const double a = 2 * kPi * (i + 0.3 * uniform(rng, -1.0, 1.0)) / n;
        p.contacts[i].p_OC = centre + 0.05 * (std::cos(a) * t1 + std::sin(a) * t2);
      }
      const double tilt = std::pow(10.0, -1.0 - 11.0 * uniform01(rng));  // 1e-1..1e-12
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
      for (Contact& c : p.contacts) c.mu = 1e-3 * uniform(rng, 0.5, 2.5);
      break;
  }
  return p;
}

GraspBatch make_batch(int n, std::size_t random_count, std::size_t degenerate_count,
                      std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  GraspBatch batch;
  batch.resize(n, random_count + degenerate_count);
  for (std::size_t g = 0; g < batch.count; ++g) {
    Problem p = g < random_count ? random_problem(rng, n)
                                 : degenerate_problem(rng, n, static_cast<int>(g - random_count));
    if (n == 2 && g < random_count && g % 2 == 1) load_through_contact_line(&p);
    batch.set(g, p.contacts.data(), p.load);
  }
  return batch;
}

namespace {

Contact radial_contact(const Vector3d& p_OC, double mu) {
  Contact c;
  c.p_OC = p_OC;
  c.normal_O = p_OC.normalized();
  c.mu = mu;
  return c;
}

}  // namespace

std::vector<Contact> hex_nut_contacts() {
  std::vector<Contact> cs;
  for (double deg : {-30.0, 210.0, 90.0}) {
    const double t = deg * kPi / 180.0;
    cs.push_back(radial_contact(0.025 * Vector3d(std::cos(t), std::sin(t), 0.0), 0.25));
  }
  return cs;
}

Wrench hex_nut_load() {
  Wrench w;
  w.force_O = Vector3d(0, 0, 10);
  w.p_OP = Vector3d::Zero();
  w.couple_O = Vector3d(0, 0, 1);
  return w;
}

std::vector<Contact> sphere_contacts() {
  std::vector<Contact> cs;
  for (const Vector3d& p :
       {Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1), Vector3d(-.5774, -.5774, -.5774)})
    cs.push_back(radial_contact(p, 0.25));
  return cs;
}

Wrench sphere_load() {
  Wrench w;
  w.force_O = Vector3d(1, 1, 1);
  w.p_OP = Vector3d(0.5, 1, 0.5);
  w.couple_O = Vector3d(0, 0, 1);
  return w;
}

}  // namespace grasp::testing

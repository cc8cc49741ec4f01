#include "solve/validation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace grasp {
namespace detail {

using Eigen::Vector3d;

void check_problem(const Contact* contacts, int n, const Wrench& load,
                   std::optional<std::size_t> grasp) {
  auto fail = [&](const std::string& msg) {
    throw std::invalid_argument(grasp ? "grasps[" + std::to_string(*grasp) + "]: " + msg : msg);
  };
  if (n < 2) fail("contacts: need at least 2 contacts, got " + std::to_string(n));
  if (n > kMaxContacts)
    fail("contacts: at most " + std::to_string(kMaxContacts) + " contacts are supported, got " +
         std::to_string(n));
  auto check_finite = [&](const Vector3d& v, const std::string& field) {
    if (!v.allFinite()) {
      std::ostringstream os;
      os << field << ": must be 3 finite numbers, got [" << v.transpose() << "]";
      fail(os.str());
    }
  };
  // Within +-limit (false for NaN and infinities too); else the message.
  auto check_range = [&](const Vector3d& v, double limit, const std::string& field,
                         const char* unit, const char* fix) {
    if ((v.cwiseAbs().array() <= limit).all()) return;  // false for NaN too
    check_finite(v, field);
    std::ostringstream os;
    os << field << ": out of range: each component must be within +-" << limit << " " << unit
       << ", got [" << v.transpose() << "]; " << fix;
    fail(os.str());
  };
  check_range(load.force_O, kMaxLoad, "load.force", "N", "give the load in newtons");
  check_range(load.p_OP, kMaxCoordinate, "load.point", "m",
              "place the origin near the object, in metres");
  check_range(load.couple_O, kMaxLoad, "load.couple", "N m", "give the couple in newton metres");
  double extent = 0.0;
  for (int i = 0; i < n; ++i) extent = std::max(extent, contacts[i].p_OC.cwiseAbs().maxCoeff());
  for (int i = 0; i < n; ++i) {
    // Built only for a message: the batch checks millions of contacts.
    auto name = [i] { return "contacts[" + std::to_string(i) + "]"; };
    if (!(contacts[i].p_OC.cwiseAbs().array() <= kMaxCoordinate).all())
      check_range(contacts[i].p_OC, kMaxCoordinate, name() + ".position", "m",
                  "place the origin near the object, in metres");
    if (contacts[i].has_normal()) {
      if (!contacts[i].normal_O.allFinite()) check_finite(contacts[i].normal_O, name() + ".normal");
      const double len = contacts[i].normal_O.norm();
      if (len < 1e-9)
        fail(name() + ".normal: has zero length; give the outward unit surface normal or omit it");
      if (std::abs(len - 1.0) > 1e-6)
        fail(name() + ".normal: must be a unit vector, got length " + std::to_string(len) +
             "; normalise it (the JSON reader does this for you)");
    }
    const double mu = contacts[i].mu;
    if (!std::isfinite(mu) || mu <= 0.0)
      fail(name() + ".mu: friction coefficient must be a finite number > 0, got " +
           std::to_string(mu));
    for (int j = 0; j < i; ++j) {
      if ((contacts[i].p_OC - contacts[j].p_OC).norm() <= 1e-12 * std::max(extent, 1e-300))
        fail(name() + ".position: coincides with contacts[" + std::to_string(j) +
             "]; every contact must be a distinct point");
    }
  }
}

void check_batch_sizes(const GraspBatch& b) {
  if (b.n < kBatchMinContacts || b.n > kBatchMaxContacts)
    throw std::invalid_argument("GraspBatch: n must be in 2..8, got " + std::to_string(b.n));
  if (b.stride < b.count)
    throw std::invalid_argument("GraspBatch: stride " + std::to_string(b.stride) +
                                " is smaller than count " + std::to_string(b.count));
  const std::size_t nc = static_cast<std::size_t>(b.n) * b.stride;
  const char* names[] = {"px", "py", "pz", "mu", "fx", "fy", "fz", "mx", "my", "mz"};
  const std::vector<double>* arrays[] = {&b.px, &b.py, &b.pz, &b.mu, &b.fx,
                                         &b.fy, &b.fz, &b.mx, &b.my, &b.mz};
  for (int a = 0; a < 10; ++a) {
    const std::size_t want = a < 4 ? nc : b.count;
    if (arrays[a]->size() != want)
      throw std::invalid_argument(std::string("GraspBatch: ") + names[a] + " has " +
                                  std::to_string(arrays[a]->size()) + " entries, expected " +
                                  std::to_string(want));
  }
}

}  // namespace detail

void validate_problem(const Contact* contacts, int n, const Wrench& load) {
  detail::check_problem(contacts, n, load);
}

namespace {

// Whether grasp g passes check_problem by a clear margin, in plain arithmetic on the
// batch's arrays (no Contact, no string): finite numbers, mu > 0, and contacts
// farther apart than the coincidence bound with 1e-6 to spare. Anything else goes
// to check_problem itself, which decides and words the message.
bool clearly_valid(const GraspBatch& b, std::size_t g) {
  // |x| <= limit is false for NaN and infinities too.
  bool ok = std::max({std::abs(b.fx[g]), std::abs(b.fy[g]), std::abs(b.fz[g]), std::abs(b.mx[g]),
                      std::abs(b.my[g]), std::abs(b.mz[g])}) <= kMaxLoad &&
            std::isfinite(b.fx[g] + b.fy[g] + b.fz[g] + b.mx[g] + b.my[g] + b.mz[g]);
  double extent = 0.0;
  for (int j = 0; j < b.n; ++j) {
    const std::size_t k = b.at(j, g);
    ok &= std::isfinite(b.px[k] + b.py[k] + b.pz[k]) & (b.mu[k] > 0.0) &
          (b.mu[k] < std::numeric_limits<double>::infinity());
    extent = std::max({extent, std::abs(b.px[k]), std::abs(b.py[k]), std::abs(b.pz[k])});
  }
  ok &= extent <= kMaxCoordinate;
  const double bound = 1e-12 * std::max(extent, 1e-300) * (1.0 + 1e-6);
  for (int i = 1; i < b.n; ++i)
    for (int j = 0; j < i; ++j) {
      const std::size_t ki = b.at(i, g), kj = b.at(j, g);
      const double dx = b.px[ki] - b.px[kj], dy = b.py[ki] - b.py[kj], dz = b.pz[ki] - b.pz[kj];
      ok &= dx * dx + dy * dy + dz * dz > bound * bound;
    }
  return ok;
}

}  // namespace

void validate_batch(const GraspBatch& b, std::size_t first_index) {
  detail::check_batch_sizes(b);
  Contact cs[kBatchMaxContacts];
  for (std::size_t g = 0; g < b.count; ++g) {
    if (clearly_valid(b, g)) continue;
    for (int j = 0; j < b.n; ++j) cs[j] = b.contact(j, g);
    detail::check_problem(cs, b.n, b.load(g), first_index + g);
  }
}

}  // namespace grasp

#include "grasp/sample/sampler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "grasp/common/frames.hpp"
#include "grasp/common/geometry.hpp"
#include "grasp/common/math.hpp"
#include "grasp/common/random.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;

// A random unit vector, uniform on the sphere.
Vector3d random_unit(std::mt19937_64& rng) {
  const double z = 2.0 * uniform01(rng) - 1.0;
  const double phi = 2.0 * kPi * uniform01(rng);
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vector3d(s * std::cos(phi), s * std::sin(phi), z);
}

// Two unit vectors completing u to an orthonormal basis.
void plane_basis(const Vector3d& u, Vector3d* e1, Vector3d* e2) {
  const Eigen::Matrix3d R = frame_with_z(u);
  *e1 = R.col(0);
  *e2 = R.col(1);
}

// Is the 2-D point inside the closed polyline (even-odd rule)?
bool inside_polyline(const std::vector<Vector3d>& poly, const Vector3d& e1, const Vector3d& e2,
                     const Vector3d& p) {
  bool inside = false;
  const double px = p.dot(e1), py = p.dot(e2);
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const double xi = poly[i].dot(e1), yi = poly[i].dot(e2);
    const double xj = poly[j].dot(e1), yj = poly[j].dot(e2);
    if ((yi > py) != (yj > py) && px < (xj - xi) * (py - yi) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

// The line the antipodal and symmetric strategies aim at, and a frame about it.
struct AimAxis {
  Vector3d u_O{0.0, 0.0, 1.0};            // unit direction
  Vector3d p_OA{kNaN, kNaN, kNaN};        // the axis point nearest the centre of mass [m]
  bool perpendicular_only{false};         // lines must cross the axis at right angles
  double along_lo{kNaN}, along_hi{kNaN};  // the object's extent along u_O from p_OA [m]
  Vector3d e1_O{kNaN, kNaN, kNaN}, e2_O{kNaN, kNaN, kNaN};  // complete u_O to a basis
};

// The load's axis through the point of it nearest p_Ocom (a pure couple's axis,
// and a zero load's z axis, through p_Ocom).
AimAxis aim_axis(const Surface& surface, const Wrench& load, const Vector3d& p_Ocom) {
  const WrenchAxis axis = wrench_axis(load);
  AimAxis aim;
  Vector3d& u = aim.u_O;
  Vector3d& a0 = aim.p_OA;
  a0 = p_Ocom;
  if (axis.kind != WrenchKind::kZero) {
    u = axis.direction_O;
    if (axis.kind == WrenchKind::kScrew) {
      a0 = axis.p_OA + (p_Ocom - axis.p_OA).dot(u) * u;  // axis point nearest the COM
      aim.perpendicular_only = std::abs(axis.pitch) > 0.0;
    }
  }
  double along_lo = std::numeric_limits<double>::infinity(), along_hi = -along_lo;
  for (const Vector3d& v : surface.mesh().vertices) {
    along_lo = std::min(along_lo, (v - a0).dot(u));
    along_hi = std::max(along_hi, (v - a0).dot(u));
  }
  aim.along_lo = along_lo;
  aim.along_hi = along_hi;
  plane_basis(u, &aim.e1_O, &aim.e2_O);
  return aim;
}

// What the aimed strategies share.
struct Aim {
  const Surface& surface;
  AimAxis axis;
  double diagonal{kNaN};       // of the mesh's bounding box [m]: rays start this far out
  double cone{kNaN};           // friction cone half-angle atan(mu) [rad]
  std::vector<double> levels;  // the symmetric strategy's cross-sections, along u_O [m]

  // The outermost surface point on the line a + t d, t > 0 side.
  std::optional<SurfacePoint> outermost(const Vector3d& a, const Vector3d& d) const {
    return surface.cast_ray(a + diagonal * d, -d);
  }
  Vector3d axis_point(double t) const { return axis.p_OA + t * axis.u_O; }
};

// The symmetric strategy's cross-sections: a fixed ladder of 16 levels along the
// axis over the middle 60 % of the object's extent, sliced once each, keeping those
// whose section encloses the axis.
std::vector<double> symmetric_levels(const Aim& aim, SamplerStats* stats) {
  constexpr int kLevels = 16;
  const AimAxis& x = aim.axis;
  std::vector<double> levels;
  for (int l = 0; l < kLevels; ++l) {
    const double t = x.along_lo + (x.along_hi - x.along_lo) * (0.2 + 0.6 * (l + 0.5) / kLevels);
    const Vector3d a = aim.axis_point(t);
    bool encloses = false;
    for (const auto& loop : aim.surface.slice(x.u_O, x.u_O.dot(a)))
      if (loop.size() >= 3 && inside_polyline(loop, x.e1_O, x.e2_O, a)) encloses = true;
    if (encloses)
      levels.push_back(t);
    else
      ++stats->slice_missed;
  }
  return levels;
}

// One antipodal attempt through the axis point a: a random line (across the axis
// when it must be), its two outermost surface points, kept when each lies in the
// other's friction cone.
bool antipodal_pair(const Aim& aim, const Vector3d& a, std::mt19937_64& rng, SamplerStats* stats,
                    CandidateSet* set) {
  const Vector3d& u = aim.axis.u_O;
  Vector3d d = random_unit(rng);
  if (aim.axis.perpendicular_only) d = (d - d.dot(u) * u).normalized();
  const auto p = aim.outermost(a, d), q = aim.outermost(a, -d);
  if (!p || !q) {
    ++stats->ray_missed;
    return false;
  }
  const Vector3d pq = (q->p_OS - p->p_OS).normalized();
  const bool in_cones = std::acos(std::clamp(-p->normal_O.dot(pq), -1.0, 1.0)) <= aim.cone &&
                        std::acos(std::clamp(q->normal_O.dot(pq), -1.0, 1.0)) <= aim.cone;
  if (!in_cones) {
    ++stats->antipodal_outside_cone;
    return false;
  }
  set->points[0] = *p;
  set->points[1] = *q;
  return true;
}

// One symmetric attempt about the axis point a: n rays at evenly spaced angles from
// a random start, in the cross-section's plane; false at the first that misses.
bool symmetric_set(const Aim& aim, const Vector3d& a, int n, std::mt19937_64& rng,
                   SamplerStats* stats, CandidateSet* set) {
  const double theta0 = 2.0 * kPi * uniform01(rng);
  for (int i = 0; i < n; ++i) {
    const double th = theta0 + 2.0 * kPi * i / n;
    const auto hit = aim.outermost(a, std::cos(th) * aim.axis.e1_O + std::sin(th) * aim.axis.e2_O);
    if (!hit) {
      ++stats->ray_missed;
      return false;
    }
    set->points[i] = *hit;
  }
  return true;
}

// What one strategy made, and in how many attempts.
struct Tally {
  int made{0};
  int attempts{0};
};

// The random strategy: quota sets of n area-weighted surface points, one attempt each.
Tally sample_random(const Surface& surface, int n, int quota, std::mt19937_64& rng,
                    std::vector<CandidateSet>* out) {
  const std::vector<SurfacePoint> pool = surface.sample(quota * n, rng);
  for (int c = 0; c < quota; ++c) {
    CandidateSet set;
    set.strategy = Strategy::kRandom;
    set.n = n;
    for (int i = 0; i < n; ++i) set.points[i] = pool[c * n + i];
    out->push_back(set);
  }
  return {quota, quota};
}

// The antipodal or symmetric strategy: attempts at random axis points (symmetric:
// at a random level) until quota sets or 20 quota + 100 attempts.
Tally sample_aimed(const Aim& aim, Strategy strategy, int n, int quota, std::mt19937_64& rng,
                   SamplerStats* stats, std::vector<CandidateSet>* out) {
  const int max_attempts = 20 * quota + 100;
  const bool symmetric = strategy == Strategy::kSymmetric;
  const std::vector<double>& levels = aim.levels;
  const AimAxis& x = aim.axis;
  Tally tally;
  while (tally.made < quota && tally.attempts < max_attempts && !(symmetric && levels.empty())) {
    ++tally.attempts;
    const double t = symmetric
                         ? levels[std::min(levels.size() - 1,
                                           static_cast<size_t>(uniform01(rng) * levels.size()))]
                         : x.along_lo + (x.along_hi - x.along_lo) * (0.2 + 0.6 * uniform01(rng));
    const Vector3d a = aim.axis_point(t);
    CandidateSet set;
    set.strategy = strategy;
    set.n = n;
    const bool ok = symmetric ? symmetric_set(aim, a, n, rng, stats, &set)
                              : antipodal_pair(aim, a, rng, stats, &set);
    if (!ok) continue;
    out->push_back(set);
    ++tally.made;
  }
  return tally;
}

// Each strategy has its own stream, so enabling one does not shift another.
std::mt19937_64 strategy_stream(std::uint64_t seed, Strategy strategy) {
  const int k = static_cast<int>(strategy);
  return std::mt19937_64(seed * 0x9E3779B97F4A7C15ull + 1442695040888963407ull * (k + 1));
}

}  // namespace

const char* to_string(Strategy s) {
  switch (s) {
    case Strategy::kRandom:
      return "random";
    case Strategy::kAntipodal:
      return "antipodal";
    case Strategy::kClosing:
      return "closing";
    case Strategy::kSymmetric:
      return "symmetric";
  }
  return "unknown";
}

std::vector<CandidateSet> make_candidates(const Surface& surface, const Wrench& load,
                                          const Vector3d& p_Ocom, const SamplerOptions& options,
                                          SamplerStats* stats) {
  const int n = options.fingers;
  std::vector<Strategy> active;
  for (Strategy s : options.strategies)
    if ((s != Strategy::kAntipodal || n == 2) && s != Strategy::kClosing) active.push_back(s);
  std::vector<CandidateSet> out;
  if (active.empty() || options.candidates <= 0) return out;
  out.reserve(options.candidates);

  Aim aim{surface,
          aim_axis(surface, load, p_Ocom),
          bounding_box(surface.mesh().vertices).diagonal().norm(),
          std::atan(options.mu),
          {}};
  if (std::find(active.begin(), active.end(), Strategy::kSymmetric) != active.end())
    aim.levels = symmetric_levels(aim, stats);

  const int per = options.candidates / static_cast<int>(active.size());
  int extra = options.candidates - per * static_cast<int>(active.size());
  for (Strategy strategy : active) {
    const int quota = per + (extra-- > 0 ? 1 : 0);
    std::mt19937_64 rng = strategy_stream(options.seed, strategy);
    const Tally tally = strategy == Strategy::kRandom
                            ? sample_random(surface, n, quota, rng, &out)
                            : sample_aimed(aim, strategy, n, quota, rng, stats, &out);
    const int k = static_cast<int>(strategy);
    stats->made[k] += tally.made;
    stats->attempts[k] += tally.attempts;
  }
  return out;
}

}  // namespace grasp

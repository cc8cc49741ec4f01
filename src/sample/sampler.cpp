#include "grasp/sample/sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

}  // namespace

const char* to_string(Strategy s) {
  switch (s) {
    case Strategy::kRandom:
      return "random";
    case Strategy::kAntipodal:
      return "antipodal";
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
    if (s != Strategy::kAntipodal || n == 2) active.push_back(s);
  std::vector<CandidateSet> out;
  if (active.empty() || options.candidates <= 0) return out;
  out.reserve(options.candidates);

  // The axis the symmetric and antipodal strategies aim at.
  const WrenchAxis axis = wrench_axis(load);
  Vector3d u(0, 0, 1), a0 = p_Ocom;
  bool perpendicular_only = false;  // lines must cross the axis at right angles
  if (axis.kind != WrenchKind::kZero) {
    u = axis.direction_O;
    if (axis.kind == WrenchKind::kScrew) {
      a0 = axis.p_OA + (p_Ocom - axis.p_OA).dot(u) * u;  // axis point nearest the COM
      perpendicular_only = std::abs(axis.pitch) > 0.0;
    }
  }
  const double diagonal = bounding_box(surface.mesh().vertices).diagonal().norm();
  // Half the object's extent along the axis.
  double along_lo = std::numeric_limits<double>::infinity(), along_hi = -along_lo;
  for (const Vector3d& v : surface.mesh().vertices) {
    along_lo = std::min(along_lo, (v - a0).dot(u));
    along_hi = std::max(along_hi, (v - a0).dot(u));
  }
  Vector3d e1, e2;
  plane_basis(u, &e1, &e2);
  const double cone = std::atan(options.mu);

  // The outermost surface point on the line a + t d, t > 0 side.
  auto outermost = [&](const Vector3d& a, const Vector3d& d) {
    return surface.cast_ray(a + diagonal * d, -d);
  };

  // The symmetric strategy's cross-sections: a fixed ladder of levels along the
  // axis, sliced once each, keeping those whose section encloses the axis.
  constexpr int kLevels = 16;
  std::vector<double> levels;
  if (std::find(active.begin(), active.end(), Strategy::kSymmetric) != active.end()) {
    for (int l = 0; l < kLevels; ++l) {
      const double t = along_lo + (along_hi - along_lo) * (0.2 + 0.6 * (l + 0.5) / kLevels);
      const Vector3d a = a0 + t * u;
      bool encloses = false;
      for (const auto& loop : surface.slice(u, u.dot(a)))
        if (loop.size() >= 3 && inside_polyline(loop, e1, e2, a)) encloses = true;
      if (encloses) levels.push_back(t);
      else ++stats->slice_missed;
    }
  }

  const int per = options.candidates / static_cast<int>(active.size());
  int extra = options.candidates - per * static_cast<int>(active.size());
  for (Strategy strategy : active) {
    const int quota = per + (extra-- > 0 ? 1 : 0);
    const int k = static_cast<int>(strategy);
    // Each strategy has its own stream, so enabling one does not shift another.
    std::mt19937_64 rng(options.seed * 0x9E3779B97F4A7C15ull + 1442695040888963407ull * (k + 1));
    int made = 0, attempts = 0;
    if (strategy == Strategy::kRandom) {
      const std::vector<SurfacePoint> pool = surface.sample(quota * n, rng);
      for (int c = 0; c < quota; ++c) {
        CandidateSet set;
        set.strategy = strategy;
        set.n = n;
        for (int i = 0; i < n; ++i) set.points[i] = pool[c * n + i];
        out.push_back(set);
        ++made;
      }
      attempts = quota;
    } else {
      const int max_attempts = 20 * quota + 100;
      const bool symmetric = strategy == Strategy::kSymmetric;
      while (made < quota && attempts < max_attempts && !(symmetric && levels.empty())) {
        ++attempts;
        const double t =
            symmetric ? levels[std::min(levels.size() - 1, static_cast<size_t>(uniform01(rng) * levels.size()))]
                      : along_lo + (along_hi - along_lo) * (0.2 + 0.6 * uniform01(rng));
        const Vector3d a = a0 + t * u;
        CandidateSet set;
        set.strategy = strategy;
        set.n = n;
        bool ok = true;
        if (strategy == Strategy::kAntipodal) {
          Vector3d d = random_unit(rng);
          if (perpendicular_only) d = (d - d.dot(u) * u).normalized();
          const auto p = outermost(a, d), q = outermost(a, -d);
          if (!p || !q) {
            ++stats->ray_missed;
            continue;
          }
          const Vector3d pq = (q->p_OS - p->p_OS).normalized();
          const bool in_cones = std::acos(std::clamp(-p->normal_O.dot(pq), -1.0, 1.0)) <= cone &&
                                std::acos(std::clamp(q->normal_O.dot(pq), -1.0, 1.0)) <= cone;
          if (!in_cones) {
            ++stats->antipodal_outside_cone;
            continue;
          }
          set.points[0] = *p;
          set.points[1] = *q;
        } else {
          const double theta0 = 2.0 * kPi * uniform01(rng);
          for (int i = 0; i < n && ok; ++i) {
            const double th = theta0 + 2.0 * kPi * i / n;
            const auto hit = outermost(a, std::cos(th) * e1 + std::sin(th) * e2);
            if (!hit) {
              ++stats->ray_missed;
              ok = false;
            } else {
              set.points[i] = *hit;
            }
          }
        }
        if (!ok) continue;
        out.push_back(set);
        ++made;
      }
    }
    stats->made[k] += made;
    stats->attempts[k] += attempts;
  }
  return out;
}

}  // namespace grasp

// Reachability of a fingertip placement: the hand's capsules and palm against the
// object, as exact segment-to-triangle and cylinder-to-triangle tests on the
// Surface's face tree (one spatial index per mesh: grasp/surface/surface.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "grasp/common/geometry.hpp"
#include "grasp/reach/hand.hpp"

namespace grasp {

struct Reachability::Impl {
  std::unique_ptr<Surface> owned;  // when built from a mesh
  const Surface* surface{nullptr};
};

namespace {

Eigen::Vector3d unit(const Eigen::Vector3d& v, const char* what) {
  const double n = v.norm();
  if (!std::isfinite(n) || n < 1e-12)
    throw std::invalid_argument(std::string("Reachability: ") + what +
                                " must be a finite non-zero vector");
  return v / n;
}

struct Finger {
  Eigen::Vector3d tip, base;  // tip- and base-sphere centres
};

Finger place(const FingerPlacement& f, const HandModel& h) {
  const Eigen::Vector3d n = unit(f.normal_O, "normal_O");
  const Eigen::Vector3d a = unit(f.approach_O, "approach_O");
  if (!f.p_OC.allFinite()) throw std::invalid_argument("Reachability: p_OC must be finite");
  Finger g;
  g.tip = f.p_OC + (h.finger_radius + h.clearance) * n;
  g.base = g.tip + h.finger_length * a;
  return g;
}

}  // namespace

Reachability::Reachability(const TriangleMesh& mesh, const HandModel& hand)
    : impl_(std::make_unique<Impl>()), hand_(hand) {
  validate_hand(hand, "hand '" + hand.name + "'");
  if (mesh.triangles.empty())
    throw std::invalid_argument("Reachability: the mesh has no triangles");
  for (const auto& v : mesh.vertices)
    if (!v.allFinite())
      throw std::invalid_argument("Reachability: the mesh has a non-finite vertex");
  impl_->owned = std::make_unique<Surface>(mesh);  // checks the vertex indices
  impl_->surface = impl_->owned.get();
}

Reachability::Reachability(const Surface& surface, const HandModel& hand)
    : impl_(std::make_unique<Impl>()), hand_(hand) {
  validate_hand(hand, "hand '" + hand.name + "'");
  impl_->surface = &surface;
}

Reachability::~Reachability() = default;

Rejection Reachability::check(const FingerPlacement* fingers, int n,
                              const Eigen::Vector3d& palm_axis_O) const {
  const HandModel& h = hand_;
  if (fingers == nullptr) throw std::invalid_argument("Reachability::check: fingers is null");
  if (n < h.min_fingers || n > h.max_fingers)
    throw std::invalid_argument(
        "Reachability::check: hand '" + h.name + "' takes " + std::to_string(h.min_fingers) + ".." +
        std::to_string(h.max_fingers) + " fingers, got " + std::to_string(n));
  // (1) Span.
  const double ap2 = h.aperture * h.aperture;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((fingers[i].p_OC - fingers[j].p_OC).squaredNorm() > ap2) return Rejection::kOutOfSpan;

  std::array<Finger, 5> g;  // n <= max_fingers <= 5
  for (int i = 0; i < n; ++i) g[i] = place(fingers[i], h);
  const Eigen::Vector3d palm_axis =
      h.has_palm ? unit(palm_axis_O, "palm_axis_O") : Eigen::Vector3d::UnitZ();

  // (2) Each finger vs the object, the likeliest to hit first: the one whose
  // approach leans furthest from its normal, towards the surface (the order changes
  // only how soon a rejection is found, never which).
  const Surface& surface = *impl_->surface;
  std::array<int, 5> order{0, 1, 2, 3, 4};
  std::array<double, 5> lean{};
  for (int i = 0; i < n; ++i)
    lean[i] = fingers[i].approach_O.dot(fingers[i].normal_O) / fingers[i].approach_O.norm() /
              fingers[i].normal_O.norm();
  for (int k = 1; k < n; ++k)  // insertion sort: n <= 5
    for (int j = k; j > 0 && lean[order[j]] < lean[order[j - 1]]; --j)
      std::swap(order[j], order[j - 1]);
  for (int k = 0; k < n; ++k) {
    const int i = order[k];
    if (surface.capsule_hits(g[i].tip, g[i].base, h.finger_radius))
      return Rejection::kFingerHitsObject;
  }

  // (3) Finger pairs: capsules of equal radius r meet iff their axes come closer than 2r.
  const double d2 = 4.0 * h.finger_radius * h.finger_radius;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (segment_segment_distance_sq(g[i].tip, g[i].base, g[j].tip, g[j].base) < d2)
        return Rejection::kFingersCollide;

  // (4) Palm vs the object: its cylinder against the triangles, else wholly inside.
  if (h.has_palm) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i) centroid += fingers[i].p_OC;
    centroid /= n;
    Cylinder palm;
    palm.centre_O = centroid + h.palm_offset * palm_axis;
    palm.axis_O = palm_axis;
    palm.radius = h.palm_radius;
    palm.half_height = 0.5 * h.palm_thickness;
    if (surface.cylinder_hits(palm) || surface.contains(palm.centre_O))
      return Rejection::kPalmHitsObject;
  }
  return Rejection::kNone;
}

double Reachability::finger_clearance(const FingerPlacement* fingers, int n) const {
  if (fingers == nullptr || n < 1)
    throw std::invalid_argument("Reachability::finger_clearance: needs at least one finger");
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const Finger g = place(fingers[i], hand_);
    best = std::min(best, impl_->surface->segment_distance(g.tip, g.base) - hand_.finger_radius);
  }
  return std::max(0.0, best);
}

}  // namespace grasp

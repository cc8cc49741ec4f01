// Reachability of a fingertip placement: hand capsules and palm vs the object (FCL
// 0.7). This is the only file that includes FCL.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <Eigen/Geometry>

#include "grasp/common/frames.hpp"
#include "grasp/common/geometry.hpp"
#include "grasp/common/parallel.hpp"
#include "grasp/reach/hand.hpp"

namespace grasp {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

struct Reachability::Impl {
  // The object's triangles in spatially compact chunks, one BVH each, so that
  // the (slow, O(n log n)) OBBRSS fitting of a large mesh runs on several threads.
  std::vector<std::unique_ptr<Bvh>> bvhs;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  Eigen::AlignedBox3d box_O;  // of the vertices the triangles use [m]
  fcl::Capsuled finger{0.008, 0.08};
  fcl::Cylinderd palm{0.04, 0.01};
};

namespace {

Eigen::Vector3d unit(const Eigen::Vector3d& v, const char* what) {
  const double n = v.norm();
  if (!std::isfinite(n) || n < 1e-12)
    throw std::invalid_argument(std::string("Reachability: ") + what +
                                " must be a finite non-zero vector");
  return v / n;
}

/// The FCL pose X_OS of a shape whose local z axis is the unit vector z_O and whose
/// centre is p_OS (capsules and cylinders are symmetric about z, so the x axis is
/// any of frame_with_z's).
fcl::Transform3d pose_along(const Eigen::Vector3d& z_O, const Eigen::Vector3d& p_OS) {
  fcl::Transform3d X_OS = fcl::Transform3d::Identity();
  X_OS.linear() = frame_with_z(z_O);
  X_OS.translation() = p_OS;
  return X_OS;
}

/// Squared distance between segments [p0,p1] and [q0,q1] (Ericson, RTCD 5.1.9).
double segment_distance_sq(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                           const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s, t;
  if (a <= 1e-300 && e <= 1e-300) return r.squaredNorm();
  if (a <= 1e-300) {
    s = 0.0;
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-300) {
      t = 0.0;
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-300 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p0 + s * d1) - (q0 + t * d2)).squaredNorm();
}

struct Finger {
  Eigen::Vector3d tip, base, axis;  // tip- and base-sphere centres, unit axis
};

Finger place(const FingerPlacement& f, const HandModel& h) {
  const Eigen::Vector3d n = unit(f.normal_O, "normal_O");
  const Eigen::Vector3d a = unit(f.approach_O, "approach_O");
  if (!f.p_OC.allFinite()) throw std::invalid_argument("Reachability: p_OC must be finite");
  Finger g;
  g.tip = f.p_OC + (h.finger_radius + h.clearance) * n;
  g.base = g.tip + h.finger_length * a;
  g.axis = a;
  return g;
}

fcl::Transform3d capsule_pose(const Finger& g, const HandModel& h) {
  return pose_along(g.axis, g.tip + 0.5 * h.finger_length * g.axis);
}

}  // namespace

Reachability::Reachability(const TriangleMesh& mesh, const HandModel& hand, int build_threads)
    : impl_(std::make_unique<Impl>()), hand_(hand) {
  validate_hand(hand, "hand '" + hand.name + "'");
  if (mesh.triangles.empty())
    throw std::invalid_argument("Reachability: the mesh has no triangles");
  const int nv = static_cast<int>(mesh.vertices.size());
  for (const auto& v : mesh.vertices)
    if (!v.allFinite())
      throw std::invalid_argument("Reachability: the mesh has a non-finite vertex");
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    for (int k : t)
      if (k < 0 || k >= nv)
        throw std::invalid_argument("Reachability: triangle vertex index " + std::to_string(k) +
                                    " is out of range (" + std::to_string(nv) + " vertices)");
    tris.emplace_back(t[0], t[1], t[2]);
  }
  Impl& m = *impl_;
  m.vertices = mesh.vertices;
  m.triangles = mesh.triangles;
  m.box_O = bounding_box(mesh.vertices, mesh.triangles);
  // Chunks: halves by the triangles' centroids along the longest box axis.
  const int chunks = tris.size() > 20000 ? 2 : 1;
  std::vector<std::vector<fcl::Triangle>> parts(chunks);
  if (chunks == 1) {
    parts[0] = std::move(tris);
  } else {
    int axis = 0;
    m.box_O.sizes().maxCoeff(&axis);
    auto key = [&](const fcl::Triangle& t) {
      return mesh.vertices[t[0]](axis) + mesh.vertices[t[1]](axis) + mesh.vertices[t[2]](axis);
    };
    const auto mid = tris.begin() + static_cast<std::ptrdiff_t>(tris.size() / 2);
    std::nth_element(
        tris.begin(), mid, tris.end(),
        [&](const fcl::Triangle& a, const fcl::Triangle& b) { return key(a) < key(b); });
    parts[0].assign(tris.begin(), mid);
    parts[1].assign(mid, tris.end());
  }
  m.bvhs.resize(chunks);
  std::vector<char> built(chunks, 0);  // not vector<bool>: its bits would race
  auto build = [&](std::size_t c) {
    auto bvh = std::make_unique<Bvh>();
    if (bvh->beginModel(static_cast<int>(parts[c].size()), nv) == fcl::BVH_OK &&
        bvh->addSubModel(mesh.vertices, parts[c]) == fcl::BVH_OK &&
        bvh->endModel() == fcl::BVH_OK) {
      bvh->computeLocalAABB();
      m.bvhs[c] = std::move(bvh);
      built[c] = 1;
    }
  };
  parallel_for(static_cast<std::size_t>(chunks), build_threads == 1 ? 1 : 2, build);
  for (int c = 0; c < chunks; ++c)
    if (!built[c]) throw std::invalid_argument("Reachability: FCL could not build the mesh's BVH");
  m.finger = fcl::Capsuled(hand.finger_radius, hand.finger_length);
  m.finger.computeLocalAABB();
  m.palm = fcl::Cylinderd(hand.palm_radius, hand.palm_thickness);
  m.palm.computeLocalAABB();
}

Reachability::~Reachability() = default;

namespace {

bool hits(const fcl::CollisionGeometryd& shape, const fcl::Transform3d& tf,
          const std::vector<std::unique_ptr<Bvh>>& bvhs) {
  for (const auto& bvh : bvhs) {
    fcl::CollisionRequestd request;  // one contact, no contact data: a boolean query
    fcl::CollisionResultd result;
    if (fcl::collide(&shape, tf, bvh.get(), fcl::Transform3d::Identity(), request, result) > 0)
      return true;
  }
  return false;
}

}  // namespace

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

  // (2) Each finger vs the object.
  for (int i = 0; i < n; ++i)
    if (hits(impl_->finger, capsule_pose(g[i], h), impl_->bvhs))
      return Rejection::kFingerHitsObject;

  // (3) Finger pairs: capsules of equal radius r meet iff their axes come closer than 2r.
  const double d2 = 4.0 * h.finger_radius * h.finger_radius;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (segment_distance_sq(g[i].tip, g[i].base, g[j].tip, g[j].base) < d2)
        return Rejection::kFingersCollide;

  // (4) Palm vs the object: the surface (FCL), else the palm wholly inside the solid.
  if (h.has_palm) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i) centroid += fingers[i].p_OC;
    centroid /= n;
    const Eigen::Vector3d centre = centroid + h.palm_offset * palm_axis;
    if (hits(impl_->palm, pose_along(palm_axis, centre), impl_->bvhs))
      return Rejection::kPalmHitsObject;
    const Impl& m = *impl_;
    if (winding_inside(m.vertices, m.triangles, m.box_O, centre)) return Rejection::kPalmHitsObject;
  }
  return Rejection::kNone;
}

double Reachability::finger_clearance(const FingerPlacement* fingers, int n) const {
  if (fingers == nullptr || n < 1)
    throw std::invalid_argument("Reachability::finger_clearance: needs at least one finger");
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const Finger g = place(fingers[i], hand_);
    for (const auto& bvh : impl_->bvhs) {
      fcl::DistanceRequestd request;
      fcl::DistanceResultd result;
      const double d = fcl::distance(&impl_->finger, capsule_pose(g, hand_), bvh.get(),
                                     fcl::Transform3d::Identity(), request, result);
      // FCL reports -1 (or 0) for a shape that penetrates a mesh: clamp to 0.
      best = std::min(best, std::max(0.0, d));
    }
  }
  return best;
}

}  // namespace grasp

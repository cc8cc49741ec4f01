// The kinematic hand's links against the object and each other, with FCL: see
// grasp/reach/hand_collision.hpp. FCL is used in this file only (and in tests).

#include "grasp/reach/hand_collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

namespace grasp {

namespace {

using Eigen::Isometry3d;
using Eigen::VectorXd;
using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<Bvh> bvh_of(const TriangleMesh& mesh) {
  auto bvh = std::make_shared<Bvh>();
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
  bvh->beginModel(static_cast<int>(tris.size()), static_cast<int>(mesh.vertices.size()));
  bvh->addSubModel(mesh.vertices, tris);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

struct Shape {
  int link{-1};
  Isometry3d X_LS{Isometry3d::Identity()};
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
};

std::shared_ptr<fcl::CollisionGeometryd> geometry_of(const LinkShape& s) {
  std::shared_ptr<fcl::CollisionGeometryd> g;
  switch (s.kind) {
    case LinkShape::Kind::kBox:
      g = std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
      break;
    case LinkShape::Kind::kSphere:
      g = std::make_shared<fcl::Sphered>(s.radius);
      break;
    case LinkShape::Kind::kCylinder:
      g = std::make_shared<fcl::Cylinderd>(s.radius, s.length);
      break;
    case LinkShape::Kind::kMesh:
      g = bvh_of(*s.mesh);
      break;
  }
  g->computeLocalAABB();
  return g;
}

}  // namespace

struct HandCollision::Impl {
  const KinematicHand* hand{nullptr};
  std::shared_ptr<Bvh> object;
  std::vector<Shape> shapes;

  bool hits_object(const Shape& s, const Isometry3d& X_OS) const {
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    return fcl::collide(s.geometry.get(), X_OS, object.get(), Isometry3d::Identity(), request,
                        result) > 0;
  }
  int first_hit(const HandPostureO& p) const {
    std::vector<Isometry3d> X_RL;
    forward_kinematics(*hand, p.q, &X_RL);
    for (const Shape& s : shapes)
      if (hits_object(s, p.X_OR * X_RL[s.link] * s.X_LS)) return s.link;
    return -1;
  }
};

HandCollision::HandCollision(const TriangleMesh& object, const KinematicHand& hand)
    : impl_(std::make_unique<Impl>()) {
  impl_->hand = &hand;
  impl_->object = bvh_of(object);
  for (size_t l = 0; l < hand.links.size(); ++l)
    for (const LinkShape& s : hand.links[l].shapes)
      impl_->shapes.push_back({static_cast<int>(l), s.X_LS, geometry_of(s)});
  // Fingertips first: they are the likeliest to touch.
  std::stable_sort(impl_->shapes.begin(), impl_->shapes.end(), [&](const Shape& a, const Shape& b) {
    return hand.links[a.link].finger > hand.links[b.link].finger;
  });
}

HandCollision::~HandCollision() = default;

int HandCollision::link_hitting_object(const HandPostureO& posture) const {
  return impl_->first_hit(posture);
}

bool HandCollision::fingers_collide(const HandPostureO& p) const {
  const KinematicHand& hand = *impl_->hand;
  std::vector<Isometry3d> X_RL;
  forward_kinematics(hand, p.q, &X_RL);
  const std::vector<Shape>& shapes = impl_->shapes;
  for (size_t a = 0; a < shapes.size(); ++a)
    for (size_t b = a + 1; b < shapes.size(); ++b) {
      const int fa = hand.links[shapes[a].link].finger, fb = hand.links[shapes[b].link].finger;
      if (fa < 0 || fb < 0 || fa == fb) continue;
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      if (fcl::collide(shapes[a].geometry.get(), p.X_OR * X_RL[shapes[a].link] * shapes[a].X_LS,
                       shapes[b].geometry.get(), p.X_OR * X_RL[shapes[b].link] * shapes[b].X_LS,
                       request, result) > 0)
        return true;
    }
  return false;
}

double HandCollision::object_distance(const HandPostureO& p) const {
  std::vector<Isometry3d> X_RL;
  forward_kinematics(*impl_->hand, p.q, &X_RL);
  double best = std::numeric_limits<double>::infinity();
  for (const Shape& s : impl_->shapes) {
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(s.geometry.get(), p.X_OR * X_RL[s.link] * s.X_LS, impl_->object.get(),
                  Isometry3d::Identity(), request, result);
    best = std::min(best, std::max(0.0, result.min_distance));
  }
  return best;
}

namespace {

// The largest fingertip displacement between two postures at the same palm pose.
double tip_travel(const KinematicHand& hand, const VectorXd& a, const VectorXd& b) {
  std::vector<Isometry3d> Xa, Xb;
  forward_kinematics(hand, a, &Xa);
  forward_kinematics(hand, b, &Xb);
  double d = 0.0;
  for (size_t f = 0; f < hand.fingers.size(); ++f) {
    const KinematicFinger& finger = hand.fingers[f];
    d = std::max(d, (Xa[finger.tip_link] * finger.tip.center_L -
                     Xb[finger.tip_link] * finger.tip.center_L).norm());
  }
  return d;
}

}  // namespace

Rejection HandCollision::check_grasp(const HandPostureO& grasp, const VectorXd& q_pregrasp,
                                   const Eigen::Vector3d& approach_O, double distance, double step,
                                   int* link) const {
  int hit = -1;
  const auto done = [&](Rejection h) {
    if (link) *link = hit;
    return h;
  };
  if (fingers_collide(grasp)) return done(Rejection::kFingersCollide);
  if ((hit = impl_->first_hit(grasp)) >= 0) return done(Rejection::kLinkHitsObject);
  HandPostureO p{grasp.X_OR, q_pregrasp};
  p.X_OR.translation() -= distance * approach_O;
  if ((hit = impl_->first_hit(p)) >= 0) return done(Rejection::kPregraspHitsObject);
  const int moves = std::max(1, static_cast<int>(std::ceil(distance / step)));
  for (int k = 1; k <= moves; ++k) {
    p.X_OR.translation() = grasp.X_OR.translation() - distance * (1.0 - double(k) / moves) * approach_O;
    if ((hit = impl_->first_hit(p)) >= 0) return done(Rejection::kApproachHitsObject);
  }
  const int closes =
      std::max(1, static_cast<int>(std::ceil(tip_travel(*impl_->hand, q_pregrasp, grasp.q) / step)));
  for (int k = 1; k < closes; ++k) {
    p.q = q_pregrasp + (grasp.q - q_pregrasp) * (double(k) / closes);
    if ((hit = impl_->first_hit(p)) >= 0) return done(Rejection::kClosingHitsObject);
  }
  return done(Rejection::kNone);
}

}  // namespace grasp

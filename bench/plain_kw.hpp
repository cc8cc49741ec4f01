#pragma once
// The baseline for the solver's speed: Kumar & Waldron's Method I with the centroid
// interaction (F_iI = s |p_i - O|), written the plain, textbook way with Eigen's
// fixed-size types: normalised directions, the body frame as a rotation matrix, a
// 2x2 inverse, run-time loops over the contacts. It computes what the library's fast
// path gives a caller: every force, the interaction scale, and tan(phi) against the
// predicted and the true normals. No heap, no shortcuts, no tuning.
// bench/solve_bench.cpp checks that it agrees with the library before timing it.

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "grasp/solve/force_distribution.hpp"

namespace grasp::bench {

struct PlainAnswer {
  bool feasible{false};
  double scale{0.0};
  std::array<Eigen::Vector3d, kMaxContacts> force;
  std::array<double, kMaxContacts> tan_phi_predicted{}, tan_phi_actual{};
};

inline void plain_kumar_waldron(const Contact* contacts, int n, const Wrench& load,
                                PlainAnswer* out) {
  using Eigen::Matrix2d;
  using Eigen::Matrix3d;
  using Eigen::Vector2d;
  using Eigen::Vector3d;
  // The centroid, the load about it, and its wrench axis.
  Vector3d O = Vector3d::Zero();
  for (int i = 0; i < n; ++i) O += contacts[i].p_OC;
  O /= n;
  const Vector3d F = load.force_O;
  const Vector3d M = load.moment_about(O);
  const double f = F.norm();
  const Vector3d u = F / f;
  const double c = u.dot(M);
  const Vector3d axis_point = F.cross(M) / (f * f);  // relative to O

  // The body frame B: Z_B along the axis.
  const Vector3d X = u.unitOrthogonal();
  const Vector3d Y = u.cross(X);
  Matrix3d R;
  R.col(0) = X;
  R.col(1) = Y;
  R.col(2) = u;
  const Vector3d a_B = R.transpose() * axis_point;

  // Contacts in B, and the planar second moments.
  std::array<Vector3d, kMaxContacts> q;
  Matrix2d S = Matrix2d::Zero();
  for (int i = 0; i < n; ++i) {
    q[i] = R.transpose() * (contacts[i].p_OC - O);
    const Vector2d xy = q[i].head<2>();
    S += xy * xy.transpose();
  }
  const double nI = S.trace();

  // Method I: planar forces k (-y_i, x_i) carry the axial moment (eq. 4); the axial
  // forces f/n + (x_i, y_i) w carry the force and the remaining moments (eq. 8).
  const double k = c / nI;
  Vector2d g(a_B.x() * f, a_B.y() * f);
  for (int i = 0; i < n; ++i) {
    g.x() -= q[i].z() * k * q[i].y();
    g.y() += q[i].z() * k * q[i].x();
  }
  Vector2d w;
  if (n == 2) {
    w = S.jacobiSvd(Eigen::ComputeFullU | Eigen::ComputeFullV).solve(g);  // S is singular
  } else {
    w = S.inverse() * g;
  }
  std::array<Vector3d, kMaxContacts> Feq;
  for (int i = 0; i < n; ++i)
    Feq[i] = Vector3d(-k * q[i].y(), k * q[i].x(), f / n + q[i].head<2>().dot(w));

  // Interaction forces along e_i (eq. 13-20): the least scale that puts every
  // finger inside its cone, F_iI = s d_i >= along_i + tang_i / mu_i.
  double s = 0.0;
  std::array<double, kMaxContacts> along, tang, d;
  for (int i = 0; i < n; ++i) {
    d[i] = q[i].norm();
    const Vector3d e = q[i] / d[i];
    along[i] = Feq[i].dot(e);
    tang[i] = (Feq[i] - along[i] * e).norm();
    s = std::max(s, (along[i] + tang[i] / contacts[i].mu) / d[i]);
  }

  // Back in O, with the friction ratios.
  for (int i = 0; i < n; ++i) {
    const Vector3d e = q[i] / d[i];
    const Vector3d F_i = R * (Feq[i] - s * d[i] * e);
    out->force[i] = F_i;
    const double normal = s * d[i] - along[i];
    out->tan_phi_predicted[i] = normal > 0.0 ? tang[i] / normal : std::nan("");
    if (contacts[i].has_normal()) {
      const double Fn = -F_i.dot(contacts[i].normal_O);
      const double Ft = (F_i + Fn * contacts[i].normal_O).norm();
      out->tan_phi_actual[i] = Fn > 0.0 ? Ft / Fn : std::nan("");
    } else {
      out->tan_phi_actual[i] = std::nan("");
    }
  }
  out->scale = s;
  out->feasible = std::isfinite(s);
}

}  // namespace grasp::bench

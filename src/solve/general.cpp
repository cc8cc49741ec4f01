// The general force-distribution path: every Method, Interaction and degenerate
// grasp (paper sections 2.2-2.3), in the order of the paper: the grasp in its body
// frame B, the equilibrating forces (Method I eq. 2-8, Method II eq. 9-12), the
// interaction forces (eq. 13-20), the forces back in O, and the equilibrium check.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "grasp/common/frames.hpp"
#include "grasp/solve/optimal.hpp"
#include "solve/solver_internal.hpp"

namespace grasp::detail {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// Small fixed-capacity matrices: the slow paths stay on the stack.
using MatX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 5, 2 * kMaxContacts>;
using VecX = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2 * kMaxContacts, 1>;
using VecB = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 5, 1>;

// Minimum-norm solution of A x = b through a complete orthogonal decomposition.
VecX min_norm_solve(const MatX& A, const VecB& b) {
  // The threshold must be set before the decomposition is computed.
  Eigen::CompleteOrthogonalDecomposition<MatX> cod(A.rows(), A.cols());
  cod.setThreshold(1e-12);
  cod.compute(A);
  return cod.solve(b);
}

// Tangential magnitude of v about the unit vector e, given a = v.e.
double tangential_part(const Vector3d& v, double a) {
  return std::sqrt(std::max(v.squaredNorm() - a * a, 0.0));
}

// Scales the positive direction v so every finger meets eq. 20: F_iI = s v_i >= req_i.
double scale_to_meet(const double* v, const double* req, int n) {
  double s = 0.0;
  for (int i = 0; i < n; ++i) s = std::max(s, req[i] / v[i]);
  return s;
}

// The kPaper variant for n > 4: F_1I = 1, the others the minimum-norm solution of
// eq. 16. Returns false when that vector has a non-positive entry.
bool paper_direction(const Vector3d* e, int n, double* v) {
  MatX E(3, n - 1);
  for (int i = 1; i < n; ++i) E.col(i - 1) = e[i];
  VecB rhs = -e[0];
  const VecX rest = min_norm_solve(E, rhs);
  if ((E * rest - rhs).norm() > 1e-9) return false;
  v[0] = 1.0;
  for (int i = 1; i < n; ++i) {
    if (!(rest(i - 1) > 0.0)) return false;
    v[i] = rest(i - 1);
  }
  return true;
}

// The kCombinatorial variant: fix every (n - k)-subset at its minimum, solve the
// other k by elimination, keep the valid solution with the smallest maximum.
bool combinatorial_interaction(const Vector3d* e, const double* req, int n, double* F_I) {
  Eigen::Matrix3d EEt = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) EEt += e[i] * e[i].transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(EEt, Eigen::EigenvaluesOnly);
  const double top = eig.eigenvalues().maxCoeff();
  int k = 0;
  for (int j = 0; j < 3; ++j) k += eig.eigenvalues()(j) > 1e-10 * top;
  const int free_count = k;       // solved by elimination
  const int fixed_count = n - k;  // set to their minimum
  if (fixed_count < 1) return false;
  // The min-max is often attained by several vertices; break ties by the smaller
  // total squeeze so the answer does not depend on the order of the contacts.
  double best = std::numeric_limits<double>::infinity();
  double best_total = std::numeric_limits<double>::infinity();
  std::array<double, kMaxContacts> trial{};
  // Enumerate subsets of size fixed_count with a bit mask (n <= kMaxContacts = 16).
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    if (__builtin_popcount(mask) != fixed_count) continue;
    Vector3d rhs = Vector3d::Zero();
    MatX E(3, free_count);
    int col = 0;
    std::array<int, 3> free_index{};
    for (int i = 0; i < n; ++i) {
      if (mask & (1u << i)) {
        trial[i] = req[i];
        rhs -= req[i] * e[i];
      } else {
        free_index[col] = i;
        E.col(col++) = e[i];
      }
    }
    VecB b = rhs;
    const VecX x = min_norm_solve(E, b);
    if ((E * x - b).norm() > 1e-9 * (1.0 + b.norm())) continue;  // not solvable exactly
    bool valid = true;
    double largest = 0.0;
    for (int j = 0; j < free_count; ++j) {
      const int i = free_index[j];
      trial[i] = x(j);
      if (x(j) < req[i] - 1e-12 * (1.0 + std::abs(req[i]))) valid = false;
    }
    if (!valid) continue;
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
      largest = std::max(largest, trial[i]);
      total += trial[i];
    }
    const double tie = 1e-12 * largest;
    if (largest < best - tie || (largest <= best + tie && total < best_total - tie)) {
      best = std::min(best, largest);
      best_total = total;
      std::copy(trial.begin(), trial.begin() + n, F_I);
    }
  }
  return std::isfinite(best);
}

Infeasibility classify_failure(const Vector3d* q_B, int n) {
  if (n == 2) return Infeasibility::kTwoContactMoment;
  // Collinear: every offset from the centroid parallel to the largest one.
  int far = 0;
  for (int i = 1; i < n; ++i)
    if (q_B[i].squaredNorm() > q_B[far].squaredNorm()) far = i;
  const Vector3d dir = q_B[far].normalized();
  for (int i = 0; i < n; ++i)
    if (q_B[i].cross(dir).norm() > 1e-9 * q_B[far].norm()) return Infeasibility::kNotEquilibrated;
  return Infeasibility::kCollinearContacts;
}

using Vectors = std::array<Vector3d, kMaxContacts>;
using Scalars = std::array<double, kMaxContacts>;

// The grasp seen from its contact centroid O, in the body frame B whose Z_B runs
// along the load's wrench axis (NOTES.md: "The wrench axis").
struct BodyGrasp {
  int n{0};
  Vector3d centroid_O{Vector3d::Zero()};              // O [m]
  double L2{0.0};                                     // sum of |p_i - O|^2 [m^2]
  double L{0.0};                                      // RMS distance of the contacts from O [m]
  Vector3d F_O{Vector3d::Zero()};                     // load force [N]
  Vector3d M_O{Vector3d::Zero()};                     // load moment about O [N m]
  double fnorm{0.0};                                  // |F| [N]
  double mnorm{0.0};                                  // |M about O| [N m]
  double f{0.0};                                      // force along Z_B [N]
  double c{0.0};                                      // moment along Z_B [N m]
  Eigen::Matrix3d R_OB{Eigen::Matrix3d::Identity()};  // columns X_B, Y_B, Z_B
  double x_s{0.0}, y_s{0.0};  // where the axis meets the X_B-Y_B plane through O [m]
  Vectors q_B{};              // p_i - O, in B [m]
  // Second moments of the q_B [m^2], and nI = Sxx + Syy.
  double Sxx{0}, Syy{0}, Sxy{0}, Sxz{0}, Syz{0}, Szz{0}, nI{0};
};

// The load about the centroid and its axis: Z_B along the axis, or along the couple
// for a pure couple (the axis then runs through O). Sets g's load fields and the axis.
void load_axis(const Wrench& load, BodyGrasp* g, Vector3d* u, Vector3d* a_C, WrenchAxis* axis) {
  const Vector3d& O = g->centroid_O;
  g->F_O = load.force_O;
  g->M_O = load.moment_about(O);
  const Vector3d& F = g->F_O;
  const Vector3d& M_C = g->M_O;
  g->fnorm = F.norm();
  g->mnorm = M_C.norm();
  const double fnorm = g->fnorm, mnorm = g->mnorm;
  *u = Vector3d(0.0, 0.0, 1.0);
  *a_C = Vector3d::Zero();  // axis point nearest O, relative to O
  g->f = 0.0;
  g->c = 0.0;
  if (fnorm > 0.0 && fnorm * g->L > kPureCoupleRatio * mnorm) {
    *u = F / fnorm;
    g->f = fnorm;
    g->c = u->dot(M_C);
    *a_C = F.cross(M_C) / (fnorm * fnorm);
    *axis = wrench_axis(load);
  } else if (mnorm > 0.0) {
    // Pure couple: Z_B along the couple, the axis through the centroid.
    *u = M_C / mnorm;
    g->c = mnorm;
    axis->kind = WrenchKind::kPureCouple;
    axis->direction_O = *u;
    axis->p_OA = O;
    axis->pitch = std::numeric_limits<double>::infinity();
  } else {
    *axis = WrenchAxis{};  // zero load: everything zero below
  }
}

// The grasp in its body frame; fills d's n, centroid, axis, f, c, R_OB and p_BA_xy.
BodyGrasp body_grasp(const Contact* contacts, int n, const Wrench& load, ForceDistribution* d) {
  BodyGrasp g;
  g.n = n;
  Vector3d O = Vector3d::Zero();
  for (int i = 0; i < n; ++i) O += contacts[i].p_OC;
  O /= n;
  g.centroid_O = O;
  double L2 = 0.0;
  for (int i = 0; i < n; ++i) L2 += (contacts[i].p_OC - O).squaredNorm();
  g.L2 = L2;
  g.L = std::sqrt(L2 / n);

  Vector3d u, a_C;
  load_axis(load, &g, &u, &a_C, &d->axis);
  const Eigen::Matrix3d R = frame_with_z(u);
  g.R_OB = R;
  g.x_s = R.col(0).dot(a_C);
  g.y_s = R.col(1).dot(a_C);

  double Sxx = 0, Syy = 0, Sxy = 0, Sxz = 0, Syz = 0, Szz = 0;
  for (int i = 0; i < n; ++i) {
    Vector3d& q = g.q_B[i];
    q = R.transpose() * (contacts[i].p_OC - O);
    Sxx += q.x() * q.x();
    Syy += q.y() * q.y();
    Sxy += q.x() * q.y();
    Sxz += q.x() * q.z();
    Syz += q.y() * q.z();
    Szz += q.z() * q.z();
  }
  g.Sxx = Sxx;
  g.Syy = Syy;
  g.Sxy = Sxy;
  g.Sxz = Sxz;
  g.Syz = Syz;
  g.Szz = Szz;
  g.nI = Sxx + Syy;

  d->n = n;
  d->centroid_O = O;
  d->f = g.f;
  d->c = g.c;
  d->R_OB = R;
  d->p_BA_xy = Vector2d(g.x_s, g.y_s);
  return g;
}

// Method II's planar forces, eq. 9-12, for contacts off the X_B-Y_B plane: the
// closed form, or for collinear contacts the pseudo-inverse of eq. 9 itself.
void method_ii_planar_forces(const BodyGrasp& g, Vectors* Feq) {
  const int n = g.n;
  const Vectors& q = g.q_B;
  const double nI = g.nI, Szz = g.Szz, Syz = g.Syz, Sxz = g.Sxz, c = g.c;
  const double den = nI * Szz - Syz * Syz - Sxz * Sxz;  // >= 0 by Cauchy-Schwarz
  if (den > kDegenerate * nI * Szz) {
    const double l3 = c * Szz / den;
    const double l4 = Syz * l3 / Szz;
    const double l5 = -Sxz * l3 / Szz;
    for (int i = 0; i < n; ++i) {
      (*Feq)[i].x() = -q[i].y() * l3 + q[i].z() * l4;
      (*Feq)[i].y() = q[i].x() * l3 + q[i].z() * l5;
    }
    return;
  }
  MatX G = MatX::Zero(5, 2 * n);
  for (int i = 0; i < n; ++i) {
    G(0, 2 * i) = 1.0;
    G(1, 2 * i + 1) = 1.0;
    G(2, 2 * i) = -q[i].y();
    G(2, 2 * i + 1) = q[i].x();
    G(3, 2 * i) = q[i].z();
    G(4, 2 * i + 1) = q[i].z();
  }
  VecB w = VecB::Zero(5);
  w(2) = c;
  const VecX r = min_norm_solve(G, w);
  for (int i = 0; i < n; ++i) {
    (*Feq)[i].x() = r(2 * i);
    (*Feq)[i].y() = r(2 * i + 1);
  }
}

// The planar (X_B, Y_B) equilibrating forces. Method I, eq. 4, is also Method II's
// answer when all contacts lie in the X_B-Y_B plane, where eq. 9's last two rows
// vanish. nI = 0: contacts on the axis, c unresisted.
void planar_forces(const BodyGrasp& g, Method method, Vectors* Feq) {
  const double size2 = std::max(g.L2, 1e-300);
  if (method == Method::kII && g.Szz > kDegenerate * size2) {
    method_ii_planar_forces(g, Feq);
    return;
  }
  const double k = g.nI > kDegenerate * size2 ? g.c / g.nI : 0.0;
  for (int i = 0; i < g.n; ++i) {
    (*Feq)[i].x() = -k * g.q_B[i].y();
    (*Feq)[i].y() = k * g.q_B[i].x();
  }
}

// F_z, eq. 8, written in the basis (1, x, y) where the normal matrix is
// diag(n, S) because sum x = sum y = 0: F_iz = f/n + [x_i y_i] S^-1 g.
void axial_forces(const BodyGrasp& g, Vectors* Feq) {
  const int n = g.n;
  const Vectors& q = g.q_B;
  double zFx = 0.0, zFy = 0.0;
  for (int i = 0; i < n; ++i) {
    zFx += q[i].z() * (*Feq)[i].x();
    zFy += q[i].z() * (*Feq)[i].y();
  }
  const double gx = zFx + g.x_s * g.f;
  const double gy = zFy + g.y_s * g.f;
  const double det = g.Sxx * g.Syy - g.Sxy * g.Sxy;
  if (det > kDegenerate * g.nI * g.nI) {
    const double wx = (g.Syy * gx - g.Sxy * gy) / det;
    const double wy = (g.Sxx * gy - g.Sxy * gx) / det;
    for (int i = 0; i < n; ++i) (*Feq)[i].z() = g.f / n + q[i].x() * wx + q[i].y() * wy;
    return;
  }
  // The projected contacts are collinear (always so for n = 2): eq. 8's matrix
  // is rank-deficient; take its pseudo-inverse and let the residual judge.
  MatX A(3, n);
  for (int i = 0; i < n; ++i) A.col(i) << 1.0, q[i].x() - g.x_s, q[i].y() - g.y_s;
  VecB b(3);
  b << g.f, zFx, zFy;
  const VecX Fz = min_norm_solve(A, b);
  for (int i = 0; i < n; ++i) (*Feq)[i].z() = Fz(i);
}

// What eq. 20 asks of each finger along its interaction direction e_i.
struct InteractionNeeds {
  Vectors e_B{};            // e_i = q_i / |q_i|, in B
  Scalars dist{};           // |q_i| [m]
  Scalars along{};          // Feq_i . e_i [N] (= F_iz cos(eta_i) for Method I)
  Scalars tang{};           // Feq_i's part across e_i [N]
  Scalars req{};            // eq. 20's minimum F_iI [N]
  bool at_centroid{false};  // some contact at O: e_i undefined
};

InteractionNeeds interaction_needs(const BodyGrasp& g, const Contact* contacts,
                                   const Vectors& Feq) {
  InteractionNeeds need;
  for (int i = 0; i < g.n; ++i) {
    need.dist[i] = g.q_B[i].norm();
    if (!(need.dist[i] > 1e-9 * g.L)) need.at_centroid = true;
    need.e_B[i] = g.q_B[i] / need.dist[i];
    need.along[i] = Feq[i].dot(need.e_B[i]);
    need.tang[i] = tangential_part(Feq[i], need.along[i]);
    need.req[i] = std::max(need.tang[i] / contacts[i].mu + need.along[i], 0.0);
  }
  return need;
}

// The searching interaction variants (section 2.3, and the LP); false when the
// variant finds nothing, and the centroid rule then applies. *scale is set only by
// kPaper.
bool search_interaction(const InteractionNeeds& need, int n, Interaction interaction, Scalars* F_I,
                        double* scale) {
  switch (interaction) {
    case Interaction::kPaper: {
      std::array<double, kMaxContacts> v;
      if (!paper_direction(need.e_B.data(), n, v.data())) return false;
      *scale = scale_to_meet(v.data(), need.req.data(), n);
      for (int i = 0; i < n; ++i) (*F_I)[i] = *scale * v[i];
      return true;
    }
    case Interaction::kCombinatorial:
      return combinatorial_interaction(need.e_B.data(), need.req.data(), n, F_I->data());
    case Interaction::kLp:
      return min_max_interaction_lp(need.e_B.data(), need.req.data(), n, F_I->data());
    case Interaction::kCentroid:
      return false;
  }
  return false;
}

// The interaction magnitudes F_iI; sets d's scale and interaction_used.
// F_iI = s d_i always solves eq. 16 because sum (p_i - O) = 0; for n = 2, 3 and
// non-coplanar n = 4 it spans the solution space (NOTES.md). The searches are
// needed only where there is more freedom: n > 4, or a coplanar n = 4 grip.
void interaction_forces(const InteractionNeeds& need, int n, Interaction interaction, Scalars* F_I,
                        ForceDistribution* d) {
  d->scale = kNaN;
  Interaction used = interaction;
  bool done = need.at_centroid;
  if (need.at_centroid) std::fill(F_I->begin(), F_I->begin() + n, 0.0);
  const bool search = n > 4 || (n == 4 && interaction == Interaction::kCombinatorial) ||
                      interaction == Interaction::kLp;
  if (!done && search) {
    done = search_interaction(need, n, interaction, F_I, &d->scale);
    if (!done) used = Interaction::kCentroid;
  }
  if (!done) {
    d->scale = scale_to_meet(need.dist.data(), need.req.data(), n);
    for (int i = 0; i < n; ++i) (*F_I)[i] = d->scale * need.dist[i];
  }
  d->interaction_used = used;
}

// Contact i's forces back in O, and its friction angles (eq. 17-19).
void assemble_contact(const BodyGrasp& g, const InteractionNeeds& need, const Vectors& Feq,
                      const Scalars& F_I, const Contact& ci, int i, ContactForces* out_i) {
  const Eigen::Matrix3d& R = g.R_OB;
  out_i->mu = ci.mu;
  out_i->interaction_magnitude = F_I[i];
  out_i->equilibrating_force_O = R * Feq[i];
  out_i->interaction_force_O =
      need.at_centroid ? Vector3d::Zero() : Vector3d(-F_I[i] * (R * need.e_B[i]));
  out_i->force_O = out_i->equilibrating_force_O + out_i->interaction_force_O;
  out_i->normal_force_predicted = F_I[i] - need.along[i];
  out_i->tan_phi_predicted =
      need.at_centroid ? kNaN : friction_ratio(need.tang[i], out_i->normal_force_predicted);
  out_i->has_normal = ci.has_normal();
  if (out_i->has_normal) {
    const Vector3d& nrm = ci.normal_O;
    const double Fn_out = out_i->force_O.dot(nrm);
    out_i->normal_force_actual = -Fn_out;
    out_i->tan_phi_actual = friction_ratio(tangential_part(out_i->force_O, Fn_out), -Fn_out);
    out_i->slips = !(out_i->tan_phi_actual <= ci.mu * (1.0 + kSlipMargin));
  } else {
    out_i->normal_force_actual = kNaN;
    out_i->tan_phi_actual = kNaN;
    out_i->slips = false;
  }
}

// Equilibrium check: never hand back a silent least-squares answer. Sets the
// residuals, feasible and reason.
double largest_force(const ForceDistribution& d, int n) {
  double m = 0.0;
  for (int i = 0; i < n; ++i) m = std::max(m, d.contacts[i].force_O.norm());
  return m;
}

void judge_equilibrium(const BodyGrasp& g, const Contact* contacts, bool at_centroid,
                       double tolerance, ForceDistribution* d) {
  const int n = g.n;
  Vector3d sumF = Vector3d::Zero(), sumM = Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    sumF += d->contacts[i].force_O;
    sumM += (contacts[i].p_OC - g.centroid_O).cross(d->contacts[i].force_O);
  }
  d->residual_force = (sumF - g.F_O).norm();
  d->residual_moment = (sumM - g.M_O).norm();
  // Backward error: against the load and the forces themselves, so that a large
  // squeeze on a near-degenerate grip is judged by its own rounding, not the load's.
  const double Lsafe = std::max(g.L, 1e-300);
  double force_sum = 0.0;
  for (int i = 0; i < n; ++i) force_sum += d->contacts[i].force_O.norm();
  const double scale = g.fnorm + g.mnorm / Lsafe + force_sum;
  d->residual_relative =
      scale > 0.0 ? (d->residual_force + d->residual_moment / Lsafe) / scale : 0.0;
  if (at_centroid) {
    d->feasible = false;
    d->reason = Infeasibility::kContactAtCentroid;
  } else if (!(d->residual_relative <= tolerance)) {
    d->feasible = false;
    d->reason = classify_failure(g.q_B.data(), n);
  } else if (largest_force(*d, n) > kMaxForceRatio * (g.fnorm + g.mnorm / Lsafe)) {
    d->feasible = false;
    d->reason = Infeasibility::kNearSingular;
  } else {
    d->feasible = true;
    d->reason = Infeasibility::kNone;
  }
}

}  // namespace

void solve_general(const Contact* contacts, int n, const Wrench& load, const SolveOptions& options,
                   ForceDistribution* out) {
  const BodyGrasp g = body_grasp(contacts, n, load, out);
  Vectors Feq;  // equilibrating forces, in B [N]
  planar_forces(g, options.method, &Feq);
  axial_forces(g, &Feq);
  const InteractionNeeds need = interaction_needs(g, contacts, Feq);
  Scalars F_I;
  interaction_forces(need, n, options.interaction, &F_I, out);
  for (int i = 0; i < n; ++i)
    assemble_contact(g, need, Feq, F_I, contacts[i], i, &out->contacts[i]);
  judge_equilibrium(g, contacts, need.at_centroid, options.feasibility_tolerance, out);
}

}  // namespace grasp::detail

#include "grasp/solve/force_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include <Eigen/Dense>

#include "grasp/common/frames.hpp"
#include "grasp/solve/optimal.hpp"

namespace grasp {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// Relative thresholds for degenerate geometry, against the grasp's own size.
constexpr double kDegenerate = 1e-12;
// A finger counts as slipping only past this relative margin above mu, so that a
// finger the scaling put exactly on its cone (eq. 20) does not flip on rounding.
constexpr double kSlipMargin = 1e-9;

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

// tan(phi) from tangential and normal components; NaN when the finger would pull.
double friction_ratio(double tangential, double normal) {
  if (normal > 0.0) return tangential / normal;
  if (normal == 0.0 && tangential == 0.0) return 0.0;  // no force at all
  return kNaN;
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
  const int free_count = k;            // solved by elimination
  const int fixed_count = n - k;       // set to their minimum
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

}  // namespace

const char* describe(Infeasibility reason) {
  switch (reason) {
    case Infeasibility::kNone:
      return "feasible";
    case Infeasibility::kTwoContactMoment:
      return "two point contacts cannot resist the load's moment about the line joining them";
    case Infeasibility::kCollinearContacts:
      return "the contacts are collinear: no moment about their common line can be resisted";
    case Infeasibility::kContactAtCentroid:
      return "a contact lies at the contact centroid, so its interaction direction is undefined";
    case Infeasibility::kNotEquilibrated:
      return "the contacts cannot balance the load";
  }
  return "unknown";
}

const char* to_string(Method m) { return m == Method::kI ? "I" : "II"; }

const char* to_string(Interaction i) {
  switch (i) {
    case Interaction::kPaper:
      return "paper";
    case Interaction::kCombinatorial:
      return "combinatorial";
    case Interaction::kLp:
      return "lp";
    case Interaction::kCentroid:
      return "centroid";
  }
  return "unknown";
}

double ForceDistribution::max_normal_force_predicted() const {
  double m = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) m = std::max(m, contacts[i].normal_force_predicted);
  return m;
}

double ForceDistribution::max_normal_force_actual() const {
  double m = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    if (!contacts[i].has_normal) return kNaN;
    m = std::max(m, contacts[i].normal_force_actual);
  }
  return m;
}

std::ostream& operator<<(std::ostream& os, const ForceDistribution& d) {
  os << "ForceDistribution{feasible=" << d.feasible << ", reason=\"" << describe(d.reason)
     << "\", n=" << d.n << ", centroid=[" << d.centroid_O.transpose() << "], scale=" << d.scale
     << ", residual_relative=" << d.residual_relative << "\n";
  for (int i = 0; i < d.n; ++i) {
    const ContactForces& c = d.contacts[i];
    os << "  [" << i << "] F=[" << c.force_O.transpose() << "] Feq=["
       << c.equilibrating_force_O.transpose() << "] FI=[" << c.interaction_force_O.transpose()
       << "] tan_pred=" << c.tan_phi_predicted << " tan_act=" << c.tan_phi_actual << "\n";
  }
  return os << "}";
}

namespace {

// Friction angle against the true unit normal n: one sqrt, one division.
inline void actual_friction(const Contact& c, double Fx, double Fy, double Fz,
                            ContactForces* out) {
  const double nx = c.normal_O.x(), ny = c.normal_O.y(), nz = c.normal_O.z();
  const double Fn = -(Fx * nx + Fy * ny + Fz * nz);  // inward component
  const double tang = std::sqrt(std::max(Fx * Fx + Fy * Fy + Fz * Fz - Fn * Fn, 0.0));
  out->normal_force_actual = Fn;
  out->tan_phi_actual = friction_ratio(tang, Fn);
  out->slips = !(out->tan_phi_actual <= c.mu * (1.0 + kSlipMargin));
}

// The fast path: Method I, interaction F_iI = s d_i, a non-degenerate grasp.
// Plain scalar arithmetic close to the paper's operation count (section 2.3):
// two square roots and one division per contact for the forces, plus one more
// of each for the friction angle against a true normal. Returns false, having
// written nothing the general path relies on, when the grasp is degenerate.
// N is the contact count as a compile-time constant: the loops unroll into
// straight-line code, which for n = 3 halves the time of the run-time-n loops.
template <int N>
bool solve_fast(const Contact* contacts, const Wrench& load, double tolerance,
                ForceDistribution* out) {
  constexpr int n = N;
  ForceDistribution& d = *out;
  const double inv_n = 1.0 / n;
  double Ox = 0, Oy = 0, Oz = 0;
  for (int i = 0; i < n; ++i) {
    Ox += contacts[i].p_OC.x();
    Oy += contacts[i].p_OC.y();
    Oz += contacts[i].p_OC.z();
  }
  Ox *= inv_n;
  Oy *= inv_n;
  Oz *= inv_n;
  const double Fx = load.force_O.x(), Fy = load.force_O.y(), Fz = load.force_O.z();
  // Moment about the centroid: (P - O) x F + C.
  const double Px = load.p_OP.x() - Ox, Py = load.p_OP.y() - Oy, Pz = load.p_OP.z() - Oz;
  const double Mx = Py * Fz - Pz * Fy + load.couple_O.x();
  const double My = Pz * Fx - Px * Fz + load.couple_O.y();
  const double Mz = Px * Fy - Py * Fx + load.couple_O.z();
  const double f2 = Fx * Fx + Fy * Fy + Fz * Fz;
  const double m2 = Mx * Mx + My * My + Mz * Mz;

  // Contact offsets r_i = p_i - O, and the grasp size.
  double rx[N], ry[N], rz[N];
  double L2 = 0;
  for (int i = 0; i < n; ++i) {
    rx[i] = contacts[i].p_OC.x() - Ox;
    ry[i] = contacts[i].p_OC.y() - Oy;
    rz[i] = contacts[i].p_OC.z() - Oz;
    L2 += rx[i] * rx[i] + ry[i] * ry[i] + rz[i] * rz[i];
  }
  // A force negligible against the couple is a pure couple: leave it to the general path.
  if (!(f2 * L2 * inv_n > 1e-24 * m2) || !(L2 > 0)) return false;
  const double f = std::sqrt(f2);
  const double inv_f = 1.0 / f;
  const double ux = Fx * inv_f, uy = Fy * inv_f, uz = Fz * inv_f;
  const double c = ux * Mx + uy * My + uz * Mz;
  // Axis point nearest O, relative to O: F x M / f^2.
  const double inv_f2 = inv_f * inv_f;
  const double ax = (Fy * Mz - Fz * My) * inv_f2;
  const double ay = (Fz * Mx - Fx * Mz) * inv_f2;
  const double az = (Fx * My - Fy * Mx) * inv_f2;
  // Body frame (Duff et al.), columns X_B, Y_B, Z_B = u.
  const double sign = std::copysign(1.0, uz);
  const double fa = -1.0 / (sign + uz);
  const double fb = ux * uy * fa;
  const double Xx = 1.0 + sign * ux * ux * fa, Xy = sign * fb, Xz = -sign * ux;
  const double Yx = fb, Yy = sign + uy * uy * fa, Yz = -uy;
  const double xs = Xx * ax + Xy * ay + Xz * az;
  const double ys = Yx * ax + Yy * ay + Yz * az;

  double x[N], y[N], z[N];
  double Sxx = 0, Syy = 0, Sxy = 0;
  for (int i = 0; i < n; ++i) {
    x[i] = Xx * rx[i] + Xy * ry[i] + Xz * rz[i];
    y[i] = Yx * rx[i] + Yy * ry[i] + Yz * rz[i];
    z[i] = ux * rx[i] + uy * ry[i] + uz * rz[i];
    Sxx += x[i] * x[i];
    Syy += y[i] * y[i];
    Sxy += x[i] * y[i];
  }
  const double nI = Sxx + Syy;
  if (!(nI > kDegenerate * L2)) return false;  // contacts on the axis
  const double det = Sxx * Syy - Sxy * Sxy;
  if (N > 2 && !(det > kDegenerate * nI * nI)) return false;  // projected contacts collinear

  // Method I planar forces (eq. 4), then F_z (eq. 8) in the basis (1, x, y).
  const double k = c / nI;
  double zFx = 0, zFy = 0;
  for (int i = 0; i < n; ++i) {
    zFx -= z[i] * k * y[i];
    zFy += z[i] * k * x[i];
  }
  const double gx = zFx + xs * f, gy = zFy + ys * f;
  double wx, wy;
  if constexpr (N == 2) {
    // S has rank one (x_2 = -x_1, y_2 = -y_1): eq. 8 is over-determined and its
    // least-squares answer is F_iz = f/2 + [x_i y_i] (x_1 g_x + y_1 g_y) / nI^2 * 2.
    // Whether it balances the load is for the residual below to say.
    const double w = 2.0 * (x[0] * gx + y[0] * gy) / (nI * nI);
    wx = w * x[0];
    wy = w * y[0];
  } else {
    wx = (Syy * gx - Sxy * gy) / det;
    wy = (Sxx * gy - Sxy * gx) / det;
  }
  const double fz_mean = f * inv_n;

  // Interaction (eq. 15-20) without normalising e_i: with d_i^2 = |q_i|^2,
  // A_i = along_i d_i = F_iz z_i (the planar part is perpendicular to the offset)
  // and T_i = tang_i d_i, eq. 20's s = max_i (T_i / mu_i + A_i) / d_i^2 and
  // tan(phi_i) = T_i / (s d_i^2 - A_i): one square root and two divisions a finger.
  double Fzb[N], A[N], T[N], D2[N];
  double s = 0;
  const double min_d2 = 1e-18 * L2 * inv_n;
  bool at_centroid = false;
  for (int i = 0; i < n; ++i) {
    const double planar_d2 = x[i] * x[i] + y[i] * y[i];
    const double d2 = planar_d2 + z[i] * z[i];
    at_centroid |= !(d2 > min_d2);
    D2[i] = d2;
    Fzb[i] = fz_mean + x[i] * wx + y[i] * wy;
    A[i] = Fzb[i] * z[i];
    const double Feq2 = k * k * planar_d2 + Fzb[i] * Fzb[i];
    T[i] = std::sqrt(std::max(d2 * Feq2 - A[i] * A[i], 0.0));
    const double mu = contacts[i].mu;
    s = std::max(s, std::max(T[i] + mu * A[i], 0.0) / (mu * d2));
  }
  if (at_centroid) return false;

  // Assemble in O: Feq = R (Fx_B, Fy_B, Fz_B); interaction -s d_i e_i = -s r_i.
  double sFx = 0, sFy = 0, sFz = 0, sMx = 0, sMy = 0, sMz = 0;
  for (int i = 0; i < n; ++i) {
    const double bx = -k * y[i], by = k * x[i], bz = Fzb[i];
    const double qx = Xx * bx + Yx * by + ux * bz;
    const double qy = Xy * bx + Yy * by + uy * bz;
    const double qz = Xz * bx + Yz * by + uz * bz;
    const double Ix = -s * rx[i], Iy = -s * ry[i], Iz = -s * rz[i];
    const double Gx = qx + Ix, Gy = qy + Iy, Gz = qz + Iz;
    ContactForces& ci = d.contacts[i];
    ci.equilibrating_force_O = Vector3d(qx, qy, qz);
    ci.interaction_force_O = Vector3d(Ix, Iy, Iz);
    ci.force_O = Vector3d(Gx, Gy, Gz);
    const double dist = std::sqrt(D2[i]);
    ci.interaction_magnitude = s * dist;
    const double normal_scaled = s * D2[i] - A[i];  // normal force times d_i
    ci.normal_force_predicted = normal_scaled / dist;
    ci.tan_phi_predicted = friction_ratio(T[i], normal_scaled);
    ci.mu = contacts[i].mu;
    ci.has_normal = contacts[i].has_normal();
    if (ci.has_normal) {
      actual_friction(contacts[i], Gx, Gy, Gz, &ci);
    } else {
      ci.normal_force_actual = kNaN;
      ci.tan_phi_actual = kNaN;
      ci.slips = false;
    }
    sFx += Gx;
    sFy += Gy;
    sFz += Gz;
    sMx += ry[i] * Gz - rz[i] * Gy;
    sMy += rz[i] * Gx - rx[i] * Gz;
    sMz += rx[i] * Gy - ry[i] * Gx;
  }

  d.n = n;
  d.centroid_O = Vector3d(Ox, Oy, Oz);
  d.axis.kind = WrenchKind::kScrew;
  d.axis.direction_O = Vector3d(ux, uy, uz);
  // Nearest the origin, not O: shift by O's component across the axis.
  const double Ou = Ox * ux + Oy * uy + Oz * uz;
  d.axis.p_OA = Vector3d(Ox + ax - Ou * ux, Oy + ay - Ou * uy, Oz + az - Ou * uz);
  d.axis.pitch = c * inv_f;
  d.R_OB << Xx, Yx, ux, Xy, Yy, uy, Xz, Yz, uz;
  d.f = f;
  d.c = c;
  d.p_BA_xy = Vector2d(xs, ys);
  d.scale = s;
  d.interaction_used = Interaction::kPaper;
  // Equilibrium holds by construction here; the residual is measured all the same.
  const double L = std::sqrt(L2 * inv_n);
  d.residual_force = std::sqrt((sFx - Fx) * (sFx - Fx) + (sFy - Fy) * (sFy - Fy) +
                               (sFz - Fz) * (sFz - Fz));
  d.residual_moment = std::sqrt((sMx - Mx) * (sMx - Mx) + (sMy - My) * (sMy - My) +
                                (sMz - Mz) * (sMz - Mz));
  // The squeeze s L n stands in for sum |F_i| (= s sum d_i plus the smaller
  // equilibrating part), which the general path measures exactly.
  const double scale = f + std::sqrt(m2) / L + s * L * n;
  d.residual_relative = (d.residual_force + d.residual_moment / L) / scale;
  // Two contacts and a load with a moment about their line: the general path
  // recomputes and explains.
  if (N == 2 && !(d.residual_relative <= tolerance)) return false;
  d.feasible = true;
  d.reason = Infeasibility::kNone;
  return true;
}

// Dispatches to the unrolled fast path for n = 2..8; false when it does not apply.
bool solve_fast_dispatch(const Contact* contacts, int n, const Wrench& load,
                         double tolerance, ForceDistribution* out) {
  switch (n) {
    case 2: return solve_fast<2>(contacts, load, tolerance, out);
    case 3: return solve_fast<3>(contacts, load, tolerance, out);
    case 4: return solve_fast<4>(contacts, load, tolerance, out);
    case 5: return solve_fast<5>(contacts, load, tolerance, out);
    case 6: return solve_fast<6>(contacts, load, tolerance, out);
    case 7: return solve_fast<7>(contacts, load, tolerance, out);
    case 8: return solve_fast<8>(contacts, load, tolerance, out);
    default: return false;
  }
}

void solve_general(const Contact* contacts, int n, const Wrench& load,
                   const SolveOptions& options, ForceDistribution* out) {
  ForceDistribution& d = *out;
  d.n = n;

  // Centroid and size of the grasp.
  Vector3d O = Vector3d::Zero();
  for (int i = 0; i < n; ++i) O += contacts[i].p_OC;
  O /= n;
  d.centroid_O = O;
  double L2 = 0.0;
  for (int i = 0; i < n; ++i) L2 += (contacts[i].p_OC - O).squaredNorm();
  const double L = std::sqrt(L2 / n);

  // The load about the centroid and its wrench axis (NOTES.md: "The wrench axis").
  const Vector3d F = load.force_O;
  const Vector3d M_C = load.moment_about(O);
  const double fnorm = F.norm();
  const double mnorm = M_C.norm();
  Vector3d u(0.0, 0.0, 1.0);
  Vector3d a_C = Vector3d::Zero();  // axis point nearest O, relative to O
  double f = 0.0, c = 0.0;
  if (fnorm > 0.0 && fnorm * L > kDegenerate * mnorm) {
    u = F / fnorm;
    f = fnorm;
    c = u.dot(M_C);
    a_C = F.cross(M_C) / (fnorm * fnorm);
    d.axis = wrench_axis(load);
  } else if (mnorm > 0.0) {
    // Pure couple: Z_B along the couple, the axis through the centroid.
    u = M_C / mnorm;
    c = mnorm;
    d.axis.kind = WrenchKind::kPureCouple;
    d.axis.direction_O = u;
    d.axis.p_OA = O;
    d.axis.pitch = std::numeric_limits<double>::infinity();
  } else {
    d.axis = WrenchAxis{};  // zero load: everything zero below
  }
  d.f = f;
  d.c = c;
  const Eigen::Matrix3d R = frame_with_z(u);
  d.R_OB = R;
  const double x_s = R.col(0).dot(a_C);
  const double y_s = R.col(1).dot(a_C);
  d.p_BA_xy = Vector2d(x_s, y_s);

  std::array<Vector3d, kMaxContacts> q;  // contact positions in B, relative to O
  double Sxx = 0, Syy = 0, Sxy = 0, Sxz = 0, Syz = 0, Szz = 0;
  for (int i = 0; i < n; ++i) {
    q[i] = R.transpose() * (contacts[i].p_OC - O);
    Sxx += q[i].x() * q[i].x();
    Syy += q[i].y() * q[i].y();
    Sxy += q[i].x() * q[i].y();
    Sxz += q[i].x() * q[i].z();
    Syz += q[i].y() * q[i].z();
    Szz += q[i].z() * q[i].z();
  }
  const double nI = Sxx + Syy;
  const double size2 = std::max(L2, 1e-300);

  // Equilibrating forces, in B.
  std::array<Vector3d, kMaxContacts> Feq;
  bool planar_done = false;
  if (options.method == Method::kII && Szz > kDegenerate * size2) {
    const double den = nI * Szz - Syz * Syz - Sxz * Sxz;  // >= 0 by Cauchy-Schwarz
    if (den > kDegenerate * nI * Szz) {
      const double l3 = c * Szz / den;
      const double l4 = Syz * l3 / Szz;
      const double l5 = -Sxz * l3 / Szz;
      for (int i = 0; i < n; ++i) {
        Feq[i].x() = -q[i].y() * l3 + q[i].z() * l4;
        Feq[i].y() = q[i].x() * l3 + q[i].z() * l5;
      }
    } else {
      // Collinear contacts: the pseudo-inverse of eq. 9 itself.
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
        Feq[i].x() = r(2 * i);
        Feq[i].y() = r(2 * i + 1);
      }
    }
    planar_done = true;
  }
  if (!planar_done) {
    // Method I, eq. 4 (and Method II when all contacts lie in the X_B-Y_B plane,
    // where eq. 9's last two rows vanish). nI = 0: contacts on the axis, c unresisted.
    const double k = nI > kDegenerate * size2 ? c / nI : 0.0;
    for (int i = 0; i < n; ++i) {
      Feq[i].x() = -k * q[i].y();
      Feq[i].y() = k * q[i].x();
    }
  }

  // F_z, eq. 8, written in the basis (1, x, y) where the normal matrix is
  // diag(n, S) because sum x = sum y = 0: F_iz = f/n + [x_i y_i] S^-1 g.
  double zFx = 0.0, zFy = 0.0;
  for (int i = 0; i < n; ++i) {
    zFx += q[i].z() * Feq[i].x();
    zFy += q[i].z() * Feq[i].y();
  }
  const double gx = zFx + x_s * f;
  const double gy = zFy + y_s * f;
  const double det = Sxx * Syy - Sxy * Sxy;
  if (det > kDegenerate * nI * nI) {
    const double wx = (Syy * gx - Sxy * gy) / det;
    const double wy = (Sxx * gy - Sxy * gx) / det;
    for (int i = 0; i < n; ++i) Feq[i].z() = f / n + q[i].x() * wx + q[i].y() * wy;
  } else {
    // The projected contacts are collinear (always so for n = 2): eq. 8's matrix
    // is rank-deficient; take its pseudo-inverse and let the residual judge.
    MatX A(3, n);
    for (int i = 0; i < n; ++i) A.col(i) << 1.0, q[i].x() - x_s, q[i].y() - y_s;
    VecB b(3);
    b << f, zFx, zFy;
    const VecX Fz = min_norm_solve(A, b);
    for (int i = 0; i < n; ++i) Feq[i].z() = Fz(i);
  }

  // Interaction forces (section 2.3): directions e_i, and eq. 20's minimum F_iI.
  std::array<Vector3d, kMaxContacts> e;
  std::array<double, kMaxContacts> dist, along, tang, req, F_I;
  bool at_centroid = false;
  for (int i = 0; i < n; ++i) {
    dist[i] = q[i].norm();
    if (!(dist[i] > 1e-9 * L)) at_centroid = true;
    e[i] = q[i] / dist[i];
    along[i] = Feq[i].dot(e[i]);  // = F_iz cos(eta_i) for Method I
    tang[i] = tangential_part(Feq[i], along[i]);
    req[i] = std::max(tang[i] / contacts[i].mu + along[i], 0.0);
  }

  // F_iI = s d_i always solves eq. 16 because sum (p_i - O) = 0; for n = 2, 3 and
  // non-coplanar n = 4 it spans the solution space (NOTES.md). The searches are
  // needed only where there is more freedom: n > 4, or a coplanar n = 4 grip.
  d.scale = kNaN;
  Interaction used = options.interaction;
  bool done = at_centroid;
  if (at_centroid) std::fill(F_I.begin(), F_I.begin() + n, 0.0);
  const bool search = n > 4 || (n == 4 && options.interaction == Interaction::kCombinatorial) ||
                      options.interaction == Interaction::kLp;
  if (!done && search) {
    switch (options.interaction) {
      case Interaction::kPaper: {
        std::array<double, kMaxContacts> v;
        if (paper_direction(e.data(), n, v.data())) {
          d.scale = scale_to_meet(v.data(), req.data(), n);
          for (int i = 0; i < n; ++i) F_I[i] = d.scale * v[i];
          done = true;
        }
        break;
      }
      case Interaction::kCombinatorial:
        done = combinatorial_interaction(e.data(), req.data(), n, F_I.data());
        break;
      case Interaction::kLp:
        done = min_max_interaction_lp(e.data(), req.data(), n, F_I.data());
        break;
      case Interaction::kCentroid:
        break;
    }
    if (!done) used = Interaction::kCentroid;
  }
  if (!done) {
    d.scale = scale_to_meet(dist.data(), req.data(), n);
    for (int i = 0; i < n; ++i) F_I[i] = d.scale * dist[i];
  }
  d.interaction_used = used;

  // Assemble per contact, back in O, and the friction angles (eq. 17-19).
  Vector3d sumF = Vector3d::Zero(), sumM = Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    ContactForces& out_i = d.contacts[i];
    const Contact& ci = contacts[i];
    out_i.mu = ci.mu;
    out_i.interaction_magnitude = F_I[i];
    out_i.equilibrating_force_O = R * Feq[i];
    out_i.interaction_force_O = at_centroid ? Vector3d::Zero() : Vector3d(-F_I[i] * (R * e[i]));
    out_i.force_O = out_i.equilibrating_force_O + out_i.interaction_force_O;
    out_i.normal_force_predicted = F_I[i] - along[i];
    out_i.tan_phi_predicted =
        at_centroid ? kNaN : friction_ratio(tang[i], out_i.normal_force_predicted);
    out_i.has_normal = ci.has_normal();
    if (out_i.has_normal) {
      const Vector3d& nrm = ci.normal_O;
      const double Fn_out = out_i.force_O.dot(nrm);
      out_i.normal_force_actual = -Fn_out;
      out_i.tan_phi_actual = friction_ratio(tangential_part(out_i.force_O, Fn_out), -Fn_out);
      out_i.slips = !(out_i.tan_phi_actual <= ci.mu * (1.0 + kSlipMargin));
    } else {
      out_i.normal_force_actual = kNaN;
      out_i.tan_phi_actual = kNaN;
      out_i.slips = false;
    }
    sumF += out_i.force_O;
    sumM += (ci.p_OC - O).cross(out_i.force_O);
  }

  // Equilibrium check: never hand back a silent least-squares answer.
  d.residual_force = (sumF - F).norm();
  d.residual_moment = (sumM - M_C).norm();
  // Backward error: against the load and the forces themselves, so that a large
  // squeeze on a near-degenerate grip is judged by its own rounding, not the load's.
  const double Lsafe = std::max(L, 1e-300);
  double force_sum = 0.0;
  for (int i = 0; i < n; ++i) force_sum += d.contacts[i].force_O.norm();
  const double scale = fnorm + mnorm / Lsafe + force_sum;
  d.residual_relative =
      scale > 0.0 ? (d.residual_force + d.residual_moment / Lsafe) / scale : 0.0;
  if (at_centroid) {
    d.feasible = false;
    d.reason = Infeasibility::kContactAtCentroid;
  } else if (!(d.residual_relative <= options.feasibility_tolerance)) {
    d.feasible = false;
    d.reason = classify_failure(q.data(), n);
  } else {
    d.feasible = true;
    d.reason = Infeasibility::kNone;
  }
}

}  // namespace

void solve_force_distribution(const Contact* contacts, int n, const Wrench& load,
                              const SolveOptions& options, ForceDistribution* out) {
  // The paper's own case (n <= 4, one interaction degree of freedom) and the
  // centroid rule take the scalar fast path; everything else the general one.
  const bool fast = options.method == Method::kI &&
                    (options.interaction == Interaction::kCentroid ||
                     (n <= 3 && options.interaction != Interaction::kLp) ||
                     (n == 4 && options.interaction == Interaction::kPaper));
  if (fast && solve_fast_dispatch(contacts, n, load, options.feasibility_tolerance, out)) {
    out->interaction_used = options.interaction;
    return;
  }
  solve_general(contacts, n, load, options, out);
}

ForceDistribution solve_force_distribution(const std::vector<Contact>& contacts,
                                           const Wrench& load, const SolveOptions& options) {
  const int n = static_cast<int>(contacts.size());
  validate_problem(contacts.data(), n, load);
  ForceDistribution d;
  solve_force_distribution(contacts.data(), n, load, options, &d);
  return d;
}

}  // namespace grasp

#include "grasp/solve/force_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include <Eigen/Core>

#include "solve/solver_internal.hpp"

namespace grasp {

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

using detail::friction_ratio;
using detail::kDegenerate;
using detail::kSlipMargin;
using Eigen::Vector2d;
using Eigen::Vector3d;

// Friction angle against the true unit normal n: one sqrt, one division.
inline void actual_friction(const Contact& c, double Fx, double Fy, double Fz, ContactForces* out) {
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
  d.residual_force =
      std::sqrt((sFx - Fx) * (sFx - Fx) + (sFy - Fy) * (sFy - Fy) + (sFz - Fz) * (sFz - Fz));
  d.residual_moment =
      std::sqrt((sMx - Mx) * (sMx - Mx) + (sMy - My) * (sMy - My) + (sMz - Mz) * (sMz - Mz));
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
bool solve_fast_dispatch(const Contact* contacts, int n, const Wrench& load, double tolerance,
                         ForceDistribution* out) {
  switch (n) {
    case 2:
      return solve_fast<2>(contacts, load, tolerance, out);
    case 3:
      return solve_fast<3>(contacts, load, tolerance, out);
    case 4:
      return solve_fast<4>(contacts, load, tolerance, out);
    case 5:
      return solve_fast<5>(contacts, load, tolerance, out);
    case 6:
      return solve_fast<6>(contacts, load, tolerance, out);
    case 7:
      return solve_fast<7>(contacts, load, tolerance, out);
    case 8:
      return solve_fast<8>(contacts, load, tolerance, out);
    default:
      return false;
  }
}

}  // namespace

void solve_force_distribution(const Contact* contacts, int n, const Wrench& load,
                              const SolveOptions& options, ForceDistribution* out) {
  // The paper's own case (n <= 4, one interaction degree of freedom) and the
  // centroid rule take the scalar fast path; everything else the general one.
  const bool fast =
      options.method == Method::kI && (options.interaction == Interaction::kCentroid ||
                                       (n <= 3 && options.interaction != Interaction::kLp) ||
                                       (n == 4 && options.interaction == Interaction::kPaper));
  if (fast && solve_fast_dispatch(contacts, n, load, options.feasibility_tolerance, out)) {
    out->interaction_used = options.interaction;
    return;
  }
  detail::solve_general(contacts, n, load, options, out);
}

ForceDistribution solve_force_distribution(const std::vector<Contact>& contacts, const Wrench& load,
                                           const SolveOptions& options) {
  const int n = static_cast<int>(contacts.size());
  validate_problem(contacts.data(), n, load);
  ForceDistribution d;
  solve_force_distribution(contacts.data(), n, load, options, &d);
  return d;
}

}  // namespace grasp

#include "grasp/force_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "grasp/optimal.hpp"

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
  Eigen::CompleteOrthogonalDecomposition<MatX> cod(A);
  cod.setThreshold(1e-12);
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

void validate_problem(const Contact* contacts, int n, const Wrench& load) {
  auto fail = [](const std::string& msg) { throw std::invalid_argument(msg); };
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
  check_finite(load.force_O, "load.force");
  check_finite(load.p_OP, "load.point");
  check_finite(load.couple_O, "load.couple");
  double extent = 0.0;
  for (int i = 0; i < n; ++i) extent = std::max(extent, contacts[i].p_OC.cwiseAbs().maxCoeff());
  for (int i = 0; i < n; ++i) {
    const std::string name = "contacts[" + std::to_string(i) + "]";
    check_finite(contacts[i].p_OC, name + ".position");
    if (contacts[i].has_normal()) {
      check_finite(contacts[i].normal_O, name + ".normal");
      if (contacts[i].normal_O.norm() < 1e-9)
        fail(name + ".normal: has zero length; give the outward unit surface normal or omit it");
    }
    const double mu = contacts[i].mu;
    if (!std::isfinite(mu) || mu <= 0.0)
      fail(name + ".mu: friction coefficient must be a finite number > 0, got " +
           std::to_string(mu));
    for (int j = 0; j < i; ++j) {
      if ((contacts[i].p_OC - contacts[j].p_OC).norm() <= 1e-12 * std::max(extent, 1e-300))
        fail(name + ".position: coincides with contacts[" + std::to_string(j) +
             "]; every contact must be a distinct point");
    }
  }
}

void solve_force_distribution(const Contact* contacts, int n, const Wrench& load,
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
      const Vector3d nrm = ci.normal_O.normalized();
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

ForceDistribution solve_force_distribution(const std::vector<Contact>& contacts,
                                           const Wrench& load, const SolveOptions& options) {
  const int n = static_cast<int>(contacts.size());
  validate_problem(contacts.data(), n, load);
  ForceDistribution d;
  solve_force_distribution(contacts.data(), n, load, options, &d);
  return d;
}

}  // namespace grasp

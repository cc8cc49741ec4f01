#include "grasp/solve/force_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include <Eigen/Core>

#include "solve/kw_core.hpp"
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
    case Infeasibility::kNearSingular:
      return "the grasp is nearly singular: a finger's force would exceed a million times the "
             "load; spread the contacts or change their normals";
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
using detail::kSlipMargin;
namespace kw = detail::kw;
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

// The contacts as the shared core reads them.
struct ContactsIn {
  const Contact* c;
  double px(int i) const { return c[i].p_OC.x(); }
  double py(int i) const { return c[i].p_OC.y(); }
  double pz(int i) const { return c[i].p_OC.z(); }
  double mu(int i) const { return c[i].mu; }
};

// The fast path: Method I, interaction F_iI = s d_i, a non-degenerate grasp, on the
// core the batched kernel shares (solve/kw_core.hpp), so the two agree bit for bit.
// Returns false, having written nothing the general path relies on, when the grasp
// is degenerate. N is the contact count as a compile-time constant: the loops unroll
// into straight-line code.
template <int N>
bool solve_fast(const Contact* contacts, const Wrench& load, const SolveOptions& options,
                ForceDistribution* out) {
  kw::Core<N> k;
  kw::solve_core<N>(ContactsIn{contacts}, load.force_O.x(), load.force_O.y(), load.force_O.z(),
                    load.p_OP.x(), load.p_OP.y(), load.p_OP.z(), load.couple_O.x(),
                    load.couple_O.y(), load.couple_O.z(), k);
  if (!k.ok) return false;
  ForceDistribution& d = *out;
  // Equilibrium holds by construction for n >= 3 up to rounding: the residual, which
  // then decides feasibility, and the other diagnostics only when asked for (the
  // planner's candidate screen does without), and for n = 2 always.
  const bool diagnostics = N == 2 || options.diagnostics;
  kw::Sums sums;
  double largest2 = 0.0;  // the largest |F_i|^2
  for (int i = 0; i < N; ++i) {
    const kw::Force g = kw::contact_force(k, i);
    largest2 = kw::max2(largest2, g.Gx * g.Gx + g.Gy * g.Gy + g.Gz * g.Gz);
    ContactForces& ci = d.contacts[i];
    ci.equilibrating_force_O = Vector3d(g.qx, g.qy, g.qz);
    ci.interaction_force_O = Vector3d(g.Ix, g.Iy, g.Iz);
    ci.force_O = Vector3d(g.Gx, g.Gy, g.Gz);
    const double normal_scaled = k.s * k.D2[i] - k.A[i];  // normal force times d_i
    ci.tan_phi_predicted = kw::tan_phi(k.T[i], normal_scaled);
    ci.mu = contacts[i].mu;
    ci.has_normal = contacts[i].has_normal();
    if (ci.has_normal) {
      actual_friction(contacts[i], g.Gx, g.Gy, g.Gz, &ci);
    } else {
      ci.normal_force_actual = kNaN;
      ci.tan_phi_actual = kNaN;
      ci.slips = false;
    }
    if (diagnostics) {
      const double dist = std::sqrt(k.D2[i]);
      ci.interaction_magnitude = k.s * dist;
      ci.normal_force_predicted = normal_scaled / dist;
      kw::accumulate(k, i, g, sums);
    } else {
      ci.interaction_magnitude = kNaN;
      ci.normal_force_predicted = kNaN;
    }
  }
  // A near-singular grasp: the general path recomputes and says so.
  if (!(largest2 <= kw::force_bound2(k))) return false;
  if (diagnostics) {
    const kw::Residual r = kw::residual(k, sums);
    // Two contacts and a load with a moment about their line, or a solution that
    // rounding has left off balance (contacts far from the origin, an ill-conditioned
    // grasp): the general path recomputes, judges by the same rule and explains.
    if (!(r.relative <= options.feasibility_tolerance)) return false;
    d.residual_force = r.force;
    d.residual_moment = r.moment;
    d.residual_relative = r.relative;
  } else {
    d.residual_force = d.residual_moment = d.residual_relative = kNaN;
  }

  d.n = N;
  d.centroid_O = Vector3d(k.Ox, k.Oy, k.Oz);
  d.axis.kind = WrenchKind::kScrew;
  d.axis.direction_O = Vector3d(k.ux, k.uy, k.uz);
  // Nearest the origin, not O: shift by O's component across the axis.
  const double Ou = k.Ox * k.ux + k.Oy * k.uy + k.Oz * k.uz;
  d.axis.p_OA = Vector3d(k.Ox + k.ax - Ou * k.ux, k.Oy + k.ay - Ou * k.uy, k.Oz + k.az - Ou * k.uz);
  d.axis.pitch = k.c * k.inv_f;
  d.R_OB << k.Xx, k.Yx, k.ux, k.Xy, k.Yy, k.uy, k.Xz, k.Yz, k.uz;
  d.f = k.f;
  d.c = k.c;
  d.p_BA_xy = Vector2d(k.xs, k.ys);
  d.scale = k.s;
  d.interaction_used = Interaction::kPaper;
  d.feasible = true;
  d.reason = Infeasibility::kNone;
  return true;
}

// Dispatches to the unrolled fast path for n = 2..8; false when it does not apply.
bool solve_fast_dispatch(const Contact* contacts, int n, const Wrench& load,
                         const SolveOptions& options, ForceDistribution* out) {
  switch (n) {
    case 2:
      return solve_fast<2>(contacts, load, options, out);
    case 3:
      return solve_fast<3>(contacts, load, options, out);
    case 4:
      return solve_fast<4>(contacts, load, options, out);
    case 5:
      return solve_fast<5>(contacts, load, options, out);
    case 6:
      return solve_fast<6>(contacts, load, options, out);
    case 7:
      return solve_fast<7>(contacts, load, options, out);
    case 8:
      return solve_fast<8>(contacts, load, options, out);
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
  if (fast && solve_fast_dispatch(contacts, n, load, options, out)) {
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

#include "grasp/solve/optimal.hpp"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "grasp/common/frames.hpp"
#include "grasp/common/math.hpp"
#include "solve/glpk_thread.hpp"

namespace grasp {
namespace {

/// Owns a glp_prob and deletes it on every exit path.
class LpGuard {
 public:
  LpGuard() : lp_((detail::glpk_thread_env(), glp_create_prob())) {}
  ~LpGuard() { glp_delete_prob(lp_); }
  LpGuard(const LpGuard&) = delete;
  LpGuard& operator=(const LpGuard&) = delete;
  glp_prob* get() const { return lp_; }

 private:
  glp_prob* lp_;
};

/// Coefficients below this magnitude are round-off (e.g. sin(pi) or the cross
/// product of nearly parallel vectors) and are dropped: left in, values like 1e-35
/// wreck GLPK's scaling and make feasible problems look infeasible. Every row is
/// normalised so that its genuine coefficients are of order one.
constexpr double kDropTolerance = 1e-13;

/// A sparse matrix in GLPK's 1-based triplet form (index 0 unused).
struct Triplets {
  std::vector<int> row{0};
  std::vector<int> col{0};
  std::vector<double> value{0.0};

  void add(int i, int j, double a) {
    if (std::abs(a) < kDropTolerance) return;
    row.push_back(i);
    col.push_back(j);
    value.push_back(a);
  }
  int size() const { return static_cast<int>(value.size()) - 1; }
};

/// Loads the matrix, runs the presolved primal simplex silently and reports
/// whether an optimum was found.
bool solve_silently(glp_prob* lp, Triplets* a) {
  glp_load_matrix(lp, a->size(), a->row.data(), a->col.data(), a->value.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_OFF;
  return glp_simplex(lp, &parm) == 0 && glp_get_status(lp) == GLP_OPT;
}

std::string contact_field(int i, const char* field) {
  return "contacts[" + std::to_string(i) + "]." + field;
}

bool all_finite(const Eigen::Vector3d& v) { return v.allFinite(); }

void validate_lp_problem(const Contact* contacts, int n, const Wrench& load,
                         const OptimalOptions& options) {
  if (options.pyramid_sides < 3) {
    throw std::invalid_argument("pyramid_sides must be >= 3, got " +
                                std::to_string(options.pyramid_sides));
  }
  if (n < 1 || contacts == nullptr) {
    throw std::invalid_argument("the LP solver needs at least one contact");
  }
  for (int i = 0; i < n; ++i) {
    const Contact& c = contacts[i];
    if (!c.has_normal()) {
      throw std::invalid_argument(contact_field(i, "normal") +
                                  " is required by the LP solver (the optimal baseline "
                                  "uses the true friction cones)");
    }
    if (!all_finite(c.normal_O) || c.normal_O.norm() == 0.0) {
      throw std::invalid_argument(contact_field(i, "normal") +
                                  " must be a finite, non-zero vector");
    }
    if (!all_finite(c.p_OC)) {
      throw std::invalid_argument(contact_field(i, "position") + " must be finite");
    }
    if (!(std::isfinite(c.mu) && c.mu > 0.0)) {
      throw std::invalid_argument(contact_field(i, "mu") + " must be finite and > 0");
    }
  }
  if (!all_finite(load.force_O)) throw std::invalid_argument("load.force must be finite");
  if (!all_finite(load.p_OP)) throw std::invalid_argument("load.point must be finite");
  if (!all_finite(load.couple_O)) throw std::invalid_argument("load.couple must be finite");
  if (!(std::isfinite(options.torsion) && options.torsion >= 0.0))
    throw std::invalid_argument("torsion must be finite and >= 0, got " +
                                std::to_string(options.torsion));
}

/// Geometry shared by both pyramid kinds.
struct Setup {
  int n{0};
  int m{0};
  Eigen::Vector3d centroid_O{Eigen::Vector3d::Zero()};
  double length_scale{1.0};  ///< RMS distance of the contacts from the centroid [m]
  double force_scale{0.0};   ///< |f| + |M_O| / L [N]
  Eigen::Vector3d force_O{Eigen::Vector3d::Zero()};   ///< load force [N]
  Eigen::Vector3d moment_O{Eigen::Vector3d::Zero()};  ///< load moment about the centroid [N m]
  std::vector<Eigen::Vector3d> normal_O;              ///< unit outward normals
  std::vector<Eigen::Vector3d> tangent1_O;
  std::vector<Eigen::Vector3d> tangent2_O;
  std::vector<Eigen::Vector3d> r_O;  ///< (p_i - O) / L, dimensionless
  std::vector<double> mu;
  double torsion{0.0};  ///< soft-contact torsion per newton of normal force, over L
};

Setup make_setup(const Contact* contacts, int n, const Wrench& load,
                 const OptimalOptions& options) {
  Setup s;
  s.n = n;
  s.m = options.pyramid_sides;
  for (int i = 0; i < n; ++i) s.centroid_O += contacts[i].p_OC;
  s.centroid_O /= n;
  double sum_sq = 0.0;
  for (int i = 0; i < n; ++i) sum_sq += (contacts[i].p_OC - s.centroid_O).squaredNorm();
  const double rms = std::sqrt(sum_sq / n);
  s.length_scale = rms > 0.0 ? rms : 1.0;
  s.force_O = load.force_O;
  s.moment_O = load.moment_about(s.centroid_O);
  s.force_scale = s.force_O.norm() + s.moment_O.norm() / s.length_scale;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d normal = contacts[i].normal_O.normalized();
    const Eigen::Matrix3d frame = frame_with_z(normal);
    s.normal_O.push_back(normal);
    s.tangent1_O.push_back(frame.col(0));
    s.tangent2_O.push_back(frame.col(1));
    s.r_O.push_back((contacts[i].p_OC - s.centroid_O) / s.length_scale);
    s.mu.push_back(contacts[i].mu);
  }
  s.torsion = options.torsion / s.length_scale;
  return s;
}

/// Fills the per-contact diagnostics from the forces.
void finish_solution(const Setup& s, OptimalSolution* out) {
  out->normal_force.assign(s.n, kNaN);
  out->tan_phi.assign(s.n, kNaN);
  if (out->torsion.size() != static_cast<size_t>(s.n)) out->torsion.assign(s.n, 0.0);
  for (int i = 0; i < s.n; ++i) {
    const Eigen::Vector3d& F = out->force_O[i];
    const double normal = -F.dot(s.normal_O[i]);
    out->normal_force[i] = normal;
    if (normal > 0.0) out->tan_phi[i] = (F + normal * s.normal_O[i]).norm() / normal;
  }
}

/// The pyramid's edge directions, contact by contact then edge by edge: edge j of
/// contact i is -n_i + k_i (cos theta_j t1_i + sin theta_j t2_i), k_i = mu_i * slope_factor.
std::vector<Eigen::Vector3d> pyramid_edges(const Setup& s, double slope_factor) {
  const int n = s.n;
  const int m = s.m;
  std::vector<Eigen::Vector3d> edge(static_cast<size_t>(n) * m);
  for (int i = 0; i < n; ++i) {
    const double k = s.mu[i] * slope_factor;
    for (int j = 0; j < m; ++j) {
      const double theta = 2.0 * kPi * j / m;
      edge[static_cast<size_t>(i) * m + j] =
          -s.normal_O[i] +
          k * (std::cos(theta) * s.tangent1_O[i] + std::sin(theta) * s.tangent2_O[i]);
    }
  }
  return edge;
}

/// Soft contacts add a free torsion column per contact and two rows bounding it.
bool soft(const Setup& s) { return s.torsion > 0.0; }

/// The LP's columns, objective and row bounds. Variables (scaled by 1/force_scale):
/// lambda_ij in columns 1..n*m; for soft contacts, tau_i / L in columns n*m+1..n*m+n
/// (free); t last. Rows 1..n: sum_j lambda_ij - t <= 0; rows n+1..n+3 force
/// balance; rows n+4..n+6 moment balance about the centroid, divided by the length
/// scale; for soft contacts, rows n+7..3n+6: +-tau_i / L - (torsion / L) sum_j
/// lambda_ij <= 0. Returns the column of t.
int set_up_pyramid_lp(const Setup& s, glp_prob* lp) {
  const int n = s.n;
  glp_set_obj_dir(lp, GLP_MIN);
  const int num_lambda = n * s.m;
  const int num_tau = soft(s) ? n : 0;
  const int col_t = num_lambda + num_tau + 1;
  glp_add_cols(lp, col_t);
  for (int c = 1; c <= col_t; ++c) glp_set_col_bnds(lp, c, GLP_LO, 0.0, 0.0);
  for (int c = num_lambda + 1; c <= num_lambda + num_tau; ++c)
    glp_set_col_bnds(lp, c, GLP_FR, 0.0, 0.0);
  glp_set_obj_coef(lp, col_t, 1.0);

  glp_add_rows(lp, n + 6 + 2 * num_tau);
  for (int i = 1; i <= n; ++i) glp_set_row_bnds(lp, i, GLP_UP, 0.0, 0.0);
  for (int i = n + 7; i <= 3 * num_tau + 6 && num_tau > 0; ++i)
    glp_set_row_bnds(lp, i, GLP_UP, 0.0, 0.0);
  // Right-hand sides of order one; round-off is dropped as in the matrix, so that a
  // row with no coefficients (e.g. a moment about the line through two contacts) is
  // not made infeasible by 1e-17 of noise.
  Eigen::Vector3d f_rhs = s.force_O / s.force_scale;
  Eigen::Vector3d m_rhs = s.moment_O / (s.length_scale * s.force_scale);
  for (int r = 0; r < 3; ++r) {
    if (std::abs(f_rhs[r]) < kDropTolerance) f_rhs[r] = 0.0;
    if (std::abs(m_rhs[r]) < kDropTolerance) m_rhs[r] = 0.0;
  }
  for (int r = 0; r < 3; ++r) {
    glp_set_row_bnds(lp, n + 1 + r, GLP_FX, f_rhs[r], f_rhs[r]);
    glp_set_row_bnds(lp, n + 4 + r, GLP_FX, m_rhs[r], m_rhs[r]);
  }
  return col_t;
}

/// The LP's matrix, in the layout set_up_pyramid_lp describes.
Triplets pyramid_matrix(const Setup& s, const std::vector<Eigen::Vector3d>& edge, int col_t) {
  const int n = s.n;
  const int m = s.m;
  Triplets a;
  for (int i = 0; i < n; ++i) {
    a.add(i + 1, col_t, -1.0);
    for (int j = 0; j < m; ++j) {
      const int col = i * m + j + 1;
      const Eigen::Vector3d& v = edge[static_cast<size_t>(i) * m + j];
      const Eigen::Vector3d moment = s.r_O[i].cross(v);
      a.add(i + 1, col, 1.0);
      for (int r = 0; r < 3; ++r) {
        a.add(n + 1 + r, col, v[r]);
        a.add(n + 4 + r, col, moment[r]);
      }
      if (soft(s)) {
        a.add(n + 7 + 2 * i, col, -s.torsion);
        a.add(n + 8 + 2 * i, col, -s.torsion);
      }
    }
    if (soft(s)) {
      const int col_tau = n * m + i + 1;
      for (int r = 0; r < 3; ++r) a.add(n + 4 + r, col_tau, s.normal_O[i][r]);
      a.add(n + 7 + 2 * i, col_tau, 1.0);
      a.add(n + 8 + 2 * i, col_tau, -1.0);
    }
  }
  return a;
}

/// Solves the LP for one pyramid with edge slope k_i = mu_i * slope_factor.
OptimalSolution solve_pyramid(const Setup& s, double slope_factor) {
  OptimalSolution out;
  const int n = s.n;
  const int m = s.m;
  if (s.force_scale == 0.0) {  // zero load: nothing to carry
    out.feasible = true;
    out.max_normal_force = 0.0;
    out.force_O.assign(n, Eigen::Vector3d::Zero());
    finish_solution(s, &out);
    return out;
  }
  out.force_O.assign(n, Eigen::Vector3d::Constant(kNaN));
  out.normal_force.assign(n, kNaN);
  out.tan_phi.assign(n, kNaN);
  out.torsion.assign(n, kNaN);

  const std::vector<Eigen::Vector3d> edge = pyramid_edges(s, slope_factor);
  LpGuard guard;
  glp_prob* lp = guard.get();
  const int col_t = set_up_pyramid_lp(s, lp);
  Triplets a = pyramid_matrix(s, edge, col_t);
  if (!solve_silently(lp, &a)) return out;

  out.feasible = true;
  out.max_normal_force = glp_get_obj_val(lp) * s.force_scale;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d F = Eigen::Vector3d::Zero();
    for (int j = 0; j < m; ++j) {
      F += glp_get_col_prim(lp, i * m + j + 1) * edge[static_cast<size_t>(i) * m + j];
    }
    out.force_O[i] = F * s.force_scale;
  }
  out.torsion.assign(n, 0.0);
  for (int i = 0; i < n && soft(s); ++i)
    out.torsion[i] = glp_get_col_prim(lp, n * m + i + 1) * s.force_scale * s.length_scale;
  finish_solution(s, &out);
  return out;
}

}  // namespace

OptimalResult solve_optimal_lp(const Contact* contacts, int n, const Wrench& load,
                               const OptimalOptions& options) {
  validate_lp_problem(contacts, n, load, options);
  const int m = options.pyramid_sides;
  const Setup setup = make_setup(contacts, n, load, options);
  OptimalResult result;
  result.pyramid_sides = m;
  result.inscribed = solve_pyramid(setup, 1.0);
  if (options.circumscribed) result.circumscribed = solve_pyramid(setup, 1.0 / std::cos(kPi / m));
  return result;
}

OptimalResult solve_optimal_lp(const std::vector<Contact>& contacts, const Wrench& load,
                               const OptimalOptions& options) {
  return solve_optimal_lp(contacts.data(), static_cast<int>(contacts.size()), load, options);
}

bool min_max_interaction_lp(const Eigen::Vector3d* e, const double* lower, int n, double* F_I) {
  if (n < 1 || e == nullptr || lower == nullptr || F_I == nullptr) return false;
  double scale = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!e[i].allFinite() || !std::isfinite(lower[i]) || lower[i] < 0.0) return false;
    scale = std::max(scale, lower[i]);
  }
  if (scale == 0.0) {  // F_I = 0 meets eq. 16 and eq. 20 with max 0
    std::fill(F_I, F_I + n, 0.0);
    return true;
  }

  // Variables (scaled by 1/scale): F_I in columns 1..n, t in column n+1.
  // Rows 1..n: F_I[i] - t <= 0; rows n+1..n+3: sum_i F_I[i] e_i = 0.
  LpGuard guard;
  glp_prob* lp = guard.get();
  glp_set_obj_dir(lp, GLP_MIN);
  const int col_t = n + 1;
  glp_add_cols(lp, col_t);
  for (int i = 0; i < n; ++i) glp_set_col_bnds(lp, i + 1, GLP_LO, lower[i] / scale, 0.0);
  glp_set_col_bnds(lp, col_t, GLP_LO, 0.0, 0.0);
  glp_set_obj_coef(lp, col_t, 1.0);

  glp_add_rows(lp, n + 3);
  for (int i = 1; i <= n; ++i) glp_set_row_bnds(lp, i, GLP_UP, 0.0, 0.0);
  for (int r = 1; r <= 3; ++r) glp_set_row_bnds(lp, n + r, GLP_FX, 0.0, 0.0);

  Triplets a;
  for (int i = 0; i < n; ++i) {
    a.add(i + 1, i + 1, 1.0);
    a.add(i + 1, col_t, -1.0);
    for (int r = 0; r < 3; ++r) a.add(n + 1 + r, i + 1, e[i][r]);
  }
  if (!solve_silently(lp, &a)) return false;
  for (int i = 0; i < n; ++i) {
    // Clamp round-off below the bound so eq. 20 holds exactly.
    F_I[i] = std::max(glp_get_col_prim(lp, i + 1) * scale, lower[i]);
  }
  return true;
}

}  // namespace grasp

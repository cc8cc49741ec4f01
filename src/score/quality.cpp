#include "grasp/score/quality.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <glpk.h>

#include <Eigen/Dense>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "grasp/common/frames.hpp"
#include "grasp/common/math.hpp"
#include "solve/glpk_thread.hpp"

namespace grasp {
namespace {

void check(const Contact* contacts, int n, const QualityOptions& o) {
  if (n < 1)
    throw std::invalid_argument("grasp quality: needs at least 1 contact, got " +
                                std::to_string(n));
  if (o.pyramid_sides < 3)
    throw std::invalid_argument("grasp quality: pyramid_sides must be >= 3, got " +
                                std::to_string(o.pyramid_sides));
  if (!(o.torque_length > 0.0) || !std::isfinite(o.torque_length))
    throw std::invalid_argument("grasp quality: torque_length must be a length > 0 [m]");
  if (!(o.torsion >= 0.0) || !std::isfinite(o.torsion))
    throw std::invalid_argument("grasp quality: torsion must be >= 0 [m]");
  for (int i = 0; i < n; ++i) {
    const std::string name = "contacts[" + std::to_string(i) + "]";
    if (!contacts[i].has_normal() || !(contacts[i].normal_O.norm() > 0.0))
      throw std::invalid_argument("grasp quality: " + name + " needs a non-zero normal");
    if (!(contacts[i].mu > 0.0) || !std::isfinite(contacts[i].mu))
      throw std::invalid_argument("grasp quality: " + name + ".mu must be finite and > 0");
    if (!contacts[i].p_OC.allFinite())
      throw std::invalid_argument("grasp quality: " + name + ".position must be finite");
  }
}

// The primitive wrenches, six coordinates each, one after another (qhull's layout).
std::vector<double> primitive_wrenches(const Contact* contacts, int n,
                                       const Eigen::Vector3d& p_Oref, const QualityOptions& o) {
  const int m = o.pyramid_sides;
  std::vector<double> w;
  w.reserve(static_cast<size_t>(n) * m * 6 * 2);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d normal = contacts[i].normal_O.normalized();
    const Eigen::Matrix3d frame = frame_with_z(normal);
    const Eigen::Vector3d r = (contacts[i].p_OC - p_Oref) / o.torque_length;
    for (int j = 0; j < m; ++j) {
      const double t = 2.0 * kPi * j / m;
      const Eigen::Vector3d f =
          -normal + contacts[i].mu * (std::cos(t) * frame.col(0) + std::sin(t) * frame.col(1));
      const Eigen::Vector3d tau = r.cross(f);
      for (double s : o.torsion > 0.0 ? std::vector<double>{1.0, -1.0} : std::vector<double>{0.0}) {
        const Eigen::Vector3d twist = tau - s * (o.torsion / o.torque_length) * normal;
        w.insert(w.end(), {f.x(), f.y(), f.z(), twist.x(), twist.y(), twist.z()});
      }
    }
  }
  return w;
}

// The smallest distance from the origin to a facet of the hull of the points, or
// a value <= 0 when the origin is not strictly inside (or the hull is flat).
double origin_depth(std::vector<double>* points) {
  qhT qh_storage;
  qhT* qh = &qh_storage;
  std::FILE* quiet = std::fopen("/dev/null", "w");
  qh_zero(qh, quiet);
  char flags[] = "qhull Pp";
  const int count = static_cast<int>(points->size() / 6);
  const int status = qh_new_qhull(qh, 6, count, points->data(), False, flags, nullptr, quiet);
  double depth = -1.0;
  if (status == 0) {
    depth = std::numeric_limits<double>::infinity();
    facetT* facet;
    FORALLfacets {
      // Outward facet normals: a point x is inside when normal . x + offset < 0.
      depth = std::min(depth, -facet->offset);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (quiet) std::fclose(quiet);
  return depth;
}

}  // namespace

GraspQuality grasp_quality(const Contact* contacts, int n, const Eigen::Vector3d& p_Oref,
                           const QualityOptions& options) {
  check(contacts, n, options);
  std::vector<double> points = primitive_wrenches(contacts, n, p_Oref, options);
  GraspQuality q;
  const double depth = origin_depth(&points);
  // A depth within rounding of zero is the origin on the boundary: not closure.
  if (depth > 1e-12) {
    q.force_closure = true;
    q.epsilon = depth;
  }
  return q;
}

namespace {

// max s s.t. W lambda = 0, sum lambda = 1, lambda_j - s >= 0 (lambda >= 0, s free).
double closure_margin(const std::vector<double>& w, int count) {
  detail::glpk_thread_env();
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MAX);
  glp_add_cols(lp, count + 1);
  for (int j = 1; j <= count; ++j) glp_set_col_bnds(lp, j, GLP_LO, 0.0, 0.0);
  glp_set_col_bnds(lp, count + 1, GLP_FR, 0.0, 0.0);
  glp_set_obj_coef(lp, count + 1, 1.0);
  glp_add_rows(lp, 7 + count);
  for (int r = 1; r <= 6; ++r) glp_set_row_bnds(lp, r, GLP_FX, 0.0, 0.0);
  glp_set_row_bnds(lp, 7, GLP_FX, 1.0, 1.0);
  for (int j = 1; j <= count; ++j) glp_set_row_bnds(lp, 7 + j, GLP_LO, 0.0, 0.0);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  auto add = [&](int i, int j, double a) {
    if (std::abs(a) < 1e-13) return;
    ia.push_back(i);
    ja.push_back(j);
    ar.push_back(a);
  };
  for (int j = 1; j <= count; ++j) {
    for (int r = 0; r < 6; ++r) add(r + 1, j, w[static_cast<size_t>(j - 1) * 6 + r]);
    add(7, j, 1.0);
    add(7 + j, j, 1.0);
    add(7 + j, count + 1, -1.0);
  }
  glp_load_matrix(lp, static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_OFF;
  const bool ok = glp_simplex(lp, &parm) == 0 && glp_get_status(lp) == GLP_OPT;
  const double s = ok ? glp_get_obj_val(lp) : -1.0;
  glp_delete_prob(lp);
  return s;
}

}  // namespace

bool is_force_closure(const Contact* contacts, int n, const Eigen::Vector3d& p_Oref,
                      const QualityOptions& options) {
  check(contacts, n, options);
  const std::vector<double> w = primitive_wrenches(contacts, n, p_Oref, options);
  const int count = static_cast<int>(w.size() / 6);
  if (count < 7) return false;  // 6-D interior needs at least 7 points
  const Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>> W(w.data(), 6, count);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(W);
  const Eigen::VectorXd sv = svd.singularValues();
  if (!(sv(5) > 1e-9 * sv(0))) return false;
  return closure_margin(w, count) > 1e-9 / count;
}

}  // namespace grasp

// An independent check of the grasps in a `grasp plan` document: it ignores
// the planner's own verdicts and recomputes, from the contacts alone,
//  - force closure and the Ferrari-Canny epsilon (8-sided pyramids at the true mu);
//  - whether any distribution applies the load inside the true cones (GLPK with
//    64-sided inscribed pyramids: within 0.12 % of the cones) and its optimum, at
//    mu and at mu/safety (the planner's friction margin);
//  - whether the REPORTED forces apply the load and stay inside the true cones.
// Soft fingers: when the plan's hand has a contact_radius a > 0, each finger may
// also apply a torque about its normal of up to (2/3) mu a times its normal force
// (Murray, Li & Sastry's model), in all three checks; the reported "torsion" (N m
// about the outward normal) is checked against that limit.
// One JSON line per grasp on standard output.
//   grasp_check PLAN.json
#include <cmath>
#include <fstream>
#include <iostream>
#include <vector>

#include <nlohmann/json.hpp>

#include "grasp/score/quality.hpp"
#include "grasp/solve/optimal.hpp"

namespace {

using Eigen::Vector3d;
using nlohmann::json;

Vector3d vec(const json& j) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    return Vector3d::Constant(grasp::kNaN);
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

// Equilibrium residual (relative; moments over the characteristic length) and the worst friction
// use of the reported forces.
struct Reported {
  double residual{grasp::kNaN};
  double worst_tan_over_mu{grasp::kNaN};  ///< inf when a finger pulls
  double max_normal_force{0};
};

Reported check_reported(const std::vector<grasp::Contact>& cs, const std::vector<Vector3d>& F,
                        const grasp::Wrench& load, const std::vector<double>& torsion,
                        double length, double radius) {
  Reported r;
  Vector3d f = Vector3d::Zero(), m = Vector3d::Zero();
  double worst = 0, scale = 0;
  for (size_t i = 0; i < cs.size(); ++i) {
    f += F[i];
    const Vector3d n = cs[i].normal_O.normalized();
    m += cs[i].p_OC.cross(F[i]) + torsion[i] * n;
    scale += F[i].norm();
    const double fn = -F[i].dot(n);
    r.max_normal_force = std::max(r.max_normal_force, fn);
    // A finger that applies (round-off of) nothing neither slips nor pulls.
    const double tiny = 1e-12 * std::max(1.0, load.force_O.norm());
    const bool idle = F[i].norm() <= tiny && std::abs(torsion[i]) <= tiny * length;
    if (idle) continue;
    worst = fn > 0 ? std::max(worst, (F[i] + fn * n).norm() / fn / cs[i].mu) : INFINITY;
    if (torsion[i] != 0.0) {
      const double limit = grasp::soft_contact_torsion(cs[i].mu, radius) * fn;
      worst = limit > 0 ? std::max(worst, std::abs(torsion[i]) / limit) : INFINITY;
    }
  }
  const double size = load.force_O.norm() + scale;
  r.residual =
      ((f - load.force_O).norm() + (m - load.moment_about(Vector3d::Zero())).norm() / length) /
      std::max(size, 1e-300);
  r.worst_tan_over_mu = worst;
  return r;
}

double optimum(std::vector<grasp::Contact> cs, const grasp::Wrench& load, double mu,
               double radius) {
  for (auto& c : cs) c.mu = mu;
  grasp::OptimalOptions o;
  o.pyramid_sides = 64;
  o.torsion = grasp::soft_contact_torsion(mu, radius);
  o.circumscribed = false;
  const grasp::OptimalResult r = grasp::solve_optimal_lp(cs, load, o);
  return r.inscribed.feasible ? r.inscribed.max_normal_force : INFINITY;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: grasp_check PLAN.json\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  json plan;
  try {
    plan = json::parse(in);
  } catch (const std::exception& e) {
    std::cerr << argv[1] << ": not a plan: " << e.what() << "\n";
    return 2;
  }
  const double mu = plan["settings"]["mu"].get<double>();
  const double safety = plan["settings"].value("safety_factor", 1.0);
  grasp::Wrench load;
  load.force_O = vec(plan["load"]["force"]);
  load.p_OP = vec(plan["load"]["point"]);
  load.couple_O = vec(plan["load"]["couple"]);
  const Vector3d com = vec(plan["mesh"]["center_of_mass"]);
  const Vector3d lo = vec(plan["mesh"]["bbox"]["min"]), hi = vec(plan["mesh"]["bbox"]["max"]);
  grasp::QualityOptions q;
  q.torque_length = 0.5 * (hi - lo).norm();  // the checker's own characteristic length
  const double radius = plan["hand"].value("contact_radius", 0.0);
  const double limit = plan["hand"].value("max_finger_force", INFINITY);
  q.torsion = grasp::soft_contact_torsion(mu, radius);
  for (const json& g : plan["grasps"]) {
    std::vector<grasp::Contact> cs;
    std::vector<Vector3d> F;
    std::vector<double> torsion;
    for (const json& c : g["contacts"]) {
      grasp::Contact k;
      k.p_OC = vec(c["position"]);
      k.normal_O = vec(c["normal"]);
      k.mu = mu;
      cs.push_back(k);
      F.push_back(vec(c["force"]));
      torsion.push_back(
          c.contains("torsion") && c["torsion"].is_number() ? c["torsion"].get<double>() : 0.0);
    }
    const grasp::GraspQuality quality =
        grasp::grasp_quality(cs.data(), static_cast<int>(cs.size()), com, q);
    const Reported rep = check_reported(cs, F, load, torsion, q.torque_length, radius);
    const double opt_mu = optimum(cs, load, mu, radius);
    const double opt_margin = optimum(cs, load, mu / safety, radius);
    json out = {
        {"rank", g["rank"]},
        {"score", g["score"]},
        {"planner_holds", g["holds"]},
        {"capacity", g.contains("capacity") ? g["capacity"]["load_multiple"] : json(nullptr)},
        {"force_closure", quality.force_closure},
        {"epsilon", quality.epsilon},
        {"load_feasible", std::isfinite(opt_mu)},
        {"optimum_at_mu", std::isfinite(opt_mu) ? json(opt_mu) : json(nullptr)},
        {"optimum_at_margin", std::isfinite(opt_margin) ? json(opt_margin) : json(nullptr)},
        {"reported_residual", rep.residual},
        {"reported_worst_tan_over_mu",
         std::isfinite(rep.worst_tan_over_mu) ? json(rep.worst_tan_over_mu) : json(nullptr)},
        {"reported_slip_free", rep.residual < 1e-6 && rep.worst_tan_over_mu <= 1 + 1e-6},
        {"reported_within_margin", rep.residual < 1e-6 &&
                                       rep.worst_tan_over_mu <= 1 / safety + 1e-6 &&
                                       rep.max_normal_force <= limit * (1 + 1e-6)},
        {"can_hold", opt_margin <= limit * (1 + 1e-6)},
        {"checker_capacity",
         std::isfinite(opt_margin) && opt_margin > 0 ? json(limit / opt_margin) : json(0.0)},
        {"reported_max_normal_force", rep.max_normal_force}};
    std::cout << out.dump() << "\n";
  }
  return 0;
}

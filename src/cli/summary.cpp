// The human summaries and the warnings: see summary.hpp.
#include "cli/summary.hpp"

#include "grasp/common/messages.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace grasp::cli {
namespace {

std::string fixed(double x, int digits) {
  if (!std::isfinite(x)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string general(double x) {
  if (!std::isfinite(x)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}

void mesh_lines(const MeshPlan& plan, std::ostringstream& os) {
  const MeshInfo& m = plan.mesh;
  const Eigen::Vector3d size = m.bbox_max_O - m.bbox_min_O;
  os << m.file << ": " << m.triangles << " triangles, " << fixed(1000 * size.x(), 0) << " x "
     << fixed(1000 * size.y(), 0) << " x " << fixed(1000 * size.z(), 0) << " mm, "
     << (m.closed ? "closed" : "open") << "\n";
  const PlanLoad& l = plan.load;
  os << "load: ";
  if (l.from_file) {
    os << l.file << ", " << general(l.wrench.force_O.norm()) << " N";
  } else {
    os << general(l.mass) << " kg, " << general(l.wrench.force_O.norm()) << " N against gravity";
  }
  os << "; hand " << plan.hand.name << ", " << plan.settings.sampler.fingers << " fingers, mu "
     << general(plan.settings.sampler.mu) << "\n";
}

void grasp_table(const MeshPlan& plan, std::ostringstream& os) {
  const auto& grasps = plan.result.grasps;
  os << "\nrank  score  holds  max force N  capacity  strategy\n";
  const std::size_t shown = std::min<std::size_t>(grasps.size(), 10);
  for (std::size_t k = 0; k < shown; ++k) {
    const PlannedGrasp& g = grasps[k];
    const GraspAssessment& a = g.assessment;
    os << pad(std::to_string(k + 1), 4) << "  " << fixed(g.score, 3) << "  "
       << (a.holds ? "yes  " : "no   ") << "  " << pad(general(a.max_normal_force), 11) << "  "
       << pad(std::isfinite(a.capacity) ? "x" + general(a.capacity) : "-", 8) << "  "
       << to_string(g.strategy) << "\n";
  }
  if (grasps.size() > shown) os << "  (" << grasps.size() - shown << " more in the JSON)\n";
}

void best_grasp(const MeshPlan& plan, std::ostringstream& os) {
  const PlannedGrasp& g = plan.result.grasps.front();
  const double mu = plan.settings.sampler.mu;
  os << "\nbest grasp, #1 (" << (g.applies_optimal() ? "optimal" : "the paper's")
     << " forces):\ncontact  position mm               force N  tan phi / mu\n";
  for (int i = 0; i < g.n; ++i) {
    const Eigen::Vector3d p = 1000 * g.fingers[i].p_OC;
    const double tan_phi =
        g.applies_optimal() ? g.applied.tan_phi[i] : g.forces.contacts[i].tan_phi_actual;
    os << pad(std::to_string(i), 7) << "  " << pad(fixed(p.x(), 1), 7) << pad(fixed(p.y(), 1), 7)
       << pad(fixed(p.z(), 1), 7) << "  " << pad(general(g.force_to_apply(i).norm()), 11) << "  "
       << pad(fixed(tan_phi / mu, 2), 12) << "\n";
  }
}

void timing_lines(const MeshPlan& plan, Verbosity verbosity, std::ostringstream& os) {
  os << "\ntook " << fixed(plan.seconds.total, 2) << " s";
  if (verbosity != Verbosity::kVerbose) {
    os << "\n";
    return;
  }
  const PlanStats& st = plan.result.stats;
  os << ": load " << fixed(plan.seconds.load, 3) << ", surface " << fixed(plan.seconds.surface, 3)
     << ", sampling " << fixed(st.seconds_sampling, 3) << ", reach "
     << fixed(st.seconds_reachability, 3) << ", solve " << fixed(st.seconds_solve, 3) << ", refine "
     << fixed(st.seconds_refine, 3) << " (the last three summed over " << st.threads
     << " threads)\n";
  os << "candidates " << st.candidates << ": rejected";
  for (int r = 1; r < kRejectionCount; ++r)
    os << " " << to_string(static_cast<Rejection>(r)) << " " << st.rejected[r];
  os << "; solved " << st.solved << ", refined " << st.refined << ", holding " << st.holding
     << "\n";
}

}  // namespace

void add_output_style_options(CLI::App* cmd, OutputStyle* style) {
  cmd->add_option("--format", style->format,
                  "auto: a summary on a terminal, JSON when piped or with -o; json; summary")
      ->check(CLI::IsMember({"auto", "json", "summary"}))
      ->capture_default_str();
  auto* quiet = cmd->add_flag("--quiet,-q", style->quiet, "Print errors only (no warnings)");
  cmd->add_flag("--verbose,-v", style->verbose,
                "Add the stage timings, the candidate statistics and the library's minor messages")
      ->excludes(quiet);
}

bool wants_summary(const OutputStyle& style, const std::string& output) {
  if (style.format == "summary") return true;
  if (style.format == "json") return false;
  return (output.empty() || output == "-") && isatty(STDOUT_FILENO) == 1;
}

void print_warnings(const std::vector<std::string>& warnings, Verbosity verbosity) {
  if (verbosity == Verbosity::kQuiet) return;
  for (const std::string& w : condense_warnings(warnings, verbosity == Verbosity::kVerbose))
    std::cerr << "grasp: warning: " << w << "\n";
}

std::string plan_summary(const MeshPlan& plan, Verbosity verbosity) {
  std::ostringstream os;
  mesh_lines(plan, os);
  if (plan.result.grasps.empty()) {
    os << "\nno grasp: " << why_none(plan) << "\n";
  } else {
    grasp_table(plan, os);
    best_grasp(plan, os);
    if (!plan.holds()) os << "\nnone holds: " << why_none(plan) << "\n";
  }
  timing_lines(plan, verbosity, os);
  os << "the JSON: add -o FILE or --format json (a pipe gets it too)\n";
  return os.str();
}

std::string solve_summary(const SolveProblem& problem, const ForceDistribution& d,
                          const std::string& input) {
  std::ostringstream os;
  os << input << ": " << problem.contacts.size() << " contacts, load "
     << general(problem.load.force_O.norm()) << " N";
  if (problem.load.couple_O.norm() > 0)
    os << " + " << general(problem.load.couple_O.norm()) << " N m";
  os << "\n";
  if (!d.feasible) {
    os << "infeasible: " << describe(d.reason) << "\n";
  } else {
    os << "feasible; interaction scale " << general(d.scale) << " N/m\n"
       << "contact  force N  normal N  tan phi / mu\n";
    for (int i = 0; i < d.n; ++i) {
      const ContactForces& c = d.contacts[i];
      const double tan_phi = c.has_normal ? c.tan_phi_actual : c.tan_phi_predicted;
      os << pad(std::to_string(i), 7) << "  " << pad(general(c.force_O.norm()), 7) << "  "
         << pad(general(c.has_normal ? c.normal_force_actual : c.normal_force_predicted), 8) << "  "
         << pad(fixed(tan_phi / c.mu, 2), 12) << "\n";
    }
  }
  os << "the JSON: add -o FILE or --format json (a pipe gets it too)\n";
  return os.str();
}

}  // namespace grasp::cli

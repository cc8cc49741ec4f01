// grasp solve: the finger forces for given contacts and a load, JSON in and out.
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/common.hpp"
#include "cli/summary.hpp"
#include "grasp/io/json_io.hpp"
#include "grasp/solve/force_distribution.hpp"
#include "grasp/solve/optimal.hpp"

namespace grasp::cli {
namespace {

enum class Solver { kKw, kLp };

struct SolveArgs {
  std::string input;
  std::string output;
  SolveOptions options;
  OptimalOptions lp_options;
  Solver solver{Solver::kKw};
  bool compare{false};
  OutputStyle style;
};

// The LP baseline; its input errors name the problem file.
OptimalResult solve_lp(const SolveProblem& problem, const OptimalOptions& options,
                       const std::string& source) {
  try {
    return solve_optimal_lp(problem.contacts.data(), static_cast<int>(problem.contacts.size()),
                            problem.load, options);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
}

// The "comparison" object of --compare: the fast method on n contacts against the
// LP optimum.
nlohmann::ordered_json comparison_json(const ForceDistribution& d, int n, const OptimalResult& lp) {
  const double kw = d.feasible ? d.max_normal_force_actual() : kNaN;
  const double best = lp.inscribed.max_normal_force;
  int kw_slipping = 0;
  for (int i = 0; i < n; ++i) kw_slipping += d.contacts[i].slips;
  return {{"kw_max_normal_force", num_json(kw)},
          {"lp_max_normal_force", num_json(best)},
          {"lp_max_normal_force_lower_bound", num_json(lp.circumscribed.max_normal_force)},
          {"ratio", num_json(kw / best)},
          {"kw_fingers_slipping", kw_slipping}};
}

int run_solve(const SolveArgs& args) {
  const std::string source = args.input == "-" ? "<stdin>" : args.input;
  const SolveProblem problem =
      parse_solve_problem(parse_json_text(read_text_file(args.input), source), source);
  if (args.solver == Solver::kLp) {
    const OptimalResult lp = solve_lp(problem, args.lp_options, source);
    emit(dump_pretty(to_json(lp, problem.contacts)), args.output);
    return lp.inscribed.feasible ? kExitOk : kExitNoAnswer;
  }
  ForceDistribution d;
  solve_force_distribution(problem.contacts.data(), static_cast<int>(problem.contacts.size()),
                           problem.load, args.options, &d);
  nlohmann::ordered_json out = to_json(d, args.options);
  if (args.compare) {
    const OptimalResult lp = solve_lp(problem, args.lp_options, source);
    out["optimal"] = to_json(lp, problem.contacts);
    out["comparison"] = comparison_json(d, static_cast<int>(problem.contacts.size()), lp);
  }
  const std::string text = dump_pretty(out);
  if (wants_summary(args.style, args.output)) {
    std::cout << solve_summary(problem, d, source);
    if (!args.output.empty() && args.output != "-") emit(text, args.output);
  } else {
    emit(text, args.output);
  }
  return d.feasible ? kExitOk : kExitNoAnswer;
}

void add_solve_options(CLI::App* cmd, SolveArgs* a) {
  cmd->add_option("problem", a->input, "Problem JSON file, or - for standard input")->required();
  cmd->add_option("-o,--output", a->output,
                  "Write the JSON here (atomically) instead of standard output");
  add_names_option(cmd, "--method", a->options.method, method_names(),
                   "Equilibrating forces: I (eq. 2-8) or II (eq. 9-12)")
      ->default_str("I");
  add_names_option(cmd, "--interaction", a->options.interaction, interaction_names(),
                   "Interaction forces for n > 4 (and coplanar n = 4): paper, combinatorial, lp "
                   "or centroid")
      ->default_str("paper");
  add_names_option(cmd, "--solver", a->solver,
                   Names<Solver>{{"kw", Solver::kKw}, {"lp", Solver::kLp}},
                   "kw: the fast sub-optimal method; lp: the optimal LP baseline (needs normals)")
      ->default_str("kw");
  cmd->add_flag("--compare", a->compare,
                "Also solve the optimal LP and report both (needs normals)");
  cmd->add_option("--pyramid-sides", a->lp_options.pyramid_sides,
                  "Sides of the LP's linearised friction cones")
      ->check(CLI::Range(3, 4096))
      ->default_str("8");
  add_output_style_options(cmd, &a->style);
}

}  // namespace

Command add_solve_command(CLI::App& app) {
  auto args = std::make_shared<SolveArgs>();
  CLI::App* cmd = app.add_subcommand(
      "solve", "Solve the finger forces for given contacts and a load (JSON in, JSON out)");
  add_solve_options(cmd, args.get());
  return {cmd, [args] { return run_solve(*args); }};
}

}  // namespace grasp::cli

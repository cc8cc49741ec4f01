// grasp: the command-line tool. Parses, calls the library, writes. Exit codes:
//   0 success (solve: feasible), 1 no answer (solve: infeasible; JSON still printed),
//   2 invalid input or usage (message on stderr, nothing on stdout),
//   3 output could not be written, 4 internal error.
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "grasp/atomic_file.hpp"
#include "grasp/force_distribution.hpp"
#include "grasp/json_io.hpp"
#include "grasp/optimal.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitNoAnswer = 1;
constexpr int kExitInvalid = 2;
constexpr int kExitOutput = 3;
constexpr int kExitInternal = 4;

struct SolveArgs {
  std::string input;
  std::string output;
  std::string method{"I"};
  std::string interaction{"paper"};
  std::string solver{"kw"};
  bool compare{false};
  int pyramid_sides{8};
};

// Writes the document to the file (atomically) or to stdout.
void emit(const nlohmann::ordered_json& doc, const std::string& output) {
  const std::string text = doc.dump(2) + "\n";
  if (output.empty() || output == "-") {
    std::cout << text << std::flush;
    if (!std::cout) throw grasp::OutputError("standard output: write failed");
  } else {
    grasp::write_file_atomically(output, text);
  }
}

int run_solve(const SolveArgs& args) {
  const std::string source = args.input == "-" ? "<stdin>" : args.input;
  const nlohmann::json doc = grasp::parse_json_text(grasp::read_text_file(args.input), source);
  const grasp::SolveProblem problem = grasp::parse_solve_problem(doc, source);
  const auto& contacts = problem.contacts;
  const int n = static_cast<int>(contacts.size());

  grasp::OptimalOptions lp_options;
  lp_options.pyramid_sides = args.pyramid_sides;
  auto solve_lp = [&] {
    try {
      return grasp::solve_optimal_lp(contacts.data(), n, problem.load, lp_options);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(source + ": " + e.what());
    }
  };
  if (args.solver == "lp") {
    const grasp::OptimalResult lp = solve_lp();
    emit(grasp::to_json(lp, contacts), args.output);
    return lp.inscribed.feasible ? kExitOk : kExitNoAnswer;
  }

  static const std::map<std::string, grasp::Interaction> kInteractions{
      {"paper", grasp::Interaction::kPaper},
      {"combinatorial", grasp::Interaction::kCombinatorial},
      {"lp", grasp::Interaction::kLp},
      {"centroid", grasp::Interaction::kCentroid}};
  grasp::SolveOptions options;
  options.method = args.method == "II" ? grasp::Method::kII : grasp::Method::kI;
  options.interaction = kInteractions.at(args.interaction);
  grasp::ForceDistribution d;
  grasp::solve_force_distribution(contacts.data(), n, problem.load, options, &d);
  nlohmann::ordered_json out = grasp::to_json(d, options);
  if (args.compare) {
    const grasp::OptimalResult lp = solve_lp();
    out["optimal"] = grasp::to_json(lp, contacts);
    const double kw = d.feasible ? d.max_normal_force_actual() : grasp::kNaN;
    const double best = lp.inscribed.max_normal_force;
    int kw_slipping = 0;
    for (int i = 0; i < n; ++i) kw_slipping += d.contacts[i].slips;
    out["comparison"] = {
        {"kw_max_normal_force", grasp::num_json(kw)},
        {"lp_max_normal_force", grasp::num_json(best)},
        {"lp_max_normal_force_lower_bound", grasp::num_json(lp.circumscribed.max_normal_force)},
        {"ratio", grasp::num_json(kw / best)},
        {"kw_fingers_slipping", kw_slipping}};
  }
  emit(out, args.output);
  return d.feasible ? kExitOk : kExitNoAnswer;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"grasp: fingertip grasps and finger forces after Kumar & Waldron (1987)"};
  app.set_version_flag("--version", "grasp 0.1.0");
  app.require_subcommand(1);

  SolveArgs solve_args;
  CLI::App* solve = app.add_subcommand(
      "solve", "Solve the finger forces for given contacts and a load (JSON in, JSON out)");
  solve->add_option("problem", solve_args.input, "Problem JSON file, or - for standard input")
      ->required();
  solve->add_option("-o,--output", solve_args.output,
                    "Write the JSON here (atomically) instead of standard output");
  solve->add_option("--method", solve_args.method, "Equilibrating forces: I (eq. 2-8) or II (eq. 9-12)")
      ->check(CLI::IsMember({"I", "II"}))
      ->default_str("I");
  solve->add_option("--interaction", solve_args.interaction,
                    "Interaction forces for n > 4 (and coplanar n = 4): paper, combinatorial, lp "
                    "or centroid")
      ->check(CLI::IsMember({"paper", "combinatorial", "lp", "centroid"}))
      ->default_str("paper");
  solve->add_option("--solver", solve_args.solver,
                    "kw: the fast sub-optimal method; lp: the optimal LP baseline (needs normals)")
      ->check(CLI::IsMember({"kw", "lp"}))
      ->default_str("kw");
  solve->add_flag("--compare", solve_args.compare,
                  "Also solve the optimal LP and report both (needs normals)");
  solve->add_option("--pyramid-sides", solve_args.pyramid_sides,
                    "Sides of the LP's linearised friction cones")
      ->check(CLI::Range(3, 4096))
      ->default_str("8");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "grasp: " << e.what() << "\nRun 'grasp --help' for usage.\n";
    return kExitInvalid;
  }

  try {
    if (*solve) return run_solve(solve_args);
  } catch (const std::invalid_argument& e) {
    std::cerr << "grasp: error: " << e.what() << "\n";
    return kExitInvalid;
  } catch (const grasp::OutputError& e) {
    std::cerr << "grasp: error: " << e.what() << "\n";
    return kExitOutput;
  } catch (const std::exception& e) {
    std::cerr << "grasp: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitInvalid;
}

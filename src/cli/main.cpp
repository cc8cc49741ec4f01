// grasp: the command-line tool. Parses, calls the library, writes. Exit codes:
//   0 success (solve: feasible), 1 no answer (solve: infeasible; JSON still printed),
//   2 invalid input or usage (message on stderr, nothing on stdout),
//   3 output could not be written, 4 internal error.
#include <cmath>
#include <iostream>
#include <sstream>
#include <map>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "grasp/atomic_file.hpp"
#include "grasp/force_distribution.hpp"
#include "grasp/json_io.hpp"
#include "grasp/optimal.hpp"
#include "grasp/pipeline.hpp"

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
  const std::string text = grasp::dump_pretty(doc);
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

// "X,Y,Z" to a vector. @throws std::invalid_argument naming the option.
Eigen::Vector3d parse_triple(const std::string& text, const std::string& option) {
  Eigen::Vector3d v;
  std::stringstream ss(text);
  std::string item;
  int k = 0;
  while (std::getline(ss, item, ',')) {
    if (k >= 3) break;
    try {
      size_t used = 0;
      v(k) = std::stod(item, &used);
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw std::invalid_argument(option + ": '" + text + "' is not X,Y,Z (three numbers)");
    }
    if (!std::isfinite(v(k))) throw std::invalid_argument(option + ": values must be finite");
    ++k;
  }
  if (k != 3 || std::getline(ss, item, ','))
    throw std::invalid_argument(option + ": '" + text + "' is not X,Y,Z (three numbers)");
  return v;
}

struct PlanArgs {
  std::string output;
  std::string gravity{"0,0,-9.81"};
  std::string com;
  std::string load;
  std::string weights;
  std::string strategies{"random,antipodal,symmetric"};
  std::string method{"I"};
  std::string interaction{"paper"};
  double mass{-1};
  double scale{-1};
  grasp::PlanRequest request;
};

grasp::HeuristicWeights parse_weights(const std::string& text) {
  grasp::HeuristicWeights w;
  if (text.empty()) return w;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument("--weights: '" + item +
                                  "' is not NAME=VALUE (names: concurrency, axis, friction, "
                                  "force, isotropy)");
    const std::string name = item.substr(0, eq);
    double value;
    try {
      value = std::stod(item.substr(eq + 1));
    } catch (const std::exception&) {
      throw std::invalid_argument("--weights: " + name + ": not a number");
    }
    if (!(value >= 0) || !std::isfinite(value))
      throw std::invalid_argument("--weights: " + name + ": must be a finite number >= 0");
    if (name == "concurrency") w.concurrency = value;
    else if (name == "axis") w.axis = value;
    else if (name == "friction") w.friction = value;
    else if (name == "force") w.force = value;
    else if (name == "isotropy") w.isotropy = value;
    else
      throw std::invalid_argument("--weights: unknown term '" + name +
                                  "'; use concurrency, axis, friction, force, isotropy");
  }
  if (w.concurrency + w.axis + w.friction + w.force + w.isotropy <= 0)
    throw std::invalid_argument("--weights: at least one weight must be > 0");
  return w;
}

std::vector<grasp::Strategy> parse_strategies(const std::string& text) {
  std::vector<grasp::Strategy> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "random") out.push_back(grasp::Strategy::kRandom);
    else if (item == "antipodal") out.push_back(grasp::Strategy::kAntipodal);
    else if (item == "symmetric") out.push_back(grasp::Strategy::kSymmetric);
    else
      throw std::invalid_argument("--strategies: unknown strategy '" + item +
                                  "'; use random, antipodal, symmetric");
  }
  if (out.empty()) throw std::invalid_argument("--strategies: give at least one strategy");
  return out;
}

int run_plan(PlanArgs& args) {
  grasp::PlanRequest& req = args.request;
  req.gravity_O = parse_triple(args.gravity, "--gravity");
  if (!args.com.empty()) req.com_O = parse_triple(args.com, "--com");
  if (args.mass >= 0) {
    if (!(args.mass > 0)) throw std::invalid_argument("--mass: must be > 0");
    req.mass = args.mass;
  }
  if (args.scale >= 0) {
    if (!(args.scale > 0)) throw std::invalid_argument("--scale: must be > 0");
    req.scale = args.scale;
  }
  if (!args.load.empty()) {
    req.load = grasp::read_load_file(args.load);
    req.load_source = args.load;
  }
  req.plan.weights = parse_weights(args.weights);
  req.plan.sampler.strategies = parse_strategies(args.strategies);
  req.plan.solve.method = args.method == "II" ? grasp::Method::kII : grasp::Method::kI;
  static const std::map<std::string, grasp::Interaction> kInteractions{
      {"paper", grasp::Interaction::kPaper},
      {"combinatorial", grasp::Interaction::kCombinatorial},
      {"lp", grasp::Interaction::kLp},
      {"centroid", grasp::Interaction::kCentroid}};
  req.plan.solve.interaction = kInteractions.at(args.interaction);
  bool found = false;
  std::vector<std::string> warnings;
  const nlohmann::ordered_json out = grasp::plan_mesh(req, &found, &warnings);
  for (const std::string& w : warnings) std::cerr << "grasp: warning: " << w << "\n";
  emit(out, args.output);
  return found ? kExitOk : kExitNoAnswer;
}

void add_plan_options(CLI::App* cmd, PlanArgs* a) {
  grasp::PlanRequest& r = a->request;
  cmd->add_option("--units", r.units, "Units of the mesh file: m, cm, mm or in")
      ->check(CLI::IsMember({"m", "cm", "mm", "in"}))
      ->default_str("m");
  cmd->add_option("--scale", a->scale, "Metres per mesh unit (overrides --units)");
  cmd->add_option("--max-triangles", r.max_triangles, "Refuse meshes with more triangles")
      ->default_str("5000000");
  cmd->add_option("--mass", a->mass, "Object mass [kg] (default: density x volume)");
  cmd->add_option("--density", r.density, "Density [kg/m^3] when --mass is not given")
      ->check(CLI::PositiveNumber)
      ->default_str("1000");
  cmd->add_option("--gravity", a->gravity, "Gravity X,Y,Z in the mesh frame [m/s^2]")
      ->default_str("0,0,-9.81");
  cmd->add_option("--com", a->com, "Centre of mass X,Y,Z [m] (needed for open meshes)");
  cmd->add_option("--load", a->load,
                  "JSON wrench {force, point, couple} the fingers apply, instead of the weight");
  cmd->add_option("--fingers", r.plan.sampler.fingers, "Number of fingers, 2 to 5")
      ->check(CLI::Range(2, 5))
      ->default_str("3");
  cmd->add_option("--candidates", r.plan.sampler.candidates, "Candidate contact sets to make")
      ->check(CLI::Range(1, 10'000'000))
      ->default_str("1000");
  cmd->add_option("--seed", r.plan.sampler.seed, "Random seed")->default_str("0");
  cmd->add_option("--mu", r.plan.sampler.mu, "Friction coefficient at every fingertip")
      ->check(CLI::PositiveNumber)
      ->default_str("0.5");
  cmd->add_option("--safety", r.plan.safety_factor,
                  "Squeeze for mu/SAFETY, judge slip against mu (1 = the paper exactly)")
      ->check(CLI::Range(1.0, 100.0))
      ->default_str("1.25");
  cmd->add_option("--hand", r.hand,
                  "Hand preset (three-finger, parallel-jaw) or JSON file; default by --fingers");
  cmd->add_option("--top", r.plan.top, "How many grasps to print")
      ->check(CLI::Range(1, 1'000'000))
      ->default_str("10");
  cmd->add_option("--weights", a->weights,
                  "Score weights, e.g. concurrency=0.3,axis=0.3,friction=0.2,force=0.1,isotropy=0.1");
  cmd->add_option("--strategies", a->strategies, "Candidate strategies, comma-separated")
      ->default_str("random,antipodal,symmetric");
  cmd->add_option("--threads", r.plan.threads, "Worker threads (0: all cores)")
      ->check(CLI::Range(0, 1024))
      ->default_str("0");
  cmd->add_option("--method", a->method, "Equilibrating forces: I or II")
      ->check(CLI::IsMember({"I", "II"}))
      ->default_str("I");
  cmd->add_option("--interaction", a->interaction, "Interaction forces: paper, combinatorial, lp, centroid")
      ->check(CLI::IsMember({"paper", "combinatorial", "lp", "centroid"}))
      ->default_str("paper");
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

  PlanArgs plan_args;
  CLI::App* plan = app.add_subcommand(
      "plan", "Plan ranked fingertip grasps on a mesh (STL, OBJ, PLY, OFF, glTF, DAE, 3MF...)");
  plan->add_option("mesh", plan_args.request.mesh_path, "Mesh file")->required();
  plan->add_option("-o,--output", plan_args.output,
                   "Write the JSON here (atomically) instead of standard output");
  add_plan_options(plan, &plan_args);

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
    if (*plan) return run_plan(plan_args);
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

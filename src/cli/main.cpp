// grasp: the command-line tool. Parses, calls the library, writes. Exit codes:
//   0 success (solve: feasible), 1 no answer (solve: infeasible; JSON still printed),
//   2 invalid input or usage (message on stderr, nothing on stdout),
//   3 output could not be written, 4 internal error.
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include <unistd.h>
#include <sstream>
#include <map>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "grasp/io/atomic_file.hpp"
#include "grasp/batch/batch.hpp"
#include "grasp/batch/inputs.hpp"
#include "grasp/batch/shard.hpp"
#include "grasp/solve/force_distribution.hpp"
#include "grasp/io/json_io.hpp"
#include "grasp/solve/optimal.hpp"
#include "grasp/plan/plan_mesh.hpp"
#include "grasp/io/hand_json.hpp"
#include "grasp/io/plan_json.hpp"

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
  std::string hand;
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

// Turns the parsed plan options into a request (everything but the mesh path).
void build_request(PlanArgs& args) {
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
  if (!args.hand.empty()) req.hand = grasp::load_hand(args.hand);
  req.plan.weights = parse_weights(args.weights);
  req.plan.sampler.strategies = parse_strategies(args.strategies);
  req.plan.solve.method = args.method == "II" ? grasp::Method::kII : grasp::Method::kI;
  static const std::map<std::string, grasp::Interaction> kInteractions{
      {"paper", grasp::Interaction::kPaper},
      {"combinatorial", grasp::Interaction::kCombinatorial},
      {"lp", grasp::Interaction::kLp},
      {"centroid", grasp::Interaction::kCentroid}};
  req.plan.solve.interaction = kInteractions.at(args.interaction);
}

int run_plan(PlanArgs& args) {
  build_request(args);
  const grasp::PlanRequest& req = args.request;
  const grasp::MeshPlan plan = grasp::plan_mesh(req);
  for (const std::string& w : plan.warnings) std::cerr << "grasp: warning: " << w << "\n";
  emit(grasp::plan_json(plan), args.output);
  return plan.found() ? kExitOk : kExitNoAnswer;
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
  cmd->add_option("--hand", a->hand,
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

std::atomic<int> g_signal{0};
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int signo) {
  g_signal = signo;
  g_stop = true;
}

struct BatchArgs {
  std::vector<std::string> inputs;
  std::string list;
  std::string output;
  std::string shard;
  std::string progress{"auto"};
  std::string summary;
  std::string csv;
  int threads{-1};
  bool resume{false};
  bool overwrite{false};
};

int run_batch(BatchArgs& b, PlanArgs& p) {
  build_request(p);
  std::vector<std::string> inputs = b.inputs;
  if (!b.list.empty())
    for (const std::string& line : grasp::read_list_file(b.list)) inputs.push_back(line);
  if (inputs.empty()) throw std::invalid_argument("batch: give mesh files or folders, or --list FILE");
  const std::vector<std::string> all = grasp::collect_meshes(inputs);

  // The shard: --shard, else a Slurm job array's, else everything.
  const grasp::Shard shard = b.shard.empty() ? grasp::shard_from_environment() : grasp::parse_shard(b.shard);
  const std::vector<std::string> meshes = grasp::select_shard(all, shard);

  std::error_code ec;
  if (!b.resume && !b.overwrite && std::filesystem::exists(b.output, ec))
    throw std::invalid_argument(b.output + ": exists; use --resume to complete it or --overwrite to start again");

  grasp::BatchOptions options;
  options.plan = p.request;
  options.output = b.output;
  options.resume = b.resume;
  options.threads = b.threads > 0 ? b.threads : grasp::threads_from_environment();

  std::string mode = b.progress;
  if (mode == "auto") mode = isatty(STDERR_FILENO) ? "bar" : "none";
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  const auto t0 = std::chrono::steady_clock::now();
  auto progress = [&](const grasp::BatchRecord& ev, const grasp::BatchSummary& s) {
    const int done = s.ok + s.failed;
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int fresh = done - s.resumed;
    const double rate = secs > 0 ? fresh / secs : 0.0;
    const double eta = rate > 0 ? (s.objects - done) / rate : 0.0;
    if (mode == "bar") {
      const int width = 30, filled = s.objects ? width * done / s.objects : width;
      std::fprintf(stderr, "\r[%s%s] %d/%d objects  %.2f/s  ETA %.0f s  %d failed ",
                   std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done,
                   s.objects, rate, eta, s.failed);
      std::fflush(stderr);
    } else if (mode == "jsonl") {
      nlohmann::ordered_json j{{"done", done}, {"objects", s.objects}, {"mesh", ev.mesh},
                               {"ok", ev.ok}, {"elapsed_s", ev.elapsed_s}, {"failed", s.failed},
                               {"rate_per_s", rate}, {"eta_s", eta}};
      std::cerr << j.dump() << std::endl;
    }
  };
  const grasp::BatchSummary s = grasp::run_batch(meshes, options, g_stop, progress);
  if (mode == "bar") std::cerr << "\n";
  std::cerr << "grasp batch: " << s.objects << " objects (" << s.resumed << " resumed), " << s.ok
            << " ok, " << s.failed << " failed, " << s.grasps << " grasps, " << s.seconds << " s";
  if (shard.count > 1) std::cerr << ", shard " << shard.index << "/" << shard.count;
  std::cerr << (s.interrupted ? ", INTERRUPTED (rerun with --resume)" : "") << "\n";
  for (const auto& [cause, n] : s.failures_by_cause) std::cerr << "  failed: " << n << " x " << cause << "\n";
  if (!b.summary.empty()) grasp::write_file_atomically(b.summary, grasp::summary_json(s));
  if (!b.csv.empty())
    grasp::write_file_atomically(b.csv, grasp::records_csv(grasp::read_complete_records(b.output, false)));
  if (s.interrupted) return 128 + (g_signal ? g_signal.load() : SIGINT);
  return s.failed == 0 ? kExitOk : kExitNoAnswer;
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

  PlanArgs batch_plan_args;
  BatchArgs batch_args;
  CLI::App* batch = app.add_subcommand(
      "batch", "Plan every mesh of a dataset into JSON Lines, with threads, shards and resume");
  batch->add_option("inputs", batch_args.inputs, "Mesh files and folders (searched recursively)");
  batch->add_option("--list", batch_args.list, "File with one mesh path a line (- for stdin)");
  batch->add_option("-o,--output", batch_args.output, "The JSON Lines output")->required();
  batch->add_option("--shard", batch_args.shard,
                    "I/N: this run's share (default: Slurm array variables, else all)");
  batch->add_flag("--resume", batch_args.resume, "Keep complete records in the output; do the rest");
  batch->add_flag("--overwrite", batch_args.overwrite, "Start the output again if it exists");
  batch->add_option("--progress", batch_args.progress, "none, bar or jsonl (default: bar on a terminal)")
      ->check(CLI::IsMember({"auto", "none", "bar", "jsonl"}));
  batch->add_option("--summary", batch_args.summary, "Write the summary as JSON here");
  batch->add_option("--csv", batch_args.csv, "Write one CSV row per object here");
  add_plan_options(batch, &batch_plan_args);
  // Each object is planned on one thread; --threads above is the object count.
  batch->remove_option(batch->get_option("--threads"));
  batch->add_option("--threads", batch_args.threads,
                    "Objects planned at once (default: all cores; 1 or SLURM_CPUS_PER_TASK under Slurm)")
      ->check(CLI::Range(1, 1024));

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
    if (*batch) return run_batch(batch_args, batch_plan_args);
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

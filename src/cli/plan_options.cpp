#include "cli/plan_options.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "cli/common.hpp"
#include "grasp/io/hand_json.hpp"
#include "grasp/io/json_io.hpp"

namespace grasp::cli {
namespace {

// The default weights with NAME=VALUE items applied; an empty item is skipped.
// @throws std::invalid_argument naming the option.
template <class Weights>
Weights parse_weights(const char* option, const std::vector<std::string>& items) {
  Weights w;
  std::vector<std::string> seen;
  for (const std::string& item : items) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument(std::string(option) + ": '" + item + "' is not NAME=VALUE");
    const std::string name = item.substr(0, eq);
    double value;
    try {
      value = std::stod(item.substr(eq + 1));
    } catch (const std::exception&) {
      throw std::invalid_argument(std::string(option) + ": " + name + ": not a number");
    }
    if (std::find(seen.begin(), seen.end(), name) != seen.end())
      throw std::invalid_argument(std::string(option) + ": " + name +
                                  " is given twice; give each term once");
    seen.push_back(name);
    set_weight(&w, name, value, Spelling::kCli);
  }
  return w;
}

void add_mesh_options(CLI::App* cmd, PlanArgs* a) {
  PlanRequest& r = a->request;
  cmd->add_option("--units", r.units, "Units of the mesh file: m, cm, mm or in")
      ->check(CLI::IsMember({"m", "cm", "mm", "in"}))
      ->default_str("m");
  cmd->add_option_function<double>(
      "--scale", [&r](double v) { r.scale = v; }, "Metres per mesh unit (overrides --units)");
  static_assert(std::is_same_v<std::size_t, std::uint64_t>, "size_t is the 64-bit count");
  add_count_option(cmd, "--max-triangles", &r.max_triangles, 1, 1'000'000'000'000,
                   "Refuse meshes with more triangles")
      ->default_str("5000000");
  cmd->add_option_function<double>(
      "--mass", [&r](double v) { r.mass = v; }, "Object mass [kg] (default: density x volume)");
  cmd->add_option("--density", r.density, "Density [kg/m^3] when --mass is not given")
      ->default_str("1000");
  add_triple_option(
      cmd, "--gravity", [&r](const Eigen::Vector3d& g) { r.gravity_O = g; },
      "Gravity X,Y,Z in the mesh frame [m/s^2]")
      ->default_str("0,0,-9.81");
  add_triple_option(
      cmd, "--com", [&r](const Eigen::Vector3d& c) { r.com_O = c; },
      "Centre of mass X,Y,Z [m] (default: the solid's; an open mesh's is estimated by "
      "filling its holes)");
  cmd->add_option("--load", a->load,
                  "JSON wrench {force, point, couple} the fingers apply, instead of the weight");
}

void add_sampling_options(CLI::App* cmd, PlanArgs* a) {
  PlanOptions& p = a->request.plan;
  a->fingers_option = cmd->add_option("--fingers", p.sampler.fingers,
                                      "Number of fingers, 2 to 5 (default 3, or the --hand's)")
                          ->check(CLI::Range(2, 5))
                          ->default_str("3");
  cmd->add_option("--candidates", p.sampler.candidates, "Candidate contact sets to make")
      ->check(CLI::Range(1, 10'000'000))
      ->default_str("1000");
  add_count_option(cmd, "--seed", &p.sampler.seed, 0, UINT64_MAX, "Random seed")->default_str("0");
  cmd->add_option("--mu", p.sampler.mu, "Friction coefficient at every fingertip, (0, 10]")
      ->default_str("0.5");
  cmd->add_option("--safety", p.safety_factor,
                  "Squeeze for mu/SAFETY, judge slip against mu (1 = the paper exactly)")
      ->default_str("1.25");
  cmd->add_option("--hand", a->hand,
                  "Hand: a preset (parallel-jaw, three-finger, four-finger: URDF hands; "
                  "fingertips: the contact-level model), a URDF's grasp description or a "
                  "fingertip-model JSON file; default by --fingers");
}

void add_ranking_options(CLI::App* cmd, PlanArgs* a, bool with_threads) {
  PlanOptions& p = a->request.plan;
  cmd->add_option("--top", p.top, "How many grasps to print")
      ->check(CLI::Range(1, 1'000'000))
      ->default_str("10");
  cmd->add_option_function<std::vector<std::string>>(
         "--weights",
         [&p](const std::vector<std::string>& items) {
           p.weights = parse_weights<HeuristicWeights>("--weights", items);
         },
         "Posture heuristic weights, e.g. "
         "concurrency=0.3,axis=0.3,friction=0.2,force=0.1,isotropy=0.1")
      ->delimiter(',')
      ->allow_extra_args(false);
  cmd->add_option_function<std::vector<std::string>>(
         "--rank-weights",
         [&p](const std::vector<std::string>& items) {
           p.ranking = parse_weights<RankingWeights>("--rank-weights", items);
         },
         "Score weights within a tier, e.g. posture=0.2,epsilon=0.4,force=0.4")
      ->delimiter(',')
      ->allow_extra_args(false);
  cmd->add_option("--refine", p.refine,
                  "Candidates (best posture first) the refinement checks; at least --top")
      ->check(CLI::Range(1, 1'000'000))
      ->default_str("100");
  add_names_option(cmd, "--strategies", p.sampler.strategies, strategy_names(),
                   "Candidate strategies, comma-separated")
      ->delimiter(',')
      ->allow_extra_args(false)
      ->default_str("random,antipodal,symmetric,closing");
  if (with_threads)
    cmd->add_option("--threads", p.threads, "Worker threads (0: all cores)")
        ->check(CLI::Range(0, 1024))
        ->default_str("0");
  add_names_option(cmd, "--method", p.solve.method, method_names(), "Equilibrating forces: I or II")
      ->default_str("I");
  add_names_option(cmd, "--interaction", p.solve.interaction, interaction_names(),
                   "Interaction forces: paper, combinatorial, lp, centroid")
      ->default_str("paper");
}

}  // namespace

void add_plan_options(CLI::App* cmd, PlanArgs* args, bool with_threads) {
  add_mesh_options(cmd, args);
  add_sampling_options(cmd, args);
  add_ranking_options(cmd, args, with_threads);
}

PlanRequest build_request(const PlanArgs& args) {
  PlanRequest req = args.request;
  if (!args.load.empty()) {
    req.load = read_load_file(args.load);
    req.load_source = args.load;
  }
  if (!args.hand.empty()) {
    req.hand = load_hand(args.hand);
    int& n = req.plan.sampler.fingers;
    const bool given = args.fingers_option != nullptr && args.fingers_option->count() > 0;
    if (!given && (n < req.hand->min_fingers || n > req.hand->max_fingers))
      n = req.hand->min_fingers;
  } else if (req.plan.sampler.fingers >= 2 && req.plan.sampler.fingers <= 5) {
    req.hand = load_hand(default_hand_name(req.plan.sampler.fingers));
  }
  check_request(req, Spelling::kCli);
  return req;
}

}  // namespace grasp::cli

#pragma once
// What a person at a terminal sees: the human summaries of plan and solve, the
// choice between them and JSON, and the warnings (demoted, deduplicated, by
// verbosity). Scripts that pipe the output get the JSON, unchanged.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "grasp/io/json_io.hpp"
#include "grasp/plan/plan_mesh.hpp"
#include "grasp/solve/force_distribution.hpp"

namespace grasp::cli {

enum class Verbosity { kQuiet, kNormal, kVerbose };

// --format auto|json|summary, --quiet and --verbose.
struct OutputStyle {
  std::string format{"auto"};
  bool quiet{false};
  bool verbose{false};
  Verbosity verbosity() const {
    return quiet ? Verbosity::kQuiet : verbose ? Verbosity::kVerbose : Verbosity::kNormal;
  }
};
void add_output_style_options(CLI::App* cmd, OutputStyle* style);

// The summary goes out when asked for, or by default when standard output is a
// terminal and no -o file was given; JSON otherwise.
bool wants_summary(const OutputStyle& style, const std::string& output);

// Prints the warnings to stderr as "grasp: warning: ...": none when quiet, the
// minor library messages only when verbose, each distinct one once with its count
// (condense_warnings, grasp/common/messages.hpp).
void print_warnings(const std::vector<std::string>& warnings, Verbosity verbosity);

// A few lines for a person: the mesh, load and hand; a table of the top grasps;
// the best grasp's contacts; the timings (verbose: by stage, with the candidate
// statistics); and how to get the JSON.
std::string plan_summary(const MeshPlan& plan, Verbosity verbosity);

// The same for solve: feasible or why not, the forces and friction use per contact.
std::string solve_summary(const SolveProblem& problem, const ForceDistribution& d,
                          const std::string& input);

}  // namespace grasp::cli

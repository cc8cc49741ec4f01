#pragma once
// The plan options that `grasp plan` and `grasp batch` share.

#include <string>

#include <CLI/CLI.hpp>

#include "grasp/plan/plan_mesh.hpp"

namespace grasp::cli {

// What the options fill: the request itself, and the few values that need files
// or a check after parsing.
struct PlanArgs {
  PlanRequest request;                   // mesh_path is left to the subcommand
  std::string load;                      // --load file
  std::string hand;                      // --hand preset or file
  CLI::Option* fingers_option{nullptr};  // to tell a --fingers given from the default
};

// Adds the plan options to `cmd`; --threads (threads within one plan) only when
// `with_threads`.
void add_plan_options(CLI::App* cmd, PlanArgs* args, bool with_threads);

// The request with --mass, --scale, --load and --hand applied; a --hand without
// --fingers takes its own finger count when the default 3 does not fit it.
// @throws std::invalid_argument naming the option or file.
PlanRequest build_request(const PlanArgs& args);

}  // namespace grasp::cli

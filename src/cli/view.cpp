// grasp view: a plan (or batch output) as a self-contained HTML page.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/common.hpp"
#include "cli/summary.hpp"
#include "grasp/io/json_io.hpp"
#include "grasp/io/viewer.hpp"

namespace grasp::cli {
namespace {

struct ViewArgs {
  std::string input;
  std::string output;
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

int run_view(const ViewArgs& args) {
  refuse_same_files({{"the input", args.input}, {"-o", args.output}});
  const std::string text = read_text_file(args.input);
  std::vector<std::string> warnings;
  std::string html;
  if (ends_with(args.input, ".jsonl")) {
    const std::vector<ViewerItem> items = viewer_items_from_batch(text, args.input, &warnings);
    html = gallery_html(items);
  } else {
    html = plan_viewer_html(viewer_item_from_plan(text, args.input, &warnings));
  }
  print_warnings(warnings, Verbosity::kNormal);
  emit(html, args.output);
  return kExitOk;
}

}  // namespace

Command add_view_command(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Write a self-contained HTML page showing a plan in 3D (or, for grasp batch's .jsonl, "
      "a gallery of the objects with their best grasps)");
  cmd->add_option("input", args->input, "A plan document (grasp plan's JSON) or a .jsonl")
      ->required();
  cmd->add_option("-o,--output", args->output,
                  "Write the page here (atomically) instead of standard output");
  return {cmd, [args] { return run_view(*args); }};
}

}  // namespace grasp::cli

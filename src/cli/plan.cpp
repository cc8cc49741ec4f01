// grasp plan: ranked fingertip grasps on one mesh, as JSON.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/common.hpp"
#include "cli/plan_options.hpp"
#include "cli/summary.hpp"
#include "grasp/io/json_io.hpp"
#include "grasp/io/moveit.hpp"
#include "grasp/io/scene_export.hpp"
#include "grasp/io/plan_json.hpp"
#include "grasp/io/viewer.hpp"
#include "grasp/plan/plan_mesh.hpp"

namespace grasp::cli {
namespace {

struct PlanCommandArgs {
  PlanArgs plan;
  std::string output;
  std::string html;
  std::string moveit;
  std::string scene;
  MoveItOptions moveit_options;
  OutputStyle style;
};

int run_plan(const PlanCommandArgs& args) {
  refuse_same_files({{"the mesh", args.plan.request.mesh_path},
                     {"-o", args.output},
                     {"--html", args.html},
                     {"--moveit", args.moveit},
                     {"--export-scene", args.scene}});
  const PlanRequest request = build_request(args.plan);
  const LoadedMesh loaded = load_plan_mesh(request);
  const MeshPlan plan = plan_mesh(request, loaded);
  print_warnings(plan.warnings, args.style.verbosity());
  const std::string text = dump_pretty(plan_json(plan));
  if (wants_summary(args.style, args.output)) {
    std::cout << plan_summary(plan, args.style.verbosity());
    if (!args.output.empty() && args.output != "-") emit(text, args.output);
  } else {
    emit(text, args.output);
  }
  if (!args.html.empty()) {  // the same page as grasp view on the JSON
    std::vector<std::string> warnings;
    emit(plan_viewer_html(viewer_item_from_plan(text, plan.mesh.file, &warnings)), args.html);
  }
  if (!args.moveit.empty())
    emit(moveit_grasps_yaml(text, plan.mesh.file, args.moveit_options), args.moveit);
  if (!args.scene.empty()) emit(scene_glb(loaded.mesh, plan), args.scene);
  if (plan.holds()) return kExitOk;
  std::cerr << "grasp: " << plan.mesh.file << ": " << why_none(plan) << "\n";
  return kExitNoAnswer;
}

}  // namespace

Command add_plan_command(CLI::App& app) {
  auto args = std::make_shared<PlanCommandArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Plan ranked fingertip grasps on a mesh (STL, OBJ, PLY, OFF, glTF, DAE, 3MF...)");
  cmd->add_option("mesh", args->plan.request.mesh_path, "Mesh file")->required();
  cmd->add_option("-o,--output", args->output,
                  "Write the JSON here (atomically) instead of standard output");
  cmd->add_option("--html", args->html,
                  "Also write the page grasp view makes of the plan here (self-contained HTML)");
  cmd->add_option("--moveit", args->moveit,
                  "Also write the grasps as MoveIt's moveit_msgs/Grasp (YAML) here");
  cmd->add_option("--export-scene", args->scene,
                  "Also write the object and the hand at each returned grasp as a glTF binary "
                  "scene (.glb) here");
  add_moveit_options(cmd, &args->moveit_options);
  add_output_style_options(cmd, &args->style);
  add_plan_options(cmd, &args->plan, /*with_threads=*/true);
  return {cmd, [args] { return run_plan(*args); }};
}

}  // namespace grasp::cli

// grasp export: a plan's grasps in a robot planner's format (MoveIt's today).
#include <memory>
#include <string>

#include "cli/common.hpp"
#include "grasp/io/json_io.hpp"
#include "grasp/io/moveit.hpp"

namespace grasp::cli {
namespace {

struct ExportArgs {
  std::string input;
  std::string output;
  std::string format{"moveit"};
  MoveItOptions moveit;
};

int run_export(const ExportArgs& args) {
  refuse_same_files({{"the input", args.input}, {"-o", args.output}});
  emit(moveit_grasps_yaml(read_text_file(args.input), args.input, args.moveit), args.output);
  return kExitOk;
}

}  // namespace

void add_moveit_options(CLI::App* cmd, MoveItOptions* o) {
  cmd->add_option("--frame-id", o->frame_id,
                  "MoveIt: the frame_id of the poses and directions (the object's frame)")
      ->capture_default_str();
  cmd->add_option("--opening-joint", o->opening_joint,
                  "MoveIt, fingertip model only: the joint the two-finger postures set to the jaw "
                  "opening [m] (URDF hands use their own joints)")
      ->capture_default_str();
  cmd->add_option("--ros", o->ros, "MoveIt: the message layout, ROS 1 or ROS 2 (durations)")
      ->check(CLI::IsMember({1, 2}))
      ->capture_default_str();
  cmd->add_option("--posture-time", o->posture_time,
                  "MoveIt: time_from_start of the postures [s]")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
}

Command add_export_command(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "export", "Write a plan's grasps for a robot planner: MoveIt's moveit_msgs/Grasp, as YAML");
  cmd->add_option("input", args->input, "A plan document (grasp plan's JSON)")->required();
  cmd->add_option("-o,--output", args->output,
                  "Write here (atomically) instead of standard output");
  cmd->add_option("--to", args->format, "The format")
      ->check(CLI::IsMember({"moveit"}))
      ->capture_default_str();
  add_moveit_options(cmd, &args->moveit);
  return {cmd, [args] { return run_export(*args); }};
}

}  // namespace grasp::cli

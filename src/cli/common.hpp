#pragma once
// Shared by the grasp executable's files: exit codes, the subcommands, and the
// option helpers that sit on top of CLI11.

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include "grasp/io/moveit.hpp"
#include "grasp/plan/options.hpp"
#include "grasp/solve/force_distribution.hpp"

namespace grasp::cli {

constexpr int kExitOk = 0;        // success (solve: feasible)
constexpr int kExitNoAnswer = 1;  // no answer: infeasible, no grasp, an object failed
constexpr int kExitInvalid = 2;   // invalid input or usage; nothing on stdout
constexpr int kExitOutput = 3;    // an output could not be written
constexpr int kExitInternal = 4;  // a bug

// A registered subcommand: run() after a parse that selected it; it returns the
// exit code and throws the library's exceptions (main maps them to codes).
struct Command {
  CLI::App* app{nullptr};
  std::function<int()> run;
};

Command add_solve_command(CLI::App& app);
Command add_plan_command(CLI::App& app);
Command add_batch_command(CLI::App& app);
Command add_view_command(CLI::App& app);
Command add_export_command(CLI::App& app);
// --frame-id and --opening-joint (export, and plan --moveit).
void add_moveit_options(CLI::App* cmd, MoveItOptions* o);

// Whether two paths name the same file, existing or not ("" and "-" name none).
bool same_file(const std::string& a, const std::string& b);

// Refuses (std::invalid_argument) two of `paths` that name the same file: each pair
// is {option, path}; an output that is an input would be destroyed.
void refuse_same_files(const std::vector<std::pair<std::string, std::string>>& paths);

// Writes text to standard output ("" or "-") or atomically to the file.
// @throws OutputError.
void emit(const std::string& text, const std::string& output);

// Option values by name (grasp/plan/options.hpp: method_names(), ...).
using grasp::Names;

// An option whose values are names, stored as what they stand for: into an E, or
// with ->delimiter(',') into a std::vector<E>. Another value is a usage error
// "--NAME: X not in {a,b}" (CLI11's IsMember).
template <typename E, typename Target>
CLI::Option* add_names_option(CLI::App* cmd, const std::string& name, Target& target,
                              const Names<E>& names, const std::string& help) {
  std::vector<std::string> keys;
  for (const auto& n : names) keys.push_back(n.first);
  // transform() puts each validator first: IsMember (added last) checks the name,
  // then the Transformer turns it into the value.
  return cmd->add_option(name, target, help)
      ->transform(CLI::Transformer(names).description(""))
      ->transform(CLI::IsMember(keys))
      ->type_name("TEXT");
}

// A whole-number option in [lo, hi], read as digits only: "-1" or a number past the
// type's range is an error naming the option ("--seed: must be a whole number in [0,
// 18446744073709551615], got '-1'"), not a wrapped value.
CLI::Option* add_count_option(CLI::App* cmd, const std::string& name, std::uint64_t* target,
                              std::uint64_t lo, std::uint64_t hi, const std::string& help);

// An "X,Y,Z" option; set() receives the three numbers. Anything else throws
// std::invalid_argument from the parse, naming the option ("--gravity: '1,2' is not
// X,Y,Z (three numbers)"): grasp's own message, which main reports as it reports
// input errors.
CLI::Option* add_triple_option(CLI::App* cmd, const std::string& name,
                               std::function<void(const Eigen::Vector3d&)> set,
                               const std::string& help);

}  // namespace grasp::cli

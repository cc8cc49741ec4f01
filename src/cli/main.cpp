// grasp: the command-line tool. Parses, calls the library, writes. Exit codes:
//   0 success (solve: feasible), 1 no answer (solve: infeasible; JSON still printed),
//   2 invalid input or usage (message on stderr, nothing on stdout),
//   3 output could not be written, 4 internal error.
// The subcommands are in solve.cpp, plan.cpp and batch.cpp.
#include <exception>
#include <iostream>
#include <stdexcept>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/common.hpp"
#include "grasp/common/errors.hpp"

namespace {

using namespace grasp::cli;

// Help and --version print and succeed; any other parse error is a usage error.
int parse_error(const CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
  std::cerr << "grasp: " << e.what() << "\nRun 'grasp --help' for usage.\n";
  return kExitInvalid;
}

// Parses the arguments and runs the subcommand they select.
int parse_and_run(CLI::App& app, const std::vector<Command>& commands, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return parse_error(app, e);
  }
  for (const Command& command : commands)
    if (*command.app) return command.run();
  return kExitInvalid;
}

// Runs `body`, mapping the library's exception kinds to exit codes. The option
// checks of common.hpp throw std::invalid_argument during parsing, too.
template <typename Body>
int mapping_exceptions(Body body) {
  try {
    return body();
  } catch (const std::invalid_argument& e) {  // InputError, FileError and older code
    std::cerr << "grasp: error: " << e.what() << "\n";
    return kExitInvalid;
  } catch (const grasp::OutputError& e) {
    std::cerr << "grasp: error: " << e.what() << "\n";
    return kExitOutput;
  } catch (const std::exception& e) {
    std::cerr << "grasp: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"grasp: fingertip grasps and finger forces after Kumar & Waldron (1987)"};
  app.set_version_flag("--version", "grasp 0.1.0");
  app.require_subcommand(1);
  const std::vector<Command> commands{add_solve_command(app), add_plan_command(app),
                                      add_batch_command(app), add_view_command(app),
                                      add_export_command(app)};
  return mapping_exceptions([&] { return parse_and_run(app, commands, argc, argv); });
}

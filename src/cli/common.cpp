#include "cli/common.hpp"

#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "grasp/common/errors.hpp"
#include "grasp/io/atomic_file.hpp"

namespace grasp::cli {
namespace {

// "X,Y,Z" to a vector. @throws std::invalid_argument naming the option.
Eigen::Vector3d parse_triple(const std::string& text, const std::string& option) {
  const std::string not_triple = option + ": '" + text + "' is not X,Y,Z (three numbers)";
  Eigen::Vector3d v;
  std::stringstream ss(text);
  std::string item;
  int k = 0;
  while (std::getline(ss, item, ',')) {
    if (k >= 3) throw std::invalid_argument(not_triple);
    try {
      size_t used = 0;
      v(k) = std::stod(item, &used);
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw std::invalid_argument(not_triple);
    }
    if (!std::isfinite(v(k))) throw std::invalid_argument(option + ": values must be finite");
    ++k;
  }
  if (k != 3 || std::getline(ss, item, ',')) throw std::invalid_argument(not_triple);
  return v;
}

}  // namespace

void emit(const std::string& text, const std::string& output) {
  if (output.empty() || output == "-") {
    std::cout << text << std::flush;
    if (!std::cout) throw OutputError("standard output: write failed");
  } else {
    write_file_atomically(output, text);
  }
}

CLI::Option* add_triple_option(CLI::App* cmd, const std::string& name,
                               std::function<void(const Eigen::Vector3d&)> set,
                               const std::string& help) {
  return cmd->add_option_function<std::string>(
      name, [name, set](const std::string& text) { set(parse_triple(text, name)); }, help);
}

}  // namespace grasp::cli

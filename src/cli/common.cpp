#include "cli/common.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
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

// Whether two paths name the same file, existing or not ("" names none).
bool same_file(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty() || a == "-" || b == "-") return false;
  std::error_code ec;
  const auto resolved = [&ec](const std::string& p) {
    return std::filesystem::weakly_canonical(std::filesystem::absolute(p, ec), ec)
        .lexically_normal();
  };
  return resolved(a) == resolved(b);
}

void refuse_same_files(const std::vector<std::pair<std::string, std::string>>& paths) {
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (same_file(paths[i].second, paths[j].second))
        throw std::invalid_argument(paths[i].second + ": " + paths[j].first + " and " +
                                    paths[i].first + " name the same file; give each its own path");
}

CLI::Option* add_count_option(CLI::App* cmd, const std::string& name, std::uint64_t* target,
                              std::uint64_t lo, std::uint64_t hi, const std::string& help) {
  return cmd
      ->add_option_function<std::string>(
          name,
          [=](const std::string& text) {
            std::uint64_t v = 0;
            const char* end = text.data() + text.size();
            const auto r = std::from_chars(text.data(), end, v);
            if (text.empty() || r.ec != std::errc() || r.ptr != end || v < lo || v > hi)
              throw std::invalid_argument(name + ": must be a whole number in [" +
                                          std::to_string(lo) + ", " + std::to_string(hi) +
                                          "], got '" + text + "'");
            *target = v;
          },
          help)
      ->type_name("UINT");
}

CLI::Option* add_triple_option(CLI::App* cmd, const std::string& name,
                               std::function<void(const Eigen::Vector3d&)> set,
                               const std::string& help) {
  return cmd->add_option_function<std::string>(
      name, [name, set](const std::string& text) { set(parse_triple(text, name)); }, help);
}

}  // namespace grasp::cli

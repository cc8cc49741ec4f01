#pragma once
// Helpers for the tests of the mesh loader's pre-checks (tests/mesh/precheck_*_test.cpp):
// the fixture folders, files written to a temporary folder, and refusals.

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#ifndef GRASP_SOURCE_DIR
#error "GRASP_SOURCE_DIR must name the repository's root (-DGRASP_SOURCE_DIR=\"...\")"
#endif

namespace grasp::testing {

inline std::string mesh_file(const std::string& name) {
  return std::string(GRASP_SOURCE_DIR) + "/meshes/" + name;
}
inline std::string mesh_fixture(const std::string& name) {
  return std::string(GRASP_SOURCE_DIR) + "/tests/data/mesh/" + name;
}

/// The bytes of a file.
inline std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// A fresh folder under the test temp dir, removed at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    path_ = std::filesystem::path(::testing::TempDir()) /
            ("grasp_precheck_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// Writes `bytes` to the file `name` in the folder; returns its path.
  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream out(file(name), std::ios::binary);
    out << bytes;
    return file(name);
  }

 private:
  std::filesystem::path path_;
  static inline int counter_ = 0;
};

/// `f()` throws std::invalid_argument whose message starts with "<path>: " and
/// contains `piece`.
template <typename F>
::testing::AssertionResult Refuses(F&& f, const std::string& path, const std::string& piece) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    if (msg.rfind(path + ": ", 0) != 0)
      return ::testing::AssertionFailure() << "the message does not start with the path: " << msg;
    if (msg.find(piece) == std::string::npos)
      return ::testing::AssertionFailure() << "the message lacks '" << piece << "': " << msg;
    return ::testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw another exception: " << e.what();
  }
  return ::testing::AssertionFailure() << "accepted, expected a refusal saying '" << piece << "'";
}

/// The message `f()` throws as std::invalid_argument, "" if it does not throw.
template <typename F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace grasp::testing

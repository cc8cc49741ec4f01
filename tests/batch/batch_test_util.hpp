#pragma once
// Helpers for the batch stage's tests: a scratch folder, files, the shipped meshes.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "grasp/plan/plan_mesh.hpp"

namespace grasp::testing {

/// A fresh folder under the test temp dir, removed at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    path_ = std::filesystem::path(::testing::TempDir()) /
            ("grasp_batch_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string path(const std::string& name) const { return (path_ / name).string(); }
  /// Writes `bytes` to `name` (creating folders) and returns its path.
  std::string write(const std::string& name, const std::string& bytes) const {
    std::filesystem::create_directories((path_ / name).parent_path());
    std::ofstream out(path(name), std::ios::binary);
    out << bytes;
    return path(name);
  }

 private:
  std::filesystem::path path_;
  static inline int counter_ = 0;
};

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A mesh shipped in meshes/.
inline std::string shipped_mesh(const std::string& name) {
  return std::string(GRASP_SOURCE_DIR) + "/meshes/" + name;
}

/// A plan request that is quick to run: few candidates, a fixed seed.
inline PlanRequest quick_request() {
  PlanRequest r;
  r.plan.sampler.candidates = 20;
  r.plan.sampler.seed = 3;
  r.plan.top = 3;
  return r;
}

}  // namespace grasp::testing

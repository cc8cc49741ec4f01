#pragma once
// Helpers for the tests of the mesh loader's pre-checks (tests/mesh/precheck_*_test.cpp):
// the fixture folders, files written to a temporary folder, and refusals.

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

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

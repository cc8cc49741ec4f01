#pragma once
// Helpers for the batch stage's tests: the shipped meshes, a quick request
// (the scratch folder is support/scratch_dir.hpp).

#include <string>

#include <gtest/gtest.h>

#include "grasp/plan/plan_mesh.hpp"
#include "support/scratch_dir.hpp"

namespace grasp::testing {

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

#pragma once
// GLPK keeps one environment per thread (glp_init_env on first use) and frees it
// only when that thread calls glp_free_env. Worker threads of parallel_for would
// leak theirs at exit; every GLPK user calls glpk_thread_env() first, so a
// thread-local guard frees the environment when its thread ends.
#include <glpk.h>

namespace grasp::detail {

struct GlpkThreadEnv {
  GlpkThreadEnv() = default;
  GlpkThreadEnv(const GlpkThreadEnv&) = delete;
  GlpkThreadEnv& operator=(const GlpkThreadEnv&) = delete;
  ~GlpkThreadEnv() { glp_free_env(); }
};

/// Registers the calling thread's GLPK environment for release at thread exit.
inline void glpk_thread_env() {
  thread_local GlpkThreadEnv guard;
  (void)guard;
}

}  // namespace grasp::detail

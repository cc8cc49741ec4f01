#!/usr/bin/env bash
# The whole test suite again, built with AddressSanitizer and
# UndefinedBehaviorSanitizer (any report fails the run), in build-sanitize/.
# The Python module is left out: an instrumented extension needs libasan preloaded
# into the interpreter; its C++ code is the library's, which this run covers.
# -O1 rather than Release's -O3, for a quicker build on 2 cores; without
# -ffast-math the floating-point results are the same (the golden test checks).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release -DGRASP_SANITIZE=ON -DGRASP_WERROR=ON \
  -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
  -DGRASP_BUILD_BENCH=OFF -DGRASP_BUILD_PYTHON=OFF ${GRASP_CMAKE_ARGS:-} >/dev/null
cmake --build build-sanitize -j"$(nproc)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export GRASP_SANITIZED=1  # tests that must expect the sanitizers' own behaviour read it
ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)"

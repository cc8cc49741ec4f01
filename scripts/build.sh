#!/usr/bin/env bash
# Installs the dependencies, then configures and builds grasp (Release) in build/,
# and installs the Python module for /usr/bin/python3 (scripts/install_python.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${GRASP_CMAKE_ARGS:-} >/dev/null
cmake --build build -j"$(nproc)"
bash scripts/install_python.sh

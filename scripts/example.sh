#!/usr/bin/env bash
# One command for a newcomer: install, build, and run the main job on a bundled
# example (the paper's hex nut): the finger forces as JSON on standard output.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >&2
./build/grasp solve examples/hex_nut.json

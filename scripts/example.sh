#!/usr/bin/env bash
# One command for a newcomer: install, build, and run the main job on a bundled
# example: `grasp plan` on the mug in meshes/, its three best grasps: a summary on a
# terminal, the JSON document when piped (build messages go to stderr).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >&2
./build/grasp plan meshes/mug.obj --top 3

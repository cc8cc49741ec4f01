#!/usr/bin/env bash
# Our own evaluation of the planner's answers (issue 8): plans every mesh in
# ../shared/datasets/ycb/ and meshes/ at 2, 3 and 4 fingers, checks every
# returned grasp independently with build/grasp_check (or $GRASP_CHECK), and
# prints a table.
#   bash bench/eval_grasps.sh [build] [extra plan options...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
shift || true
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
meshes=("$root"/meshes/{box,cylinder,hex_nut,mug,sphere}.obj)
ycb=$root/../shared/datasets/ycb
if [ -d "$ycb" ]; then meshes+=("$ycb"/*.obj); else echo "($ycb absent: YCB rows skipped)" >&2; fi
for fingers in 2 3 4; do
  for m in "${meshes[@]}"; do
    name=$(basename "$m" .obj)
    out="$tmp/$name.$fingers.json"
    rc=0
    "$build/grasp" plan "$m" --fingers "$fingers" --seed 7 --mu 0.5 --candidates 1000 --top 20 \
      --threads 1 "$@" -o "$out" 2>/dev/null || rc=$?
    if [ -f "$out" ]; then
      "${GRASP_CHECK:-$build/grasp_check}" "$out" >"$out.check"
    fi
    echo "$name $fingers $rc" >>"$tmp/runs"
  done
done
python3 "$root/bench/eval_table.py" "$tmp"

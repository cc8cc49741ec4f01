#!/usr/bin/env bash
# Plan time per YCB object with the URDF hands (inverse kinematics and FCL on every
# link) against the parametric fingertip model they replace as the default
# (fingertips-2 for 2 fingers, fingertips for 3 and 4), interleaved run by run:
# 1000 candidates, one thread, stats.seconds.total, medians. Also the share of
# candidates the hand reaches and of returned grasps that hold.
#   bash bench/hand_plan_time.sh GRASP [repeats]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
grasp=$1 repeats=${2:-3}
ycb=$root/../shared/datasets/ycb
[ -d "$ycb" ] || { echo "no $ycb" >&2; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for fingers in 2 3 4; do
  base=fingertips; [ "$fingers" = 2 ] && base=fingertips-2
  for m in "$ycb"/*.obj; do
    for r in $(seq "$repeats"); do
      for hand in default "$base"; do
        args=(); [ "$hand" = default ] || args=(--hand "$hand")
        "$grasp" plan "$m" --fingers "$fingers" "${args[@]}" --seed 7 --threads 1 -o "$tmp/out.json" \
          2>/dev/null || true
        python3 - "$hand" "$fingers" "$(basename "$m" .obj)" "$tmp/out.json" >>"$tmp/times" <<'PY'
import json, sys
d = json.load(open(sys.argv[4])); s = d["stats"]
reached = s["candidates"] - sum(v for k, v in s["rejected"].items() if k in (
    "unreachable", "tip_misaligned", "out_of_span"))
print(sys.argv[1], sys.argv[2], sys.argv[3], s["seconds"]["total"], reached / max(1, s["candidates"]),
      sum(g["holds"] for g in d["grasps"]), len(d["grasps"]))
PY
      done
    done
  done
done
python3 - "$tmp/times" <<'PY'
import collections, statistics, sys
t = collections.defaultdict(list); extra = {}
for line in open(sys.argv[1]):
    hand, fingers, mesh, s, reached, holds, returned = line.split()
    key = ("urdf" if hand == "default" else "tips", fingers, mesh)
    t[key].append(float(s)); extra[key] = (float(reached), int(holds), int(returned))
ratios = collections.defaultdict(list)
print("fingers object             fingertips  urdf hand  ratio  reached  holding/returned")
for (kind, fingers, mesh), v in sorted(t.items()):
    if kind != "urdf":
        continue
    base = statistics.median(t[("tips", fingers, mesh)])
    ratios[fingers].append(statistics.median(v) / base)
    reached, holds, returned = extra[(kind, fingers, mesh)]
    print(f"{fingers:7s} {mesh:18s} {base:9.3f} s {statistics.median(v):8.3f} s {ratios[fingers][-1]:6.2f} "
          f"{reached:7.2f}  {holds}/{returned}")
for f in sorted(ratios):
    print(f"{f} fingers: median ratio {statistics.median(ratios[f]):.2f}, largest {max(ratios[f]):.2f}")
PY

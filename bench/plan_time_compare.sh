#!/usr/bin/env bash
# Per-object plan time of two builds, interleaved run by run so that both see the
# same machine load: YCB and meshes/ at 2, 3 and 4 fingers, 1000 candidates, one
# thread, stats.seconds.total. Prints the median ratio NEW / OLD per finger count
# and overall.
#   bash bench/plan_time_compare.sh OLD/grasp NEW/grasp [repeats]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
old=$1 new=$2 repeats=${3:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
meshes=("$root"/meshes/{box,cylinder,hex_nut,mug,sphere}.obj)
ycb=$root/../shared/datasets/ycb
if [ -d "$ycb" ]; then meshes+=("$ycb"/*.obj); fi
for fingers in 2 3 4; do
  for m in "${meshes[@]}"; do
    for r in $(seq "$repeats"); do
      for which in old new; do
        bin=$old; [ "$which" = new ] && bin=$new
        "$bin" plan "$m" --fingers "$fingers" --seed 7 --candidates 1000 --top 20 --threads 1 \
          -o "$tmp/out.json" 2>/dev/null || true
        python3 -c "import json,sys; print(sys.argv[1], sys.argv[2], sys.argv[3], json.load(open(sys.argv[4]))['stats']['seconds']['total'])" \
          "$which" "$fingers" "$(basename "$m")" "$tmp/out.json" >>"$tmp/times"
      done
    done
  done
done
python3 - "$tmp/times" <<'PY'
import collections, statistics, sys
t = collections.defaultdict(list)
for line in open(sys.argv[1]):
    which, fingers, mesh, s = line.split()
    t[(which, fingers, mesh)].append(float(s))
ratios = collections.defaultdict(list)
for (which, fingers, mesh), v in sorted(t.items()):
    if which == "new":
        old = statistics.median(t[("old", fingers, mesh)])
        ratios[fingers].append(statistics.median(v) / old)
        print(f"{fingers} {mesh:24s} old {old:.3f} s, new {statistics.median(v):.3f} s, ratio {ratios[fingers][-1]:.3f}")
for f in sorted(ratios):
    r = ratios[f]
    print(f"{f} fingers: new/old plan time per object, median {statistics.median(r):.3f}, max {max(r):.3f} ({len(r)} objects)")
allr = [x for r in ratios.values() for x in r]
print(f"all: median {statistics.median(allr):.3f}, max {max(allr):.3f}")
PY

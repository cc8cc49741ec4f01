#!/usr/bin/env bash
# Stage timings of `grasp plan` at default settings on the YCB objects and on a
# ~100k-triangle mesh, plus wall time and peak memory (GNU time).
#   bash bench/plan_bench.sh [build/grasp] [repeats]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
grasp=${1:-$root/build/grasp}
repeats=${2:-3}
ycb=$root/../shared/datasets/ycb
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 "$root/scripts/make_meshes.py" --sphere-triangles 100000 "$tmp/sphere_100k.obj" >/dev/null
meshes=("$tmp/sphere_100k.obj")
if [ -d "$ycb" ]; then meshes+=("$ycb"/*.obj); else echo "($ycb absent: YCB rows skipped)"; fi
printf '%-22s %9s %7s %7s %7s %7s %7s %7s %7s %7s %8s %7s\n' mesh triangles load surface sample reach solve score refine total wall_s peak_MB
for m in "${meshes[@]}"; do
  for r in $(seq "$repeats"); do
    /usr/bin/time -f '%e %M' -o "$tmp/time.$r" "$grasp" plan "$m" -o "$tmp/out.$r.json" 2>/dev/null || true
  done
  python3 - "$m" "$tmp" "$repeats" <<'PY'
import json, os, statistics, sys
m, tmp, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
runs = [json.load(open(f"{tmp}/out.{r}.json")) for r in range(1, n + 1)]
times = [open(f"{tmp}/time.{r}").read().split() for r in range(1, n + 1)]
med = lambda xs: statistics.median(xs)
sec = lambda k: med([d["stats"]["seconds"].get(k, 0.0) for d in runs])
print(f"{os.path.basename(m):22s} {runs[0]['mesh']['triangles']:9d} " +
      " ".join(f"{sec(k):7.3f}" for k in ["load", "surface", "sampling", "reachability", "solve", "scoring", "refine", "total"]) +
      f" {med([float(t[0]) for t in times]):8.3f} {med([int(t[1]) for t in times]) / 1024:7.1f}")
PY
done
echo "(medians of $repeats runs; reachability/solve/scoring are summed over threads)"

#!/usr/bin/env bash
# Stage timings of `grasp plan` at default settings on two 100k-triangle meshes (a
# UV sphere and a lumpy, non-convex one, both generated) and the YCB objects, plus
# wall time and peak memory (GNU time) and, as the baseline of issue 9, the wall
# time of reading the same file with `assimp info` (Debian's assimp-utils; the
# column is left out when it is not installed).
#   bash bench/plan_bench.sh [build/grasp] [repeats] [threads]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
grasp=${1:-$root/build/grasp}
repeats=${2:-3}
threads=${3:-0}
ycb=$root/../shared/datasets/ycb
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 "$root/scripts/make_meshes.py" --sphere-triangles 100000 "$tmp/sphere_100k.obj" >/dev/null
python3 "$root/scripts/make_meshes.py" --sphere-triangles 100000 --bumps 5 "$tmp/lumpy_100k.obj" >/dev/null
meshes=("$tmp/sphere_100k.obj" "$tmp/lumpy_100k.obj")
if [ -d "$ycb" ]; then meshes+=("$ycb"/*.obj); else echo "($ycb absent: YCB rows skipped)"; fi
have_assimp=0
command -v assimp >/dev/null && have_assimp=1
printf '%-22s %9s %7s %7s %7s %7s %7s %7s %7s %7s %8s %7s %8s %7s\n' mesh triangles load surface \
  sample reach solve score refine total wall_s peak_MB assimp_s ratio
for m in "${meshes[@]}"; do
  for r in $(seq "$repeats"); do
    /usr/bin/time -f '%e %M' -o "$tmp/time.$r" "$grasp" plan "$m" --threads "$threads" \
      -o "$tmp/out.$r.json" 2>/dev/null || true
    if [ $have_assimp = 1 ]; then
      /usr/bin/time -f '%e' -o "$tmp/assimp.$r" assimp info "$m" >/dev/null 2>&1 || true
    else
      echo nan >"$tmp/assimp.$r"
    fi
  done
  python3 - "$m" "$tmp" "$repeats" <<'PY'
import json, math, os, statistics, sys
m, tmp, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
runs = [json.load(open(f"{tmp}/out.{r}.json")) for r in range(1, n + 1)]
times = [open(f"{tmp}/time.{r}").read().split() for r in range(1, n + 1)]
assimp = statistics.median([float(open(f"{tmp}/assimp.{r}").read().split()[-1]) for r in range(1, n + 1)])
med = lambda xs: statistics.median(xs)
sec = lambda k: med([d["stats"]["seconds"].get(k, 0.0) for d in runs])
wall = med([float(t[0]) for t in times])
ratio = wall / assimp if assimp > 0 else math.nan
print(f"{os.path.basename(m):22s} {runs[0]['mesh']['triangles']:9d} " +
      " ".join(f"{sec(k):7.3f}" for k in ["load", "surface", "sampling", "reachability", "solve", "scoring", "refine", "total"]) +
      f" {wall:8.3f} {med([int(t[1]) for t in times]) / 1024:7.1f} {assimp:8.3f} {ratio:7.2f}")
PY
done
echo "(medians of $repeats runs, --threads $threads; reach/solve/score are summed over threads;"
echo " ratio = grasp plan wall time / assimp info wall time)"

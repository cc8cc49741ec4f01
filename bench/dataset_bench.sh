#!/usr/bin/env bash
# Objects per minute of `grasp batch` on the YCB set at default settings with 1
# and 2 threads, and the per-object overhead beyond `grasp plan`'s own time
# (wall time of a 1-thread batch against the sum of the records' plan totals).
#   bash bench/dataset_bench.sh [build/grasp]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
grasp=${1:-$root/build/grasp}
ycb=$root/../shared/datasets/ycb
[ -d "$ycb" ] || { echo "$ycb absent: nothing to measure"; exit 0; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for t in 1 2; do
  start=$(date +%s.%N)
  "$grasp" batch "$ycb" -o "$tmp/t$t.jsonl" --threads "$t" --progress none 2>/dev/null || true
  end=$(date +%s.%N)
  python3 - "$tmp/t$t.jsonl" "$t" "$start" "$end" <<'PY'
import json, sys
recs = [json.loads(l) for l in open(sys.argv[1])]
t, wall = int(sys.argv[2]), float(sys.argv[4]) - float(sys.argv[3])
plan = sum(r["stats"]["seconds"]["total"] for r in recs if r["status"] == "ok")
line = f"threads {t}: {len(recs)} objects in {wall:.2f} s = {60 * len(recs) / wall:.1f} objects/min"
if t == 1: line += f"; plan time {plan:.2f} s, overhead {100 * (wall - plan) / plan:.1f} %"
print(line)
PY
done

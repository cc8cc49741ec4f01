#!/usr/bin/env bash
# The cost of process isolation in `grasp batch`: the ten YCB objects at default
# settings, --isolation process against --isolation none at the same --threads,
# interleaved run by run so both see the same machine. Prints the median wall time
# of each and their ratio, and checks that both wrote the same records (timings
# aside).
#   bash bench/isolation_overhead.sh build/grasp [threads] [repeats]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
grasp=$(realpath "$1") threads=${2:-2} repeats=${3:-5}
ycb=$root/../shared/datasets/ycb
if [ ! -d "$ycb" ]; then
  echo "($ycb absent: nothing to measure)"
  exit 0
fi
/usr/bin/python3 - "$grasp" "$threads" "$repeats" "$ycb" <<'PY'
import json, os, statistics, subprocess, sys, tempfile, time
grasp, threads, repeats, ycb = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
tmp = tempfile.mkdtemp()

def run(mode, k):
    out = os.path.join(tmp, "%s%d.jsonl" % (mode, k))
    t = time.perf_counter()
    subprocess.run([grasp, "batch", ycb, "-o", out, "--threads", threads, "--isolation", mode,
                    "--progress", "none", "-q"], check=True)
    return time.perf_counter() - t, out

def records(path):
    out = {}
    for line in open(path):
        r = json.loads(line)
        r.pop("elapsed_s"); r.get("stats", {}).pop("seconds", None)
        out[r["mesh"]] = r
    return out

times = {"none": [], "process": []}
for k in range(repeats):
    for mode in (("none", "process") if k % 2 == 0 else ("process", "none")):
        t, out = run(mode, k)
        times[mode].append(t)
assert records(os.path.join(tmp, "none0.jsonl")) == records(os.path.join(tmp, "process0.jsonl"))
a, b = statistics.median(times["none"]), statistics.median(times["process"])
print("YCB (%d objects), --threads %s, median of %d interleaved runs:" % (
    len(records(os.path.join(tmp, "none0.jsonl"))), threads, repeats))
print("  --isolation none     %.3f s" % a)
print("  --isolation process  %.3f s   ratio %.3f (%+.1f %%)" % (b, b / a, 100 * (b / a - 1)))
print("  the two wrote the same records")
PY

#!/usr/bin/env bash
# The ten YCB objects planned by two builds at default settings and --threads 1,
# interleaved run by run so both see the same machine: wall time of each
# `grasp plan` process (load to JSON written), median of the repeats per object,
# and the ratio of the summed medians NEW / OLD. Checks that both builds return the
# same grasps (the JSON without its timings, and without the fields only the new
# build writes).
#   bash bench/ycb_speedup.sh OLD/grasp NEW/grasp [repeats]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
old=$1 new=$2 repeats=${3:-5}
ycb=$root/../shared/datasets/ycb
if [ ! -d "$ycb" ]; then
  echo "($ycb absent: nothing to compare)"
  exit 0
fi
python3 - "$old" "$new" "$repeats" "$ycb" <<'PY'
import glob, json, os, statistics, subprocess, sys, tempfile, time
old, new, repeats, ycb = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
tmp = tempfile.mkdtemp()

def run(binary, mesh, out):
    t = time.perf_counter()
    subprocess.run([binary, "plan", mesh, "--threads", "1", "-o", out],
                   stderr=subprocess.DEVNULL, check=False)
    return time.perf_counter() - t

def load(path):
    d = json.load(open(path))
    d.get("stats", {}).pop("seconds", None)  # the rest of stats (rejections...) must agree
    return d

def only(new, old):
    """new without the fields old lacks (a newer build may add fields, as issue 10 did)."""
    if isinstance(new, dict) and isinstance(old, dict):
        return {k: only(v, old[k]) for k, v in new.items() if k in old}
    if isinstance(new, list) and isinstance(old, list) and len(new) == len(old):
        return [only(a, b) for a, b in zip(new, old)]
    return new

print(f"{'object':22s} {'old_s':>8s} {'new_s':>8s} {'new/old':>8s} same_grasps")
sums = {"old": 0.0, "new": 0.0}
for mesh in sorted(glob.glob(os.path.join(ycb, "*.obj"))):
    times = {"old": [], "new": []}
    for _ in range(repeats):
        for which, binary in (("old", old), ("new", new)):
            times[which].append(run(binary, mesh, f"{tmp}/{which}.json"))
    a, b = load(f"{tmp}/old.json"), load(f"{tmp}/new.json")
    same = only(b, a) == a
    med = {k: statistics.median(v) for k, v in times.items()}
    for k in sums:
        sums[k] += med[k]
    print(f"{os.path.basename(mesh):22s} {med['old']:8.3f} {med['new']:8.3f} "
          f"{med['new'] / med['old']:8.2f} {'yes' if same else 'NO'}")
print(f"{'all ten':22s} {sums['old']:8.3f} {sums['new']:8.3f} {sums['new'] / sums['old']:8.2f}")
print(f"(wall time per process, median of {repeats} interleaved runs, --threads 1)")
PY

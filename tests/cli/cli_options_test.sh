#!/usr/bin/env bash
# Every number a user types is checked: each numeric option of plan, batch and solve
# walked through NaN, +-inf, negative, zero, huge and wrong-length values. A bad
# value is exit 2 with a message naming the option and nothing on stdout; a value
# in range is taken (exit 0 or 1).
# Usage: cli_options_test.sh GRASP_BINARY SOURCE_ROOT
set -u
grasp=$(realpath "$1")
root=$(realpath "$2")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
/usr/bin/python3 - "$grasp" "$root" <<'PY'
import subprocess, sys
grasp, root = sys.argv[1], sys.argv[2]
mug = root + "/meshes/mug.obj"
quick = ["--candidates", "40", "--top", "1", "--refine", "2", "--format", "json"]

BAD_NUMBERS = ["nan", "inf", "-inf", "-1", "1e300", "abc", ""]
# option -> (values that must be refused, values that must be taken)
PLAN = {
    "--scale": (BAD_NUMBERS + ["0", "1e7"], ["0.001"]),
    "--max-triangles": (BAD_NUMBERS + ["0", "1.5", "18446744073709551616"], ["100000"]),
    "--mass": (BAD_NUMBERS + ["0", "2e6"], ["1e-6", "0.3"]),
    "--density": (BAD_NUMBERS + ["0"], ["500"]),
    "--gravity": (["nan,0,0", "0,inf,0", "0,0,-1e300", "1,2", "1,2,3,4", "a,b,c", ""],
                  ["0,0,0", "0,-9.81,0"]),
    "--com": (["nan,0,0", "1e300,0,0", "0,0", "0,0,0,0"], ["0,0,0"]),
    "--fingers": (BAD_NUMBERS + ["0", "1", "6", "2.5"], ["2", "4"]),
    "--candidates": (BAD_NUMBERS + ["0", "2.5"], ["10"]),
    "--seed": (BAD_NUMBERS + ["18446744073709551616", "1.5"], ["0", "18446744073709551615"]),
    "--mu": (BAD_NUMBERS + ["0", "11"], ["0.01", "10"]),
    "--safety": (BAD_NUMBERS + ["0", "0.99", "101"], ["1", "2"]),
    "--top": (BAD_NUMBERS + ["0"], ["3"]),
    "--refine": (BAD_NUMBERS + ["0"], ["5"]),
    "--threads": (BAD_NUMBERS + ["1025"], ["0", "2"]),
    "--weights": (["concurrency=" + v for v in BAD_NUMBERS + ["2e6"]]
                  + ["concurrency=1,concurrency=2", "bogus=1", "concurrency"],
                  ["concurrency=0", "axis=2"]),
    "--rank-weights": (["posture=" + v for v in BAD_NUMBERS]
                       + ["posture=0,epsilon=0,force=0"], ["epsilon=1"]),
}
BATCH = {
    "--timeout": (BAD_NUMBERS[:4] + ["1e300"], ["0", "30"]),
    "--max-memory": (BAD_NUMBERS + ["1.5"], ["0", "2048"]),
    "--threads": (BAD_NUMBERS + ["0"], ["1"]),
}
SOLVE = {"--pyramid-sides": (BAD_NUMBERS + ["0", "2"], ["3"])}

failures = []
checked = 0

def run(args):
    p = subprocess.run([grasp] + args, capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr

def check(kind, option, value, bad, args):
    global checked
    checked += 1
    code, out, err = run(args)
    what = "%s %s %r" % (kind, option, value)
    if bad:
        if code != 2 or out or option not in err:
            failures.append("%s: exit %d, stdout %d bytes, stderr %r" % (what, code, len(out), err[:200]))
    elif code not in (0, 1):
        failures.append("%s was refused: exit %d, %r" % (what, code, err[:200]))

def quick_without(option):
    out, skip = [], False
    for a in quick:
        if skip:
            skip = False
        elif a == option:
            skip = True
        else:
            out.append(a)
    return out

for option, (bad, good) in PLAN.items():
    rest = quick_without(option)
    for v in bad: check("plan", option, v, True, ["plan", mug, option + "=" + v] + rest)
    for v in good: check("plan", option, v, False, ["plan", mug, option + "=" + v] + rest)
for n, (option, (bad, good)) in enumerate(BATCH.items()):
    for k, v in enumerate(bad + good):
        out = "b%d_%d.jsonl" % (n, k)
        check("batch", option, v, k < len(bad),
              ["batch", mug, "-o", out, option + "=" + v, "--candidates", "40", "--progress", "none"])
for option, (bad, good) in SOLVE.items():
    for k, v in enumerate(bad + good):
        check("solve", option, v, k < len(bad),
              ["solve", root + "/examples/hex_nut.json", "--compare", option + "=" + v,
               "--format", "json"])

# Messages that say what is wrong and the range, in short form.
for args, needle in [
    (["plan", mug, "--mu", "0"], "--mu: must be a positive number, at most 10"),
    (["plan", mug, "--seed", "-1"], "--seed: must be a whole number in [0, 18446744073709551615], got '-1'"),
    (["plan", mug, "--gravity", "0,0,-9.81,5"], "--gravity: '0,0,-9.81,5' is not X,Y,Z"),
    (["plan", mug, "--strategies", "antipodal", "--fingers", "3"], "antipodal makes two-finger grasps only"),
    (["plan", mug, "--weights", "concurrency=1,concurrency=2"], "concurrency is given twice"),
]:
    code, out, err = run(args)
    checked += 1
    if code != 2 or needle not in err:
        failures.append("%s: exit %d, %r (wanted %r)" % (" ".join(args[2:]), code, err[:200], needle))

# A key given twice in a JSON input is refused, not resolved to its last value.
open("dup.json", "w").write('{"contacts": [{"position": [0.02, 0, 0]}, {"position": [-0.02, 0, 0]}],'
                            ' "load": {"force": [0, 0, 1]}, "mu": 0.5, "mu": 0.9}')
open("dup_hand.json", "w").write('{"name": "x", "finger_radius": 0.01, "finger_radius": 0.02}')
open("siblings.json", "w").write('{"contacts": [{"position": [0.02, 0, 0], "mu": 0.5},'
                                 ' {"position": [-0.02, 0, 0], "mu": 0.5}], "load": {"force": [0, 0, 1]}}')
for args, needle in [(["solve", "dup.json"], 'dup.json: the key "mu" appears twice'),
                     (["plan", mug, "--hand", "dup_hand.json"], 'the key "finger_radius" appears twice')]:
    code, out, err = run(args)
    checked += 1
    if code != 2 or needle not in err or out:
        failures.append("%s: exit %d, %r" % (" ".join(args), code, err[:200]))
code, out, err = run(["solve", "siblings.json", "--format", "json"])
checked += 1
if code != 0:
    failures.append("the same key in sibling objects was refused: %r" % err[:200])

# Outputs that would overwrite each other, or an input: refused before anything is written.
import os
subprocess.run([grasp, "plan", mug, "--top", "1", "-o", "plan.json"], capture_output=True)
before = open("plan.json").read()
for args, needle in [
    (["plan", mug, "-o", "out.json", "--html", "./out.json"], "-o and --html name the same file"),
    (["plan", mug, "-o", "out.json", "--moveit", "out.json"], "-o and --moveit name the same file"),
    (["plan", mug, "--html", "o.html", "--moveit", "o.html"], "--html and --moveit name the same file"),
    (["plan", mug, "-o", mug], "the mesh and -o name the same file"),
    (["view", "plan.json", "-o", "plan.json"], "the input and -o name the same file"),
    (["export", "plan.json", "--to", "moveit", "-o", "./plan.json"], "the input and -o name the same file"),
]:
    code, out, err = run(args)
    checked += 1
    if code != 2 or needle not in err:
        failures.append("%s: exit %d, %r (wanted %r)" % (" ".join(args[1:]), code, err[:200], needle))
checked += 1
if os.path.exists("out.json") or os.path.exists("o.html") or open("plan.json").read() != before:
    failures.append("a refused run wrote or changed a file")

for f in failures: print("FAIL:", f)
print("%d checked, %d failed" % (checked, len(failures)))
sys.exit(1 if failures else 0)
PY

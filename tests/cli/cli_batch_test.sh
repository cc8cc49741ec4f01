#!/usr/bin/env bash
# End-to-end tests of `grasp batch`: one record per object, equality with
# `grasp plan`, thread-count independence, shards (also under GNU parallel),
# SIGTERM and --resume, torn lines, Slurm variables, usage errors.
# Usage: cli_batch_test.sh GRASP_BINARY SOURCE_ROOT
set -u
grasp=$(realpath "$1")
root=$(realpath "$2")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
py=/usr/bin/python3
cd "$tmp" || exit 1

# A dataset: good meshes in nested folders, and broken files.
mkdir -p data/a data/b/c
cp "$root"/meshes/{box,cylinder,mug}.obj data/a/
cp "$root"/meshes/sphere.obj "$root"/meshes/box.stl data/b/
cp "$root"/meshes/box.ply data/b/c/
printf 'not a mesh' >data/b/broken.stl
head -c 3000 /dev/urandom >data/b/c/noise.ply
printf 'v 0 0 0\n' >data/a/points.obj
opts=(--candidates 120 --seed 5)

# same A B: the two JSONL files hold the same records, ignoring timings and order.
same() {
  "$py" - "$1" "$2" <<'PY'
import json, sys
def load(p):
    out = {}
    for line in open(p):
        r = json.loads(line)
        r.pop("elapsed_s", None)
        if "stats" in r: r["stats"].pop("seconds", None)
        out[r["mesh"]] = r
    return out
a, b = load(sys.argv[1]), load(sys.argv[2])
assert a.keys() == b.keys(), (sorted(a), sorted(b))
for k in a: assert a[k] == b[k], k
PY
}

"$grasp" batch data -o all.jsonl "${opts[@]}" --threads 2 --summary sum.json --csv all.csv 2>err.txt
rc=$?
[ $rc = 1 ] && ok || bad "mixed folder: exit $rc, wanted 1 (some failed)"
"$py" - <<'PY' && ok || bad "record per object"
import json
recs = [json.loads(l) for l in open("all.jsonl")]
by = {r["mesh"]: r for r in recs}
assert len(recs) == len(by) == 9, len(recs)
bad = {"data/b/broken.stl", "data/b/c/noise.ply", "data/a/points.obj"}
for m, r in by.items():
    assert r["status"] == ("error" if m in bad else "ok"), (m, r["status"])
    if r["status"] == "error": assert m in r["error"] and r["error_cause"], r
    else: assert r["grasps"] and r["mesh_info"]["file"] == m
s = json.load(open("sum.json"))
assert (s["objects"], s["ok"], s["failed"]) == (9, 6, 3), s
assert sum(s["failed_by_cause"].values()) == 3
rows = open("all.csv").read().splitlines()
assert len(rows) == 10 and rows[0].startswith("mesh,status")
PY
grep -q "9 objects" err.txt && ok || bad "summary line missing on stderr"

# Equality with grasp plan (same options, one thread).
"$grasp" plan data/a/mug.obj "${opts[@]}" --threads 1 >plan.json 2>/dev/null
"$py" - <<'PY' && ok || bad "batch record differs from grasp plan"
import json
plan = json.load(open("plan.json"))
rec = next(r for r in map(json.loads, open("all.jsonl")) if r["mesh"] == "data/a/mug.obj")
for k in ("load", "hand", "settings", "grasps"): assert rec[k] == plan[k], k
assert rec["mesh_info"] == plan["mesh"]
for k in ("candidates", "made", "rejected", "solved", "holding", "returned"):
    assert rec["stats"][k] == plan["stats"][k], k
PY

# Thread-count independence.
"$grasp" batch data -o t1.jsonl "${opts[@]}" --threads 1 2>/dev/null
same all.jsonl t1.jsonl && ok || bad "records differ between --threads 1 and 2"

# Shards cover everything exactly once.
for i in 0 1 2; do "$grasp" batch data -o s$i.jsonl "${opts[@]}" --shard $i/3 --threads 1 2>/dev/null; done
cat s0.jsonl s1.jsonl s2.jsonl >merged.jsonl
[ "$(wc -l <merged.jsonl)" = 9 ] && ok || bad "shards: $(wc -l <merged.jsonl) records, wanted 9"
same all.jsonl merged.jsonl && ok || bad "shard union differs from one run"

# The same under GNU parallel, and through Slurm's array variables.
if command -v parallel >/dev/null; then
  parallel --will-cite "$grasp" batch data -o p{}.jsonl "${opts[@]}" --shard {}/3 --threads 1 2>/dev/null ::: 0 1 2
  cat p0.jsonl p1.jsonl p2.jsonl >pmerged.jsonl
  same all.jsonl pmerged.jsonl && ok || bad "GNU parallel shards differ from one run"
else
  bad "GNU parallel is not installed (Debian package parallel)"
fi
SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=3 "$grasp" batch data -o slurm1.jsonl "${opts[@]}" --threads 1 2>/dev/null
same s1.jsonl slurm1.jsonl && ok || bad "Slurm array variables do not pick shard 1/3"

# SIGTERM mid-run, then --resume, gives exactly the uninterrupted set.
mkdir -p many
for k in $(seq 1 40); do cp "$root/meshes/mug.obj" many/mug$k.obj; done
big=(--candidates 1500 --seed 5)
"$grasp" batch many -o full.jsonl "${big[@]}" --threads 2 2>/dev/null
"$grasp" batch many -o cut.jsonl "${big[@]}" --threads 2 2>/dev/null &
pid=$!
# Interrupt once the first records are out, well before the 40th.
for _ in $(seq 1 400); do [ -s cut.jsonl ] && break; sleep 0.02; done
kill -TERM $pid
wait $pid
rc=$?
[ $rc = 143 ] && ok || bad "SIGTERM: exit $rc, wanted 143"
lines=$(wc -l <cut.jsonl)
[ "$lines" -lt 40 ] && ok || bad "SIGTERM came too late to test ($lines records)"
"$py" -c "
import json
for l in open('cut.jsonl'): json.loads(l)
assert open('cut.jsonl').read().endswith('\n')
" && ok || bad "interrupted output holds a torn record"
"$grasp" batch many -o cut.jsonl "${big[@]}" --threads 2 --resume 2>/dev/null
same full.jsonl cut.jsonl && ok || bad "resume after SIGTERM differs from an uninterrupted run"

# A torn last line is dropped and redone.
head -n 5 full.jsonl >torn.jsonl
printf '{"mesh": "many/mug9.obj", "status": "o' >>torn.jsonl
"$grasp" batch many -o torn.jsonl "${big[@]}" --resume 2>/dev/null
same full.jsonl torn.jsonl && ok || bad "resume with a torn last line"

# Usage errors.
"$grasp" batch data "${opts[@]}" >/dev/null 2>err.txt; [ $? = 2 ] && ok || bad "missing -o: not exit 2"
"$grasp" batch data -o x.jsonl --shard 3/3 >/dev/null 2>err.txt; [ $? = 2 ] && grep -q -- "--shard" err.txt && ok || bad "bad shard"
"$grasp" batch data -o all.jsonl >/dev/null 2>err.txt; [ $? = 2 ] && grep -q -- "--resume" err.txt && ok || bad "existing output not refused"
"$grasp" batch nowhere -o y.jsonl >/dev/null 2>err.txt; [ $? = 2 ] && grep -q nowhere err.txt && ok || bad "missing input"
printf 'data/a/box.obj\n# comment\n\ndata/a/mug.obj\n' | "$grasp" batch --list - -o list.jsonl "${opts[@]}" 2>/dev/null
[ "$(wc -l <list.jsonl)" = 2 ] && ok || bad "--list -"

# Outputs that would clobber each other, or the run reading its own output.
"$grasp" batch data/a -o clash.jsonl --csv clash.jsonl "${opts[@]}" 2>err >/dev/null
[ $? = 2 ] && grep -q "name the same file" err && [ ! -e clash.jsonl ] && ok || bad "-o = --csv: $(cat err)"
"$grasp" batch data/a -o clash.jsonl --summary ./clash.jsonl "${opts[@]}" 2>err >/dev/null
[ $? = 2 ] && grep -q "name the same file" err && ok || bad "-o = --summary: $(cat err)"
"$grasp" batch data/a -o list.jsonl --resume --overwrite "${opts[@]}" 2>err >/dev/null
[ $? = 2 ] && grep -q "give one of them" err && ok || bad "--resume --overwrite: $(cat err)"
mkdir -p own && cp "$root/meshes/box.obj" own/
"$grasp" batch own -o own/result.stl "${opts[@]}" --progress none 2>/dev/null
"$grasp" batch own -o own/result.stl --resume "${opts[@]}" --progress none 2>err
[ "$(wc -l <own/result.stl)" = 1 ] && ok || bad "the run read its own output as a mesh: $(cat err)"

# --resume keeps one set of settings: other ones are refused, with the differences.
"$grasp" batch data/a/box.obj -o mixed.jsonl "${opts[@]}" 2>/dev/null
"$grasp" batch data/a -o mixed.jsonl "${opts[@]}" --mu 0.7 --units mm --resume 2>err >/dev/null
rc=$?
[ $rc = 2 ] && grep -q "planned with other settings" err && grep -q "settings.mu: 0.5 -> 0.7" err &&
  grep -q 'mesh.units: "m" -> "mm"' err && [ "$(wc -l <mixed.jsonl)" = 1 ] && ok ||
  bad "--resume with other settings: exit $rc, $(cat err)"
"$grasp" batch data/a -o mixed.jsonl "${opts[@]}" --mu 0.7 --resume --resume-any-settings 2>/dev/null
[ "$(wc -l <mixed.jsonl)" = 4 ] && ok || bad "--resume-any-settings"

# An object that plans but where no grasp holds has its own status and fails the run.
"$grasp" batch data/a/mug.obj -o heavy.jsonl --mass 50 "${opts[@]}" --summary heavy.json 2>err
rc=$?
"$py" -c "
import json
r = json.loads(open('heavy.jsonl').read())
assert r['status'] == 'no_grasp' and r['grasps'] and 'max_finger_force' in r['stats']['why_none'], r['status']
s = json.load(open('heavy.json'))
assert (s['ok'], s['no_grasp'], s['failed']) == (0, 1, 0), s
" && [ $rc = 1 ] && grep -q "no grasp holds: 1" err && ok || bad "no_grasp: exit $rc, $(cat err)"

# --list: space around a path is cut; a missing path is that path's error record.
printf '  data/a/box.obj  \n\tmissing/gone.obj\n' >spaced.txt
"$grasp" batch --list spaced.txt -o spaced.jsonl "${opts[@]}" 2>/dev/null
rc=$?
"$py" -c "
import json
by = {r['mesh']: r for r in map(json.loads, open('spaced.jsonl'))}
assert by['data/a/box.obj']['status'] == 'ok', by
gone = by['missing/gone.obj']
assert gone['status'] == 'error' and 'no such file' in gone['error'], gone
" && [ $rc = 1 ] && ok || bad "--list with spaces and a missing path (exit $rc)"

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]

#!/usr/bin/env bash
# `grasp batch` with each object in a worker process: a crashing, a hanging and a
# memory-hungry object (by GRASP_BATCH_FAULT, the testing aid) among good ones;
# SIGTERM then --resume; no worker left after SIGTERM or SIGKILL of the parent;
# error records final on --resume, --retry-errors; --isolation none.
# Usage: cli_batch_isolation_test.sh GRASP_BINARY SOURCE_ROOT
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

mkdir -p data
cp "$root"/meshes/{box,cylinder,hex_nut,mug,sphere}.obj data/
opts=(--candidates 150 --seed 3 --progress none)
faults="crash=mug.obj,hang=sphere.obj,oom=box.obj"

# workers_of OUTPUT: the processes whose command line names OUTPUT (the batch and
# its workers, which are forks of it).
workers_of() { pgrep -f -- "-o $1" || true; }

# same_records A B [COUNT]: A and B hold one record per mesh each, the same ones
# (timings aside), COUNT of them when given; with ALL_OK=1 every one is ok.
same_records() {
  ALL_OK=${ALL_OK:-0} "$py" - "$@" <<'PY'
import json, os, sys
def load(p):
    out = {}
    for line in open(p):
        r = json.loads(line)
        r.pop("elapsed_s"); r.get("stats", {}).pop("seconds", None)
        assert r["mesh"] not in out, p + ": two records for " + r["mesh"]
        out[r["mesh"]] = r
    return out
a, b = load(sys.argv[1]), load(sys.argv[2])
assert a == b, (sorted(a), sorted(b))
if len(sys.argv) > 3: assert len(a) == int(sys.argv[3]), len(a)
if os.environ["ALL_OK"] == "1": assert all(r["status"] == "ok" for r in a.values())
PY
}

# 1. The bad objects become typed error records; the good ones equal grasp plan.
GRASP_BATCH_FAULT=$faults timeout 120 "$grasp" batch data -o run.jsonl "${opts[@]}" \
  --threads 2 --timeout 3 --max-memory 1024 2>err.txt
rc=$?
[ $rc = 1 ] && ok || bad "faults: exit $rc, wanted 1 (some objects failed; 124 = the run hung)"
for m in cylinder hex_nut; do
  "$grasp" plan data/$m.obj "${opts[@]:0:4}" --threads 1 --format json >plan_$m.json 2>/dev/null
done
"$py" - <<'PY' && ok || bad "records of the faulty run: $(cat err.txt)"
import json, os
by = {r["mesh"]: r for r in map(json.loads, open("run.jsonl"))}
assert len(by) == 5, sorted(by)
for m in ("cylinder", "hex_nut"):
    r, plan = by["data/%s.obj" % m], json.load(open("plan_%s.json" % m))
    assert r["status"] == "ok", r
    for k in ("load", "hand", "settings", "grasps"): assert r[k] == plan[k], (m, k)
    assert r["mesh_info"] == plan["mesh"]
crash, hang, oom = (by["data/%s.obj" % m] for m in ("mug", "sphere", "box"))
assert crash["error_kind"] == "crashed" and crash["signal_name"] == "SIGSEGV", crash
assert crash["signal"] == 11 and "data/mug.obj" in crash["error"], crash
assert hang["error_kind"] == "timeout" and "--timeout 3 s" in hang["error"], hang
assert "data/sphere.obj" in hang["error"] and hang["elapsed_s"] >= 3, hang
if os.environ.get("GRASP_SANITIZED"):
    # AddressSanitizer's operator new aborts instead of throwing std::bad_alloc, so
    # under the sanitizers the overrun is a dead worker; the plain run checks the
    # out_of_memory record.
    assert oom["error_kind"] in ("out_of_memory", "crashed"), oom
else:
    assert oom["error_kind"] == "out_of_memory" and "--max-memory" in oom["error"], oom
for r in (crash, hang, oom): assert r["status"] == "error" and r["error_cause"], r
PY
grep -q "1 x crashed (SIGSEGV)" err.txt && grep -q "1 x timeout" err.txt &&
  { [ -n "${GRASP_SANITIZED:-}" ] || grep -q "1 x out of memory" err.txt; } && ok ||
  bad "summary on stderr: $(cat err.txt)"
[ -z "$(workers_of run.jsonl)" ] && ok || bad "workers left after a finished run"

# 2. --resume keeps error records as final; --retry-errors plans them again.
timeout 60 "$grasp" batch data -o run.jsonl "${opts[@]}" --resume --summary s1.json 2>/dev/null
"$py" -c "
import json; s = json.load(open('s1.json'))
assert (s['resumed'], s['failed']) == (5, 3), s
assert len(open('run.jsonl').readlines()) == 5
" && ok || bad "--resume retried error records"
timeout 60 "$grasp" batch data -o run.jsonl "${opts[@]}" --resume --retry-errors 2>/dev/null
rc=$?
"$grasp" batch data -o clean.jsonl "${opts[@]}" 2>/dev/null
ALL_OK=1 same_records run.jsonl clean.jsonl && [ $rc = 0 ] && ok || bad "--retry-errors (exit $rc)"
"$grasp" batch data -o x.jsonl --retry-errors "${opts[@]}" >/dev/null 2>err.txt
[ $? = 2 ] && grep -q -- "--retry-errors: give it with --resume" err.txt && ok ||
  bad "--retry-errors without --resume: $(cat err.txt)"

# 3. SIGTERM: the workers are stopped, no torn line, exit 143; --resume completes
# the run to the uninterrupted set.
mkdir -p many
for k in $(seq 1 12); do cp "$root/meshes/mug.obj" many/mug$k.obj; done
cp "$root/meshes/sphere.obj" many/
GRASP_BATCH_FAULT=hang=sphere.obj "$grasp" batch many -o cut.jsonl "${opts[@]}" --threads 2 \
  --timeout 600 2>/dev/null &
pid=$!
for _ in $(seq 1 500); do [ -f cut.jsonl ] && [ "$(wc -l <cut.jsonl)" -ge 2 ] && break; sleep 0.02; done
kill -TERM $pid
wait $pid
rc=$?
[ $rc = 143 ] && ok || bad "SIGTERM: exit $rc, wanted 143"
# The killed workers go within moments; a loaded machine may take longer to reap them.
for _ in $(seq 1 50); do [ -z "$(workers_of cut.jsonl)" ] && break; sleep 0.1; done
[ -z "$(workers_of cut.jsonl)" ] && ok || bad "SIGTERM left processes: $(workers_of cut.jsonl)"
"$py" -c "
import json
text = open('cut.jsonl').read()
assert text.endswith('\n')
recs = [json.loads(l) for l in text.splitlines()]
assert 2 <= len(recs) < 13, len(recs)
assert all(r['mesh'] != 'many/sphere.obj' for r in recs)  # in flight: left for --resume
" && ok || bad "the interrupted output"
"$grasp" batch many -o cut.jsonl "${opts[@]}" --threads 2 --resume 2>/dev/null
"$grasp" batch many -o full.jsonl "${opts[@]}" --threads 2 2>/dev/null
same_records cut.jsonl full.jsonl 13 && ok || bad "SIGTERM + --resume differs from an uninterrupted run"

# 4. SIGKILL of the parent: the workers die with it (no orphan).
GRASP_BATCH_FAULT=hang=sphere.obj "$grasp" batch many -o killed.jsonl "${opts[@]}" --threads 2 \
  --timeout 600 2>/dev/null &
pid=$!
for _ in $(seq 1 500); do [ "$(workers_of killed.jsonl | wc -l)" -ge 3 ] && break; sleep 0.02; done
[ "$(workers_of killed.jsonl | wc -l)" -ge 3 ] && ok || bad "the workers did not start"
kill -KILL $pid
wait $pid 2>/dev/null
for _ in $(seq 1 100); do [ -z "$(workers_of killed.jsonl)" ] && break; sleep 0.05; done
[ -z "$(workers_of killed.jsonl)" ] && ok || bad "orphans after SIGKILL: $(workers_of killed.jsonl)"

# 5. --isolation none gives the same records (here, without faults).
"$grasp" batch data -o none.jsonl "${opts[@]}" --isolation none 2>/dev/null
same_records none.jsonl clean.jsonl && ok || bad "--isolation none differs"
"$grasp" batch data -o y.jsonl --isolation fork >/dev/null 2>err.txt
[ $? = 2 ] && grep -q -- "--isolation" err.txt && ok || bad "bad --isolation value"
"$grasp" batch data -o y.jsonl --timeout -1 >/dev/null 2>err.txt
[ $? = 2 ] && grep -q -- "--timeout" err.txt && ok || bad "negative --timeout"

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]

#!/usr/bin/env bash
# The shell experience: under a pseudo-terminal (`script -q`) plan and solve print a
# short human summary; piped, or with --format json, they print the JSON, the same
# as before; --format summary forces the summary; minor library messages (missing
# materials) show only with --verbose, --quiet prints no warning at all.
# Usage: cli_summary_test.sh GRASP_BINARY SOURCE_ROOT
set -u
grasp=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
py=/usr/bin/python3

# tty CMD...: run under a pseudo-terminal; its output (stdout and stderr) in $tmp/tty.
tty() {
  local cmd=""
  for a in "$@"; do cmd+=" $(printf '%q' "$a")"; done
  script -q -e -c "$cmd" /dev/null >"$tmp/tty" 2>&1 </dev/null
}

# --- plan on a terminal: the summary, not JSON.
tty "$grasp" plan "$root/meshes/mug.obj" --top 3 --seed 3
for needle in "meshes/mug.obj: 1184 triangles" "rank  score  holds  max force N  capacity  strategy" \
  "best grasp, #1" "tan phi / mu" "took " "the JSON: add -o FILE or --format json"; do
  grep -qF -- "$needle" "$tmp/tty" && ok || bad "plan summary lacks '$needle': $(head -c 600 "$tmp/tty")"
done
grep -q '"grasps"' "$tmp/tty" && bad "JSON on a terminal" || ok
rows=$(grep -cE '^ +[0-9]+  0\.[0-9]{3}  (yes|no) ' "$tmp/tty")
[ "$rows" = 3 ] && ok || bad "wanted 3 grasp rows, got $rows"

# --- piped: the JSON, unchanged apart from the timings, whatever the format default.
"$grasp" plan "$root/meshes/mug.obj" --top 3 --seed 3 >"$tmp/piped.json" 2>/dev/null
"$grasp" plan "$root/meshes/mug.obj" --top 3 --seed 3 --format json -o "$tmp/file.json" 2>/dev/null
"$py" - "$tmp/piped.json" "$tmp/file.json" <<'PY' && ok || bad "piped output is not the plan JSON"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for d in (a, b):
    d["stats"].pop("seconds")
assert a == b and len(a["grasps"]) == 3
PY
# --format json on a terminal, and -o on a terminal: no summary.
tty "$grasp" plan "$root/meshes/mug.obj" --top 3 --seed 3 --format json
"$py" -c "import json,sys; json.loads(open(sys.argv[1]).read())" "$tmp/tty" && ok || bad "--format json on a terminal is not JSON"
tty "$grasp" plan "$root/meshes/mug.obj" --top 3 --seed 3 -o "$tmp/o.json"
[ ! -s "$tmp/tty" ] && [ -s "$tmp/o.json" ] && ok || bad "-o on a terminal printed: $(head -c 300 "$tmp/tty")"
# --format summary, piped; with -o it also writes the JSON.
"$grasp" plan "$root/meshes/mug.obj" --top 3 --seed 3 --format summary -o "$tmp/s.json" >"$tmp/s.txt" 2>/dev/null
grep -q "best grasp, #1" "$tmp/s.txt" && "$py" -c "import json,sys; json.load(open(sys.argv[1]))" "$tmp/s.json" &&
  ok || bad "--format summary -o"

# --- warnings: minor ones only with --verbose, none with --quiet; --verbose adds stages.
printf 'mtllib nothere.mtl\nv 0 0 0\nv 0.05 0 0\nv 0 0.05 0\nv 0 0 0.05\nusemtl red\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' >"$tmp/tet.obj"
"$grasp" plan "$tmp/tet.obj" --format summary >/dev/null 2>"$tmp/err"
grep -q "material" "$tmp/err" && bad "material warnings by default: $(cat "$tmp/err")" || ok
"$grasp" plan "$tmp/tet.obj" --hand fingertips --format summary --verbose >"$tmp/out" 2>"$tmp/err"
grep -q "Unable to locate material file nothere.mtl" "$tmp/err" && ok || bad "--verbose lacks the material warning"
grep -q "candidates 1000: rejected out_of_span" "$tmp/out" && grep -q "took .* s: load" "$tmp/out" &&
  ok || bad "--verbose lacks the stages and statistics: $(cat "$tmp/out")"
"$grasp" plan "$tmp/tet.obj" --format summary --quiet >/dev/null 2>"$tmp/err"
grep -q "warning" "$tmp/err" && bad "--quiet printed a warning: $(cat "$tmp/err")" || ok
"$grasp" plan "$tmp/tet.obj" --quiet --verbose >/dev/null 2>"$tmp/err"
[ $? = 2 ] && ok || bad "--quiet --verbose accepted"

# --- solve on a terminal.
tty "$grasp" solve "$root/examples/hex_nut.json"
grep -q "feasible; interaction scale" "$tmp/tty" && grep -q "contact  force N  normal N  tan phi / mu" "$tmp/tty" &&
  ok || bad "solve summary: $(head -c 400 "$tmp/tty")"
"$grasp" solve "$root/examples/hex_nut.json" | "$py" -c "import json,sys; assert json.load(sys.stdin)['feasible']" &&
  ok || bad "piped solve is not JSON"

# --- batch: --quiet leaves stderr empty when nothing fails; the records keep the warnings.
mkdir -p "$tmp/set" && cp "$tmp/tet.obj" "$root/meshes/box.obj" "$tmp/set/"
"$grasp" batch "$tmp/set" -o "$tmp/b.jsonl" --hand fingertips --candidates 100 --quiet 2>"$tmp/err" >/dev/null
[ ! -s "$tmp/err" ] && ok || bad "batch --quiet printed: $(cat "$tmp/err")"
grep -q "Unable to locate material file" "$tmp/b.jsonl" && ok || bad "the record lost its material warning"
"$grasp" batch "$tmp/set" -o "$tmp/b2.jsonl" --candidates 100 --progress none 2>"$tmp/err" >/dev/null
grep -q "^grasp batch: 2 objects" "$tmp/err" && ok || bad "batch summary missing: $(cat "$tmp/err")"

echo "cli_summary: $pass passed, $fail failed"
[ $fail = 0 ]

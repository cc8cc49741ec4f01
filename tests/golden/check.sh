#!/usr/bin/env bash
# Behaviour lock: runs `grasp solve` on examples/*.json, `grasp plan` on every
# mesh in meshes/ and ../shared/datasets/ycb/ (fixed seed, --threads 1), and
# `grasp plan` on every file in tests/data/mesh/ (exit code and stderr), then
# compares the output with tests/golden/expected/, timings removed.
#
#   tests/golden/check.sh GRASP SOURCE_DIR            compare (exit 1 on a difference)
#   tests/golden/check.sh GRASP SOURCE_DIR --update   rewrite the expected files
#
# Run it before and after a change that must not change behaviour; --update
# only when a change of output is intended, and say so in the commit.
set -euo pipefail
grasp=$(realpath "$1")
src=$(realpath "$2")
mode=${3:-check}
expected="$src/tests/golden/expected"
actual=$(mktemp -d)
trap 'rm -rf "$actual"' EXIT

# Timings are the one part of the output that may differ between runs.
strip_timings() {
  python3 -c '
import json, sys
d = json.load(sys.stdin)
if isinstance(d, dict) and isinstance(d.get("stats"), dict):
    d["stats"].pop("seconds", None)
json.dump(d, sys.stdout, indent=1, sort_keys=False)
print()'
}

run_plan() {  # dir file outname (exit 1, nothing holds, is an output too)
  (cd "$1" && { "$grasp" plan "$2" --seed 7 --threads 1 --top 3 || [ $? -eq 1 ]; }) |
    strip_timings >"$actual/$3"
}

for name in hex_nut sphere; do
  (cd "$src" && "$grasp" solve "examples/$name.json" --compare) | strip_timings >"$actual/solve_$name.json"
done
(cd "$src" && "$grasp" plan meshes/hex_nut.obj --hand fingertips --load examples/hex_nut_twist.json --mu 0.25 \
    --seed 7 --threads 1 --top 3) | strip_timings >"$actual/plan_hex_nut_twist.json"

# A command's exit code, its stderr and (when it succeeds) its output.
run_status() {  # outname dir command...
  local out=$1 dir=$2 rc=0
  shift 2
  (cd "$dir" && "$@" >"$actual/tmp.out" 2>"$actual/tmp.err") || rc=$?
  if [ "$rc" -eq 0 ]; then strip_timings <"$actual/tmp.out" >"$actual/$out.out"; fi
  { echo "exit $rc"; cat "$actual/tmp.err"; } >"$actual/$out.err"
}

for f in "$src"/tests/data/solve/*.json; do
  run_status "solve_data_$(basename "$f")" "$src/tests/data/solve" "$grasp" solve "$(basename "$f")"
done

for f in "$src"/meshes/*; do
  case "$f" in *.md|*.bin|*.mtl) continue ;; esac
  run_plan "$src" "meshes/$(basename "$f")" "plan_meshes_$(basename "$f").json"
done

ycb="$src/../shared/datasets/ycb"
if [ -d "$ycb" ]; then
  for f in "$ycb"/*.obj; do
    run_plan "$ycb" "$(basename "$f")" "plan_ycb_$(basename "$f").json"
  done
else
  echo "golden: $ycb absent, YCB outputs not compared" >&2
fi

for f in "$src"/tests/data/mesh/*; do
  case "$f" in *.md) continue ;; esac
  run_status "mesh_data_$(basename "$f")" "$src/tests/data/mesh" \
    "$grasp" plan "$(basename "$f")" --seed 7 --threads 1 --top 1
done
rm -f "$actual/tmp.out" "$actual/tmp.err"

if [ "$mode" = "--update" ]; then
  rm -rf "$expected"
  mkdir -p "$expected"
  cp "$actual"/* "$expected"/
  echo "golden: wrote $(ls "$expected" | wc -l) expected files"
  exit 0
fi

status=0
for f in "$expected"/*; do
  name=$(basename "$f")
  case "$name" in plan_ycb_*) [ -d "$ycb" ] || continue ;; esac
  if [ ! -f "$actual/$name" ]; then
    echo "golden: missing output $name" >&2; status=1
  elif ! cmp -s "$f" "$actual/$name"; then
    echo "golden: $name differs:" >&2
    diff -u "$f" "$actual/$name" | head -20 >&2 || true
    status=1
  fi
done
for f in "$actual"/*; do
  [ -f "$expected/$(basename "$f")" ] || { echo "golden: unexpected output $(basename "$f")" >&2; status=1; }
done
[ "$status" -eq 0 ] && echo "golden: $(ls "$actual" | wc -l) outputs identical"
exit "$status"

#!/usr/bin/env bash
# End-to-end tests of `grasp solve`: exit codes, error messages, JSON output and
# atomic writes. Run by CTest as
#   bash tests/cli_solve_test.sh /path/to/grasp /path/to/repo_root
# Exit codes under test: 0 feasible, 1 infeasible (JSON still on stdout),
# 2 invalid input or usage (stderr names the file and field, stdout empty),
# 3 output file not written, 4 internal error.
# Prints one line per case and finally "N passed, M failed"; exits 1 if any failed.
set -u

if [ $# -ne 2 ]; then
  echo "usage: $0 GRASP_BINARY REPO_ROOT" >&2
  exit 2
fi
GRASP=$1
ROOT=$2
case $GRASP in /*) ;; *) GRASP=$PWD/$GRASP ;; esac
case $ROOT in /*) ;; *) ROOT=$PWD/$ROOT ;; esac
DATA=$ROOT/tests/data/solve
HEX=$ROOT/examples/hex_nut.json
SPHERE=$ROOT/examples/sphere.json
for f in "$GRASP" "$HEX" "$SPHERE" "$DATA/truncated.json"; do
  if [ ! -e "$f" ]; then
    echo "missing: $f" >&2
    exit 2
  fi
done

WORK=$(mktemp -d "${TMPDIR:-/tmp}/grasp_cli_test.XXXXXX") || exit 2
trap 'rm -rf "$WORK"' EXIT
RUN=$WORK/run  # the working directory of every grasp run; relative -o paths land here
mkdir -p "$RUN"
OUT=$WORK/stdout
ERR=$WORK/stderr

PASSED=0
FAILED=0
PROBLEMS=()
RC=0

# ---------------------------------------------------------------------------
# JSON checker: check_json FILE EXPR... evaluates each Python expression with the
# parsed document bound to d; close(a, b, tol) compares numbers or lists.
cat >"$WORK/check_json.py" <<'PY'
import json, math, sys

def close(a, b, tol=1e-3):
    if isinstance(b, (list, tuple)):
        return isinstance(a, list) and len(a) == len(b) and all(
            close(x, y, tol) for x, y in zip(a, b))
    return isinstance(a, (int, float)) and not isinstance(a, bool) and abs(a - b) <= tol

path = sys.argv[1]
try:
    with open(path, encoding="utf-8") as f:
        text = f.read()
    if not text.strip():
        print("output is empty")
        sys.exit(1)
    d = json.loads(text)
except Exception as e:  # noqa: BLE001
    print("output is not valid JSON: %s" % e)
    sys.exit(1)
bad = 0
for expr in sys.argv[2:]:
    try:
        ok = eval(expr, {"d": d, "close": close, "math": math})
    except Exception as e:  # noqa: BLE001
        ok = False
        expr += "  (raised %s: %s)" % (type(e).__name__, e)
    if not ok:
        print("JSON check failed: " + expr)
        bad = 1
sys.exit(bad)
PY

# ---------------------------------------------------------------------------
# Helpers.

# run [--stdin FILE] ARGS...: runs grasp in $RUN; sets RC, fills $OUT and $ERR.
run() {
  local in=/dev/null
  if [ "${1:-}" = --stdin ]; then
    in=$2
    shift 2
  fi
  (cd "$RUN" && exec timeout 120 "$GRASP" "$@" <"$in" >"$OUT" 2>"$ERR")
  RC=$?
}

problem() { PROBLEMS+=("$1"); }

# finish NAME: records the case as passed or failed and resets the problem list.
finish() {
  local name=$1 p
  if [ ${#PROBLEMS[@]} -eq 0 ]; then
    PASSED=$((PASSED + 1))
    echo "ok   - $name"
  else
    FAILED=$((FAILED + 1))
    echo "FAIL - $name"
    for p in "${PROBLEMS[@]}"; do echo "         $p"; done
    echo "         stderr: $(head -c 400 "$ERR" | tr '\n' ' ')"
  fi
  PROBLEMS=()
}

expect_rc() {
  [ "$RC" -eq "$1" ] || problem "exit code $RC, expected $1"
}

expect_stdout_empty() {
  [ ! -s "$OUT" ] || problem "stdout not empty: $(head -c 200 "$OUT" | tr '\n' ' ')"
}

expect_stderr_empty() {
  [ ! -s "$ERR" ] || problem "stderr not empty"
}

expect_stderr_nonempty() {
  [ -s "$ERR" ] || problem "stderr is empty; expected a message"
}

# expect_stderr_has STR...: every fixed string must occur in stderr.
expect_stderr_has() {
  local s
  for s in "$@"; do
    grep -qF -- "$s" "$ERR" || problem "stderr lacks '$s'"
  done
}

# expect_stderr_any STR...: at least one of the fixed strings occurs in stderr.
expect_stderr_any() {
  local s
  for s in "$@"; do
    grep -qF -- "$s" "$ERR" && return 0
  done
  problem "stderr lacks any of: $*"
}

# check_json FILE EXPR...
check_json() {
  local msg
  if ! msg=$(python3 "$WORK/check_json.py" "$@" 2>&1); then
    while IFS= read -r line; do problem "$line"; done <<<"$msg"
  fi
}

# expect_no_tmp DIR: atomic writes must never leave "*.tmp.*" files behind.
expect_no_tmp() {
  local left
  left=$(find "$1" -maxdepth 1 -name '*.tmp.*' 2>/dev/null)
  [ -z "$left" ] || problem "temporary file left behind: $left"
}

# invalid NAME FILE_NEEDLE FIELD [ARGS...]: exit 2, nothing on stdout, stderr names
# the file and the field.
invalid() {
  local name=$1 file=$2 field=$3
  shift 3
  run "$@"
  expect_rc 2
  expect_stdout_empty
  expect_stderr_has "$file" "$field"
  finish "$name"
}

# usage_error NAME NEEDLE ARGS...: exit 2, nothing on stdout, stderr names the option.
usage_error() {
  local name=$1 needle=$2
  shift 2
  run "$@"
  expect_rc 2
  expect_stdout_empty
  expect_stderr_has "$needle"
  finish "$name"
}

# solved NAME RC ARGS...: exit RC (0 or 1), stdout non-empty valid JSON, stderr empty.
# The JSON is left in $OUT for further check_json calls before finish.
solved() {
  local rc=$1
  shift
  run "$@"
  expect_rc "$rc"
  expect_stderr_empty
  check_json "$OUT" "isinstance(d, dict)"
}

# ---------------------------------------------------------------------------
# Invalid input: exit 2, message naming file and field, nothing on stdout.

invalid "malformed JSON (truncated file)" "$DATA/truncated.json" "not valid JSON" \
  solve "$DATA/truncated.json"

: >"$WORK/empty.json"
invalid "empty file" "$WORK/empty.json" "not valid JSON" solve "$WORK/empty.json"

printf '\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\xff\xfe\xfd\x01\x02{\x80\x81' >"$WORK/random.bin"
invalid "random bytes" "$WORK/random.bin" "not valid JSON" solve "$WORK/random.bin"

invalid "JSON array at top level" "$DATA/top_level_array.json" "(top level)" \
  solve "$DATA/top_level_array.json"

invalid "missing contacts" "$DATA/missing_contacts.json" ": contacts:" \
  solve "$DATA/missing_contacts.json"

invalid "contacts not an array" "$DATA/contacts_not_array.json" ": contacts:" \
  solve "$DATA/contacts_not_array.json"

invalid "missing load" "$DATA/missing_load.json" ": load:" solve "$DATA/missing_load.json"

invalid "missing load.force" "$DATA/missing_load_force.json" "load.force" \
  solve "$DATA/missing_load_force.json"

invalid "load.force with 2 numbers" "$DATA/load_force_two_numbers.json" "load.force" \
  solve "$DATA/load_force_two_numbers.json"

invalid "string where a number belongs" "$DATA/string_for_number.json" \
  "contacts[1].position[1]" solve "$DATA/string_for_number.json"

# 1e999 overflows a double: nlohmann may read it as inf (then load.force[2] is not
# finite) or reject the text; either way it is invalid input, exit 2.
run solve "$DATA/huge_number.json"
expect_rc 2
expect_stdout_empty
expect_stderr_has "$DATA/huge_number.json"
expect_stderr_any "load.force[2]" "not valid JSON"
finish "huge number 1e999"

{
  printf '{"contacts": [{"position": [0, 0, 0]}, {"position": [1, 0, 0]}], "mu": 0.5,\n'
  printf ' "load": {"force": [1, 0, 1'
  for _ in $(seq 40); do printf '0000000000'; done
  printf ']}}\n'
} >"$WORK/huge_integer.json"
run solve "$WORK/huge_integer.json"
expect_rc 2
expect_stdout_empty
expect_stderr_has "$WORK/huge_integer.json"
expect_stderr_any "load.force[2]" "not valid JSON"
finish "huge integer literal (401 digits)"

invalid "fewer than 2 contacts" "$DATA/one_contact.json" ": contacts:" \
  solve "$DATA/one_contact.json"

invalid "more than 16 contacts" "$DATA/seventeen_contacts.json" ": contacts:" \
  solve "$DATA/seventeen_contacts.json"

invalid "coincident contacts" "$DATA/coincident_contacts.json" "contacts[2].position" \
  solve "$DATA/coincident_contacts.json"

invalid "zero-length normal" "$DATA/zero_normal.json" "contacts[2].normal" \
  solve "$DATA/zero_normal.json"

invalid "mu = 0 (top level)" "$DATA/mu_zero.json" ": mu:" solve "$DATA/mu_zero.json"

invalid "mu negative (per contact)" "$DATA/mu_negative.json" "contacts[1].mu" \
  solve "$DATA/mu_negative.json"

invalid "mu missing everywhere" "$DATA/mu_missing.json" "contacts[0].mu" \
  solve "$DATA/mu_missing.json"

invalid "mu a string" "$DATA/mu_string.json" "contacts[1].mu" solve "$DATA/mu_string.json"

invalid "missing position" "$DATA/missing_position.json" "contacts[1].position" \
  solve "$DATA/missing_position.json"

invalid "nonexistent input file" "$WORK/does_not_exist.json" "cannot open" \
  solve "$WORK/does_not_exist.json"

mkdir -p "$WORK/a_directory.json"
run solve "$WORK/a_directory.json"
expect_rc 2
expect_stdout_empty
expect_stderr_has "$WORK/a_directory.json"
finish "a directory as input"

: >"$WORK/empty_stdin.json"
run --stdin "$WORK/empty_stdin.json" solve -
expect_rc 2
expect_stdout_empty
expect_stderr_has "<stdin>" "not valid JSON"
finish "empty standard input"

# ---------------------------------------------------------------------------
# Usage errors: exit 2, nothing on stdout, stderr names the option.

usage_error "unknown option" "--bogus" solve --bogus "$HEX"
usage_error "bad --method value" "--method" solve --method III "$HEX"
usage_error "bad --interaction value" "--interaction" solve --interaction sideways "$HEX"
usage_error "bad --solver value" "--solver" solve --solver simplex "$HEX"
usage_error "--pyramid-sides 2" "--pyramid-sides" solve --pyramid-sides 2 "$HEX"
usage_error "--pyramid-sides not a number" "--pyramid-sides" solve --pyramid-sides many "$HEX"

run
expect_rc 2
expect_stdout_empty
expect_stderr_nonempty
finish "no subcommand"

usage_error "solve without a problem file" "problem" solve

# ---------------------------------------------------------------------------
# Feasible and infeasible problems.

solved 0 --stdin "$HEX" solve -
check_json "$OUT" "d['feasible'] is True" "len(d['contacts']) == 3"
finish "stdin input via - (hex nut)"

solved 1 solve "$DATA/infeasible_two_contacts.json"
check_json "$OUT" "d['feasible'] is False" \
  "isinstance(d.get('reason'), str) and len(d['reason']) > 0"
finish "infeasible: two contacts, moment about their line (exit 1)"

solved 1 solve "$DATA/infeasible_collinear.json"
check_json "$OUT" "d['feasible'] is False" \
  "isinstance(d.get('reason'), str) and len(d['reason']) > 0"
finish "infeasible: three collinear contacts, couple about their line (exit 1)"

solved 0 solve "$DATA/feasible_two_contacts_on_line.json"
check_json "$OUT" "d['feasible'] is True" "'reason' not in d" \
  "close(d['contacts'][0]['force'][0] + d['contacts'][1]['force'][0], 1.0, 1e-9)"
finish "feasible: two contacts, load along their line (exit 0)"

solved 0 solve "$HEX"
check_json "$OUT" "d['feasible'] is True" "len(d['contacts']) == 3" \
  "close(d['contacts'][0]['equilibrating_force'], [6.667, 11.547, 3.333], 1e-3)" \
  "close(d['contacts'][0]['interaction_force'], [-47.61, 27.49, 0.0], 1e-2)" \
  "all(close(c['tan_phi_predicted'], 0.25, 1e-6) for c in d['contacts'])" \
  "all(close(c['tan_phi_actual'], 0.25, 1e-6) for c in d['contacts'])" \
  "all(c['slips'] is False for c in d['contacts'])"
finish "hex nut: paper values"

solved 0 solve --method II --interaction combinatorial "$HEX"
check_json "$OUT" "d['feasible'] is True" "d['method'] == 'II'"
finish "hex nut: --method II --interaction combinatorial"

solved 0 solve "$SPHERE"
check_json "$OUT" "d['feasible'] is True" "len(d['contacts']) == 4" \
  "close([c['tan_phi_actual'] for c in d['contacts']], [0.428, 0.320, 0.226, 0.000], 1e-3)" \
  "[c['slips'] for c in d['contacts']] == [True, True, False, False]"
finish "sphere: tan_phi_actual and slips"

solved 0 solve --solver lp "$HEX"
check_json "$OUT" "d['solver'] == 'lp'" "d['feasible'] is True" \
  "isinstance(d['max_normal_force'], (int, float)) and d['max_normal_force'] > 0" \
  "len(d['contacts']) == 3"
finish "hex nut: --solver lp"

solved 0 solve --compare "$HEX"
check_json "$OUT" "d['feasible'] is True" "'comparison' in d" "'optimal' in d" \
  "d['comparison']['lp_max_normal_force'] > 0" \
  "d['comparison']['kw_fingers_slipping'] == 0"
finish "hex nut: --compare"

solved 0 solve --solver lp --pyramid-sides 3 "$HEX"
check_json "$OUT" "d['pyramid_sides'] == 3"
finish "hex nut: --solver lp --pyramid-sides 3"

run solve --solver lp "$DATA/no_normals.json"
expect_rc 2
expect_stdout_empty
expect_stderr_has "normal" "contacts[0].normal"
finish "--solver lp without normals: exit 2, mentions normal"

run solve --solver lp "$DATA/no_normals.json"
expect_stderr_has "$DATA/no_normals.json"
finish "--solver lp without normals: message names the file"

run solve --compare "$DATA/no_normals.json"
expect_rc 2
expect_stdout_empty
expect_stderr_has "normal"
finish "--compare without normals: exit 2, mentions normal"

solved 0 solve "$DATA/no_normals.json"
check_json "$OUT" "all(c['slips'] is None for c in d['contacts'])" \
  "all(c['tan_phi_actual'] is None for c in d['contacts'])"
finish "kw solver without normals: exit 0, slips null"

# ---------------------------------------------------------------------------
# Output files: atomic, nothing on stdout, never a torn or temporary file.

run solve "$HEX"
cp "$OUT" "$WORK/hex_stdout.json"
run solve "$HEX" -o out.json
expect_rc 0
expect_stdout_empty
expect_stderr_empty
if [ -f "$RUN/out.json" ]; then
  cmp -s "$RUN/out.json" "$WORK/hex_stdout.json" || problem "out.json differs from stdout output"
  check_json "$RUN/out.json" "d['feasible'] is True"
else
  problem "out.json not written"
fi
expect_no_tmp "$RUN"
finish "-o out.json writes the file, nothing on stdout"

printf 'old content\n' >"$RUN/replace.json"
run solve "$HEX" --output replace.json
expect_rc 0
expect_stdout_empty
cmp -s "$RUN/replace.json" "$WORK/hex_stdout.json" || problem "replace.json not replaced"
expect_no_tmp "$RUN"
finish "--output replaces an existing file"

run solve "$DATA/infeasible_two_contacts.json" -o "$RUN/infeasible.json"
expect_rc 1
expect_stdout_empty
check_json "$RUN/infeasible.json" "d['feasible'] is False" "len(d['reason']) > 0"
expect_no_tmp "$RUN"
finish "-o with an infeasible problem: exit 1, file written"

run solve "$HEX" -o -
expect_rc 0
cmp -s "$OUT" "$WORK/hex_stdout.json" || problem "-o - did not write the JSON to stdout"
finish "-o - writes to stdout"

run solve "$HEX" -o "$RUN/no_such_dir/out.json"
expect_rc 3
expect_stdout_empty
expect_stderr_has "no_such_dir/out.json"
[ ! -e "$RUN/no_such_dir" ] || problem "no_such_dir was created"
expect_no_tmp "$RUN"
finish "-o into a nonexistent directory: exit 3, nothing left"

mkdir -p "$RUN/outdir"
run solve "$HEX" -o "$RUN/outdir"
expect_rc 3
expect_stdout_empty
expect_stderr_has "outdir"
[ -d "$RUN/outdir" ] || problem "outdir is no longer a directory"
[ -z "$(ls -A "$RUN/outdir")" ] || problem "outdir is not empty"
expect_no_tmp "$RUN"
finish "-o naming a directory: exit 3, nothing left"

printf '{"precious": "old bytes"}\n\x00\x01 trailing\n' >"$RUN/existing.json"
cp "$RUN/existing.json" "$WORK/existing.orig"
run solve "$DATA/mu_negative.json" -o "$RUN/existing.json"
expect_rc 2
expect_stdout_empty
expect_stderr_has "$DATA/mu_negative.json" "contacts[1].mu"
cmp -s "$RUN/existing.json" "$WORK/existing.orig" || problem "existing.json was modified"
expect_no_tmp "$RUN"
finish "invalid input with -o existing.json: file kept byte for byte"

run solve "$DATA/truncated.json" -o "$RUN/existing.json"
expect_rc 2
cmp -s "$RUN/existing.json" "$WORK/existing.orig" || problem "existing.json was modified"
expect_no_tmp "$RUN"
finish "malformed JSON with -o existing.json: file kept byte for byte"

run solve --method III "$HEX" -o "$RUN/existing.json"
expect_rc 2
cmp -s "$RUN/existing.json" "$WORK/existing.orig" || problem "existing.json was modified"
expect_no_tmp "$RUN"
finish "usage error with -o existing.json: file kept byte for byte"

run solve --solver lp "$DATA/no_normals.json" -o "$RUN/existing.json"
expect_rc 2
cmp -s "$RUN/existing.json" "$WORK/existing.orig" || problem "existing.json was modified"
expect_no_tmp "$RUN"
finish "LP error with -o existing.json: file kept byte for byte"

# ---------------------------------------------------------------------------
# Help and version.

run --help
expect_rc 0
[ -s "$OUT" ] || problem "--help printed nothing on stdout"
finish "--help exits 0"

run solve --help
expect_rc 0
grep -qF -- "--pyramid-sides" "$OUT" || problem "solve --help does not list --pyramid-sides"
finish "solve --help exits 0 and lists the options"

run --version
expect_rc 0
grep -qF "grasp" "$OUT" || problem "--version printed no version"
finish "--version exits 0"

# ---------------------------------------------------------------------------
left=$(find "$WORK" -name '*.tmp.*')
[ -z "$left" ] || problem "temporary files left: $left"
: >"$ERR"
finish "no *.tmp.* file anywhere in the test folders"

echo "$PASSED passed, $FAILED failed"
[ "$FAILED" -eq 0 ]

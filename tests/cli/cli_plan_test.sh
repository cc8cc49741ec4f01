#!/usr/bin/env bash
# End-to-end tests of `grasp plan`: output against the JSON Schema, exit codes
# and messages for bad input, determinism across thread counts, atomic output.
# Usage: cli_plan_test.sh GRASP_BINARY SOURCE_ROOT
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

# run NAME EXPECTED_EXIT NEEDLE ARGS...: exit code, stderr needle, and for exit 2
# an empty stdout.
run() {
  local name=$1 want=$2 needle=$3
  shift 3
  "$grasp" "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" != "$want" ]; then bad "$name: exit $got, wanted $want; stderr: $(head -c 300 "$tmp/err")"; return; fi
  if [ -n "$needle" ] && ! grep -qF -- "$needle" "$tmp/err"; then bad "$name: stderr lacks '$needle': $(head -c 300 "$tmp/err")"; return; fi
  if [ "$want" = 2 ] && [ -s "$tmp/out" ]; then bad "$name: stdout not empty on exit 2"; return; fi
  ok
}

validate() {  # FILE: the document matches the shipped schema
  "$py" - "$root/schema/plan.schema.json" "$1" <<'PY'
import json, sys, jsonschema
schema = json.load(open(sys.argv[1])); doc = json.load(open(sys.argv[2]))
jsonschema.Draft202012Validator(schema).validate(doc)
PY
}

# A good plan validates against the schema and finds holding grasps.
for mesh in box.obj cylinder.obj sphere.obj mug.obj hex_nut.obj; do
  [ -f "$root/meshes/$mesh" ] || { bad "meshes/$mesh missing"; continue; }
  "$grasp" plan "$root/meshes/$mesh" --candidates 300 --seed 3 >"$tmp/plan.json" 2>"$tmp/err"
  rc=$?
  if [ $rc != 0 ]; then bad "plan $mesh: exit $rc: $(head -c 300 "$tmp/err")"; continue; fi
  if validate "$tmp/plan.json" 2>"$tmp/verr"; then ok; else bad "plan $mesh: schema: $(tail -3 "$tmp/verr")"; fi
  "$py" -c "
import json,sys; d=json.load(open('$tmp/plan.json'))
assert d['grasps'] and d['grasps'][0]['holds'], 'no holding grasp'
assert d['mesh']['watertight'] is True
assert [g['rank'] for g in d['grasps']] == list(range(1, len(d['grasps'])+1))
s=[g['score'] for g in d['grasps']]; assert s == sorted(s, reverse=True)
" 2>"$tmp/perr" && ok || bad "plan $mesh: $(tail -1 "$tmp/perr")"
done

# The paper's example (a) from the shipped mesh: three contacts on the flats, 25 mm
# out, centred on the axis, normals concurrent, and the paper's forces. The paper's
# grasp squeezes with 55 N, so the hand is made strong enough; the ranking uses the
# posture heuristic alone within a tier.
sed 's/"max_finger_force": 40/"max_finger_force": 200/' "$root/hands/fingertips.json" >"$tmp/strong.json"
"$grasp" plan "$root/meshes/hex_nut.obj" --load "$root/examples/hex_nut_twist.json" --mu 0.25 \
  --safety 1 --weights concurrency=1,axis=1,friction=0,force=0,isotropy=0 --candidates 900 \
  --rank-weights posture=1,epsilon=0,force=0 --hand "$tmp/strong.json" >"$tmp/nut.json" 2>/dev/null
"$py" - "$tmp/nut.json" <<'PY' && ok || bad "hex nut: not the paper's grasp"
import json, math, sys
g = json.load(open(sys.argv[1]))["grasps"][0]
h = g["heuristic"]
assert g["holds"] and g["force_closure"], g
assert h["normal_concurrency_deg"] < 1 and h["axis_offset"] < 0.01, h
for c in g["contacts"]:
    r = math.hypot(c["position"][0], c["position"][1])
    assert abs(r - 0.025) < 2e-4, r
    eq, it = c["equilibrating_force"], c["interaction_force"]
    assert abs(math.hypot(eq[0], eq[1]) - 13.333) < 0.4 and abs(eq[2] - 3.333) < 0.05, eq
    assert abs(math.hypot(*it) - 54.97) < 1.7, it
    assert abs(c["tan_phi_predicted"] - 0.25) < 1e-6
PY

# Two fingers, a file load, units.
run "two fingers" 0 "" plan "$root/meshes/cylinder.obj" --fingers 2 --candidates 300
printf '{"force": [0, 0, 5], "point": [0, 0, 0], "couple": [0, 0, 0.2]}' >"$tmp/load.json"
run "load file" 0 "" plan "$root/meshes/cylinder.obj" --load "$tmp/load.json" --candidates 300
"$py" -c "import json; d=json.load(open('$tmp/out')); assert d['load']['source']=='file' and d['load']['couple'][2]==0.2" && ok || bad "load file: not in output"
run "units mm" 0 "" plan "$root/tests/data/mesh/box_mm.obj" --units mm --candidates 50
"$py" -c "import json; d=json.load(open('$tmp/out')); assert abs(d['mesh']['bbox']['max'][0]-0.03)<1e-9, d['mesh']['bbox']" && ok || bad "--units mm: bbox not in metres"
# A box 1000 times too big for the hand: nothing survives, exit 1, stats say why.
run "nothing survives" 1 "50 out_of_span" plan "$root/meshes/box.obj" --hand fingertips --scale 1000 --candidates 50
"$py" -c "import json; d=json.load(open('$tmp/out')); assert d['grasps'] == [] and d['stats']['why_none'] and d['stats']['rejected']['out_of_span'] == 50" && ok || bad "exit 1 without a reason"
# Grasps that the hand is too weak for: returned, none holds, exit 1 and the reason.
sed 's/"max_finger_force": 40/"max_finger_force": 0.01/' "$root/hands/fingertips.json" >"$tmp/weak.json"
run "too weak to hold" 1 "above the hand's max_finger_force" plan "$root/meshes/box.obj" --candidates 100 --hand "$tmp/weak.json"
"$py" -c "
import json; d=json.load(open('$tmp/out')); g=d['grasps']
assert g and not any(x['holds'] for x in g) and 'max_finger_force' in d['stats']['why_none'], d['stats']
assert all(x['capacity']['load_multiple'] < 1 for x in g)
" && ok || bad "too weak: grasps or why_none wrong"
# A grasp that holds needs forces inside the true cones of mu/safety and within the limit.
"$grasp" plan "$root/meshes/mug.obj" --candidates 300 --seed 4 -o "$tmp/mug.json" 2>/dev/null
"$py" - "$tmp/mug.json" <<'PY' && ok || bad "holding grasps: forces outside the cones or the limit"
import json, math, sys
d = json.load(open(sys.argv[1]))
mu, safety, limit = d["settings"]["mu"], d["settings"]["safety_factor"], d["hand"]["max_finger_force"]
held = [g for g in d["grasps"] if g["holds"]]
assert held, "nothing holds on the mug"
for g in held:
    assert g["forces_from"] == "optimal" and g["force_closure"] and g["epsilon"] > 0
    for c in g["contacts"]:
        n, f = c["normal"], c["force"]
        fn = -sum(a * b for a, b in zip(f, n))
        ft = math.sqrt(max(sum(a * a for a in f) - fn * fn, 0))
        assert -1e-9 <= fn <= limit * (1 + 1e-9) and ft <= mu / safety * fn * (1 + 1e-7) + 1e-12, (fn, ft)
PY

# Same seed, same grasps, whatever the thread count.
"$grasp" plan "$root/meshes/mug.obj" --candidates 400 --seed 9 --threads 1 >"$tmp/t1.json" 2>/dev/null
"$grasp" plan "$root/meshes/mug.obj" --candidates 400 --seed 9 --threads 2 >"$tmp/t2.json" 2>/dev/null
"$py" -c "
import json; a=json.load(open('$tmp/t1.json')); b=json.load(open('$tmp/t2.json'))
assert a['grasps'] == b['grasps'] and a['grasps'], 'grasps differ between 1 and 2 threads'
assert a['stats']['rejected'] == b['stats']['rejected']
" && ok || bad "threads: results differ"

# Bad input: exit 2, the file named, nothing on stdout.
run "missing mesh" 2 "nope.obj" plan "$tmp/nope.obj"
printf 'solid x\nthis is not stl\n' >"$tmp/garbage.stl"
run "garbage stl" 2 "garbage.stl" plan "$tmp/garbage.stl"
head -c 2000 /dev/urandom >"$tmp/random.ply"
run "random bytes" 2 "random.ply" plan "$tmp/random.ply"
: >"$tmp/empty.obj"
run "empty file" 2 "empty.obj" plan "$tmp/empty.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' >"$tmp/points.obj"
run "no triangles" 2 "points.obj" plan "$tmp/points.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$tmp/open.obj"
run "open mesh without com" 2 "--com" plan "$tmp/open.obj"
run "too many triangles" 2 "max-triangles" plan "$root/meshes/sphere.obj" --max-triangles 10
run "bad fingers" 2 "--fingers" plan "$root/meshes/box.obj" --fingers 7
run "bad hand" 2 "three-finger" plan "$root/meshes/box.obj" --hand nosuchhand
run "hand cannot take 2" 2 "--fingers" plan "$root/meshes/box.obj" --hand three-finger --fingers 2
run "bad gravity" 2 "--gravity" plan "$root/meshes/box.obj" --gravity 1,2
run "gravity with four values" 2 "--gravity" plan "$root/meshes/box.obj" --gravity 0,0,-9.81,5
run "com with four values" 2 "--com" plan "$root/meshes/box.obj" --com 0,0,0,1
run "negative mass" 2 "--mass" plan "$root/meshes/box.obj" --mass -2
run "nan mass" 2 "--mass" plan "$root/meshes/box.obj" --mass nan
run "zero scale" 2 "--scale" plan "$root/meshes/box.obj" --scale 0
run "negative scale" 2 "--scale" plan "$root/meshes/box.obj" --scale -0.001
run "nan density" 2 "--density" plan "$root/meshes/box.obj" --density nan
run "nan mu" 2 "--mu: must be a positive number, at most 10" plan "$root/meshes/box.obj" --mu nan
run "infinite mu" 2 "--mu" plan "$root/meshes/box.obj" --mu inf
run "nan safety" 2 "--safety: must be in [1, 100]" plan "$root/meshes/box.obj" --safety nan
run "safety below 1" 2 "--safety" plan "$root/meshes/box.obj" --safety 0.5
run "bad weights" 2 "--weights" plan "$root/meshes/box.obj" --weights axis=-1
run "bad rank weights" 2 "--rank-weights" plan "$root/meshes/box.obj" --rank-weights epsilon=x
run "bad refine" 2 "--refine" plan "$root/meshes/box.obj" --refine 0
run "bad strategy" 2 "--strategies" plan "$root/meshes/box.obj" --strategies fancy
run "bad units" 2 "--units" plan "$root/meshes/box.obj" --units furlong
printf '{"force": [0, 0]}' >"$tmp/badload.json"
run "bad load file" 2 "badload.json" plan "$root/meshes/box.obj" --load "$tmp/badload.json"

# Atomic output: a failed run leaves an existing file as it was.
echo previous >"$tmp/keep.json"
run "failed run keeps output" 2 "" plan "$tmp/nope.obj" -o "$tmp/keep.json"
[ "$(cat "$tmp/keep.json")" = previous ] && ok || bad "output file was touched by a failed run"
run "output file" 0 "" plan "$root/meshes/box.obj" --candidates 50 -o "$tmp/keep.json"
[ -s "$tmp/out" ] && bad "stdout not empty with -o" || ok
validate "$tmp/keep.json" && ok || bad "-o output does not validate"
ls "$tmp" | grep -q '\.tmp\.' && bad "temporary file left behind" || ok

# --hand alone takes its own finger count; with a --fingers it does not take, a clear error.
"$grasp" plan "$root/meshes/box.obj" --hand parallel-jaw --candidates 100 -o "$tmp/jaw.json" 2>"$tmp/err"
"$py" -c "import json,sys; assert json.load(open(sys.argv[1]))['settings']['fingers'] == 2" "$tmp/jaw.json" &&
  ok || bad "--hand parallel-jaw alone: $(cat "$tmp/err")"
run "jaw with three fingers" 2 "hand 'parallel-jaw' takes 2 to 2 fingers" plan "$root/meshes/box.obj" --hand parallel-jaw --fingers 3
# A hand file with a typo, or nothing in it, is refused with the field named.
sed 's/"finger_radius"/"finger_radus"/' "$root/hands/fingertips.json" >"$tmp/typo.json"
run "hand typo" 2 "finger_radus: not a hand field; did you mean finger_radius?" plan "$root/meshes/box.obj" --hand "$tmp/typo.json"
echo '{}' >"$tmp/empty_hand.json"
run "empty hand" 2 "an empty hand file" plan "$root/meshes/box.obj" --hand "$tmp/empty_hand.json"

# --- URDF hands: a fixture whose links are STL meshes (package:// and relative
# paths) plans end to end, and its plan matches the schema.
fixture=$root/tests/data/hands/mesh_jaw/urdf/mesh_jaw.grasp.json
"$grasp" plan "$root/meshes/box.obj" --hand "$fixture" --top 3 -o "$tmp/mesh_jaw.json" 2>"$tmp/err" &&
  "$py" - "$tmp/mesh_jaw.json" <<'PY' && validate "$tmp/mesh_jaw.json" && ok || bad "mesh-link hand: $(head -c 300 "$tmp/err")"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["hand"]["model"] == "urdf" and d["hand"]["urdf"]["path"].endswith("mesh_jaw.urdf")
assert [j["name"] for j in d["hand"]["urdf"]["joints"] if j["actuated"]] == ["left_joint"]
assert d["grasps"] and all(g["holds"] for g in d["grasps"])
for g in d["grasps"]:
    assert sorted(c["link"] for c in g["contacts"]) == ["left", "right"]
    assert g["joints"]["names"] == ["left_joint", "right_joint"]
    assert g["joints"]["grasp"][0] == g["joints"]["grasp"][1]  # the mimic follows
    assert abs(2 * g["joints"]["grasp"][0] - g["opening"]) < 0.002  # the gap is the contacts' distance
PY
for hand in parallel-jaw three-finger four-finger; do
  "$grasp" plan "$root/meshes/box.obj" --hand "$hand" --mass 0.05 --top 2 -o "$tmp/$hand.json" 2>/dev/null
  validate "$tmp/$hand.json" && ok || bad "$hand: the plan does not match the schema"
done
# --- --export-scene: a glTF binary with the object and the hand at each grasp.
for hand in three-finger fingertips; do
  "$grasp" plan "$root/meshes/mug.obj" --hand "$hand" --top 3 -o "$tmp/scene.json" \
    --export-scene "$tmp/scene.glb" 2>"$tmp/err" &&
    "$py" - "$tmp/scene.glb" "$tmp/scene.json" "$root/hands/$hand.urdf" <<'PY' && ok || bad "--export-scene ($hand): $(head -c 300 "$tmp/err")"
import json, os, struct, sys
data = open(sys.argv[1], "rb").read()
magic, version, length = struct.unpack("<4sII", data[:12])
assert magic == b"glTF" and version == 2 and length == len(data)
n, kind = struct.unpack("<II", data[12:20])
assert kind == 0x4E4F534A  # JSON
gltf = json.loads(data[20:20 + n])
plan = json.load(open(sys.argv[2]))
nodes = {node["name"]: node for node in gltf["nodes"]}
obj = gltf["meshes"][nodes["object"]["mesh"]]["primitives"][0]
assert gltf["accessors"][obj["attributes"]["POSITION"]]["count"] == plan["mesh"]["vertices"]
shapes = open(sys.argv[3]).read().count("<collision") if os.path.exists(sys.argv[3]) else len(plan["grasps"][0]["contacts"])
for k in range(1, len(plan["grasps"]) + 1):
    assert len(nodes[f"grasp_{k}"]["children"]) == shapes, (k, len(nodes[f"grasp_{k}"]["children"]), shapes)
PY
done

# A URDF hand whose mesh is missing, a grasp description without its URDF.
mkdir -p "$tmp/broken/urdf"
cp "$root/tests/data/hands/mesh_jaw/urdf/"* "$tmp/broken/urdf/"
run "mesh not found" 2 "link 'body': mesh '../meshes/body.stl' not found" plan "$root/meshes/box.obj" \
  --hand "$tmp/broken/urdf/mesh_jaw.grasp.json"
rm "$tmp/broken/urdf/mesh_jaw.urdf"
run "urdf missing" 2 "urdf: no such file" plan "$root/meshes/box.obj" --hand "$tmp/broken/urdf/mesh_jaw.grasp.json"

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]

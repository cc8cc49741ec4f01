#!/usr/bin/env bash
# End-to-end tests of `grasp export --to moveit` and `grasp plan --moveit`: the YAML
# parses, holds one moveit_msgs/Grasp per returned grasp, best first, and each
# carries the plan's flange pose, approach, pre-grasp, retreat and jaw openings;
# bad input is refused with the file and field named.
# Usage: cli_export_test.sh GRASP_BINARY SOURCE_ROOT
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

for case in "box.obj 2 parallel-jaw" "mug.obj 3 three-finger" "box.obj 2 fingertips-2" "mug.obj 3 fingertips"; do
  set -- $case
  mesh=$1 fingers=$2 hand=$3
  "$grasp" plan "$root/meshes/$mesh" --fingers "$fingers" --hand "$hand" --top 4 --seed 5 -o "$tmp/plan.json" \
    --moveit "$tmp/plan.yaml" --frame-id mug_link --opening-joint jaw 2>"$tmp/err"
  [ $? = 0 ] || { bad "$mesh: plan --moveit failed: $(head -c 300 "$tmp/err")"; continue; }
  "$grasp" export "$tmp/plan.json" -o "$tmp/export.yaml" --frame-id mug_link --opening-joint jaw \
    2>"$tmp/err" || bad "$mesh: export failed: $(cat "$tmp/err")"
  cmp -s "$tmp/plan.yaml" "$tmp/export.yaml" && ok || bad "$mesh: plan --moveit and export differ"
  "$py" - "$tmp/plan.json" "$tmp/export.yaml" "$fingers" <<'PY' && ok || bad "$mesh: the YAML does not carry the plan's grasps"
import json, math, sys, yaml
plan = json.load(open(sys.argv[1])); grasps = yaml.safe_load(open(sys.argv[2])); n = int(sys.argv[3])
assert isinstance(grasps, list) and len(grasps) == len(plan["grasps"]) > 0, "one Grasp per grasp"
close = lambda a, b: all(math.isclose(x, y, rel_tol=1e-15, abs_tol=1e-300) for x, y in zip(a, b))
for k, (m, g) in enumerate(zip(grasps, plan["grasps"])):
    assert m["id"] == f"grasp_{k + 1}"
    assert m["grasp_pose"]["header"]["frame_id"] == "mug_link"
    p, q = m["grasp_pose"]["pose"]["position"], m["grasp_pose"]["pose"]["orientation"]
    assert close([p["x"], p["y"], p["z"]], g["flange"]["position"]), "grasp_pose is the flange"
    assert close([q["x"], q["y"], q["z"], q["w"]], g["flange"]["quaternion_xyzw"])
    assert m["grasp_quality"] == g["score"]
    a = m["pre_grasp_approach"]
    assert close([a["direction"]["vector"][c] for c in "xyz"], g["approach"])
    assert a["desired_distance"] == g["pregrasp"]["distance"] == plan["hand"]["pregrasp_distance"]
    assert a["min_distance"] == 0.5 * a["desired_distance"]
    r = m["post_grasp_retreat"]
    assert close([r["direction"]["vector"][c] for c in "xyz"], g["retreat"]["direction"])
    assert r["desired_distance"] == g["retreat"]["distance"]
    back = m["post_place_retreat"]["direction"]["vector"]
    assert close([-back[c] for c in "xyz"], g["approach"])
    largest = max(math.sqrt(sum(f * f for f in c["force"])) for c in g["contacts"])
    assert math.isclose(m["max_contact_force"], largest, rel_tol=1e-15), "the largest planned force"
    if "urdf" in plan["hand"]:
        actuated = [j["name"] for j in plan["hand"]["urdf"]["joints"] if j["actuated"]]
        value = dict(zip(g["joints"]["names"], g["joints"]["grasp"]))
        before = dict(zip(g["joints"]["names"], g["joints"]["pregrasp"]))
        effort = dict(zip(g["joints"]["names"], g["joints"]["effort"]))
        for posture, values in (("grasp_posture", value), ("pre_grasp_posture", before)):
            assert m[posture]["joint_names"] == actuated
            assert m[posture]["points"][0]["positions"] == [values[a] for a in actuated]
            assert m[posture]["points"][0]["time_from_start"] == {"sec": 0, "nanosec": 500000000}
        assert m["grasp_posture"]["points"][0]["effort"] == [abs(effort[a]) for a in actuated]
    elif n == 2:
        assert m["grasp_posture"]["joint_names"] == ["jaw"]
        assert math.isclose(m["grasp_posture"]["points"][0]["positions"][0], g["opening"], rel_tol=1e-15)
        assert math.isclose(m["pre_grasp_posture"]["points"][0]["positions"][0], g["pregrasp"]["opening"], rel_tol=1e-15)
        assert g["pregrasp"]["opening"] >= g["opening"]
    else:
        assert m["grasp_posture"] == {"joint_names": [], "points": []}
print(f"{len(grasps)} grasps checked")
PY
done

# Bad input.
echo '{"grasps": [{"score": 1}], "hand": {"max_finger_force": 20}}' >"$tmp/partial.json"
"$grasp" export "$tmp/partial.json" >"$tmp/out" 2>"$tmp/err"
[ $? = 2 ] && grep -q 'partial.json: grasps\[0\].flange: missing' "$tmp/err" && [ ! -s "$tmp/out" ] && ok ||
  bad "partial plan: $(cat "$tmp/err")"
"$grasp" export "$tmp/none.json" >/dev/null 2>"$tmp/err"
[ $? = 2 ] && grep -q 'none.json' "$tmp/err" && ok || bad "missing file: $(cat "$tmp/err")"
"$grasp" export "$tmp/partial.json" --to urdf >/dev/null 2>"$tmp/err"
[ $? = 2 ] && ok || bad "--to urdf accepted"

echo "cli_export: $pass passed, $fail failed"
[ $fail = 0 ]

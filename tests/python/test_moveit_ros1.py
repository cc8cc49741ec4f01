"""The MoveIt export read by a real ROS 1 client: genpy (Debian's python3-genpy)
builds moveit_msgs/Grasp from its field lists (tests/data/moveit_msgs) and the
std/geometry/trajectory message definitions Debian ships, fills each exported
grasp the way `rostopic pub` does (genpy.message.fill_message_args) and
serializes it. For 2, 3 and 4 fingers on the URDF hands: the joint names are the
URDF's actuated joints, the positions are inside their limits."""

import io
import os
import subprocess
from pathlib import Path

import pytest
import yaml

genpy = pytest.importorskip("genpy")
import genpy.dynamic  # noqa: E402
import genpy.message  # noqa: E402

MSG_DIRS = {"std_msgs": Path("/usr/share/std_msgs/msg"),
            "geometry_msgs": Path("/usr/share/geometry_msgs/msg"),
            "trajectory_msgs": Path("/usr/share/trajectory_msgs/msg")}


def definition(package, name, fixtures):
    root = fixtures if package == "moveit_msgs" else MSG_DIRS[package]
    return (root / f"{name}.msg").read_text()


def dependencies(package, text, seen, fixtures):
    """The concatenated definitions genpy.dynamic reads, dependencies first."""
    out = []
    for line in text.splitlines():
        line = line.split("#")[0].strip()
        if not line or "=" in line.split()[-1]:
            continue
        kind = line.split()[0].rstrip("[]").split("[")[0]
        if kind in ("string", "float64", "float32", "uint32", "int32", "uint8", "bool",
                    "time", "duration", "int8", "uint16", "int16", "int64", "uint64", "byte", "char"):
            continue
        if kind == "Header":
            pkg, name = "std_msgs", "Header"
        elif "/" in kind:
            pkg, name = kind.split("/")
        else:
            pkg, name = package, kind
        if (pkg, name) in seen:
            continue
        seen.add((pkg, name))
        sub = definition(pkg, name, fixtures)
        out.append(f"{'=' * 80}\nMSG: {pkg}/{name}\n{sub}")
        out.extend(dependencies(pkg, sub, seen, fixtures))
    return out


@pytest.fixture
def grasp_class(root, monkeypatch):
    if not all(d.is_dir() for d in MSG_DIRS.values()):
        pytest.skip("the ROS message packages are not installed")
    fixtures = root / "tests" / "data" / "moveit_msgs" / "msg"
    text = definition("moveit_msgs", "Grasp", fixtures)
    full = text + "\n" + "\n".join(dependencies("moveit_msgs", text, set(), fixtures))
    classes = genpy.dynamic.generate_dynamic("moveit_msgs/Grasp", full)
    # rostopic finds nested classes through roslib; here they are the generated ones.
    monkeypatch.setattr(genpy.message, "get_message_class",
                        lambda name, reload_on_error=False: classes.get(name))
    return classes["moveit_msgs/Grasp"]


@pytest.mark.parametrize("fingers", [2, 3, 4])
def test_every_exported_grasp_fills_and_serializes(root, tmp_path, grasp_class, fingers):
    exe = os.environ["GRASP_EXE"]
    plan = tmp_path / "plan.json"
    ros1 = tmp_path / "ros1.yaml"
    ros2 = tmp_path / "ros2.yaml"
    done = subprocess.run([exe, "plan", str(root / "meshes" / "box.obj"), "--fingers", str(fingers),
                           "--mass", "0.05", "--seed", "1", "--top", "5", "-o", str(plan)],
                          capture_output=True, text=True)
    assert done.returncode in (0, 1), done.stderr
    for ros, out in ((1, ros1), (2, ros2)):
        subprocess.run([exe, "export", str(plan), "--to", "moveit", "--ros", str(ros), "-o", str(out)],
                       check=True)
    import json
    doc = json.loads(plan.read_text())
    assert doc["grasps"], f"no grasp for {fingers} fingers: {doc['stats'].get('why_none')}"
    joints = {j["name"]: j for j in doc["hand"]["urdf"]["joints"]}
    actuated = [j["name"] for j in doc["hand"]["urdf"]["joints"] if j["actuated"]]
    grasps = yaml.safe_load(ros1.read_text())
    assert len(grasps) == len(doc["grasps"])
    for k, g in enumerate(grasps):
        msg = grasp_class()
        genpy.message.fill_message_args(msg, [g])
        buffer = io.BytesIO()
        msg.serialize(buffer)
        back = grasp_class()
        back.deserialize(buffer.getvalue())
        assert back.id == f"grasp_{k + 1}"
        for posture in (back.pre_grasp_posture, back.grasp_posture):
            assert list(posture.joint_names) == actuated
            assert posture.points[0].time_from_start.to_sec() == pytest.approx(0.5)
            for name, value in zip(posture.joint_names, posture.points[0].positions):
                assert joints[name]["lower"] - 1e-9 <= value <= joints[name]["upper"] + 1e-9, name
        planned = doc["grasps"][k]
        by_name = dict(zip(planned["joints"]["names"], planned["joints"]["grasp"]))
        assert list(back.grasp_posture.points[0].positions) == pytest.approx([by_name[a] for a in actuated])
        largest = max(sum(f * f for f in c["force"]) ** 0.5 for c in planned["contacts"])
        assert back.max_contact_force == pytest.approx(largest, rel=1e-6)
    # ROS 2 names its duration fields sec/nanosec: ROS 1's client refuses them.
    ros2_grasps = yaml.safe_load(ros2.read_text())
    assert ros2_grasps[0]["grasp_posture"]["points"][0]["time_from_start"] == {"sec": 0, "nanosec": 500000000}
    with pytest.raises(Exception):
        genpy.message.fill_message_args(grasp_class(), [ros2_grasps[0]])

"""grasp.load_mesh and grasp.plan against `grasp plan`: the same grasps for the same seed."""

import json
import math

import numpy as np
import pytest

import grasp
from conftest import ycb_objects


def without_timings(doc):
    """The plan document without its wall-clock seconds (which differ run to run)."""
    doc = json.loads(json.dumps(doc))
    doc["stats"].pop("seconds")
    return doc


def test_the_module_under_test_is_the_build_tree(root):
    # ctest must exercise the freshly built module, not an installed copy.
    assert "build" in grasp.__file__ and "dist-packages" not in grasp.__file__


@pytest.mark.parametrize("args,kwargs", [
    (["--seed", 7, "--top", 5], dict(seed=7, top=5)),
    (["--fingers", 2, "--seed", 3, "--candidates", 400, "--hand", "fingertips-2"],
     dict(fingers=2, seed=3, candidates=400, hand="fingertips-2")),
    (["--fingers", 4, "--mu", 0.7, "--hand", "fingertips", "--threads", 2],
     dict(fingers=4, mu=0.7, hand="fingertips", threads=2)),
    (["--mass", 0.3, "--gravity", "0,-9.81,0", "--strategies", "symmetric,random",
      "--weights", "concurrency=1", "--method", "II"],
     dict(mass=0.3, gravity=[0, -9.81, 0], strategies=["symmetric", "random"],
          weights={"concurrency": 1}, method="II")),
])
def test_plan_equals_the_cli(root, run_cli, args, kwargs):
    mesh = root / "meshes" / "mug.obj"
    code, cli, err = run_cli("plan", mesh, *args)
    assert code == 0, err
    py = grasp.plan(str(mesh), **kwargs)
    assert without_timings(py.to_dict()) == without_timings(cli)
    # to_json is the CLI's text, not just the same values.
    assert json.loads(py.to_json()) == py.to_dict()


def test_plan_of_a_loaded_mesh_equals_plan_of_its_path(root):
    path = str(root / "meshes" / "mug.obj")
    mesh = grasp.load_mesh(path)
    a = grasp.plan(mesh, seed=11, top=4)
    b = grasp.plan(path, seed=11, top=4)
    assert without_timings(a.to_dict()) == without_timings(b.to_dict())
    # A loaded mesh can be planned again, with other settings.
    c = grasp.plan(mesh, fingers=2, seed=11, top=2)
    assert c.to_dict()["settings"]["fingers"] == 2


def test_the_arrays_are_the_json(root):
    p = grasp.plan(str(root / "meshes" / "mug.obj"), seed=5, top=3)
    doc = p.to_dict()
    assert len(p) == len(p.grasps) == len(doc["grasps"]) == 3
    for g, j in zip(p.grasps, doc["grasps"]):
        assert g.to_dict() == j
        assert g.rank == j["rank"] and g.score == j["score"] and g.holds == j["holds"]
        assert g.epsilon == j["epsilon"] and g.strategy == j["strategy"]
        assert g.capacity == j["capacity"]["load_multiple"]
        c = g.contacts
        assert len(c) == g.n == len(j["contacts"])
        for key in ("position", "normal", "approach", "force"):
            np.testing.assert_array_equal(getattr(c, key), [x[key] for x in j["contacts"]])
        np.testing.assert_array_equal(c.normal_force, [x["normal_force"] for x in j["contacts"]])
        np.testing.assert_array_equal(g.tcp, j["tcp"]["transform"])
        np.testing.assert_array_equal(g.flange, j["flange"]["transform"])
        np.testing.assert_array_equal(g.pose[:3, :3], j["pose"]["matrix"])
        np.testing.assert_array_equal(g.pose[:3, 3], j["pose"]["position"])
        assert np.allclose(g.tcp[3], [0, 0, 0, 1])
        # The forces the JSON calls applied balance the load, as the CLI's do.
        force = np.asarray(doc["load"]["force"])
        assert np.allclose(c.force.sum(axis=0), force, atol=1e-9 * np.abs(force).max())


def test_the_mesh_object(root):
    m = grasp.load_mesh(root / "meshes" / "mug.obj")
    assert m.vertices.shape[1] == 3 and m.triangles.shape[1] == 3
    assert m.vertices.dtype == np.float64 and m.triangles.dtype == np.int32
    assert m.triangles.min() == 0 and m.triangles.max() == len(m.vertices) - 1
    np.testing.assert_array_equal(m.vertices.min(axis=0), m.bbox_min)
    np.testing.assert_array_equal(m.vertices.max(axis=0), m.bbox_max)
    assert m.closed and m.format == "obj" and len(m.sha256) == 64
    with pytest.raises(ValueError):
        m.vertices[0, 0] = 1.0  # read-only: the planner uses these very numbers
    mm = grasp.load_mesh(root / "meshes" / "mug.obj", units="mm")
    np.testing.assert_allclose(mm.vertices, m.vertices * 1e-3, rtol=1e-15)


def test_a_load_and_a_hand_as_python_objects(root, tmp_path, run_cli):
    mesh = root / "meshes" / "mug.obj"
    load = {"force": [0, 0, 2.0], "point": [0, 0, 0.01], "couple": [0, 0, 0.01]}
    load_file = tmp_path / "load.json"
    load_file.write_text(json.dumps(load))
    hand = json.loads((root / "hands" / "fingertips.json").read_text())
    hand["max_finger_force"] = 7.5
    hand_file = tmp_path / "hand.json"
    hand_file.write_text(json.dumps(hand))
    code, cli, err = run_cli("plan", mesh, "--load", load_file, "--hand", hand_file, "--seed", 2)
    assert code == 0, err
    py = grasp.plan(str(mesh), load=load, hand=hand, seed=2)
    a, b = without_timings(py.to_dict()), without_timings(cli)
    assert a["grasps"] == b["grasps"] and a["hand"] == b["hand"]
    assert a["load"]["force"] == b["load"]["force"]
    assert a["load"]["file"] == "<python>"
    # Six numbers are a force through the origin and its moment about it.
    six = grasp.plan(str(mesh), load=[0, 0, 2.0, 0, 0, 0.01], seed=2)
    assert six.load["point"] == [0, 0, 0]


@pytest.mark.skipif(not ycb_objects(), reason="../shared/datasets/ycb/ is not on this machine")
@pytest.mark.parametrize("index", [0, 3, 8])
def test_ycb_objects_plan_as_the_cli(run_cli, index):
    mesh = ycb_objects()[index]
    code, cli, err = run_cli("plan", mesh, "--seed", 1, "--top", 3)
    py = grasp.plan(str(mesh), seed=1, top=3)
    assert without_timings(py.to_dict()) == without_timings(cli)
    assert py.holds == (code == 0)


def test_no_grasp_that_holds_is_a_plan_with_a_reason(root):
    p = grasp.plan(str(root / "meshes" / "mug.obj"), mass=50.0, top=2)
    assert not p.holds and "max_finger_force" in p.why_none
    assert all(not g.holds for g in p.grasps)


def test_nan_is_never_a_number_we_take(root):
    for key in ("mu", "mass", "density", "safety", "scale"):
        with pytest.raises(ValueError, match=key):
            grasp.plan(str(root / "meshes" / "mug.obj"), **{key: math.nan})


@pytest.mark.parametrize("fingers", [2, 3, 4])
def test_urdf_hands_give_the_palm_and_the_joints_as_arrays(root, fingers):
    plan = grasp.plan(str(root / "meshes" / "box.obj"), fingers=fingers, mass=0.05, top=3)
    doc = plan.to_dict()
    assert doc["hand"]["model"] == "urdf" and plan.grasps
    for g, j in zip(plan.grasps, doc["grasps"]):
        assert g.joint_names == j["joints"]["names"]
        np.testing.assert_array_equal(g.joints, j["joints"]["grasp"])
        np.testing.assert_array_equal(g.pregrasp_joints, j["joints"]["pregrasp"])
        np.testing.assert_allclose(g.joint_efforts, j["joints"]["effort"], rtol=1e-15, atol=1e-300)
        np.testing.assert_allclose(g.palm, j["palm"]["transform"], rtol=0, atol=1e-15)
        assert g.joints.shape == (len(g.joint_names),)


def test_the_fingertip_model_has_no_joints(root):
    plan = grasp.plan(str(root / "meshes" / "box.obj"), hand="fingertips", top=1)
    g = plan.grasps[0]
    assert g.palm is None and g.joint_names == [] and g.joints.shape == (0,)

"""Bad input raises ValueError (or OSError for files) with the argument named."""

import numpy as np
import pytest

import grasp

GOOD = [[0.02, 0, 0], [-0.01, 0.017, 0], [-0.01, -0.017, 0]]
NORMALS = [[1, 0, 0], [-0.5, 0.866025403784, 0], [-0.5, -0.866025403784, 0]]
LOAD = {"force": [0, 0, 1]}


@pytest.mark.parametrize("call,field", [
    (lambda: grasp.solve([[0, 0, 0]], load=LOAD), "contacts"),
    (lambda: grasp.solve([[0, 0]], load=LOAD), "positions: must have shape (n, 3), got (1, 2)"),
    (lambda: grasp.solve(GOOD, NORMALS, [0.5, -1, 0.5], load=LOAD), "mu[1]"),
    (lambda: grasp.solve(GOOD, NORMALS, [0.5, 0.5], load=LOAD), "mu: must be a number, or have"),
    (lambda: grasp.solve(GOOD, [[0, 0, 0]] + NORMALS[1:], load=LOAD), "normals[0]: must be finite"),
    (lambda: grasp.solve(GOOD, [[np.nan, 0, 0]] + NORMALS[1:], load=LOAD), "normals[0]"),
    (lambda: grasp.solve(GOOD, NORMALS[:2], load=LOAD), "normals: must have one row"),
    (lambda: grasp.solve([GOOD[0], GOOD[0], GOOD[2]], load=LOAD), "positions[1]: coincides"),
    (lambda: grasp.solve(GOOD, load={"force": [0, 0, np.inf]}), "load: force must be finite"),
    (lambda: grasp.solve(GOOD, load={"forse": [0, 0, 1]}), "load: unknown key 'forse'"),
    (lambda: grasp.solve([[1e300, 0, 0]] + GOOD[1:], load=LOAD), "positions[0]: out of range"),
    (lambda: grasp.solve(GOOD, load={"force": [0, 0, 1e300]}), "load.force: out of range"),
    (lambda: grasp.solve_batch(np.array([GOOD, GOOD, [[0, 0, 1e300]] + GOOD[1:]]), None, 0.5,
                               np.zeros(6)), "positions[2, 0]: out of range"),
    (lambda: grasp.solve(GOOD, load=[0, 0, 1]), "load: must have shape (6,)"),
    (lambda: grasp.solve(GOOD, load=LOAD, method="III"), "method: unknown value 'III'; use I, II"),
    (lambda: grasp.solve(GOOD, load=LOAD, interaction="x"), "interaction: unknown value"),
    (lambda: grasp.solve_batch(np.zeros((4, 9, 3)), None, 0.5, np.zeros(6)), "2 to 8 contacts"),
    (lambda: grasp.solve_batch(np.zeros((4, 3)), None, 0.5, np.zeros(6)), "positions: must have"),
    (lambda: grasp.solve_batch(np.array([GOOD] * 3), None, [0.5, 0.5], np.zeros(6)), "mu:"),
    (lambda: grasp.solve_batch(np.array([GOOD] * 3), None, 0.5, np.zeros(5)), "load:"),
    (lambda: grasp.solve_batch(np.array([GOOD] * 3), None, 0.5), "load: required"),
    (lambda: grasp.solve_batch(np.array([GOOD] * 3), np.zeros((3, 3, 3)), 0.5, np.zeros(6)),
     "normals[0, 0]: must be finite and of non-zero length"),
    (lambda: grasp.solve_batch(np.array([GOOD] * 3), None, np.array([0.5, 0.5, -0.1]), np.zeros(6)),
     "mu[2, 0]"),
    (lambda: grasp.solve_batch(np.array([GOOD] * 3), None, 0.5, np.zeros(6), threads=-1),
     "threads"),
])
def test_solve_errors_name_the_argument(call, field):
    with pytest.raises(ValueError) as e:
        call()
    assert field in str(e.value)


def test_the_first_bad_grasp_is_named_at_any_thread_count():
    positions = np.tile(np.array(GOOD), (50_000, 1, 1))
    positions[31_000, 2] = positions[31_000, 1]
    positions[45_000, 0, 0] = np.nan
    for threads in (1, 2):
        with pytest.raises(ValueError, match=r"positions\[31000, 2\]: coincides"):
            grasp.solve_batch(positions, None, 0.5, np.zeros(6), threads=threads)


@pytest.fixture
def mug(root):
    return str(root / "meshes" / "mug.obj")


@pytest.mark.parametrize("kwargs,field", [
    (dict(mu=0), "mu: must be a positive number, at most 10"),
    (dict(mu=1e300), "mu: must be a positive number, at most 10"),
    (dict(mu="a lot"), "mu: must be a number, got 'a lot'"),
    (dict(mass=-1), "mass: must be a positive number"),
    (dict(gravity=[0, 0, 1e300]), "gravity: component 2 must be a number within +-10000"),
    (dict(density=np.inf), "density"),
    (dict(fingers=7), "fingers: must be an integer in [2, 5], got 7"),
    (dict(fingers=3.0), "fingers: must be an integer"),
    (dict(seed=-1), "seed"),
    (dict(seed=2**64), "seed"),
    (dict(top=0), "top"),
    (dict(candidates=True), "candidates"),
    (dict(safety=0.5), "safety: must be in [1, 100]"),
    (dict(gravity=[0, 0, -9.81, 5]), "gravity: must have shape (3,)"),
    (dict(gravity=[0, 0, np.nan]), "gravity: component 2"),
    (dict(com=[0, 0]), "com"),
    (dict(weights={"concurency": 1}), "weights: unknown term 'concurency'"),
    (dict(weights={"concurrency": -1}), "weights: concurrency"),
    (dict(weights={k: 0 for k in ("concurrency", "axis", "friction", "force", "isotropy")}),
     "weights: at least one weight"),
    (dict(rank_weights={"posture": np.nan}), "rank_weights: posture"),
    (dict(strategies=["random", "clever"]), "strategies: unknown value 'clever'"),
    (dict(strategies="random"), "strategies: must be a list"),
    (dict(strategies=[]), "strategies: give at least one"),
    (dict(hand="no-such-hand"), "no-such-hand"),
    (dict(hand={"finger_radus": 0.01}), "finger_radus"),
    (dict(hand=3), "hand: must be"),
    (dict(units="furlong"), "units"),
    (dict(method="I", interaction="best"), "interaction"),
    (dict(threads=5000), "threads"),
    (dict(load={"force": [0, 0]}), "load.force: must have shape (3,)"),
])
def test_plan_errors_name_the_argument(mug, kwargs, field):
    with pytest.raises(ValueError) as e:
        grasp.plan(mug, **kwargs)
    assert field in str(e.value)


def test_a_loaded_mesh_takes_no_units(root):
    m = grasp.load_mesh(root / "meshes" / "mug.obj")
    with pytest.raises(ValueError, match="already loaded"):
        grasp.plan(m, units="mm")


def test_files_that_cannot_be_read_are_oserror(root, tmp_path):
    with pytest.raises(OSError, match="no such file"):
        grasp.plan(str(tmp_path / "missing.obj"))
    with pytest.raises(OSError, match="is a directory"):
        grasp.load_mesh(tmp_path)
    with pytest.raises(OSError, match="missing-load.json"):
        grasp.plan(str(root / "meshes" / "mug.obj"), load=str(tmp_path / "missing-load.json"))
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nf 1 2 9\n")
    with pytest.raises(ValueError, match="bad.obj") as e:
        grasp.load_mesh(bad)
    assert not isinstance(e.value, OSError)  # content, not the file: ValueError only


def test_the_messages_are_the_clis(root, run_cli, tmp_path):
    bad = tmp_path / "empty.stl"
    bad.write_bytes(b"")
    code, _, err = run_cli("plan", bad)
    assert code == 2
    with pytest.raises(ValueError) as e:
        grasp.load_mesh(bad)
    assert str(e.value) in err


def test_help_is_useful():
    doc = grasp.plan.__doc__
    for word in ("fingers", "mu", "seed", "hand", "load", "ValueError"):
        assert word in doc
    assert "positions" in grasp.solve_batch.__doc__ and "threads" in grasp.solve_batch.__doc__

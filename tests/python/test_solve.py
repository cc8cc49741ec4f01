"""grasp.solve and grasp.solve_batch: the paper's hex nut, the CLI, and each other."""

import json

import numpy as np
import pytest

import grasp


def hex_nut(root):
    doc = json.loads((root / "examples" / "hex_nut.json").read_text())
    positions = [c["position"] for c in doc["contacts"]]
    normals = [c["normal"] for c in doc["contacts"]]
    return doc, positions, normals


def test_the_papers_hex_nut(root):
    _, positions, normals = hex_nut(root)
    s = grasp.solve(positions, normals, 0.25,
                    load={"force": [0, 0, 10], "point": [0, 0, 0], "couple": [0, 0, 1]})
    assert s.feasible and s.reason is None
    # Kumar & Waldron's table (NOTES.md: 6.66 and 27.48 are truncations of these).
    np.testing.assert_allclose(s.equilibrating_forces[0], [6.667, 11.547, 3.333], atol=1e-3)
    np.testing.assert_allclose(s.interaction_forces,
                               [[-47.61, 27.49, 0], [47.61, 27.49, 0], [0, -54.97, 0]], atol=5e-3)
    np.testing.assert_allclose(s.interaction, 54.975, atol=1e-3)
    np.testing.assert_allclose(s.tan_phi, 0.25, rtol=1e-12)
    np.testing.assert_allclose(s.tan_phi_predicted, 0.25, rtol=1e-12)
    assert not s.slips.any()
    np.testing.assert_allclose(s.forces.sum(axis=0), [0, 0, 10], atol=1e-12)


def test_solve_equals_the_cli(root, run_cli):
    doc, positions, normals = hex_nut(root)
    code, cli, err = run_cli("solve", root / "examples" / "hex_nut.json")
    assert code == 0, err
    s = grasp.solve(positions, normals, doc["mu"], load=doc["load"])
    assert s.to_dict() == cli
    for method in ("I", "II"):
        code, cli, _ = run_cli("solve", root / "examples" / "hex_nut.json", "--method", method,
                               "--interaction", "centroid")
        s = grasp.solve(positions, normals, doc["mu"], load=doc["load"], method=method,
                        interaction="centroid")
        assert s.to_dict() == cli


def test_normals_of_any_length_are_normalised_as_the_json_reader_does(root):
    _, positions, normals = hex_nut(root)
    load = {"force": [0, 0, 10], "couple": [0, 0, 1]}
    unit = grasp.solve(positions, normals, 0.25, load=load)
    long = grasp.solve(positions, 3.0 * np.asarray(normals), 0.25, load=load)
    np.testing.assert_allclose(long.tan_phi, unit.tan_phi, rtol=1e-12)
    b = grasp.solve_batch(np.array([positions]), 3.0 * np.array([normals]), 0.25,
                          [0, 0, 10, 0, 0, 1])
    np.testing.assert_allclose(b.tan_phi[0], unit.tan_phi, rtol=1e-12)


def test_an_infeasible_grasp_says_why():
    s = grasp.solve([[0, 0, 0], [1, 0, 0]], [[-1, 0, 0], [1, 0, 0]], 0.5,
                    load=[0, 0, 1, 1, 0, 0])  # a moment about the line through both
    assert not s.feasible and "two point contacts" in s.reason


def random_grasps(rng, count, n):
    """Contacts near a sphere of radius 5 cm, normals roughly outward, random loads."""
    dirs = rng.normal(size=(count, n, 3))
    dirs /= np.linalg.norm(dirs, axis=2, keepdims=True)
    positions = 0.05 * dirs * rng.uniform(0.8, 1.2, size=(count, n, 1))
    normals = dirs + 0.3 * rng.normal(size=(count, n, 3))
    normals /= np.linalg.norm(normals, axis=2, keepdims=True)
    normals *= rng.uniform(0.5, 2.0, size=(count, n, 1))  # any length: both normalise
    mu = rng.uniform(0.2, 1.0, size=(count, n))
    force = rng.normal(size=(count, 3)) * 5
    moment = rng.normal(size=(count, 3)) * 0.1
    if n == 2:  # half of them a force through the midpoint: a load two fingers can carry
        mid = positions.mean(axis=1)
        moment[::2] = np.cross(mid[::2], force[::2])
    return positions, normals, mu, np.concatenate([force, moment], axis=1)


@pytest.mark.parametrize("n", [2, 3, 4, 5, 8])
def test_solve_batch_equals_solve_on_random_grasps(n):
    rng = np.random.default_rng(1000 + n)
    count = 10_000 if n == 3 else 1_000  # 10,000 for the planner's case, 1,000 for each other n
    positions, normals, mu, load = random_grasps(rng, count, n)
    b = grasp.solve_batch(positions, normals, mu, load)
    assert len(b) == count and b.forces.shape == (count, n, 3)
    assert b.feasible.any()
    if n == 2:
        assert not b.feasible.all()  # a random moment about the contact line is not carried
    for g in range(count):
        s = grasp.solve(positions[g], normals[g], mu[g], load=load[g], interaction="centroid")
        assert bool(b.feasible[g]) == s.feasible, g
        if not s.feasible:
            assert grasp.REASONS[b.reason[g]] == s.reason
            continue
        assert b.reason[g] == 0
        np.testing.assert_array_equal(b.forces[g], s.forces, err_msg=str(g))
        np.testing.assert_array_equal(b.interaction[g], s.interaction)
        np.testing.assert_array_equal(b.tan_phi_predicted[g], s.tan_phi_predicted)
        np.testing.assert_allclose(b.tan_phi[g], s.tan_phi, rtol=1e-12, atol=0)
        np.testing.assert_allclose(b.normal_force[g], s.normal_force, rtol=1e-12, atol=1e-12)
        np.testing.assert_array_equal(b.slips[g], s.slips)
        assert b.scale[g] == s.scale


def test_solve_batch_is_the_same_at_any_thread_count():
    positions, normals, mu, load = random_grasps(np.random.default_rng(7), 40_000, 3)
    one = grasp.solve_batch(positions, normals, mu, load, threads=1)
    two = grasp.solve_batch(positions, normals, mu, load, threads=2)
    for field in ("forces", "feasible", "tan_phi", "interaction", "scale"):
        np.testing.assert_array_equal(getattr(one, field), getattr(two, field))


def test_solve_batch_takes_shared_or_per_grasp_mu_and_load():
    positions, normals, _, _ = random_grasps(np.random.default_rng(3), 50, 3)
    load = np.array([0, 0, 5.0, 0, 0, 0.05])
    scalar = grasp.solve_batch(positions, normals, 0.5, load)
    per = grasp.solve_batch(positions, normals, np.full(50, 0.5), np.tile(load, (50, 1)))
    per_contact = grasp.solve_batch(positions, normals, np.full((50, 3), 0.5), load)
    np.testing.assert_array_equal(scalar.forces, per.forces)
    np.testing.assert_array_equal(scalar.forces, per_contact.forces)
    no_normals = grasp.solve_batch(positions, None, 0.5, load)
    np.testing.assert_array_equal(no_normals.forces, scalar.forces)
    assert no_normals.tan_phi is None and no_normals.slips is None
    assert no_normals.normal_force is None
    f32 = grasp.solve_batch(positions.astype(np.float32), None, 0.5, load)
    assert f32.forces.dtype == np.float64

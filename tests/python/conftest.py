"""Shared fixtures: the grasp executable, the repository, and the YCB set.

ctest runs these tests with PYTHONPATH at the build's python/ folder, GRASP_EXE at
the CLI built with it and GRASP_SOURCE_DIR at the repository.
"""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(os.environ.get("GRASP_SOURCE_DIR", Path(__file__).resolve().parents[2]))
YCB = ROOT.parent / "shared" / "datasets" / "ycb"


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def grasp_exe():
    exe = os.environ.get("GRASP_EXE", str(ROOT / "build" / "grasp"))
    if not os.access(exe, os.X_OK):
        pytest.fail("GRASP_EXE: no grasp executable at %s; build first" % exe)
    return exe


@pytest.fixture(scope="session")
def run_cli(grasp_exe):
    """Runs the CLI; returns (exit code, parsed JSON stdout or None, stderr)."""

    def run(*args):
        p = subprocess.run([grasp_exe, *map(str, args), "--format", "json"],
                           capture_output=True, text=True)
        out = json.loads(p.stdout) if p.stdout.strip() else None
        return p.returncode, out, p.stderr

    return run


def ycb_objects():
    """The YCB meshes, or [] when the dataset is not on this machine."""
    if not YCB.is_dir():
        return []
    return sorted(YCB.glob("*.obj"))

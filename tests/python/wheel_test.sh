#!/usr/bin/env bash
# The wheel: `python3 -m build --no-isolation --wheel` makes one that pip installs
# into a fresh virtual environment (offline, with the system's NumPy), and that
# environment imports grasp from the wheel, plans and solves.
# Usage: wheel_test.sh PYTHON SOURCE_DIR BUILD_DIR
set -euo pipefail
py=$1 src=$2 build=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# Build from a copy of the sources' Python files, so that the test writes nothing
# into the source tree (setuptools leaves build/ and egg-info behind).
cp -r "$src/python" "$src/setup.py" "$src/pyproject.toml" "$src/README.md" "$tmp/"
mkdir -p "$tmp/build/setuptools"
(cd "$tmp" && GRASP_BUILD_DIR="$build" "$py" -m build --no-isolation --wheel --outdir dist . \
  >"$tmp/build.log" 2>&1) || { cat "$tmp/build.log"; fail "the wheel did not build"; }
wheel=$(ls "$tmp"/dist/grasp-*.whl)
case "$(basename "$wheel")" in
  grasp-0.1.0-cp3*-linux_*.whl) ;;
  *) fail "unexpected wheel name $(basename "$wheel")" ;;
esac
contents=$("$py" -m zipfile -l "$wheel")
for f in grasp/__init__.py grasp/__init__.pyi grasp/py.typed grasp/_grasp; do
  grep -q "$f" <<<"$contents" || fail "the wheel lacks $f"
done

"$py" -m venv --system-site-packages "$tmp/venv"
"$tmp/venv/bin/python" -m pip install --quiet --no-index --no-deps --ignore-installed "$wheel" ||
  fail "pip did not install the wheel"
cd "$tmp"  # not the source tree: import the installed package
"$tmp/venv/bin/python" - "$src" <<'PY' || fail "the installed wheel does not work"
import sys, grasp
assert grasp.__file__.startswith(sys.prefix), grasp.__file__
p = grasp.plan(sys.argv[1] + "/meshes/mug.obj", top=2)
assert p.holds and len(p.grasps) == 2
s = grasp.solve([[0.02, 0, 0], [-0.02, 0, 0]], [[1, 0, 0], [-1, 0, 0]], 0.5,
                load={"force": [0, 0, 1]})
assert s.feasible
print("wheel ok:", grasp.__file__)
PY
echo "PASS: the wheel builds, installs into a fresh venv and plans"

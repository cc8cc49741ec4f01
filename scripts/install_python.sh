#!/usr/bin/env bash
# Makes `import grasp` work for Debian's /usr/bin/python3: builds the wheel from
# build/ (python3 -m build --no-isolation --wheel, offline) and installs it with pip,
# system-wide for root (/usr/local/lib/python3.*/dist-packages), else for the user.
# Debian's pip refuses both without --break-system-packages (PEP 668); the wheel
# needs nothing but Debian's python3-numpy, so --no-deps leaves the system as it is.
set -euo pipefail
cd "$(dirname "$0")/.."
py=/usr/bin/python3
dist=build/wheel-dist
rm -rf "$dist"
mkdir -p build/setuptools
GRASP_BUILD_DIR=build "$py" -m build --no-isolation --wheel --outdir "$dist" . >build/wheel.log 2>&1 ||
  { cat build/wheel.log >&2; echo "install_python: the wheel did not build (log above)" >&2; exit 1; }
wheel=$(ls "$dist"/grasp-*.whl)
where=()
[ "$(id -u)" -eq 0 ] || where=(--user)
"$py" -m pip install --quiet --root-user-action=ignore --no-index --no-deps --force-reinstall --break-system-packages \
  "${where[@]}" "$wheel"
echo "install_python: installed $(basename "$wheel") for $py ($(cd /tmp && "$py" -c 'import grasp; print(grasp.__file__)'))"

#!/usr/bin/env bash
# Installs what grasp needs to build and test, from Debian 12 packages
# (libjs-three: three.js, embedded in `grasp view`'s pages at build time;
# chromium: the viewer's test renders the page in a real, headless browser;
# pybind11-dev and python3-*: the Python module, its wheel and its tests;
# python3-matplotlib: examples/plot_forces.py;
# liburdfdom-dev: kinematic hands are read from URDF;
# python3-genpy, python3-genmsg and the ros-*-msgs: the MoveIt export is checked
# with a real ROS 1 message client; python3-scipy: the independent check of the
# URDF hands' grasps).
# Idempotent: packages already present are skipped, and nothing runs apt when
# everything is there.
set -euo pipefail

packages=(
  cmake g++ make python3 python3-jsonschema python3-yaml parallel
  libeigen3-dev libcli11-dev nlohmann-json3-dev libglpk-dev libssl-dev
  libassimp-dev libcgal-dev libfcl-dev libminizip-dev libpugixml-dev pkgconf libqhull-dev
  libgtest-dev libbenchmark-dev liburdfdom-dev
  libjs-three chromium
  pybind11-dev python3-dev python3-numpy python3-pytest python3-build python3-wheel
  python3-setuptools python3-pip python3-venv python3-matplotlib
  python3-genpy python3-genmsg ros-std-msgs ros-geometry-msgs ros-trajectory-msgs python3-scipy
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null; then sudo="sudo"; else
    echo "setup: need root (or sudo) to install: ${missing[*]}" >&2
    exit 1
  fi
fi
echo "setup: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

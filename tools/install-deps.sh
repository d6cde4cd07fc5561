#!/usr/bin/env bash
# Installs every Debian 12 package that ptvr's build, tests, benchmarks and viewer need.
# Idempotent: packages already present are left alone. Run as root (CI and the dev
# machines are root); with sudo elsewhere.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # GL: EGL surfaceless + Mesa llvmpipe, OSMesa, GL headers, GLFW for the viewer
  libegl-dev libgl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri libosmesa6-dev
  libglfw3-dev libglm-dev
  # mesh files (VTK 9: XML/legacy/AVS UCD/PLOT3D/Exodus readers, triangulation)
  libvtk9-dev
  # .vtu appended data (meshes, and a series step's scalars) inflated by ptvr itself
  libdeflate-dev
  # the brick cache's checksums (XXH3)
  libxxhash-dev
  # many machines (issue #19): OpenMPI, and IceT, which Debian ships inside ParaView
  # (paraview: libvtkIceT*-pv5.11; paraview-dev: its headers). No recommends: ParaView's
  # recommended python3-paraview conflicts with python3-vtk9.
  openmpi-bin libopenmpi-dev paraview-dev
  # transfer-function presets and bench scenes (JSON), command-line parsing
  nlohmann-json3-dev libcli11-dev
  # images: PNG and OpenEXR through their own libraries (start-up cost: README)
  libpng-dev libopenexr-dev
  # the raycast renderer's CPU backend: Embree for boundary entries, xsimd for the packet step
  libembree-dev libxsimd-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # viewer panel and its headless test
  libimgui-dev xvfb xauth
  # bench plots
  python3 python3-matplotlib python3-numpy
  # the Python module (import ptvr): pybind11 and the headers to build it, pytest and
  # meshio for its tests, pip for `pip install .` and the PyPI pieces below
  pybind11-dev python3-dev python3-pytest python3-meshio python3-pip
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages already installed"
else
  echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
  echo "install-deps: done"
fi
# What Debian lacks for the Python module (scikit-build-core, PyVista), from PyPI.
bash "$(dirname "$0")/install-python-deps.sh"

#!/usr/bin/env bash
# The peer's own virtual environment: VTK's wheel from the package registry, kept apart
# from the build (which uses Debian's VTK) and from every test.
#   bash tools/vtk-peer/setup.sh [VENV]     (default /work/vtk-venv)
set -euo pipefail
venv="${1:-/work/vtk-venv}"
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/pip" install -q vtk numpy
"$venv/bin/python" -c 'import vtkmodules.all as v; print("VTK", v.vtkVersion.GetVTKVersion(), "in", "'"$venv"'")'

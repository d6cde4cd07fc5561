#!/usr/bin/env bash
# The Python pieces Debian 12 does not package, from PyPI into Debian's python3
# (/usr/bin/python3, /usr/local/lib/python3.11/dist-packages), pinned:
#   scikit-build-core  the build backend of `pip install .` (pyproject.toml)
#   pyvista            the PyVista input tests and docs/pyvista_compare.py; it brings pip's
#                      vtk wheel (~100 MB), which the tests load beside Debian's VTK
# Nothing in the C++ build needs them. Idempotent; PTVR_NO_PYVISTA=1 skips PyVista (its
# tests then skip and say so). Called by tools/install-deps.sh.
set -euo pipefail
python=/usr/bin/python3
wanted=("scikit-build-core==1.2.1")
[ "${PTVR_NO_PYVISTA:-0}" = 1 ] || wanted+=("pyvista==0.49.3")
missing=()
for spec in "${wanted[@]}"; do
  name=${spec%%==*}
  version=${spec##*==}
  have=$("$python" -c "import importlib.metadata as m; print(m.version('$name'))" 2>/dev/null || true)
  [ "$have" = "$version" ] || missing+=("$spec")
done
if ((${#missing[@]} == 0)); then
  echo "install-python-deps: ${wanted[*]} already installed"
  exit 0
fi
echo "install-python-deps: installing ${missing[*]} for $python"
# --break-system-packages: Debian's pip refuses to install into its python otherwise
# (PEP 668); the packages go to /usr/local, beside (not over) Debian's own.
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
$SUDO "$python" -m pip install -q --break-system-packages --root-user-action=ignore "${missing[@]}"

#!/usr/bin/env bash
# The README's first command: install the Debian packages, build the release preset and
# render the bundled default mesh. Prints where the image went.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh release
# The Python module, for Debian's python3 (README: Python): into /usr/local as root, else
# into the user's site-packages (which /usr/bin/python3 also reads).
user=()
if [ "$(id -u)" -ne 0 ]; then user=(--user); fi
CMAKE_CXX_COMPILER_LAUNCHER=$(command -v ccache || true) CMAKE_C_COMPILER_LAUNCHER=$(command -v ccache || true) \
  /usr/bin/python3 -m pip install -q --break-system-packages --root-user-action=ignore --no-build-isolation "${user[@]}" .
mkdir -p out
./build/release/ptvr render meshes/post.vtk -o out/post.png --elevation 35 --azimuth 20 --stats
echo
echo "quickstart: the bundled mesh (meshes/post.vtk) is rendered to $(pwd)/out/post.png"
echo "quickstart: try  ./build/release/ptvr --help  and  ./build/release/ptvr info meshes/post.vtk"
echo "quickstart: and  /usr/bin/python3 -c 'import ptvr; print(ptvr.read(\"meshes/post.vtk\"))'"

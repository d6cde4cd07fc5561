"""Shared fixtures: the ptvr executable and the source tree, from the CTest environment."""
import os
import pathlib
import subprocess

import numpy as np
import pytest

SOURCE = pathlib.Path(os.environ.get("PTVR_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
POST = SOURCE / "meshes" / "post.vtk"


@pytest.fixture(scope="session")
def ptvr_exe():
    exe = os.environ.get("PTVR_EXE")
    if not exe or not os.path.exists(exe):
        pytest.fail("PTVR_EXE is not set to the ptvr executable (run the tests through ctest)")
    return exe


@pytest.fixture()
def out_dir(tmp_path):
    return tmp_path


def cli_render(exe, mesh, out, *args):
    """`ptvr render MESH -o OUT ARGS...`; fails the test with ptvr's message on error."""
    r = subprocess.run([exe, "render", str(mesh), "-o", str(out), *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out


def kuhn_grid(n=4, dtype=np.float32):
    """An n^3 grid of cubes, each split into 6 tetrahedra (Kuhn), with s = x + 2y - z."""
    g = np.linspace(0.0, 1.0, n + 1)
    x, y, z = np.meshgrid(g, g, g, indexing="ij")
    points = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1).astype(dtype)
    idx = np.arange((n + 1) ** 3).reshape(n + 1, n + 1, n + 1)
    corners = [idx[i:i + n, j:j + n, k:k + n].ravel() for i in (0, 1) for j in (0, 1) for k in (0, 1)]
    c = dict(zip(range(8), corners))  # bit 2: x, bit 1: y, bit 0: z
    paths = [(4, 6, 7), (4, 5, 7), (2, 6, 7), (2, 3, 7), (1, 5, 7), (1, 3, 7)]
    tets = np.concatenate([np.stack([c[0], c[a], c[b], c[d]], axis=1) for a, b, d in paths]).astype(np.int64)
    s = (points[:, 0] + 2 * points[:, 1] - points[:, 2]).astype(np.float32)
    return points, tets, s

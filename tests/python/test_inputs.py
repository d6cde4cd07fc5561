"""PyVista and meshio inputs, through their NumPy arrays, and PyVista's VTK beside ptvr's."""
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import ptvr
from conftest import POST, kuhn_grid


def test_meshio_mesh_equals_numpy_mesh(tmp_path):
    meshio = pytest.importorskip("meshio")
    points, tets, s = kuhn_grid(4)
    m = meshio.Mesh(points, [("triangle", np.array([[0, 1, 2]])), ("tetra", tets)],
                    point_data={"s": s, "v": np.zeros((len(points), 3))})
    expected = ptvr.render(ptvr.Mesh(points, tets, {"s": s}), size=(48, 48), azimuth=20)
    assert np.array_equal(ptvr.render(m, size=(48, 48), azimuth=20), expected)
    mesh = ptvr.as_mesh(m)
    assert mesh.array_names == ["s"] and mesh.n_cells == len(tets)
    # Through a file meshio wrote (the tetrahedra alone: ptvr's readers refuse triangles)
    # and ptvr read: the same picture.
    meshio.write(tmp_path / "g.vtu", meshio.Mesh(points, [("tetra", tets)], point_data={"s": s}))
    assert np.array_equal(ptvr.render(ptvr.read(tmp_path / "g.vtu", array="s"), size=(48, 48), azimuth=20),
                          expected)


def test_meshio_refuses_other_volume_cells():
    meshio = pytest.importorskip("meshio")
    m = meshio.Mesh(np.zeros((8, 3)), [("hexahedron", np.arange(8)[None, :])])
    with pytest.raises(ptvr.Error, match="cells of types hexahedron; ptvr takes tetra"):
        ptvr.as_mesh(m)


def test_pyvista_grid_equals_numpy_mesh():
    pv = pytest.importorskip("pyvista")
    points, tets, s = kuhn_grid(4)
    cells = np.hstack([np.full((len(tets), 1), 4), tets]).ravel()
    grid = pv.UnstructuredGrid(cells, np.full(len(tets), pv.CellType.TETRA, np.uint8), points)
    grid.point_data["other"] = np.zeros(len(points), np.float32)
    grid.point_data["s"] = s
    grid.set_active_scalars("s")
    expected = ptvr.render(ptvr.Mesh(points, tets, {"s": s}), size=(48, 48), elevation=30)
    assert np.array_equal(ptvr.render(grid, size=(48, 48), elevation=30), expected)
    assert ptvr.as_mesh(grid).array_names == ["s", "other"]  # active scalars first
    # A PyVista camera gives the same view as the same camera in ptvr's keywords.
    cam = pv.Camera()
    cam.position, cam.focal_point, cam.up = (3.0, 2.0, 1.0), (0.5, 0.5, 0.5), (0.0, 0.0, 1.0)
    cam.view_angle = 40.0
    by_keywords = ptvr.render(grid, size=(40, 40), camera_position=(3, 2, 1), focal_point=(0.5, 0.5, 0.5),
                              view_up=(0, 0, 1), view_angle=40)
    assert np.array_equal(ptvr.render(grid, size=(40, 40), camera=cam), by_keywords)


def test_pyvista_non_tet_cells_are_triangulated():
    pv = pytest.importorskip("pyvista")
    image = pv.ImageData(dimensions=(5, 5, 5))
    image.point_data["s"] = np.linspace(0, 1, image.n_points)
    mesh = ptvr.as_mesh(image)
    assert mesh.n_cells == 64 * 5 or mesh.n_cells == 64 * 6  # hexahedra split into 5 or 6 tets
    assert ptvr.render(image, size=(24, 24))[..., 3].max() > 0


COEXIST = textwrap.dedent("""
    import sys
    first = sys.argv[1]
    if first == "pyvista":
        import pyvista, ptvr
    else:
        import ptvr, pyvista
    import numpy as np
    path = sys.argv[2]
    grid = pyvista.read(path)                     # pip's VTK reads the file
    mesh = ptvr.read(path)                        # Debian's VTK, inside ptvr, reads it again
    assert grid.n_points == mesh.n_points, (grid.n_points, mesh.n_points)
    a = ptvr.render(mesh, size=(32, 32))
    b = ptvr.render(grid, size=(32, 32))
    assert a.shape == (32, 32, 4) and a[..., 3].max() > 0
    print("vtk", pyvista.vtk_version_info if hasattr(pyvista, "vtk_version_info") else "?", "ok")
""")


@pytest.mark.parametrize("first", ["pyvista", "ptvr"])
def test_pyvista_vtk_and_debian_vtk_in_one_process(first):
    pytest.importorskip("pyvista")
    r = subprocess.run([sys.executable, "-c", COEXIST, first, str(POST)], capture_output=True, text=True,
                       env=dict(os.environ))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "ok" in r.stdout

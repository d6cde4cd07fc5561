"""A render from Python equals `ptvr render` of the same mesh and options, bit for bit
(both run scene::FrameRenderer; these tests check that the keywords reach it unchanged)."""
import numpy as np
import pytest

import ptvr
from conftest import POST, cli_render, kuhn_grid

# (command-line options, the same as render() keywords)
CASES = [
    ([], {}),
    (["--azimuth", "35", "--elevation", "-20.5", "--zoom", "1.3", "--size", "96,64"],
     dict(azimuth=35, elevation=-20.5, zoom=1.3, size=(96, 64))),
    (["--tf", "viridis", "--scalar-range", "0.1,0.4", "--unit-distance", "0.1", "--size", "80,80"],
     dict(tf="viridis", scalar_range=(0.1, 0.4), unit_distance=0.1, size=(80, 80))),
    (["--interp", "hapt", "--integrate", "table", "--cull", "off", "--sorter", "mpvonc", "--size", "64,48"],
     dict(interp="hapt", integrate="table", cull=False, sorter="mpvonc", size=(64, 48))),
    (["--iso", "0.2:orange:0.5,0.3", "--light", "1,2,3", "--size", "64,64"],
     dict(iso=[(0.2, "orange", 0.5), 0.3], light=(1, 2, 3), size=(64, 64))),
    (["--parallel", "--camera-position", "3,2,1", "--focal-point", "0.5,0.5,0.5", "--view-up", "0,0,1",
      "--size", "48,40"],
     dict(parallel=True, camera_position=(3, 2, 1), focal_point=(0.5, 0.5, 0.5), view_up=(0, 0, 1),
          size=(48, 40))),
    (["--renderer", "reference", "--size", "40,32", "--azimuth", "10"],
     dict(renderer="reference", size=(40, 32), azimuth=10)),
    (["--brick-cells", "2000", "--size", "64,48"], dict(brick_cells=2000, size=(64, 48))),
    (["--gpu-memory", "100K", "--renderer", "hapt", "--size", "48,48"],
     dict(gpu_memory="100K", renderer="hapt", size=(48, 48))),
]


@pytest.mark.parametrize("args,kwargs", CASES, ids=[" ".join(a) or "defaults" for a, _ in CASES])
def test_file_render_equals_cli(ptvr_exe, out_dir, args, kwargs):
    exr = cli_render(ptvr_exe, POST, out_dir / "cli.exr", *args)
    expected = ptvr.read_image(exr)
    image = ptvr.render(POST, **kwargs)
    assert image.dtype == np.float32 and image.shape == expected.shape
    assert np.array_equal(image, expected)
    # The mesh read once and rendered: the same frame.
    assert np.array_equal(ptvr.render(ptvr.read(POST), **kwargs), expected)


def test_written_files_equal_cli(ptvr_exe, out_dir):
    args = ["--azimuth", "30", "--size", "72,56", "--background", "0.2,0.3,0.4"]
    cli_render(ptvr_exe, POST, out_dir / "cli.png", *args)
    cli_render(ptvr_exe, POST, out_dir / "cli.exr", *args)
    image = ptvr.render(POST, azimuth=30, size=(72, 56))
    ptvr.write_image(out_dir / "py.png", image, background=(0.2, 0.3, 0.4))
    ptvr.write_image(out_dir / "py.exr", image)
    assert (out_dir / "py.png").read_bytes() == (out_dir / "cli.png").read_bytes()
    assert np.array_equal(ptvr.read_image(out_dir / "py.exr"), ptvr.read_image(out_dir / "cli.exr"))


def test_numpy_mesh_equals_cli_of_its_file(ptvr_exe, out_dir):
    meshio = pytest.importorskip("meshio")
    points, tets, s = kuhn_grid(5)
    meshio.write(out_dir / "grid.vtu", meshio.Mesh(points, [("tetra", tets)], point_data={"s": s}),
                 binary=True, compression=None)
    args, kwargs = ["--azimuth", "25", "--elevation", "15", "--size", "64,64"], dict(azimuth=25, elevation=15,
                                                                                     size=(64, 64))
    expected = ptvr.read_image(cli_render(ptvr_exe, out_dir / "grid.vtu", out_dir / "cli.exr", *args))
    image = ptvr.render(ptvr.Mesh(points, tets, {"s": s}), **kwargs)
    assert np.array_equal(image, expected)
    assert image[..., 3].max() > 0.05  # something was drawn


def test_image_layout_row_zero_is_top():
    points, tets, s = kuhn_grid(3)
    # Only the top half (y > 0.5) is opaque: looking down -z with view-up +y, it is row 0's half.
    s = (points[:, 1] > 0.5).astype(np.float32)
    tf = ptvr.TransferFunction([0, 0.5, 0.51, 1], np.ones((4, 3)), [0, 0, 5, 5])
    image = ptvr.render(ptvr.Mesh(points, tets, s), tf=tf, size=(32, 32))
    top, bottom = image[:16, :, 3].sum(), image[16:, :, 3].sum()
    assert top > 4 * bottom


def test_stats_and_options_come_from_the_declarations():
    image, stats = ptvr.render(POST, size=(32, 32), stats=True, renderer="hapt")
    assert image.shape == (32, 32, 4)
    assert "draw" in stats["phases"] and stats["camera"].startswith("--camera-position")
    # Without a renderer, `auto` chooses one and says which.
    _, chosen = ptvr.render(POST, size=(32, 32), stats=True)
    assert chosen["renderer"] in ptvr.renderers()
    opts = ptvr.options()
    for key in ("azimuth", "unit_distance", "scalar_range", "camera_position", "time_step"):
        assert key in opts
    # Renderer parameters are the declared ones, values and defaults included.
    declared = ptvr.renderers()["hapt"]["params"]
    assert declared["interp"][1] == "exact" and "hapt" in declared["interp"][0]
    assert all(key in opts for key in declared)

"""Transfer functions, cameras, iso-surfaces, series, bench and display."""
import json
import os
import subprocess

import numpy as np
import pytest

import ptvr
from conftest import POST, SOURCE, cli_render, kuhn_grid


def test_transfer_function_from_file_points_and_colormap(ptvr_exe, tmp_path):
    # A ParaView JSON file: the same as --tf FILE.
    preset = tmp_path / "tf.json"
    preset.write_text(json.dumps([{"Name": "t", "RGBPoints": [0.1, 0, 0, 1, 0.3, 1, 0.5, 0],
                                   "Points": [0.1, 0, 0.5, 0, 0.3, 1, 0.5, 0]}]))
    expected = ptvr.read_image(cli_render(ptvr_exe, POST, tmp_path / "c.exr", "--tf", preset, "--size", "48,48"))
    assert np.array_equal(ptvr.render(POST, tf=preset, size=(48, 48)), expected)
    loaded = ptvr.TransferFunction.load(str(preset))
    assert np.array_equal(ptvr.render(POST, tf=loaded, size=(48, 48)), expected)
    # The same nodes from NumPy control points.
    x, rgb, a = loaded.nodes
    assert np.array_equal(ptvr.render(POST, tf=ptvr.TransferFunction(x, rgb, a), size=(48, 48)), expected)
    # Evaluation is linear between nodes.
    assert np.allclose(loaded([0.2])[0], [0.5, 0.25, 0.5, 0.5])


def test_colormap_transfer_function():
    pytest.importorskip("matplotlib")
    tf = ptvr.from_colormap("viridis", opacity=[(0, 0.5, 1), (0, 0, 1)], n=32)
    x, rgb, a = tf.nodes
    assert x[0] == 0 and x[-1] == 1 and a[0] == 0 and np.isclose(a[-1], 1)
    # Fitted to the array's range like a shipped preset: the same as its rescaled copy.
    lo, hi = ptvr.read(POST).range()
    fitted = ptvr.render(POST, tf=tf, size=(40, 40))
    assert np.array_equal(ptvr.render(POST, tf=tf.rescaled(lo, hi), size=(40, 40)), fitted)
    assert np.array_equal(ptvr.render(POST, tf="viridis", size=(40, 40)).shape, fitted.shape)
    import matplotlib
    assert ptvr.render(POST, tf=matplotlib.colormaps["plasma"], size=(16, 16))[..., 3].max() > 0


def test_iso_surfaces_alone():
    points, tets, s = kuhn_grid(6)
    mesh = ptvr.Mesh(points, tets, s)
    image = ptvr.render(mesh, iso=[(0.5, "#ff0000")], volume="off", light="none", size=(48, 48))
    lit = image[image[..., 3] > 0]
    assert len(lit) > 100 and np.allclose(lit[:, 1:3], 0)  # red only, unshaded


def test_series_iterates_steps_and_updates_only_scalars(tmp_path):
    make_series = os.environ.get("PTVR_MAKE_SERIES")
    if not make_series:
        pytest.fail("PTVR_MAKE_SERIES is not set (run through ctest)")
    subprocess.run([make_series, str(POST), str(tmp_path / "run"), "--steps", "3"], check=True, capture_output=True)
    pvd = tmp_path / "run" / "run.pvd"
    steps = list((k.index, k.time, k.mesh.scalars().copy(), id(k.mesh)) for k in ptvr.series(pvd))
    assert [k[0] for k in steps] == [0, 1, 2]
    assert len({k[3] for k in steps}) == 1  # one mesh object, scalars replaced in place
    assert not np.array_equal(steps[0][2], steps[2][2])
    images = [ptvr.render(k.mesh, size=(32, 32)) for k in ptvr.series(pvd)]
    assert not np.array_equal(images[0], images[2])


def test_bench_runs_a_scene_file(tmp_path):
    scenes = tmp_path / "scenes.json"
    scenes.write_text(json.dumps({"scenes": [{"name": "post", "mesh": str(POST), "size": [24, 24]}]}))
    result = ptvr.bench(scenes, tmp_path / "out", modes="hapt/radix/interp=exact/integrate=ppi/cull=on/projection=gs", frames=2)
    assert (tmp_path / "out" / "results.csv").exists()
    assert result["scenes"][0]["name"] == "post"
    assert [m["mode"] for m in result["scenes"][0]["modes"]][1:] == ["hapt/radix/interp=exact/integrate=ppi/cull=on/projection=gs"]


def test_repr_png_is_the_png_render_writes(ptvr_exe, tmp_path):
    picture = ptvr.show(POST, size=(40, 30), azimuth=10, background=(0.1, 0.2, 0.3))
    cli_render(ptvr_exe, POST, tmp_path / "c.png", "--size", "40,30", "--azimuth", "10", "--background",
               "0.1,0.2,0.3")
    assert picture._repr_png_() == (tmp_path / "c.png").read_bytes()
    assert ptvr.read(POST)._repr_png_().startswith(b"\x89PNG")


def test_mesh_views_and_set_scalars():
    points, tets, s = kuhn_grid(3)
    mesh = ptvr.Mesh(points, tets.astype(np.int32), {"s": s})
    assert mesh.tets.dtype == np.uint32 and not mesh.tets.flags.writeable
    assert np.array_equal(mesh.tets, tets) and np.allclose(mesh.points, points, atol=1e-6)
    view = mesh.scalars("s")
    before = ptvr.render(mesh, size=(32, 32))
    mesh.set_scalars("s", (1 - s).astype(np.float64))
    assert np.allclose(view, 1 - s)  # the view sees the new values: they were written in place
    assert not np.array_equal(ptvr.render(mesh, size=(32, 32)), before)

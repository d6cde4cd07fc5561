#!/usr/bin/env python3
"""A PyVista example dataset rendered by ptvr beside PyVista's own volume rendering, with
both times. Needs a display for PyVista's VTK (pip's wheel); headless:

    xvfb-run -a /usr/bin/python3 docs/pyvista_compare.py          (ptvr installed, or
    PYTHONPATH=build/release/python xvfb-run -a /usr/bin/python3 docs/pyvista_compare.py)

The dataset is PyVista's bundled `channels` (examples.load_channels(): no download),
every 4th sample, its cell array `facies` moved to the points. PyVista volume-renders the
image data with its smart volume mapper (GPU ray casting on the image grid); ptvr renders
the same samples as tetrahedra (each voxel split by pyvista's triangulate()), through the
same camera, with viridis and a linear opacity ramp. Writes docs/pyvista-compare.png
(PyVista left, ptvr right) and prints the times: the first frame and the median of the
next ones, for each.
"""
import os
import statistics
import sys
import time

import numpy as np
import pyvista as pv
from pyvista import examples

import ptvr

SIZE = (480, 480)
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "pyvista-compare.png")


def timed(fn, frames=3):
    t0 = time.perf_counter()
    first = fn()
    first_s = time.perf_counter() - t0
    rest = []
    for _ in range(frames):
        t0 = time.perf_counter()
        fn()
        rest.append(time.perf_counter() - t0)
    return first, first_s, statistics.median(rest)


def main():
    full = examples.load_channels()
    grid = full.extract_subset((0, 250, 0, 250, 0, 100), rate=(4, 4, 4)).cell_data_to_point_data()
    grid.set_active_scalars("facies")
    lo, hi = grid.get_data_range("facies")

    pl = pv.Plotter(off_screen=True, window_size=SIZE)
    pl.add_volume(grid, scalars="facies", cmap="viridis", opacity="linear", clim=(lo, hi), show_scalar_bar=False)
    pl.camera_position = "iso"
    pl.camera.zoom(1.2)
    cam = pv.Camera()  # the view both render first
    cam.position, cam.focal_point, cam.up = pl.camera.position, pl.camera.focal_point, pl.camera.up
    cam.view_angle = pl.camera.view_angle

    def pyvista_frame():  # each call a new view, as in an orbit (an unchanged one is cached)
        pl.render()
        shot = pl.screenshot(return_img=True)
        pl.camera.Azimuth(0.5)
        return shot

    shot, pv_first, pv_next = timed(pyvista_frame)

    t0 = time.perf_counter()
    mesh = ptvr.as_mesh(grid)
    convert_s = time.perf_counter() - t0
    tf = ptvr.from_colormap("viridis", opacity=None, scalar_range=(lo, hi))
    # Each frame a new view (as an orbit would), so ptvr sorts every frame.
    azimuth = iter(np.arange(100) * 0.5)
    image, pt_first, pt_next = timed(lambda: ptvr.render(mesh, tf=tf, camera=cam, size=SIZE,
                                                         azimuth=next(azimuth)))

    left = np.ones((SIZE[1], SIZE[0], 4), np.float32)
    left[..., :3] = shot[..., :3] / 255.0
    bg = np.asarray(pl.background_color.float_rgb, np.float32)
    right = image.copy()
    right[..., :3] += (1 - image[..., 3:4]) * bg  # over PyVista's background
    right[..., 3] = 1
    ptvr.write_image(OUT, np.ascontiguousarray(np.concatenate([left, right], axis=1)))
    pl.close()

    print(f"dataset: channels every 4th sample, {grid.n_points} points, {grid.n_cells} voxels; "
          f"ptvr: {mesh.n_cells} tetrahedra (conversion {convert_s:.2f} s)")
    print(f"PyVista add_volume (smart mapper, image data): first frame {pv_first:.3f} s, then {pv_next:.3f} s")
    print(f"ptvr.render (hapt, tetrahedra):               first frame {pt_first:.3f} s, then {pt_next:.3f} s")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    sys.exit(main())

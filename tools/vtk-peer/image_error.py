#!/usr/bin/env python3
"""RMSE and max |difference| of an image against a reference, over RGB in [0, 1].

For the peer's PNG (vtk_pt_frame.py -o, RGB over black) against ptvr's reference PNG
(`ptvr bench --save-images`: images/<scene>/reference.png, premultiplied over black, so
its RGB is the picture): both are 8-bit, so differences come in steps of 1/255. Runs in
the peer's venv (numpy and VTK's PNG reader):

    /work/vtk-venv/bin/python tools/vtk-peer/image_error.py vtk.png reference.png
"""
import json
import sys


def read_rgb(vtk, np, path):
    reader = vtk.vtkPNGReader()
    if not reader.CanReadFile(path):
        sys.exit(f"image_error: {path}: not a PNG file")
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    from vtkmodules.util.numpy_support import vtk_to_numpy
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    w, h, _ = image.GetDimensions()
    return pixels.reshape(h, w, -1)[:, :, :3].astype(np.float64) / 255.0


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    import numpy as np
    import vtkmodules.all as vtk
    a, b = (read_rgb(vtk, np, p) for p in sys.argv[1:3])
    if a.shape != b.shape:
        sys.exit(f"image_error: {sys.argv[1]} is {a.shape[1]}x{a.shape[0]}, "
                 f"{sys.argv[2]} is {b.shape[1]}x{b.shape[0]}")
    d = np.abs(a - b)
    print(json.dumps({"image": sys.argv[1], "reference": sys.argv[2],
                      "rmse": float(np.sqrt(np.mean(d * d))), "max_abs": float(d.max()),
                      "fraction_over_1_255": float(np.mean(d > 1.5 / 255))}))


if __name__ == "__main__":
    main()

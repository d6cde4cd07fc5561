#!/usr/bin/env python3
"""VTK's vtkProjectedTetrahedraMapper on a .vtu, timed: the peer ptvr is measured against.

A benchmark, never a test dependency. It runs in a virtual environment of its own with
VTK's wheel from the package registry (tools/vtk-peer/setup.sh), not the build's VTK.

    /work/vtk-venv/bin/python tools/vtk-peer/vtk_pt_frame.py MESH.vtu --array field \
        --size 512 --azimuth 30 --elevation 25 --frames 5 -o /tmp/vtk.png

It maps the transfer function the way ptvr does by default: a ParaView preset
(presets/default.json unless --preset) stretched over the array's range, opacity read
as an attenuation per unit distance (as ptvr and every VTK unstructured mapper read it)
with ptvr's default unit distance, the bounding-box diagonal / cbrt(cells). It prints
one JSON line: read time, first frame (set-up included), median of the later frames,
write time and the whole process's wall time so far.
"""
import argparse
import json
import os
import statistics
import sys
import time

T0 = time.perf_counter()


def parse_args():
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("mesh", help="an unstructured grid of tetrahedra (.vtu, or legacy .vtk)")
    p.add_argument("--array", required=True, help="the point array to render")
    p.add_argument("--preset", default=os.path.join(here, "..", "..", "presets", "default.json"),
                   help="ParaView colour-map preset JSON (RGBPoints and Points)")
    p.add_argument("--size", type=int, default=512, help="square image size (default 512)")
    p.add_argument("--azimuth", type=float, default=30.0)
    p.add_argument("--elevation", type=float, default=25.0)
    p.add_argument("--frames", type=int, default=5, help="frames after the first (default 5)")
    p.add_argument("-o", "--output", help="write the last frame here (PNG)")
    return p.parse_args()


def load_preset(path):
    with open(path) as f:
        data = json.load(f)
    preset = data[0] if isinstance(data, list) else data
    if "RGBPoints" not in preset or "Points" not in preset:
        sys.exit(f"{path}: a preset needs RGBPoints and Points")
    return preset


def transfer_function(vtk, preset, lo, hi):
    def at(x):  # presets are on [0, 1] (ptvr's) or in data units (ParaView's)
        return lo + x * (hi - lo)

    rgb = preset["RGBPoints"]
    xs = rgb[0::4]
    normalised = min(xs) >= 0.0 and max(xs) <= 1.0
    color = vtk.vtkColorTransferFunction()
    for i in range(0, len(rgb), 4):
        color.AddRGBPoint(at(rgb[i]) if normalised else rgb[i], rgb[i + 1], rgb[i + 2], rgb[i + 3])
    opacity = vtk.vtkPiecewiseFunction()
    pts = preset["Points"]
    for i in range(0, len(pts), 4):
        opacity.AddPoint(at(pts[i]) if normalised else pts[i], pts[i + 1])
    return color, opacity


def gl_renderer(win):
    for line in (win.ReportCapabilities() or "").splitlines():
        if "OpenGL renderer string" in line:
            return line.split(":", 1)[1].strip()
    return ""


def import_vtk():
    """Only the modules this script uses, not vtkmodules.all (which loads every module's
    library): the whole-process time is then what a lean VTK script pays."""
    import types
    from vtkmodules import vtkCommonCore, vtkCommonDataModel, vtkIOImage, vtkIOLegacy, vtkIOXML, vtkRenderingCore
    from vtkmodules import vtkRenderingOpenGL2, vtkRenderingVolume, vtkRenderingVolumeOpenGL2  # noqa: F401 (factories)
    vtk = types.SimpleNamespace()
    for module in (vtkCommonCore, vtkCommonDataModel, vtkIOImage, vtkIOLegacy, vtkIOXML, vtkRenderingCore,
                   vtkRenderingVolume, vtkRenderingVolumeOpenGL2):
        for name in dir(module):
            if name.startswith("vtk"):
                setattr(vtk, name, getattr(module, name))
    return vtk


def main():
    args = parse_args()
    if not os.environ.get("DISPLAY"):  # headless, as ptvr runs: EGL rather than X
        os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    vtk = import_vtk()  # here, so that --help works without VTK

    t = time.perf_counter()
    legacy = args.mesh.endswith(".vtk")
    reader = vtk.vtkUnstructuredGridReader() if legacy else vtk.vtkXMLUnstructuredGridReader()
    if legacy:
        reader.ReadAllScalarsOn()
    reader.SetFileName(args.mesh)
    reader.Update()
    grid = reader.GetOutput()
    if grid.GetNumberOfCells() == 0:
        sys.exit(f"{args.mesh}: no cells (is it a .vtu of tetrahedra?)")
    scalars = grid.GetPointData().GetArray(args.array)
    if scalars is None:
        sys.exit(f"{args.mesh}: no point array '{args.array}'")
    grid.GetPointData().SetActiveScalars(args.array)
    read_s = time.perf_counter() - t

    lo, hi = scalars.GetRange()
    b = grid.GetBounds()
    diag = ((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2) ** 0.5
    unit = diag / grid.GetNumberOfCells() ** (1.0 / 3.0)
    color, opacity = transfer_function(vtk, load_preset(args.preset), lo, hi)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(unit)
    prop.SetInterpolationTypeToLinear()

    mapper = vtk.vtkProjectedTetrahedraMapper()
    mapper.SetInputData(grid)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    ren = vtk.vtkRenderer()
    ren.SetBackground(0, 0, 0)
    ren.AddVolume(volume)
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(args.size, args.size)
    win.AddRenderer(ren)
    ren.ResetCamera()
    ren.GetActiveCamera().Azimuth(args.azimuth)
    ren.GetActiveCamera().Elevation(args.elevation)
    ren.GetActiveCamera().OrthogonalizeViewUp()
    ren.ResetCamera()

    t = time.perf_counter()
    win.Render()
    first_s = time.perf_counter() - t
    times = []
    for _ in range(args.frames):
        ren.GetActiveCamera().Azimuth(1e-3)  # a new view: the mapper re-sorts each frame
        t = time.perf_counter()
        win.Render()
        times.append(time.perf_counter() - t)

    write_s = 0.0
    if args.output:
        t = time.perf_counter()
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(win)
        grab.ShouldRerenderOff()  # the last frame as drawn: writing it costs no extra render
        grab.ReadFrontBufferOff()
        grab.Update()
        writer = vtk.vtkPNGWriter()
        writer.SetFileName(args.output)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()
        write_s = time.perf_counter() - t

    print(json.dumps({
        "mesh": args.mesh, "cells": grid.GetNumberOfCells(), "size": args.size,
        "vtk": vtk.vtkVersion.GetVTKVersion(),
        "gl": gl_renderer(win),
        "read_ms": round(read_s * 1e3, 1), "first_frame_ms": round(first_s * 1e3, 1),
        "median_frame_ms": round(statistics.median(times) * 1e3, 1) if times else None,
        "frames_ms": [round(x * 1e3, 1) for x in times],
        "write_ms": round(write_s * 1e3, 1),
        "process_ms": round((time.perf_counter() - T0) * 1e3, 1)}))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""ptvr's colour lookup against the vtkColorTransferFunction of another VTK (the Python
wheel's, e.g. /work/vtk-venv), over the presets of tests/io/data/paraview-5.11-presets.json.

    PTVR_TF_SAMPLES_OUT=/tmp/ptvr-tf.json build/release/tests/io/ptvr_io_vtk_color_lookup_test
    python3 tools/compare_tf_with_vtk_wheel.py /tmp/ptvr-tf.json

Prints the largest channel difference per preset in 1/255. VTK is configured as ParaView
configures its lookup tables (HSVWrap from the preset, duplicate x kept), as
tests/io/VtkColorLookupTest.cpp does with the linked VTK. A measurement, not a test.
"""
import json
import os
import sys

import vtk

here = os.path.dirname(os.path.abspath(__file__))
presets = json.load(open(os.path.join(here, "..", "tests", "io", "data", "paraview-5.11-presets.json")))
samples = json.load(open(sys.argv[1]))
spaces = {"RGB": "RGB", "HSV": "HSV", "Lab": "Lab", "CIELAB": "LabCIEDE2000", "Lab/CIEDE2000": "LabCIEDE2000",
          "Diverging": "Diverging", "Step": "Step"}
print("VTK", vtk.vtkVersion.GetVTKVersion())
for p in presets:
    ctf = vtk.vtkColorTransferFunction()
    getattr(ctf, "SetColorSpaceTo" + spaces[p.get("ColorSpace", "RGB")])()
    ctf.SetHSVWrap(p.get("HSVWrap", 0))
    ctf.AllowDuplicateScalarsOn()
    pts = p["RGBPoints"]
    for i in range(0, len(pts), 4):
        ctf.AddRGBPoint(*pts[i:i + 4])
    ours = samples[p["Name"]]
    table = [0.0] * (3 * len(ours))
    ctf.GetTable(ours[0][0], ours[-1][0], len(ours), table)
    worst, at = 0.0, 0.0
    for i, (x, r, g, b) in enumerate(ours):
        d = max(abs(c - table[3 * i + k]) for k, c in enumerate((r, g, b))) * 255
        if d > worst:
            worst, at = d, x
    print(f"{p['Name']} ({p.get('ColorSpace', 'RGB')}{', HSVWrap' if p.get('HSVWrap') else ''}): "
          f"max {worst:.3g}/255 at x = {at:.6g}")

#!/usr/bin/env python3
"""Cuts a tetrahedral .vtu into a .pvtu of P pieces, as a simulation's domain
decomposition hands them over (every piece holds its own copy of the points on its
boundary), for measuring `mpirun -np N ptvr render X.pvtu`'s redistribution
(tools/mpi-scaling.sh redistribute). The decomposition, --split:
  slabs-z     P slabs of equal cell count along z (coherent, but unlike the ranks'
              k-d boxes, which split the longest axis first: x on a cube);
  index       P runs of consecutive cell indices (as the fixture in tests/io/data/pvtu);
  roundrobin  cell i to piece i mod P (the worst case: nearly every cell moves).
Pieces are written by VTK's vtkXMLUnstructuredGridWriter (binary appended, raw).
Needs VTK's Python module (/usr/bin/python3 here, or the vtk wheel); a benchmark tool,
no test depends on it.
    /usr/bin/python3 tools/make-pvtu.py IN.vtu OUT.pvtu --pieces 8 [--split slabs-z]"""
import argparse
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support as ns


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mesh")
    ap.add_argument("out")
    ap.add_argument("--pieces", type=int, required=True)
    ap.add_argument("--split", choices=["slabs-z", "index", "roundrobin"], default="slabs-z")
    a = ap.parse_args()
    if a.pieces < 1:
        sys.exit("make-pvtu: --pieces must be at least 1")
    if not a.out.endswith(".pvtu"):
        sys.exit("make-pvtu: " + a.out + ": the output must end in .pvtu")
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(a.mesh)
    reader.Update()
    grid = reader.GetOutput()
    n = grid.GetNumberOfCells()
    if n == 0:
        sys.exit("make-pvtu: " + a.mesh + ": no cells")
    if a.split == "slabs-z":
        conn = ns.vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
        z = ns.vtk_to_numpy(grid.GetPoints().GetData())[:, 2]
        order = np.argsort(z[conn].mean(axis=1), kind="stable")
        piece = np.empty(n, dtype=np.int64)
        piece[order] = np.arange(n) * a.pieces // n
    elif a.split == "index":
        piece = np.arange(n) * a.pieces // n
    else:
        piece = np.arange(n) % a.pieces
    folder = os.path.dirname(os.path.abspath(a.out))
    stem = os.path.splitext(os.path.basename(a.out))[0]
    os.makedirs(folder, exist_ok=True)
    names = []
    tag = ns.numpy_to_vtk(piece.astype(np.int32), deep=1)
    tag.SetName("make-pvtu piece")
    grid.GetCellData().AddArray(tag)
    for k in range(a.pieces):
        pick = vtk.vtkThreshold()
        pick.SetInputData(grid)
        pick.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_CELLS, "make-pvtu piece")
        pick.SetThresholdFunction(vtk.vtkThreshold.THRESHOLD_BETWEEN)
        pick.SetLowerThreshold(k - 0.5)
        pick.SetUpperThreshold(k + 0.5)
        pick.Update()
        part = pick.GetOutput()
        part.GetCellData().RemoveArray("make-pvtu piece")
        name = f"{stem}_{k}.vtu"
        w = vtk.vtkXMLUnstructuredGridWriter()
        w.SetFileName(os.path.join(folder, name))
        w.SetInputData(part)
        w.SetDataModeToAppended()
        w.EncodeAppendedDataOff()
        w.SetCompressorTypeToNone()
        if not w.Write():
            sys.exit("make-pvtu: could not write " + name)
        names.append(name)
    # VTK XML type names of the arrays' types.
    xml = {"float": "Float32", "double": "Float64", "int": "Int32", "long long": "Int64", "short": "Int16",
           "char": "Int8", "signed char": "Int8", "unsigned char": "UInt8", "unsigned int": "UInt32",
           "unsigned short": "UInt16", "long": "Int64", "unsigned long": "UInt64", "unsigned long long": "UInt64",
           "idtype": "Int64"}
    pd = grid.GetPointData()
    arrays = "".join(
        f'      <PDataArray type="{xml[pd.GetArray(i).GetDataTypeAsString()]}" '
        f'Name="{pd.GetArrayName(i)}" NumberOfComponents="{pd.GetArray(i).GetNumberOfComponents()}"/>\n'
        for i in range(pd.GetNumberOfArrays()))
    point_type = xml[grid.GetPoints().GetData().GetDataTypeAsString()]
    tmp = a.out + ".partial"
    with open(tmp, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="PUnstructuredGrid" version="0.1" byte_order="LittleEndian" '
                'header_type="UInt64">\n  <PUnstructuredGrid GhostLevel="0">\n'
                f'    <PPointData>\n{arrays}    </PPointData>\n'
                f'    <PPoints>\n      <PDataArray type="{point_type}" Name="Points" NumberOfComponents="3"/>\n'
                '    </PPoints>\n')
        for name in names:
            f.write(f'    <Piece Source="{name}"/>\n')
        f.write("  </PUnstructuredGrid>\n</VTKFile>\n")
    os.replace(tmp, a.out)
    print(f"make-pvtu: wrote {a.out}: {n} cells in {a.pieces} pieces ({a.split})")


if __name__ == "__main__":
    main()

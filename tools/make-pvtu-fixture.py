#!/usr/bin/env python3
"""Writes tests/io/data/pvtu/post.pvtu: meshes/post.vtk cut into 3 pieces by cell index
(as a simulation's domain decomposition hands them over: every piece holds its own copy
of the points on its boundary), each piece with VTK's vtkXMLUnstructuredGridWriter
(binary appended, zlib), the header as vtkXMLPUnstructuredGridWriter writes it. Run
once; the files are committed.
    /usr/bin/python3 tools/make-pvtu-fixture.py"""
import os

import vtk

here = os.path.dirname(os.path.abspath(__file__))
reader = vtk.vtkUnstructuredGridReader()
reader.SetFileName(os.path.join(here, "..", "meshes", "post.vtk"))
reader.Update()
grid = reader.GetOutput()
out = os.path.join(here, "..", "tests", "io", "data", "pvtu")
os.makedirs(out, exist_ok=True)
pieces = 3
cells = grid.GetNumberOfCells()
names = []
for k in range(pieces):
    ids = vtk.vtkIdList()
    for c in range(k * cells // pieces, (k + 1) * cells // pieces):
        ids.InsertNextId(c)
    extract = vtk.vtkExtractCells()
    extract.SetInputData(grid)
    extract.SetCellList(ids)
    extract.Update()
    name = f"post_{k}.vtu"
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetFileName(os.path.join(out, name))
    w.SetInputData(extract.GetOutput())
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOff()
    w.SetCompressorTypeToZLib()
    w.Write()
    names.append(name)
with open(os.path.join(out, "post.pvtu"), "w") as f:
    f.write('<?xml version="1.0"?>\n<VTKFile type="PUnstructuredGrid" version="0.1" byte_order="LittleEndian" '
            'header_type="UInt32" compressor="vtkZLibDataCompressor">\n  <PUnstructuredGrid GhostLevel="0">\n'
            '    <PPointData>\n      <PDataArray type="Float32" Name="Pressure"/>\n    </PPointData>\n'
            '    <PPoints>\n      <PDataArray type="Float32" Name="Points" NumberOfComponents="3"/>\n    </PPoints>\n')
    for name in names:
        f.write(f'    <Piece Source="{name}"/>\n')
    f.write("  </PUnstructuredGrid>\n</VTKFile>\n")
print("wrote", sorted(os.listdir(out)))

"""PyVista and meshio objects as ptvr meshes and cameras, through their NumPy arrays only.

ptvr links Debian's VTK and never PyVista's (pip's vtk wheel): an UnstructuredGrid is
read through grid.points, grid.cell_connectivity and grid.point_data, which are NumPy
views, so the only copy is the one into ptvr.Mesh.
"""
import os

import numpy as np

from ._ptvr import Error, Mesh

_VTK_TETRA = 10
# meshio cell types that are not volumes: boundary and physical-group blocks (gmsh writes
# them beside the tetrahedra); left out without a word.
_MESHIO_NOT_VOLUMES = {"vertex", "line", "line3", "triangle", "triangle6", "quad", "quad8", "quad9",
                       "polygon"}


def _scalar_array(values):
    """A 1-D point array as ptvr.Mesh takes it (float: as it is, a view), else None.
    Integer labels (facies, material ids) are mapped as float32, as VTK maps them; that
    conversion is a copy of its own before the one into ptvr.Mesh."""
    values = np.asarray(values)
    if values.ndim != 1:
        return None
    if values.dtype.kind == "f":
        return values
    if values.dtype.kind in "iub":
        return values.astype(np.float32)
    return None


def _from_pyvista(grid):
    if not hasattr(grid, "celltypes"):  # ImageData, StructuredGrid, ...: cells as an unstructured grid
        grid = grid.cast_to_unstructured_grid()
    if grid.n_cells == 0:
        raise Error("ptvr.as_mesh: the PyVista grid has no cells")
    if not np.all(grid.celltypes == _VTK_TETRA):
        # PyVista's own triangulation (vtkDataSetTriangleFilter in its VTK, as ptvr's
        # readers split cells in theirs); ptvr does not link PyVista's VTK.
        grid = grid.triangulate()
        if not np.all(grid.celltypes == _VTK_TETRA):
            raise Error("ptvr.as_mesh: the PyVista grid still has non-tetrahedral cells after triangulate() "
                        f"(VTK cell types {sorted(set(int(t) for t in np.unique(grid.celltypes)))})")
    tets = grid.cell_connectivity.reshape(-1, 4)  # a view: every cell has 4 points
    scalars = {}
    names = list(grid.point_data.keys())
    active = grid.active_scalars_name
    if active in names:  # the active scalars first: the default array, as PyVista maps it
        names.remove(active)
        names.insert(0, active)
    for name in names:  # vector arrays (more than one component) are left out
        values = _scalar_array(grid.point_data[name])
        if values is not None:
            scalars[name] = values
    return Mesh(np.asarray(grid.points), tets, scalars)


def _from_meshio(m):
    blocks, refused = [], []
    for block in m.cells:
        if block.type == "tetra":
            blocks.append(block.data)
        elif block.type not in _MESHIO_NOT_VOLUMES:
            refused.append(block.type)
    if refused:
        raise Error("ptvr.as_mesh: the meshio mesh has cells of types " + ", ".join(sorted(set(refused))) +
                    "; ptvr takes tetra (convert the file with `ptvr convert IN OUT.vtu`, which splits "
                    "hexahedra, wedges and pyramids)")
    if not blocks:
        raise Error("ptvr.as_mesh: the meshio mesh has no tetra cells")
    tets = blocks[0] if len(blocks) == 1 else np.concatenate(blocks)
    scalars = {name: _scalar_array(v) for name, v in m.point_data.items() if _scalar_array(v) is not None}
    points = np.asarray(m.points)
    if points.ndim == 2 and points.shape[1] == 2:
        raise Error("ptvr.as_mesh: the meshio mesh has 2-D points; tetrahedra need x, y, z")
    return Mesh(points, tets, scalars)


def as_mesh(obj):
    """A ptvr.Mesh from a ptvr.Mesh, a file path, a PyVista dataset or a meshio.Mesh."""
    if isinstance(obj, Mesh):
        return obj
    if isinstance(obj, (str, os.PathLike)):
        from . import read
        return read(obj)
    module = type(obj).__module__ or ""
    if module.startswith("pyvista"):
        return _from_pyvista(obj)
    if module.startswith("meshio") or (hasattr(obj, "cells") and hasattr(obj, "point_data")
                                       and hasattr(obj, "points")):
        return _from_meshio(obj)
    raise TypeError(f"ptvr: cannot make a mesh from a {type(obj).__module__}.{type(obj).__name__}; "
                    "give a ptvr.Mesh, a path, a pyvista dataset or a meshio.Mesh")


def _triple(v):
    return tuple(float(x) for x in v)


def camera_options(camera):
    """render() keywords for a PyVista camera or plotter, or a PyVista camera position
    [(position), (focal point), (view-up)]."""
    if hasattr(camera, "camera") and not hasattr(camera, "focal_point"):  # a Plotter
        camera = camera.camera
    if hasattr(camera, "focal_point"):
        out = {"camera_position": _triple(camera.position), "focal_point": _triple(camera.focal_point),
               "view_up": _triple(camera.up), "view_angle": float(camera.view_angle)}
        if getattr(camera, "parallel_projection", False):
            out["parallel"] = True
            out["parallel_scale"] = float(camera.parallel_scale)
        return out
    try:
        position, focal, up = camera
        return {"camera_position": _triple(position), "focal_point": _triple(focal), "view_up": _triple(up)}
    except (TypeError, ValueError):
        raise TypeError("camera=: give a pyvista Camera or Plotter, or [(position), (focal point), (view-up)]")

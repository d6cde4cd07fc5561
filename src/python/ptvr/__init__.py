"""ptvr: projected-tetrahedra volume rendering of unstructured tetrahedral meshes.

    import ptvr
    mesh = ptvr.read("meshes/post.vtk")            # or ptvr.Mesh(points, tets, scalars)
    image = ptvr.render(mesh, azimuth=35, size=(640, 480), interp="exact")
    ptvr.write_image("post.png", image)             # the file `ptvr render` would write

render()'s keywords are `ptvr render`'s options with underscores (unit_distance=0.1,
scalar_range=(0, 1), camera_position=(x, y, z)); they come from the same table
(src/scene/OptionTable.cpp) and the renderers' parameter declarations, so
ptvr.options() lists exactly what the command line takes. Images are NumPy (H, W, 4)
float32 premultiplied RGBA, row 0 at the top.

Rendering runs on one thread of ptvr's own, which makes the headless GL context on the
first frame and keeps it; the GIL is released meanwhile, and frames asked for from
several threads run one after the other.
"""
import atexit as _atexit
import os as _os

from . import _ptvr
from ._ptvr import Error, Mesh, TransferFunction, write_image, read_image
from ._options import options, renderers, option_texts as _option_texts
from ._adapters import as_mesh, camera_options as _camera_options
from ._colormap import from_colormap
from ._jupyter import Picture, show
from ._series import series, Step

__all__ = ["Error", "Mesh", "TransferFunction", "read", "render", "render_frame", "write_image",
           "read_image", "from_colormap", "options", "renderers", "series", "Step", "bench",
           "show", "Picture", "as_mesh"]

_atexit.register(_ptvr._shutdown)


def read(path, **options):
    """Reads a mesh file of any format `ptvr` reads (every point array, as `ptvr info` does).

    Keywords: q (PLOT3D solution), format, array (read only this one), time_step, sanitize.
    """
    return _ptvr._read(_os.fspath(path), _option_texts(options))


def render_frame(mesh, *, tf=None, camera=None, **options):
    """Like render(), but returns (image, stats): stats holds the frame's phases (seconds),
    counters, notes and the camera as `ptvr render` options."""
    path = ""
    if isinstance(mesh, (str, _os.PathLike)):
        path, mesh = _os.fspath(mesh), None
    else:
        mesh = as_mesh(mesh)
    if camera is not None:
        for key, value in _camera_options(camera).items():
            options.setdefault(key, value)
    tf_object, fit = None, False
    if isinstance(tf, TransferFunction):
        tf_object, fit = tf, getattr(tf, "_fit_to_data", False)
    elif tf is not None and not isinstance(tf, (str, _os.PathLike)):
        tf_object, fit = from_colormap(tf), True
    elif tf is not None:
        options["tf"] = _os.fspath(tf)
    return _ptvr._render(mesh, path, _option_texts(options), tf_object, fit)


def render(mesh, *, tf=None, camera=None, stats=False, **options):
    """Renders `mesh` (a ptvr.Mesh, a file path, a pyvista.UnstructuredGrid or a meshio.Mesh)
    and returns the (H, W, 4) float32 premultiplied image, row 0 at the top.

    Keywords are `ptvr render`'s options with underscores; ptvr.options() lists them.
    tf: a shipped preset name or ParaView JSON path, a ptvr.TransferFunction, or a
    matplotlib colormap (name or object; a linear opacity ramp: see ptvr.from_colormap).
    camera: a PyVista camera (or plotter), as position, focal point, view-up and angle.
    stats=True returns (image, stats) as render_frame() does.
    """
    image, frame_stats = render_frame(mesh, tf=tf, camera=camera, **options)
    return (image, frame_stats) if stats else image


def bench(scene_file="", output="bench-out", *, modes="", scenes="", frames=3, shared="",
          backend="egl", threads=0, save_images=False):
    """`ptvr bench` from Python: returns the results as a dict (results.json's content) and
    writes results.csv and results.json under `output`."""
    import json
    text = _ptvr.bench(_os.fspath(scene_file), _os.fspath(output), modes, scenes, frames,
                       _os.fspath(shared), backend, threads, save_images)
    return json.loads(text)

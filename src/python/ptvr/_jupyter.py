"""Display in Jupyter: a rendered picture with _repr_png_, and Mesh._repr_png_."""
import os
import tempfile

from . import _ptvr


class Picture:
    """An image ptvr rendered; Jupyter shows it through _repr_png_ (over `background`)."""

    def __init__(self, image, background=(0.0, 0.0, 0.0), stats=None):
        self.image = image
        self.background = tuple(float(c) for c in background)
        self.stats = stats

    def png(self):
        """The PNG bytes `ptvr render -o x.png` would write."""
        fd, path = tempfile.mkstemp(suffix=".png")
        os.close(fd)
        try:
            _ptvr.write_image(path, self.image, self.background)
            with open(path, "rb") as f:
                return f.read()
        finally:
            os.unlink(path)

    def _repr_png_(self):
        return self.png()


def show(mesh, background=(0.0, 0.0, 0.0), **options):
    """Renders and returns a Picture (shown inline in Jupyter); the keywords are render()'s."""
    from . import render_frame
    image, stats = render_frame(mesh, **options)
    return Picture(image, background, stats)


def _mesh_repr_png(mesh):
    return show(mesh, size=(400, 300)).png()


_ptvr.Mesh._repr_png_ = _mesh_repr_png

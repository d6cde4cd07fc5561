"""Transfer functions from a matplotlib colormap and an opacity curve."""
import numpy as np

from ._ptvr import TransferFunction


def from_colormap(cmap, opacity=None, n=64, scalar_range=None):
    """A TransferFunction sampled from a matplotlib colormap at n points.

    cmap: a name ("viridis") or a matplotlib Colormap. opacity: None (a ramp from 0 to 1),
    a number (constant), an array of n values, a callable of s in [0, 1], or control
    points (x, y) on [0, 1] interpolated linearly. Without scalar_range the function is
    defined on [0, 1] and fitted to the mapped array's range, as the shipped presets are;
    scalar_range=(lo, hi) fixes it in data units instead.
    """
    import matplotlib
    if isinstance(cmap, str):
        cmap = matplotlib.colormaps[cmap]
    if n < 2:
        raise ValueError("from_colormap: n must be at least 2")
    s = np.linspace(0.0, 1.0, n)
    rgb = np.asarray(cmap(s))[:, :3].astype(np.float64)
    if opacity is None:
        a = s.copy()
    elif callable(opacity):
        a = np.asarray([float(opacity(x)) for x in s])
    elif np.isscalar(opacity):
        a = np.full(n, float(opacity))
    else:
        o = np.asarray(opacity, dtype=np.float64)
        if o.ndim == 2 and o.shape[0] == 2:
            a = np.interp(s, o[0], o[1])
        elif o.ndim == 1 and o.shape[0] == n:
            a = o
        else:
            raise ValueError(f"from_colormap: opacity has shape {o.shape}; give n={n} values or (x, y) points")
    tf = TransferFunction(s, rgb, a)
    if scalar_range is not None:
        tf = tf.rescaled(float(scalar_range[0]), float(scalar_range[1]))
    else:
        tf._fit_to_data = True  # render() fits it to the array's range, as a shipped preset
    tf.name = getattr(cmap, "name", "colormap")
    return tf

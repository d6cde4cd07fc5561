"""Bad arrays and options raise ptvr.Error (or TypeError) with a clear message; none crashes."""
import numpy as np
import pytest

import ptvr
from conftest import POST, kuhn_grid

P, T, S = kuhn_grid(2)


def error(match, fn, *args, **kwargs):
    with pytest.raises((ptvr.Error, TypeError)) as info:
        fn(*args, **kwargs)
    assert info.match(match), str(info.value)


def test_dtypes():
    error(r"points has dtype int64; expected float32 or float64", ptvr.Mesh, P.astype(np.int64), T, S)
    error(r"points has dtype complex128", ptvr.Mesh, P.astype(np.complex128), T, S)
    error(r"tets has dtype float64; expected int32, int64, uint32 or uint64", ptvr.Mesh, P, T.astype(float), S)
    error(r"scalars 'scalars' has dtype int32; expected float32 or float64", ptvr.Mesh, P, T, S.astype(np.int32))
    error(r"points has dtype >f8", ptvr.Mesh, P.astype(">f8"), T, S)  # non-native byte order


def test_shapes():
    error(r"points has shape \(27, 2\); expected \(N, 3\)", ptvr.Mesh, P[:, :2].copy(), T, S)
    error(r"points has shape \(81,\); expected \(N, 3\)", ptvr.Mesh, P.ravel(), T, S)
    error(r"tets has shape \(48, 3\); expected \(M, 4\)", ptvr.Mesh, P, T[:, :3].copy(), S)
    error(r"scalars 'scalars' has 26 values, but the mesh has 27 points", ptvr.Mesh, P, T, S[:-1].copy())
    error(r"scalars 's' has shape \(27, 1\)", ptvr.Mesh, P, T, {"s": S[:, None]})
    error(r"at least one tetrahedron", ptvr.Mesh, P, T[:0], S)


def test_non_finite():
    p = P.copy()
    p[5, 1] = np.nan
    error(r"vertex 5 has a non-finite coordinate", ptvr.Mesh, p, T, S)
    p[5, 1] = np.inf
    error(r"vertex 5 has a non-finite coordinate", ptvr.Mesh, p, T, S)
    s = S.copy()
    s[7] = np.nan
    error(r"scalars 'scalars': vertex 7 has the value nan", ptvr.Mesh, P, T, s)
    error(r"vertex 3 has the value 1e\+300, which is not a finite float", ptvr.Mesh, P, T,
          np.where(np.arange(27) == 3, 1e300, 0.0))


def test_indices():
    t = T.copy()
    t[9, 2] = 27
    error(r"tets: cell 9 has vertex 27, but the mesh has 27 vertices", ptvr.Mesh, P, t, S)
    t[9, 2] = -1
    error(r"tets: cell 9 has vertex -1", ptvr.Mesh, P, t, S)
    error(r"cell 9 has vertex 4294967296", ptvr.Mesh, P, np.where(t == -1, 2**32, t).astype(np.uint64), S)


def test_non_contiguous():
    wide = np.zeros((27, 6), np.float32)
    wide[:, :3] = P
    error(r"points is not C-contiguous.*numpy.ascontiguousarray\(points\)", ptvr.Mesh, wide[:, :3], T, S)
    error(r"tets is not C-contiguous", ptvr.Mesh, P, np.asfortranarray(T), S)
    error(r"scalars 'scalars' is not C-contiguous", ptvr.Mesh, P, T, np.repeat(S, 2)[::2])
    ptvr.Mesh(np.ascontiguousarray(wide[:, :3]), T, S)  # the remedy the message gives works


def test_options():
    mesh = ptvr.Mesh(P, T, S)
    error(r"unknown option 'azimth'; valid: .*azimuth", ptvr.render, mesh, azimth=3)
    error(r"--zoom: '-1' must be positive", ptvr.render, mesh, zoom=-1)
    error(r"--size: '0,5'", ptvr.render, mesh, size=(0, 5))
    error(r"--camera-position: '1,2' has 2 numbers, expected 3", ptvr.render, mesh, camera_position=(1, 2))
    error(r"--cull: unknown value 'maybe'; valid: on, off \(renderer 'hapt'\)", ptvr.render, mesh, cull="maybe")
    error(r"--renderer: unknown renderer 'nope'", ptvr.render, mesh, renderer="nope")
    error(r"--azimuth: 'nan' is not a finite number", ptvr.render, mesh, azimuth=float("nan"))
    error(r"--array: <numpy> has no point array 'nope'; it has: scalars", ptvr.render, mesh, array="nope")
    error(r"format= applies to reading a file", ptvr.render, mesh, format="vtu")
    error(r"--tf: .*'no-such' is neither a shipped preset", ptvr.render, mesh, tf="no-such")
    error(r"cannot make a mesh from a builtins.int", ptvr.render, 3)


def test_files_and_images(tmp_path):
    error(r"readMesh: .*nope.vtu: no such file", ptvr.read, tmp_path / "nope.vtu")
    error(r"the image must be an \(H, W, 4\) float32 array", ptvr.write_image, tmp_path / "x.png",
          np.zeros((4, 4, 3), np.float32))
    error(r"the image is not C-contiguous", ptvr.write_image, tmp_path / "x.png",
          np.zeros((4, 8, 4), np.float32)[:, ::2])
    error(r"valid: .png, .exr", ptvr.write_image, tmp_path / "x.jpg", np.zeros((4, 4, 4), np.float32))
    error(r"x, rgb and opacity need the same number of points", ptvr.TransferFunction, [0, 1], [[0, 0, 0]], [0, 1])


def test_still_renders_after_errors():
    # The render thread survives every error above.
    assert ptvr.render(POST, size=(16, 16)).shape == (16, 16, 4)

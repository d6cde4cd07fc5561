"""Time series as an iterator (what `ptvr play` reads: .pvd, numbered files, array globs)."""
import os
from dataclasses import dataclass

from . import _ptvr


@dataclass
class Step:
    index: int
    time: float
    mesh: "_ptvr.Mesh"


def series(spec, *, array="", format="", q="", every=1):
    """Yields a Step (index, time, mesh) per step of a series.

    Steps with the first step's topology replace only the scalars of one mesh object, in
    place (so a render of it uploads only them, as in `ptvr play`): keep step.mesh across
    iterations only through a copy (ptvr.Mesh(m.points, m.tets, {n: m.scalars(n)})).
    A step with another topology yields a new mesh.
    """
    s = _ptvr._Series(os.fspath(spec), format, q, array)
    times = s.times
    mesh = s.base()
    for k in range(0, len(s), max(1, int(every))):
        time = s.load_into(k, mesh)
        yield Step(k, times[k] if k < len(times) else time, mesh)

r"""The sweep store: an :class:`xarray.Dataset` written chunk by chunk to Zarr.

On disk the points lie along one dimension ``point`` (C order over the grid), in Zarr chunks
that are exactly the task chunks, so that each finished task writes its own region and nothing
else; ``done[chunk]`` is set after the region is written. A rerun on the same store computes only
the chunks that are not done, and ends with the same data as an uninterrupted run.
:func:`open_sweep` gives the dataset on the grid, with one named coordinate per axis.

Variables: ``value`` (float64, NaN unless ok), ``text`` (the value with the digits its error
supports), ``error`` (float64), ``status`` (int8, see :mod:`riemann_tre.sweep.quantities`),
``label`` (region), ``message`` (why a point was refused). Attributes: the library version, the
quantity and its definition, ``dps``, the grid specification and the chunk size.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from riemann_tre.core.errors import ParameterError
from riemann_tre.sweep.grid import Axis, Grid
from riemann_tre.sweep.quantities import MESSAGE_CHARS, MISSING, QUANTITIES, ChunkResult

_LABEL_CHARS = 24


_DTYPE = {  # fixed-width strings (Zarr format 2 stores them as they are)
    "text": lambda dps: f"<U{dps + 12}",  # the digits, sign, point and exponent
    "label": lambda dps: f"<U{_LABEL_CHARS}",
    "message": lambda dps: f"<U{MESSAGE_CHARS}",
}


def _attrs(quantity: str, grid: Grid, dps: int, chunk: int) -> dict[str, Any]:
    # the installed version, not riemann_tre.__version__: the package riemann_tre imports
    # the api, a layer above the sweeps (the import-linter contract)
    from importlib.metadata import version

    q = QUANTITIES[quantity]
    return {"library": f"riemann_tre {version('riemann_tre')}", "quantity": quantity,
            "definition": q.definition, "rigorous": int(q.rigorous), "dps": dps,
            "grid": json.dumps(grid.specs()), "axes": json.dumps(list(grid.names)),
            "shape": json.dumps(list(grid.shape)), "chunk": chunk,
            "status_codes": "0 ok, 1 no solution, 2 refused, -1 missing"}


def create(path: str | Path, quantity: str, grid: Grid, dps: int, chunk: int) -> None:
    """Write an empty store (every point missing) with its attributes.

    Written with zarr directly (nothing but metadata: the fill values stand for the missing
    points), in the layout xarray reads (``_ARRAY_DIMENSIONS``)."""
    import zarr

    n = len(grid)
    n_chunks = -(-n // chunk)
    fill = {"value": (np.nan, "f8"), "error": (np.nan, "f8"), "status": (MISSING, "i1"),
            "text": ("", _DTYPE["text"](dps)), "label": ("", _DTYPE["label"](dps)),
            "message": ("", _DTYPE["message"](dps))}
    try:
        g = zarr.open_group(str(path), mode="w-", zarr_format=2)
    except (OSError, zarr.errors.ContainsGroupError) as exc:
        raise ParameterError(f"cannot create the store {path}: {exc}") from None
    for f in QUANTITIES[quantity].fields:
        value, dtype = fill[f]
        arr = g.create_array(f, shape=(n,), chunks=(chunk,), dtype=dtype, fill_value=value)
        arr.attrs["_ARRAY_DIMENSIONS"] = ["point"]
    done = g.create_array("done", shape=(n_chunks,), chunks=(max(1, n_chunks),), dtype=bool,
                          fill_value=False)
    done.attrs["_ARRAY_DIMENSIONS"] = ["chunk"]
    g.attrs.update(_attrs(quantity, grid, dps, chunk))


def read_attrs(path: str | Path) -> dict[str, Any]:
    import zarr

    try:
        return dict(zarr.open_group(str(path), mode="r", zarr_format=2).attrs)
    except (OSError, KeyError, ValueError, zarr.errors.GroupNotFoundError) as exc:
        raise ParameterError(f"{path}: not a sweep store ({exc})") from None


def matches(path: str | Path, quantity: str, grid: Grid, dps: int, chunk: int) -> bool:
    """Whether the store at ``path`` holds this very sweep (so that it can be resumed)."""
    old = read_attrs(path)
    new = _attrs(quantity, grid, dps, chunk)
    keys = ("quantity", "dps", "grid", "chunk")
    return all(str(old.get(k)) == str(new[k]) for k in keys)


def done_chunks(path: str | Path) -> np.ndarray:
    import zarr

    return np.asarray(_array(zarr.open_group(str(path), mode="r", zarr_format=2), "done")[:],
                      dtype=bool)


def pack(res: ChunkResult, dps: int, fields: tuple[str, ...]) -> dict[str, np.ndarray]:
    """The stored ``fields`` of a chunk as numpy arrays of the store's dtypes.

    A worker packs its chunk before returning it, so that what travels to the client (and
    is written) is a few contiguous arrays, not lists of Python strings to convert there."""
    out = {}
    for f in fields:
        v = getattr(res, f)
        out[f] = (np.array(v, dtype=_DTYPE[f](dps)) if f in _DTYPE else
                  np.asarray(v, dtype=np.int8 if f == "status" else float))
    return out


class Writer:
    """Writes finished chunks into an open store: the group and its arrays are opened once
    (opening them again for every chunk cost a third of each write)."""

    def __init__(self, path: str | Path, chunk: int, dps: int, fields: tuple[str, ...]) -> None:
        import zarr

        g = zarr.open_group(str(path), mode="r+", zarr_format=2)
        self.chunk, self.dps, self.fields = chunk, dps, fields
        self.arrays = {f: _array(g, f) for f in fields}
        self.done = _array(g, "done")

    def write(self, index: int, packed: dict[str, np.ndarray]) -> None:
        """Write chunk ``index`` (from :func:`pack`), then mark it done."""
        start = index * self.chunk
        for f in self.fields:
            v = packed[f]
            self.arrays[f][start:start + len(v)] = v
        self.done[index] = True


def write_chunk(path: str | Path, index: int, chunk: int, res: ChunkResult, dps: int,
                fields: tuple[str, ...]) -> None:
    """Write one finished chunk's region (the quantity's ``fields``), then mark it done.

    Written with zarr directly (one chunk file per variable; xarray's region writes cost about
    a hundred times more per chunk). A run writing many chunks keeps a :class:`Writer`."""
    Writer(path, chunk, dps, fields).write(index, pack(res, dps, fields))


def grid_of(attrs: dict[str, Any]) -> Grid:
    return Grid(tuple(Axis.parse(s) for s in json.loads(attrs["grid"])))


def _array(g: Any, name: str) -> Any:
    """The array ``name`` of the zarr group ``g`` (typed: a group's items may be groups)."""
    import zarr

    arr = g[name]
    if not isinstance(arr, zarr.Array):
        raise ParameterError(f"the sweep store has no array {name!r}")
    return arr


def open_sweep(path: str | Path) -> Any:
    """The stored sweep as an :class:`xarray.Dataset` on its grid (one coordinate per axis)."""
    import xarray as xr
    import zarr

    attrs = read_attrs(path)
    grid = grid_of(attrs)
    g = zarr.open_group(str(path), mode="r", zarr_format=2)
    shape = grid.shape
    data = {f: (grid.names, np.asarray(_array(g, f)[:]).reshape(shape))
            for f in QUANTITIES[attrs["quantity"]].fields}
    return xr.Dataset(data, coords={a.name: a.values for a in grid.axes},
                      attrs={**attrs, "complete": int(bool(np.all(_array(g, "done")[:])))})

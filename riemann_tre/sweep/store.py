r"""The sweep store: an :class:`xarray.Dataset` written chunk by chunk to Zarr.

On disk the points lie along one dimension ``point`` (C order over the grid), in Zarr chunks
that are exactly the task chunks, so that each finished task writes its own region and nothing
else; ``done[chunk]`` is set after the region is written. A rerun on the same store computes only
the chunks that are not done, and ends with the same data as an uninterrupted run.
:func:`open_sweep` gives the dataset on the grid, with one named coordinate per axis.

Variables (issue 20: every stored number comes with a bound that holds):

* ``text``: the value as a decimal with the digits its error supports, and ``error`` (float64)
  a bound on ``|text - true value|``, the rounding of the decimal included
  (:func:`riemann_tre.core.result.enclosing`, rounded up to a double);
* ``value`` (float64, NaN unless ok): a *display copy*, the double nearest the value, and
  ``value_error`` (float64) a bound on ``|value - true value|`` (the rounding to a double plus
  the error, rounded up);
* ``status`` (int8, see :mod:`riemann_tre.sweep.quantities`), ``label`` (region), ``message``
  (why a point was refused or failed).

Coordinates: one per axis, the doubles nearest the points (for plotting and ``sel``), and
``NAME_exact``, the point's exact text along the same dimension (the decimal typed, the
rational ``p/q`` of a linear axis, the decimal defining a log axis's point), which is where
every value was computed. Attributes: the library version, the store format, the quantity and
its definition, ``dps``, the grid specification and the chunk size.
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
#: The layout of the store (2: exact coordinates, ``value_error``, status 3); part of the
#: sweep's identity, so that a store written by another layout is not resumed.
FORMAT = 2
#: The attributes that make a store's identity (a store is resumed only if all agree).
IDENTITY = ("format", "quantity", "dps", "grid", "chunk")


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
    return {"library": f"riemann_tre {version('riemann_tre')}", "format": FORMAT,
            "quantity": quantity,
            "definition": q.definition, "rigorous": int(q.rigorous), "dps": dps,
            "grid": json.dumps(grid.specs()), "axes": json.dumps(list(grid.names)),
            "shape": json.dumps(list(grid.shape)), "chunk": chunk,
            "status_codes": "0 ok, 1 no solution, 2 refused, 3 failed, -1 missing",
            "columns": "text with error bounding |text - true|; value a float64 display "
                       "copy with value_error bounding |value - true|; NAME_exact the exact "
                       "point"}


def create(path: str | Path, quantity: str, grid: Grid, dps: int, chunk: int) -> None:
    """Write an empty store (every point missing) with its attributes.

    Written with zarr directly (nothing but metadata: the fill values stand for the missing
    points), in the layout xarray reads (``_ARRAY_DIMENSIONS``)."""
    import zarr

    n = len(grid)
    n_chunks = -(-n // chunk)
    fill = {"value": (np.nan, "f8"), "value_error": (np.nan, "f8"), "error": (np.nan, "f8"),
            "status": (MISSING, "i1"),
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
    for ax in grid.axes:  # the exact points, where every value was computed
        c = g.create_array(f"{ax.name}_exact", shape=(len(ax),), chunks=(max(1, len(ax)),),
                           dtype=ax.exact.dtype, fill_value="")
        c[:] = ax.exact
        c.attrs["_ARRAY_DIMENSIONS"] = [ax.name]
    g.attrs.update(_attrs(quantity, grid, dps, chunk))


def read_attrs(path: str | Path) -> dict[str, Any]:
    import zarr

    try:
        return dict(zarr.open_group(str(path), mode="r", zarr_format=2).attrs)
    except (OSError, KeyError, ValueError, zarr.errors.GroupNotFoundError) as exc:
        raise ParameterError(f"{path}: not a sweep store ({exc})") from None


def differences(path: str | Path, quantity: str, grid: Grid, dps: int,
                chunk: int) -> list[str]:
    """The identity fields (:data:`IDENTITY`) in which the store at ``path`` differs from this
    sweep, each as ``"FIELD (stored X, asked Y)"``; empty when it can be resumed."""
    old = read_attrs(path)
    new = _attrs(quantity, grid, dps, chunk)
    return [f"{k} (stored {old.get(k, 'none')}, asked {new[k]})" for k in IDENTITY
            if str(old.get(k)) != str(new[k])]


def matches(path: str | Path, quantity: str, grid: Grid, dps: int, chunk: int) -> bool:
    """Whether the store at ``path`` holds this very sweep (so that it can be resumed)."""
    return not differences(path, quantity, grid, dps, chunk)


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
    """The grid of a store's attributes (its log axes defined at the store's ``dps``)."""
    return Grid.parse(json.loads(attrs["grid"]), int(attrs["dps"]))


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
    g = zarr.open_group(str(path), mode="r", zarr_format=2)
    specs = json.loads(attrs["grid"])
    names = json.loads(attrs["axes"])
    if all(f"{n}_exact" in g for n in names):  # the points as stored, not recomputed
        grid = Grid(tuple(Axis(n, np.asarray(_array(g, f"{n}_exact")[:]), spec)
                          for n, spec in zip(names, specs)))
    else:  # a store of the first layout
        grid = grid_of(attrs)
    shape = grid.shape
    fields = [f for f in QUANTITIES[attrs["quantity"]].fields if f in g]
    data = {f: (grid.names, np.asarray(_array(g, f)[:]).reshape(shape)) for f in fields}
    coords: dict[str, Any] = {}
    for a in grid.axes:
        coords[a.name] = a.values
        coords[f"{a.name}_exact"] = (a.name, a.exact)
    return xr.Dataset(data, coords=coords,
                      attrs={**attrs, "complete": int(bool(np.all(_array(g, "done")[:])))})

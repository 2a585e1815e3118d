r"""The sweep store: a gridded :class:`xarray.Dataset` in Zarr (format 2), written block by block.

The store is what ``xr.open_zarr(path)`` reads without a warning (consolidated metadata) and
:func:`open_sweep` returns (``riemann_tre.open_sweep``); for ``riemann-tre sweep eps_S --grid
a=5:400:6:log b=0.06,0.5 c=-1e-6,0,1e-9 --dps 20``::

    <xarray.Dataset> Size: 33kB
    Dimensions:      (a: 6, b: 2, c: 3)
    Coordinates:
      * a            (a) float64 48B 5.0 12.01 28.85 69.31 166.5 400.0
        a_exact      (a) <U21 504B ...
      * b            (b) float64 16B 0.06 0.5
        b_exact      (b) <U4 32B ...
      * c            (c) float64 24B -1e-06 0.0 1e-09
        c_exact      (c) <U9 108B ...
    Data variables:
        error        (a, b, c) float64 288B ...
        label        (a, b, c) <U24 3kB ...
        message      (a, b, c) <U160 23kB ...
        status       (a, b, c) int8 36B ...
        text         (a, b, c) <U32 5kB ...
        value        (a, b, c) float64 288B ...
        value_error  (a, b, c) float64 288B ...
    Attributes:
        title:       riemann_tre sweep of eps_S over a, b, c
        format:      3
        quantity:    eps_S
        dps:         20
        grid:        ["a=5:400:6:log", "b=0.06,0.5", "c=-1e-6,0,1e-9"]
        ...

One dimension per grid axis, named by it (``a``, ``b``, ``c`` or ``c_norm``, ``u``, ``eps``,
``psi0``, ``v0``), in the grid's order; the dimension coordinate ``NAME`` is the double
nearest each point (for plotting and ``sel``), and ``NAME_exact`` the point's exact text (the
decimal typed, the rational ``p/q`` of a linear axis, the decimal defining a log axis's point,
:mod:`riemann_tre.sweep.grid`), which is where every value was computed. Every variable and
coordinate has CF attributes ``long_name`` and ``units``; ``status`` has ``flag_values`` and
``flag_meanings`` (:data:`FLAGS`) and no fill value, so that it reads as an integer. The global
attributes say what was swept: the quantity and its definition, ``dps``, the grid, the library.

Variables (issue 20: every stored number comes with a bound that holds):

* ``text``: the value as a decimal with the digits its error supports, and ``error`` (float64)
  a bound on ``|text - true value|``, the rounding of the decimal included
  (:func:`riemann_tre.core.result.enclosing`, rounded up to a double);
* ``value`` (float64, NaN unless ok): a *display copy*, the double nearest the value, and
  ``value_error`` (float64) a bound on ``|value - true value|`` (the rounding to a double plus
  the error, rounded up);
* ``status`` (int8, see :mod:`riemann_tre.sweep.quantities`), ``label`` (region), ``message``
  (why a point was refused or failed).

**Tasks and resuming.** A task computes one *block* of the grid (:class:`Layout`): whole rows
of the trailing axes, at most ``chunk`` points, which is a contiguous run of points in C order
and exactly one Zarr chunk of every variable, so that each finished task writes its own chunk
files and nothing else. The bookkeeping lives in the group ``_sweep`` (which xarray does not
read): ``_sweep/done[task]`` is set after the task's block is written, and its attributes hold
the chunk size and the block. A rerun on the same store computes only the blocks not done and
ends with the same data as an uninterrupted run.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from riemann_tre.core.errors import ParameterError
from riemann_tre.sweep.grid import Axis, Grid
from riemann_tre.sweep.quantities import (
    MESSAGE_CHARS,
    MISSING,
    QUANTITIES,
    STATUS_NAMES,
    ChunkResult,
)

_LABEL_CHARS = 24
#: The layout of the store (3: gridded, one dimension per axis, bookkeeping in ``_sweep``;
#: 2: flat ``point`` dimension with exact coordinates; 1: without them); part of the sweep's
#: identity, so that a store written by another layout is not resumed.
FORMAT = 3
#: The attributes that make a store's identity (a store is resumed only if all agree).
IDENTITY = ("format", "quantity", "dps", "grid", "chunk")
#: The group of the resume bookkeeping (not a variable of the dataset).
BOOKKEEPING = "_sweep"
#: ``status``'s CF flags: values and meanings, in one order.
FLAGS = {code: STATUS_NAMES[code].replace(" ", "_") for code in sorted(STATUS_NAMES)}

#: CF ``long_name`` and ``units`` of the grid axes (the paper's definitions, Eq. 1-2).
AXES: dict[str, tuple[str, str]] = {
    "a": ("a = I_y/I_z - 1", "1"),
    "b": ("b = 1 - I_y/I_x", "1"),
    "c": ("c = 2 I_y H/J^2 - 1", "1"),  # the signed distance to the separatrix
    "c_norm": ("c/c_max", "1"),  # c_max = b exp(-2 pi sqrt(ab) - m), Theorem 1
    "u": ("u = sin^2 eps", "1"),
    "eps": ("eps", "rad"),  # psi_0 = -pi/2 + eps
    "psi0": ("initial angle psi_0", "rad"),
    "v0": ("initial rate d psi/d phi", "1"),
}

_DTYPE = {  # fixed-width strings (Zarr format 2 stores them as they are)
    "text": lambda dps: f"<U{dps + 12}",  # the digits, sign, point and exponent
    "label": lambda dps: f"<U{_LABEL_CHARS}",
    "message": lambda dps: f"<U{MESSAGE_CHARS}",
}
# The fill value of each variable: NaN for the floats (NaN is what a missing point holds);
# none for status and the strings (a fill value is a CF _FillValue, which xarray masks: status
# would read as float, the strings as objects). status is written as missing (-1) up front.
_FILL = {"value": np.nan, "value_error": np.nan, "error": np.nan, "status": None, "text": None,
         "label": None, "message": None}


@dataclass(frozen=True)
class Layout:
    """How a grid of ``shape`` is cut into tasks: blocks of shape ``block``, in C order.

    A block is ``(1, ..., 1, k, n_{j+1}, ..., n_last)``: ``k`` rows of axis ``j`` and the whole
    of the axes after it, so that it is one contiguous run of points in C order (the order of
    :meth:`Grid.columns <riemann_tre.sweep.grid.Grid.columns>`) and one Zarr chunk.

    >>> lay = Layout.of((6, 2, 3), 5)
    >>> lay.block, len(lay), lay.region(3), lay.span(3)
    ((1, 1, 3), 12, (slice(1, 2, None), slice(1, 2, None), slice(0, 3, None)), (9, 12))
    """

    shape: tuple[int, ...]
    block: tuple[int, ...]

    @classmethod
    def of(cls, shape: tuple[int, ...], chunk: int) -> Layout:
        """The largest block of at most ``chunk`` points (one point at least): the trailing
        axes whole while they fit, then as many rows of the next axis as fit."""
        shape = tuple(int(n) for n in shape)
        tail = 1
        for j in range(len(shape) - 1, -1, -1):
            if tail * shape[j] > chunk:
                k = max(1, chunk // tail)
                return cls(shape, (1,) * j + (k,) + shape[j + 1:])
            tail *= shape[j]
        return cls(shape, shape)

    @property
    def counts(self) -> tuple[int, ...]:
        """Blocks along each axis."""
        return tuple(-(-n // b) for n, b in zip(self.shape, self.block))

    def __len__(self) -> int:
        return math.prod(self.counts)

    def region(self, i: int) -> tuple[slice, ...]:
        """The slices of task ``i``'s block (the last block along an axis may be shorter)."""
        idx = np.unravel_index(i, self.counts)
        return tuple(slice(int(k) * b, min(n, (int(k) + 1) * b))
                     for k, b, n in zip(idx, self.block, self.shape))

    def span(self, i: int) -> tuple[int, int]:
        """Task ``i``'s points as the C-order range ``start:stop`` of the grid."""
        reg = self.region(i)
        start = int(np.ravel_multi_index(tuple(s.start for s in reg), self.shape))
        return start, start + math.prod(s.stop - s.start for s in reg)

    def points(self, i: int) -> int:
        start, stop = self.span(i)
        return stop - start


def _identity(quantity: str, grid: Grid, dps: int, chunk: int) -> dict[str, Any]:
    return {"format": FORMAT, "quantity": quantity, "dps": dps,
            "grid": json.dumps(grid.specs()), "chunk": chunk}


def _attrs(quantity: str, grid: Grid, dps: int) -> dict[str, Any]:
    # the installed version, not riemann_tre.__version__: the package riemann_tre imports
    # the api, a layer above the sweeps (the import-linter contract)
    from importlib.metadata import version

    q = QUANTITIES[quantity]
    ident = _identity(quantity, grid, dps, 0)
    del ident["chunk"]  # bookkeeping: in the group _sweep
    return {"title": f"riemann_tre sweep of {quantity} over {', '.join(grid.names)}",
            **ident, "definition": q.definition, "rigorous": int(q.rigorous),
            "library": f"riemann_tre {version('riemann_tre')}",
            "references": "Mardesic, Van Damme, Gutierrez Guillen, Sugny: Geometric Origin of "
                          "the Tennis Racket Effect",
            "comment": "text with error bounding |text - true|; value a float64 display copy "
                       "with value_error bounding |value - true|; NAME_exact the exact point "
                       "where each value was computed; status: see its flag_meanings"}


def _variable_attrs(quantity: str, field: str) -> dict[str, Any]:
    q = QUANTITIES[quantity]
    attrs: dict[str, dict[str, Any]] = {
        "value": {"long_name": q.long_name, "units": q.units},  # a float64 display copy
        "value_error": {"long_name": f"bound on |value - {q.name}|", "units": q.units},
        "text": {"long_name": f"{q.long_name} (decimal)", "units": q.units},
        "error": {"long_name": f"bound on |text - {q.name}|", "units": q.units},
        "status": {"long_name": "status of the point", "flag_values": list(FLAGS),
                   "flag_meanings": " ".join(FLAGS.values())},
        "label": {"long_name": "region of the point"},
        "message": {"long_name": "why the point has no value (refusal or failure)"},
    }
    return attrs[field]


def create(path: str | Path, quantity: str, grid: Grid, dps: int, chunk: int) -> None:
    """Write an empty store (every point missing) with its coordinates and attributes.

    Written with zarr directly (metadata, the coordinates and ``status = -1``: the fill values
    stand for the other variables' missing points), in the layout xarray reads
    (``_ARRAY_DIMENSIONS``, ``coordinates``), its metadata consolidated."""
    import zarr

    lay = Layout.of(grid.shape, chunk)
    try:
        g = zarr.open_group(str(path), mode="w-", zarr_format=2)
    except (OSError, zarr.errors.ContainsGroupError) as exc:
        raise ParameterError(f"cannot create the store {path}: {exc}") from None
    exact = " ".join(f"{n}_exact" for n in grid.names)
    for ax in grid.axes:
        long_name, units = AXES.get(ax.name, (ax.name, "1"))
        c = g.create_array(ax.name, shape=(len(ax),), chunks=(len(ax),), dtype="f8",
                           fill_value=None)
        c[:] = ax.values
        c.attrs.update({"_ARRAY_DIMENSIONS": [ax.name], "long_name": long_name,
                        "units": units})
        e = g.create_array(f"{ax.name}_exact", shape=(len(ax),), chunks=(len(ax),),
                           dtype=ax.exact.dtype, fill_value=None)
        e[:] = ax.exact  # the exact points, where every value was computed
        e.attrs.update({"_ARRAY_DIMENSIONS": [ax.name],
                        "long_name": f"exact {ax.name} of the point (decimal or p/q)"})
    for f in QUANTITIES[quantity].fields:
        dtype = _DTYPE[f](dps) if f in _DTYPE else ("i1" if f == "status" else "f8")
        arr = g.create_array(f, shape=grid.shape, chunks=lay.block, dtype=dtype,
                             fill_value=_FILL[f])
        if f == "status":
            arr[...] = np.full(grid.shape, MISSING, dtype=np.int8)
        arr.attrs.update({"_ARRAY_DIMENSIONS": list(grid.names), "coordinates": exact,
                          **_variable_attrs(quantity, f)})
    g.attrs.update(_attrs(quantity, grid, dps))
    book = g.create_group(BOOKKEEPING)
    book.create_array("done", shape=(len(lay),), chunks=(max(1, len(lay)),), dtype=bool,
                      fill_value=False)
    book.attrs.update({"chunk": chunk, "block": list(lay.block), "tasks": len(lay),
                       "comment": "resume bookkeeping: done[i] is set once task i (block i "
                                  "of the grid in C order) is written"})
    zarr.consolidate_metadata(str(path), zarr_format=2)


def _group(path: str | Path) -> Any:
    import zarr

    try:
        return zarr.open_group(str(path), mode="r", zarr_format=2)
    except (OSError, KeyError, ValueError, zarr.errors.GroupNotFoundError) as exc:
        if (Path(path) / "atlas.json").is_file():
            stores = ", ".join(sorted(p.name for p in Path(path).glob("*.zarr")))
            raise ParameterError(f"{path} is an atlas folder, not a sweep store: open one of "
                                 f"its stores ({stores})") from None
        raise ParameterError(f"{path}: not a sweep store ({exc})") from None


def read_attrs(path: str | Path) -> dict[str, Any]:
    """The store's attributes and its bookkeeping's (``chunk``, ``block``) in one dict."""
    g = _group(path)
    attrs = dict(g.attrs)
    if BOOKKEEPING in g:
        attrs.update(g[BOOKKEEPING].attrs)
    return attrs


def differences(path: str | Path, quantity: str, grid: Grid, dps: int,
                chunk: int) -> list[str]:
    """The identity fields (:data:`IDENTITY`) in which the store at ``path`` differs from this
    sweep, each as ``"FIELD (stored X, asked Y)"``; empty when it can be resumed."""
    old = read_attrs(path)
    new = _identity(quantity, grid, dps, chunk)
    return [f"{k} (stored {old.get(k, 'none')}, asked {new[k]})" for k in IDENTITY
            if str(old.get(k)) != str(new[k])]


def matches(path: str | Path, quantity: str, grid: Grid, dps: int, chunk: int) -> bool:
    """Whether the store at ``path`` holds this very sweep (so that it can be resumed)."""
    return not differences(path, quantity, grid, dps, chunk)


def done_chunks(path: str | Path) -> np.ndarray:
    """Which tasks are written (``_sweep/done``; ``done`` in the flat layouts)."""
    g = _group(path)
    book = g[BOOKKEEPING] if BOOKKEEPING in g else g
    return np.asarray(_array(book, "done")[:], dtype=bool)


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
    """Writes finished tasks into an open store: the group and its arrays are opened once
    (opening them again for every chunk cost a third of each write)."""

    def __init__(self, path: str | Path, layout: Layout, fields: tuple[str, ...]) -> None:
        import zarr

        g = zarr.open_group(str(path), mode="r+", zarr_format=2)
        self.layout, self.fields = layout, fields
        self.arrays = {f: _array(g, f) for f in fields}
        self.done = _array(g[BOOKKEEPING], "done")

    def write(self, index: int, packed: dict[str, np.ndarray]) -> None:
        """Write task ``index``'s block (from :func:`pack`, in C order), then mark it done."""
        reg = self.layout.region(index)
        shape = tuple(s.stop - s.start for s in reg)
        for f in self.fields:
            self.arrays[f][reg] = packed[f].reshape(shape)
        self.done[index] = True


def grid_of(attrs: dict[str, Any]) -> Grid:
    """The grid of a store's attributes (its log axes defined at the store's ``dps``)."""
    return Grid.parse(json.loads(attrs["grid"]), int(attrs["dps"]))


def _array(g: Any, name: str) -> Any:
    """The array ``name`` of the zarr group ``g`` (typed: a group's items may be groups)."""
    import zarr

    arr = g[name] if name in g else None
    if not isinstance(arr, zarr.Array):
        raise ParameterError(f"the sweep store has no array {name!r}")
    return arr


def open_sweep(path: str | Path) -> Any:
    """The stored sweep as an :class:`xarray.Dataset` on its grid.

    What ``xr.open_zarr(path)`` gives (one dimension per axis, its coordinate, the exact
    points ``NAME_exact``, CF attributes), read lazily (each variable's chunks when indexed;
    no dask), with the attribute ``complete`` (1 when every task is written). A store of the
    flat layouts (formats 1 and 2) is read into memory on its grid.

    Examples
    --------
    >>> import tempfile, os
    >>> from riemann_tre.sweep import Grid, run_sweep, open_sweep
    >>> path = os.path.join(tempfile.mkdtemp(), "u.zarr")
    >>> _ = run_sweep("u_S", Grid.parse(["a=10,20", "b=0.5", "c=0"]), path, dps=20,
    ...               engine="serial", progress=False)
    >>> ds = open_sweep(path)
    >>> dict(ds.sizes), str(ds["status"].dtype), ds["status"].attrs["flag_meanings"]
    ({'a': 2, 'b': 1, 'c': 1}, 'int8', 'missing ok no_solution refused failed')
    >>> ds["a_exact"].values.tolist(), ds.attrs["complete"], ds["value"].attrs["units"]
    (['10', '20'], 1, '1')
    """
    attrs = read_attrs(path)
    if int(attrs.get("format", 1)) < 3:
        return _open_flat(path, attrs)
    import xarray as xr

    ds = xr.open_zarr(str(path), consolidated=True, chunks=None)
    ds.attrs["complete"] = int(bool(np.all(done_chunks(path))))
    return ds


def _open_flat(path: str | Path, attrs: dict[str, Any]) -> Any:
    """A store of format 1 or 2 (one dimension ``point``) on its grid, in memory."""
    import xarray as xr

    g = _group(path)
    specs = json.loads(attrs["grid"])
    names = json.loads(attrs["axes"])
    if all(f"{n}_exact" in g for n in names):  # the points as stored, not recomputed
        grid = Grid(tuple(Axis(n, np.asarray(_array(g, f"{n}_exact")[:]), spec)
                          for n, spec in zip(names, specs)))
    else:  # a store of the first layout
        grid = grid_of(attrs)
    fields = [f for f in QUANTITIES[attrs["quantity"]].fields if f in g]
    data = {f: (grid.names, np.asarray(_array(g, f)[:]).reshape(grid.shape)) for f in fields}
    coords: dict[str, Any] = {}
    for a in grid.axes:
        coords[a.name] = a.values
        coords[f"{a.name}_exact"] = (a.name, a.exact)
    return xr.Dataset(data, coords=coords,
                      attrs={**attrs, "complete": int(bool(np.all(done_chunks(path))))})

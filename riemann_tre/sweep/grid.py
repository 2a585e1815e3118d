r"""Grids of parameter points: one named axis per parameter, their product is the sweep.

An axis is written ``NAME=LO:HI:N`` (linear), ``NAME=LO:HI:N:log`` (logarithmic, ``LO`` and
``HI`` of one sign), ``NAME=V1,V2,...`` (given values) or ``NAME=V`` (one value). Points are
double-precision numbers and are used *exactly* (a float is an exact binary number; the library
carries it into Arb without rounding), so the coordinate stored with a result is the very number
it was computed at.

Examples
--------
>>> from riemann_tre.sweep.grid import Grid
>>> g = Grid.parse(["a=10:1000:3:log", "b=0.06", "c=-1e-9,0,1e-9"])
>>> g.names, g.shape, len(g)
(('a', 'b', 'c'), (3, 1, 3), 9)
>>> g.axis("a").values.tolist()
[10.0, 100.0, 1000.0]
>>> g.point(4)
{'a': 100.0, 'b': 0.06, 'c': 0.0}
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from riemann_tre.core.errors import ParameterError

#: The most points one sweep may hold (a 2000 x 2000 Fig. 7 map is 4e6); larger grids are
#: refused before any work starts.
MAX_POINTS = 20_000_000
#: The most points one axis may hold.
MAX_AXIS = 1_000_000

_ASCII_NUMBER = set("0123456789+-.eE")


def _number(text: str, where: str) -> float:
    t = text.strip()
    if not t or not set(t) <= _ASCII_NUMBER:
        raise ParameterError(f"{where}: {text!r} is not a decimal number (digits 0-9, sign, '.',"
                             " exponent)")
    try:
        v = float(t)
    except ValueError:
        raise ParameterError(f"{where}: {text!r} is not a decimal number") from None
    if not math.isfinite(v):
        raise ParameterError(f"{where}: {text!r} is not a finite number")
    return v


@dataclass(frozen=True)
class Axis:
    """One named axis: its values (strictly increasing, finite) and how they were given."""

    name: str
    values: np.ndarray
    spec: str

    @classmethod
    def parse(cls, text: str) -> Axis:
        """Parse ``NAME=LO:HI:N[:lin|log]`` or ``NAME=V1,V2,...``; see the module docstring."""
        if "=" not in text:
            raise ParameterError(f"grid axis {text!r}: expected NAME=LO:HI:N[:log] or "
                                 "NAME=V1,V2,...")
        name, _, body = text.partition("=")
        name = name.strip()
        if not name.isidentifier():
            raise ParameterError(f"grid axis {text!r}: the name must be an identifier")
        where = f"grid axis {name}"
        if ":" in body:
            parts = body.split(":")
            if len(parts) not in (3, 4):
                raise ParameterError(f"{where}: expected LO:HI:N or LO:HI:N:log, got {body!r}")
            lo, hi = _number(parts[0], where), _number(parts[1], where)
            n_text = parts[2].strip()
            if not n_text.isascii() or not n_text.isdigit():
                raise ParameterError(f"{where}: the number of points must be a positive "
                                     f"integer, got {parts[2]!r}")
            n = int(n_text)
            scale = parts[3].strip() if len(parts) == 4 else "lin"
            if not 1 <= n <= MAX_AXIS:
                raise ParameterError(f"{where}: the number of points must be in 1..{MAX_AXIS},"
                                     f" got {n}")
            if scale not in ("lin", "log"):
                raise ParameterError(f"{where}: the scale must be 'lin' or 'log', got {scale!r}")
            if hi < lo or (hi == lo and n > 1):
                raise ParameterError(f"{where}: the range {lo}:{hi} is empty or reversed "
                                     "(LO < HI is required)")
            if scale == "log":
                if lo * hi <= 0:
                    raise ParameterError(f"{where}: a log axis needs LO and HI of one sign "
                                         f"and nonzero, got {lo}:{hi}")
                sign = 1.0 if lo > 0 else -1.0
                ends = sorted((math.log10(abs(lo)), math.log10(abs(hi))))
                vals = sign * np.logspace(ends[0], ends[1], n)
                vals = np.sort(vals)
                vals[0], vals[-1] = lo, hi  # the end points exactly as given
            else:
                vals = np.linspace(lo, hi, n)
        else:
            items = [s for s in body.split(",")]
            if not items or any(not s.strip() for s in items):
                raise ParameterError(f"{where}: empty value in {body!r}")
            vals = np.array([_number(s, where) for s in items], dtype=float)
            if len(vals) > MAX_AXIS:
                raise ParameterError(f"{where}: at most {MAX_AXIS} values")
            if np.any(np.diff(vals) <= 0):
                raise ParameterError(f"{where}: the values must be strictly increasing")
        return cls(name, np.asarray(vals, dtype=float), f"{name}={body.strip()}")

    @classmethod
    def of(cls, name: str, values: Iterable[float]) -> Axis:
        """An axis from given values (strictly increasing)."""
        vals = np.asarray(list(values), dtype=float)
        if vals.ndim != 1 or len(vals) == 0:
            raise ParameterError(f"grid axis {name}: no values")
        if not np.all(np.isfinite(vals)) or np.any(np.diff(vals) <= 0):
            raise ParameterError(f"grid axis {name}: values must be finite and strictly "
                                 "increasing")
        return cls(name, vals, f"{name}=" + ",".join(repr(float(v)) for v in vals))


@dataclass(frozen=True)
class Grid:
    """The product of named axes, in order; point ``i`` is the ``i``-th in C (row-major) order."""

    axes: tuple[Axis, ...]

    def __post_init__(self) -> None:
        names = [a.name for a in self.axes]
        if not names:
            raise ParameterError("the grid has no axis")
        if len(set(names)) != len(names):
            raise ParameterError(f"grid axes repeat a name: {names}")
        if len(self) > MAX_POINTS:
            raise ParameterError(f"the grid has {len(self)} points; at most {MAX_POINTS}")

    @classmethod
    def parse(cls, specs: Sequence[str]) -> Grid:
        """A grid from axis specifications (see :meth:`Axis.parse`)."""
        return cls(tuple(Axis.parse(s) for s in specs))

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(a.name for a in self.axes)

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(len(a.values) for a in self.axes)

    def __len__(self) -> int:
        return int(np.prod(self.shape, dtype=np.int64))

    def axis(self, name: str) -> Axis:
        for a in self.axes:
            if a.name == name:
                return a
        raise KeyError(name)

    def columns(self, start: int = 0, stop: int | None = None) -> dict[str, np.ndarray]:
        """The coordinates of points ``start:stop`` as one array per axis."""
        stop = len(self) if stop is None else stop
        idx = np.unravel_index(np.arange(start, stop), self.shape)
        return {a.name: a.values[i] for a, i in zip(self.axes, idx)}

    def point(self, i: int) -> dict[str, float]:
        """Point ``i`` as a dict of floats."""
        return {k: float(v[0]) for k, v in self.columns(i, i + 1).items()}

    def specs(self) -> list[str]:
        return [a.spec for a in self.axes]

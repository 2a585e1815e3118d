r"""Grids of parameter points: one named axis per parameter, their product is the sweep.

An axis is written ``NAME=LO:HI:N`` (linear), ``NAME=LO:HI:N:log`` (logarithmic, ``LO`` and
``HI`` of one sign), ``NAME=V1,V2,...`` (given values) or ``NAME=V`` (one value).

Points are **exact** (issue 20), never double-precision numbers:

* a value typed (``0.06``, ``-1e-9``, the ends ``LO`` and ``HI``) is that decimal;
* the points of a linear axis are the rationals :math:`LO + k\,(HI - LO)/(N - 1)`, kept
  exactly;
* the interior points of a log axis are *defined* as the decimals
  :math:`\pm 10^{\ell_0 + k(\ell_1 - \ell_0)/(N - 1)}` rounded to the working precision
  (``dps`` significant digits; its ends are ``LO`` and ``HI`` as typed), so that they too are
  exact decimals, and the same at every later reading of the store.

Each point's exact text (:attr:`Axis.exact`: a decimal such as ``"0.06"``, or ``"p/q"`` for a
rational with no finite decimal such as :math:`1/3`) is what the quantities are computed at
(:func:`riemann_tre.sweep.exact.number` turns it into the library's exact input: the decimal
string itself, or a ``Fraction``) and is stored with the sweep. :attr:`Axis.values` are the nearest
doubles, a display copy for plotting and for ``Dataset.sel``.

Examples
--------
>>> from riemann_tre.sweep.grid import Grid
>>> g = Grid.parse(["a=10:1000:3:log", "b=0.06", "c=-1e-9,0,1e-9"])
>>> g.names, g.shape, len(g)
(('a', 'b', 'c'), (3, 1, 3), 9)
>>> g.axis("a").values.tolist()
[10.0, 100.0, 1000.0]
>>> g.point(4)
{'a': '100', 'b': '0.06', 'c': '0'}
>>> Grid.parse(["a=0:1:4"]).axis("a").exact.tolist()
['0', '1/3', '2/3', '1']
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import numpy as np

from riemann_tre.core.errors import ParameterError
from riemann_tre.core.precision import resolve_dps
from riemann_tre.sweep.exact import exact_text, fraction, number

__all__ = ["MAX_AXIS", "MAX_POINTS", "Axis", "Grid", "exact_text", "fraction", "number"]

#: The most points one sweep may hold (a 2000 x 2000 Fig. 7 map is 4e6); larger grids are
#: refused before any work starts.
MAX_POINTS = 20_000_000
#: The most points one axis may hold.
MAX_AXIS = 1_000_000
#: The largest decimal exponent a typed value may have (the doubles of the display copy end
#: near 1e308; a larger exponent would only build a huge integer).
MAX_EXPONENT = 10_000

_ASCII_NUMBER = set("0123456789+-.eE")


def _number(text: str, where: str) -> Fraction:
    t = text.strip()
    if not t or not set(t) <= _ASCII_NUMBER:
        raise ParameterError(f"{where}: {text!r} is not a decimal number (digits 0-9, sign, '.',"
                             " exponent)")
    mant, _, exp = t.lower().partition("e")
    try:
        if exp and abs(int(exp)) > MAX_EXPONENT:
            raise ParameterError(f"{where}: {text!r} has an exponent beyond +-{MAX_EXPONENT}")
        q = Fraction(t)
    except ValueError:
        raise ParameterError(f"{where}: {text!r} is not a decimal number") from None
    return _in_range(q, where, text)


def _in_range(q: Fraction, where: str, text: str) -> Fraction:
    try:
        f = float(q)
    except OverflowError:
        f = math.inf
    if not math.isfinite(f):
        raise ParameterError(f"{where}: {text!r} is not a finite number in double range "
                             "(the display copy of the coordinates is a double)")
    return q


def _log_points(lo: Fraction, hi: Fraction, n: int, dps: int) -> list[Fraction]:
    """The points of a log axis: its ends exactly, the interior ones as ``dps``-digit decimals."""
    import mpmath

    from riemann_tre.core.numbers import to_mpf
    from riemann_tre.core.precision import working_dps

    if n == 1:
        return [lo]
    sign = 1 if lo > 0 else -1
    out = []
    with working_dps(dps):  # dps + guard digits: the decimals below are rounded to dps
        l0, l1 = mpmath.log10(to_mpf(abs(lo))), mpmath.log10(to_mpf(abs(hi)))
        for k in range(1, n - 1):
            x = mpmath.power(10, l0 + (l1 - l0) * k / (n - 1))
            out.append(Fraction(mpmath.nstr(x, dps)))
    return sorted(sign * q for q in [abs(lo), *out, abs(hi)])


@dataclass(frozen=True)
class Axis:
    """One named axis: its exact points (``exact``, strictly increasing), their doubles
    (``values``, a display copy) and how it was given (``spec``)."""

    name: str
    exact: np.ndarray  # the points' exact texts (decimal or p/q), numpy strings
    spec: str
    #: the precision at which a log axis's interior decimals were defined (None: no log axis)
    log_dps: int | None = None
    values: np.ndarray = field(init=False, compare=False, repr=False)

    def __post_init__(self) -> None:
        vals = np.array([float(fraction(str(s))) for s in self.exact], dtype=float)
        object.__setattr__(self, "values", vals)

    @classmethod
    def _make(cls, name: str, points: Sequence[Fraction], spec: str,
              log_dps: int | None = None) -> Axis:
        where = f"grid axis {name}"
        if len(points) == 0:
            raise ParameterError(f"{where}: no values")
        if len(points) > MAX_AXIS:
            raise ParameterError(f"{where}: at most {MAX_AXIS} values")
        if any(y <= x for x, y in zip(points, points[1:])):
            raise ParameterError(f"{where}: the values must be strictly increasing"
                                 + (f" (at {log_dps} digits the log axis's points coincide:"
                                    " fewer points or a higher dps)" if log_dps else ""))
        texts = [exact_text(q) for q in points]
        width = max(len(t) for t in texts)
        return cls(name, np.array(texts, dtype=f"<U{width}"), spec, log_dps)

    @classmethod
    def parse(cls, text: str, dps: int | None = None) -> Axis:
        """Parse ``NAME=LO:HI:N[:lin|log]`` or ``NAME=V1,V2,...``; see the module docstring
        (``dps``: the precision that defines a log axis's points, default 30)."""
        if "=" not in text:
            raise ParameterError(f"grid axis {text!r}: expected NAME=LO:HI:N[:log] or "
                                 "NAME=V1,V2,...")
        name, _, body = text.partition("=")
        name = name.strip()
        if not name.isidentifier():
            raise ParameterError(f"grid axis {text!r}: the name must be an identifier")
        where = f"grid axis {name}"
        spec = f"{name}={body.strip()}"
        if ":" not in body:
            items = body.split(",")
            if not items or any(not s.strip() for s in items):
                raise ParameterError(f"{where}: empty value in {body!r}")
            if len(items) > MAX_AXIS:
                raise ParameterError(f"{where}: at most {MAX_AXIS} values")
            return cls._make(name, [_number(s, where) for s in items], spec)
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
            raise ParameterError(f"{where}: the range {parts[0].strip()}:{parts[1].strip()} is "
                                 "empty or reversed (LO < HI is required)")
        if scale == "log":
            if lo * hi <= 0:
                raise ParameterError(f"{where}: a log axis needs LO and HI of one sign "
                                     f"and nonzero, got {parts[0].strip()}:{parts[1].strip()}")
            d = resolve_dps(dps)
            return cls._make(name, _log_points(lo, hi, n, d), spec, d)
        step = (hi - lo) / (n - 1) if n > 1 else Fraction(0)
        return cls._make(name, [lo + k * step for k in range(n - 1)] + [hi], spec)

    @classmethod
    def of(cls, name: str, values: Iterable[Any]) -> Axis:
        """An axis from given values (strictly increasing): decimal strings, ints, Fractions
        exactly; a float as the decimal it prints as (``0.06``, not the double nearest it)."""
        where = f"grid axis {name}"
        pts: list[Fraction] = []
        for v in values:
            if isinstance(v, bool):
                raise ParameterError(f"{where}: {v!r} is not a number")
            if isinstance(v, Fraction | int):
                pts.append(_in_range(Fraction(v), where, str(v)))
            else:
                pts.append(_number(repr(float(v)) if isinstance(v, float | np.floating)
                                   else str(v), where))
        return cls._make(name, pts, f"{name}=" + ",".join(exact_text(p) for p in pts))

    def __len__(self) -> int:
        return len(self.exact)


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
    def parse(cls, specs: Sequence[str], dps: int | None = None) -> Grid:
        """A grid from axis specifications (see :meth:`Axis.parse`; ``dps`` defines the
        points of its log axes)."""
        return cls(tuple(Axis.parse(s, dps) for s in specs))

    def at_dps(self, dps: int) -> Grid:
        """This grid with its log axes defined at ``dps`` digits (itself when they are)."""
        if all(a.log_dps in (None, dps) for a in self.axes):
            return self
        return Grid(tuple(Axis.parse(a.spec, dps) if a.log_dps is not None else a
                          for a in self.axes))

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(a.name for a in self.axes)

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(len(a.exact) for a in self.axes)

    def __len__(self) -> int:
        return int(np.prod(self.shape, dtype=np.int64))

    def axis(self, name: str) -> Axis:
        for a in self.axes:
            if a.name == name:
                return a
        raise KeyError(name)

    def columns(self, start: int = 0, stop: int | None = None) -> dict[str, np.ndarray]:
        """The exact coordinates (texts, see :func:`riemann_tre.sweep.exact.number`) of points
        ``start:stop``, one array per axis."""
        stop = len(self) if stop is None else stop
        idx = np.unravel_index(np.arange(start, stop), self.shape)
        return {a.name: a.exact[i] for a, i in zip(self.axes, idx)}

    def take(self, indices: Any) -> dict[str, np.ndarray]:
        """The exact coordinates of the points ``indices`` (C order), one array per axis."""
        idx = np.unravel_index(np.asarray(indices, dtype=np.int64), self.shape)
        return {a.name: a.exact[i] for a, i in zip(self.axes, idx)}

    def point(self, i: int) -> dict[str, str]:
        """Point ``i``: the exact text of each coordinate."""
        return {k: str(v[0]) for k, v in self.columns(i, i + 1).items()}

    def specs(self) -> list[str]:
        return [a.spec for a in self.axes]

r"""Paths in the :math:`x`-plane: segments, circular arcs, circles and their compositions.

Every piece is parametrised by :math:`t \in [0, 1]`; it knows its point :math:`x(t)`, its
derivative :math:`x'(t)`, its reverse, and where it meets a real interval (used to find cut
crossings). Pieces compose with ``+``, which checks that the end of one is the start of the next.
Coordinates are mpmath numbers at the precision in force when they are evaluated; the
defining data are stored as given (``"0.3"`` stays exact; a complex point may be given as
``("0.2", "0.3")`` for 0.2 + 0.3i).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import mpmath

from riemann_tre.core.errors import DomainError
from riemann_tre.core.precision import same_point_tolerance


def _c(z: Any) -> Any:
    if isinstance(z, Fraction):
        return mpmath.mpf(z.numerator) / z.denominator
    if isinstance(z, tuple):  # (re, im), each exact as given
        return mpmath.mpc(_c(z[0]), _c(z[1]))
    return mpmath.mpmathify(z)


def _is_exact(z: Any) -> bool:
    if isinstance(z, tuple):
        return all(_is_exact(v) for v in z)
    return not isinstance(z, mpmath.mpf | mpmath.mpc)


class Piece:
    """A smooth piece of path, parametrised on ``[0, 1]``."""

    def point(self, t: Any) -> Any:
        raise NotImplementedError

    def derivative(self, t: Any) -> Any:
        raise NotImplementedError

    def reverse(self) -> Piece:
        raise NotImplementedError

    def real_axis_crossings(self, lo: Any, hi: Any) -> list[Any]:
        """Parameters ``t`` in ``(0, 1)`` where the piece crosses the real interval ``(lo, hi)``.

        Only transversal crossings count (a piece that runs along the axis does not cross it).
        """
        raise NotImplementedError

    @property
    def start_point(self) -> Any:
        return self.point(mpmath.mpf(0))

    @property
    def end_point(self) -> Any:
        return self.point(mpmath.mpf(1))

    def split(self, ts: Sequence[Any]) -> list[Piece]:
        """Cut the piece at the increasing parameters ``ts`` (all inside ``(0, 1)``); the
        first part of a segment starts and its last part ends at the data as given."""
        raise NotImplementedError

    def exact_end(self, at_start: bool) -> bool:
        """Whether the start (or end) point is known exactly, at every precision: its defining
        data are exact (strings, ints, ``Fraction``, floats as the binary numbers they are),
        not mpmath numbers rounded when the piece was made."""
        raise NotImplementedError

    def delta_start(self, t: Any) -> Any:
        """``x(t) - x(0)``, computed without cancellation for small ``t``."""
        raise NotImplementedError

    def delta_end(self, s: Any) -> Any:
        """``x(1 - s) - x(1)``, computed without cancellation for small ``s``."""
        raise NotImplementedError

    def rotated(self, w: Any) -> Piece:
        """The piece multiplied by the unimodular number ``w`` (a rotation about 0)."""
        raise NotImplementedError

    def distance_to(self, z: Any) -> Any:
        """Distance from the point ``z`` to the piece."""
        raise NotImplementedError

    def sample(self, n: int) -> list[Any]:
        """``n + 1`` equally spaced points (for plotting and stepwise continuation)."""
        return [self.point(mpmath.mpf(k) / n) for k in range(n + 1)]

    def __add__(self, other: Piece | Path) -> Path:
        return Path([self]) + other


@dataclass(frozen=True)
class Segment(Piece):
    r"""The straight segment :math:`x(t) = z_0 + t (z_1 - z_0)`."""

    z0: Any
    z1: Any

    def point(self, t: Any) -> Any:
        z0, z1 = _c(self.z0), _c(self.z1)
        return z0 + t * (z1 - z0)

    def derivative(self, t: Any) -> Any:
        return _c(self.z1) - _c(self.z0)

    @property
    def start_point(self) -> Any:
        return _c(self.z0)

    @property
    def end_point(self) -> Any:
        # z1 itself, not z0 + (z1 - z0): that rounds a tiny end (beta = 1e-19 reached from 1)
        # to the absolute precision of the start, so that it is no longer the branch point
        return _c(self.z1)

    def reverse(self) -> Segment:
        return Segment(self.z1, self.z0)

    def real_axis_crossings(self, lo: Any, hi: Any) -> list[Any]:
        z0, z1 = mpmath.mpc(_c(self.z0)), mpmath.mpc(_c(self.z1))
        y0, y1 = z0.imag, z1.imag
        if y0 == y1 or (y0 > 0) == (y1 > 0) or y0 == 0 or y1 == 0:
            return []
        t = y0 / (y0 - y1)
        x = (z0 + t * (z1 - z0)).real
        return [t] if lo < x < hi else []

    def split(self, ts: Sequence[Any]) -> list[Piece]:
        inner = [self.point(t) for t in ts]
        ends = [self.z0, *inner, self.z1]
        return [Segment(s, e) for s, e in zip(ends, ends[1:])]

    def exact_end(self, at_start: bool) -> bool:
        return _is_exact(self.z0 if at_start else self.z1)

    def delta_start(self, t: Any) -> Any:
        return t * (_c(self.z1) - _c(self.z0))

    def delta_end(self, s: Any) -> Any:
        return s * (_c(self.z0) - _c(self.z1))

    def rotated(self, w: Any) -> Segment:
        return Segment(_c(self.z0) * w, _c(self.z1) * w)

    def distance_to(self, z: Any) -> Any:
        z0, d = _c(self.z0), _c(self.z1) - _c(self.z0)
        t = mpmath.re((_c(z) - z0) * mpmath.conj(d)) / abs(d) ** 2
        t = min(max(t, 0), 1)
        return abs(z0 + t * d - z)


@dataclass(frozen=True)
class Arc(Piece):
    r"""The arc :math:`x(t) = z_c + \rho\, e^{2\pi i(s_0 + t(s_1 - s_0))}`.

    Angles are given in *turns* (``s = 1/4`` is :math:`\pi/2`), stored as given and converted
    at the precision of each evaluation, so a circle is exactly closed at every precision.
    ``stop - start`` may exceed 1 in size: an arc may wind several times.
    """

    center: Any
    radius: Any
    start: Any = 0
    stop: Any = 1

    def __post_init__(self) -> None:
        if not _c(self.radius) > 0:
            raise DomainError(f"an arc needs a radius > 0, got {self.radius}")

    @property
    def sweep(self) -> Any:
        """Signed number of turns, ``stop - start``."""
        return _c(self.stop) - _c(self.start)

    winding = sweep

    def angle(self, t: Any) -> Any:
        """The angle in radians at parameter ``t``."""
        return 2 * mpmath.pi * (_c(self.start) + t * self.sweep)

    def point(self, t: Any) -> Any:
        return _c(self.center) + _c(self.radius) * mpmath.expjpi(2 * self.turn_at(t))

    def derivative(self, t: Any) -> Any:
        return 2j * mpmath.pi * self.sweep * (self.point(t) - _c(self.center))

    def delta_start(self, t: Any) -> Any:
        z0 = _c(self.radius) * mpmath.expjpi(2 * _c(self.start))
        return z0 * mpmath.expm1(2j * mpmath.pi * t * self.sweep)

    def delta_end(self, s: Any) -> Any:
        z1 = _c(self.radius) * mpmath.expjpi(2 * _c(self.stop))
        return z1 * mpmath.expm1(-2j * mpmath.pi * s * self.sweep)

    def reverse(self) -> Arc:
        return Arc(self.center, self.radius, self.stop, self.start)

    def turn_at(self, t: Any) -> Any:
        return _c(self.start) + t * self.sweep

    def real_axis_crossings(self, lo: Any, hi: Any) -> list[Any]:
        zc, rho = mpmath.mpc(_c(self.center)), _c(self.radius)
        sn = -zc.imag / rho  # sin(theta) at a crossing of Im x = 0
        if not -1 < sn < 1:
            return []
        s0, s1 = _c(self.start), _c(self.stop)
        lo_s, hi_s = min(s0, s1), max(s0, s1)
        twopi = 2 * mpmath.pi
        out = []
        for base in (mpmath.asin(sn) / twopi, mpmath.mpf(1) / 2 - mpmath.asin(sn) / twopi):
            k = int(mpmath.floor(lo_s - base)) - 1
            while base + k <= hi_s:
                turn = base + k
                if lo_s < turn < hi_s:
                    x = (zc + rho * mpmath.expjpi(2 * turn)).real
                    if lo < x < hi:
                        out.append((turn - s0) / (s1 - s0))
                k += 1
        return sorted(out)

    def split(self, ts: Sequence[Any]) -> list[Piece]:
        knots = [mpmath.mpf(0), *ts, mpmath.mpf(1)]
        return [
            Arc(self.center, self.radius, self.turn_at(a), self.turn_at(b))
            for a, b in zip(knots, knots[1:])
        ]

    def exact_end(self, at_start: bool) -> bool:
        return all(_is_exact(v) for v in (self.center, self.radius,
                                           self.start if at_start else self.stop))

    def rotated(self, w: Any) -> Arc:
        phase = mpmath.arg(w) / (2 * mpmath.pi)
        return Arc(_c(self.center) * w, self.radius, _c(self.start) + phase,
                   _c(self.stop) + phase)

    def distance_to(self, z: Any) -> Any:
        zc, rho = _c(self.center), _c(self.radius)
        d = _c(z) - zc
        if abs(d) == 0:
            return rho
        lo_s, hi_s = sorted([_c(self.start), _c(self.stop)])
        turn = mpmath.arg(d) / (2 * mpmath.pi)
        k = mpmath.ceil(lo_s - turn)
        if turn + k <= hi_s:  # the direction of z is swept by the arc
            return abs(abs(d) - rho)
        return min(abs(self.start_point - z), abs(self.end_point - z))


def Circle(center: Any, radius: Any, start: Any = 0, turns: Any = 1) -> Arc:
    """A full circle: ``turns`` times round (counter-clockwise for ``turns > 0``) from the
    angle ``start`` (in turns)."""
    return Arc(center, radius, start, _exact_sum(start, turns))


def _exact_sum(x: Any, y: Any) -> Any:
    # Keep exact inputs exact (so that angles are exact at every later precision).
    if isinstance(x, int | str | Fraction) and isinstance(y, int | str | Fraction):
        return Fraction(x) + Fraction(y)
    return _c(x) + _c(y)


class Path:
    """A composite path: pieces joined end to start.

    ``+`` checks continuity at the junction (to 10 digits below the working precision).
    """

    def __init__(self, pieces: Sequence[Piece]):
        pieces = list(pieces)
        if not pieces:
            raise DomainError("a path needs at least one piece")
        for p, q in zip(pieces, pieces[1:]):
            _check_joined(p.end_point, q.start_point)
        self.pieces: list[Piece] = pieces

    def __iter__(self) -> Iterator[Piece]:
        return iter(self.pieces)

    def __len__(self) -> int:
        return len(self.pieces)

    def __add__(self, other: Piece | Path) -> Path:
        more = [other] if isinstance(other, Piece) else list(other.pieces)
        return Path([*self.pieces, *more])

    def reverse(self) -> Path:
        return Path([p.reverse() for p in reversed(self.pieces)])

    @property
    def start_point(self) -> Any:
        return self.pieces[0].start_point

    @property
    def end_point(self) -> Any:
        return self.pieces[-1].end_point

    @property
    def is_closed(self) -> bool:
        return _close(self.start_point, self.end_point)

    def sample(self, n_per_piece: int = 64) -> list[Any]:
        pts: list[Any] = []
        for p in self.pieces:
            s = p.sample(n_per_piece)
            pts.extend(s if not pts else s[1:])
        return pts

    def __repr__(self) -> str:
        return f"Path({self.pieces!r})"


def as_path(p: Piece | Path) -> Path:
    return p if isinstance(p, Path) else Path([p])


def _close(z: Any, w: Any) -> bool:
    scale = max(1, abs(_c(z)), abs(_c(w)))
    return bool(abs(_c(z) - _c(w)) <= scale * same_point_tolerance())


def _check_joined(z: Any, w: Any) -> None:
    if not _close(z, w):
        raise DomainError(
            f"pieces do not join: one ends at {mpmath.nstr(z, 10)}, "
            f"the next starts at {mpmath.nstr(w, 10)}"
        )

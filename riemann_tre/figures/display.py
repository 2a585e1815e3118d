r"""The monotone display coordinate of the :math:`x`-plane used by the surface pictures.

The branch points :math:`\alpha, \beta, 0, 1` span many scales (for the racket
:math:`\alpha \approx -209` while :math:`|\beta|` may be :math:`10^{-9}`), so the surface
pictures do *not* draw :math:`x` to scale. :class:`DisplayScale` maps the real axis by a
monotone (order-preserving) function: the landmarks (the branch points and the points
:math:`\pm u` where the cycle crosses the real axis) are placed one unit apart, and between
landmarks the map is a monotone cubic in :math:`\operatorname{asinh}(x/\xi)` (log-like away
from 0, linear near it). The imaginary part uses the odd part of the same map, so a circle
:math:`|x| = u` is drawn as a closed curve through the display images of :math:`\pm u` and
:math:`\pm iu`, enclosing exactly the branch points that the circle encloses. Which point lies
inside which curve, which cut a path crosses and on which sheet -- all the topology of Fig. 3
-- is kept; distances are not.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np

from riemann_tre.core.errors import ParameterError
from riemann_tre.geometry.curve import LOWER, UPPER, cuts
from riemann_tre.geometry.params import Parameters

__all__ = ["BRANCH_LABELS", "SHEET_NAMES", "DisplayScale", "cut_spans"]

#: Names of the sheets (``gid`` parts) and mathtext labels of the branch points.
SHEET_NAMES = {UPPER: "upper", LOWER: "lower"}
BRANCH_LABELS = {"alpha": r"$\alpha$", "beta": r"$\beta$", "zero": r"$0$", "one": r"$1$"}


@dataclass(frozen=True)
class DisplayScale:
    r"""A monotone display coordinate :math:`D` of the real :math:`x` axis (see the module
    docstring).

    ``landmarks`` (increasing, distinct) are sent to ``0, 1, 2, ...``; between them :math:`D`
    is a monotone cubic (PCHIP) in :math:`\operatorname{asinh}(x/\xi)`, and beyond the ends it
    continues linearly with the end secant slopes. :meth:`im`, the odd part
    :math:`(D(y) - D(-y))/2`, displays imaginary parts.

    Examples
    --------
    >>> s = DisplayScale.from_points([-209.0, 0.0, 1e-9, 1.0])
    >>> [round(float(v), 6) for v in s(np.array([-209.0, 0.0, 1e-9, 1.0]))]
    [0.0, 1.0, 2.0, 3.0]
    >>> bool(np.all(np.diff(s(np.linspace(-300, 2, 1001))) > 0))  # monotone
    True
    """

    knots: tuple[float, ...]  # asinh(landmark / xi)
    xi: float
    center: float  # D(0)

    @classmethod
    def from_points(cls, landmarks: Sequence[float], xi: float | None = None) -> DisplayScale:
        pts = np.unique(np.asarray(landmarks, dtype=float))
        if pts.size < 2:
            raise ParameterError("a display scale needs at least two distinct landmarks")
        if xi is None:
            nz = np.abs(pts[pts != 0])
            xi = float(nz.min()) if nz.size else 1.0
        t = np.arcsinh(pts / xi)
        d0 = float(np.interp(0.0, t, np.arange(t.size))) if t[0] <= 0 <= t[-1] else 0.0
        return cls(tuple(float(v) for v in t), float(xi), d0)

    def _t(self, x: Any) -> np.ndarray:
        return np.arcsinh(np.asarray(x, dtype=float) / self.xi)

    @cached_property
    def _pchip(self) -> Any:
        from scipy.interpolate import PchipInterpolator

        k = np.asarray(self.knots)
        return PchipInterpolator(k, np.arange(k.size, dtype=float), extrapolate=False)

    @cached_property
    def _dpchip(self) -> Any:
        return self._pchip.derivative()

    @cached_property
    def _table(self) -> tuple[np.ndarray, np.ndarray]:
        k = np.asarray(self.knots)
        t = np.linspace(k[0], k[-1], 8001)
        return t, self._pchip(t)

    def _ends(self) -> tuple[float, float]:
        # continued linearly beyond the landmarks with the end secant slopes dD/dt
        k = np.asarray(self.knots)
        return 1.0 / float(k[1] - k[0]), 1.0 / float(k[-1] - k[-2])

    def __call__(self, x: Any) -> np.ndarray:
        """:math:`D(x)` for real ``x`` (vectorised)."""
        k = np.asarray(self.knots)
        t = self._t(x)
        s0, s1 = self._ends()
        inside = np.clip(t, k[0], k[-1])
        out = self._pchip(inside)
        out = np.where(t < k[0], (t - k[0]) * s0, out)
        return np.where(t > k[-1], (k.size - 1) + (t - k[-1]) * s1, out)

    def inverse(self, dd: Any) -> np.ndarray:
        """:math:`D^{-1}` (vectorised; a dense table inside the landmarks)."""
        k = np.asarray(self.knots)
        top = float(k.size - 1)
        dd = np.asarray(dd, dtype=float)
        s0, s1 = self._ends()
        tt, dt = self._table
        t = np.interp(dd, dt, tt)
        inside = (dd >= 0) & (dd <= top)
        if np.any(inside):  # polish the table look-up by Newton steps on the interpolant
            der = self._dpchip
            ti = t[inside]
            for _ in range(3):
                slope = der(ti)
                ti = np.clip(ti - (self._pchip(ti) - dd[inside]) / np.where(slope > 0, slope,
                                                                             np.inf),
                             k[0], k[-1])
            t = t.copy()
            t[inside] = ti
        t = np.where(dd < 0, k[0] + dd / s0, t)
        t = np.where(dd > top, k[-1] + (dd - top) / s1, t)
        return self.xi * np.sinh(t)

    def im(self, y: Any) -> np.ndarray:
        """Display of an imaginary part: the odd part of :math:`D`."""
        y = np.asarray(y, dtype=float)
        return 0.5 * (self(y) - self(-y))

    @cached_property
    def _im_table(self) -> tuple[np.ndarray, np.ndarray]:
        k = np.asarray(self.knots)
        t = np.linspace(0.0, max(abs(k[0]), abs(k[-1])) + 60.0, 20001)
        return self.im(self.xi * np.sinh(t)), t

    def im_inverse(self, e: Any) -> np.ndarray:
        """Inverse of :meth:`im` (a table of the monotone odd part, polished by Newton)."""
        e = np.asarray(e, dtype=float)
        ae = np.abs(e)
        tab_e, tab_t = self._im_table
        t = np.interp(ae, tab_e, tab_t)
        h = 1e-6
        for _ in range(3):
            f0 = self.im(self.xi * np.sinh(t)) - ae
            f1 = self.im(self.xi * np.sinh(t + h)) - ae
            slope = (f1 - f0) / h
            t = np.maximum(t - f0 / np.where(slope > 0, slope, np.inf), 0.0)
        return np.sign(e) * self.xi * np.sinh(t)

    def complex(self, z: Any) -> tuple[np.ndarray, np.ndarray]:
        """Display coordinates ``(D(Re z), im(Im z))`` of complex points."""
        z = np.asarray(z, dtype=complex)
        return self(z.real), self.im(z.imag)

    def to_x(self, dre: Any, dim: Any) -> np.ndarray:
        """The complex :math:`x` at display coordinates ``(dre, dim)``."""
        return self.inverse(dre) + 1j * self.im_inverse(dim)


def cut_spans(p: Parameters, scale: DisplayScale, lo: float, hi: float
               ) -> list[tuple[str, float, float]]:
    """The cuts of :func:`riemann_tre.geometry.curve.cuts` as display intervals of the real
    axis, clipped to ``[lo, hi]`` (rays run to the edge), named ``0-beta``, ``ray-alpha``,
    ``ray-one``; the segment :math:`[0, \\beta]` is left out when it is a point (``c = 0``)."""
    names = ("0-beta", "ray-alpha", "ray-one")
    out = []
    for name, (e0, e1) in zip(names, cuts(p)):
        x0, x1 = sorted((float(e0), float(e1)))
        if x0 == x1:
            continue
        out.append((name, lo if x0 == -np.inf else float(scale(x0)),
                    hi if x1 == np.inf else float(scale(x1))))
    order = ("ray-alpha", "ray-one", "0-beta")  # the drawing order
    return sorted(out, key=lambda span: order.index(span[0]))

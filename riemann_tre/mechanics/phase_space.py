r"""The reduced phase space :math:`(\psi, d\psi/d\phi)` of Eq. (1) and Fig. 2 (double precision).

Eq. (1) of the main text,

.. math::
    :label: eq1

    v \equiv \frac{d\psi}{d\phi} = \pm\frac{\sqrt{(a + b\cos^2\psi)(c + b\cos^2\psi)}}
                                        {1 - b\cos^2\psi},

is a first integral: the level curves of

.. math::
    :label: c-of-point

    c(\psi, v) = v^2\,\frac{(1 - b\cos^2\psi)^2}{a + b\cos^2\psi} - b\cos^2\psi

are the trajectories. ``c < 0``: oscillating loops around :math:`\psi = k\pi` with
:math:`\cos^2\psi \ge \beta = -c/b`; ``c > 0``: rotating curves over all :math:`\psi`;
``c = 0``: the separatrix through the saddles :math:`\psi = \pi/2 + k\pi`. The phase portrait
is :math:`\pi`-periodic in :math:`\psi` (the pendulum's is :math:`2\pi`-periodic).

Fixed points (all with :math:`v = 0`), from :math:`d^2\psi/d\phi^2 = \tfrac12\,\partial_\psi v^2`:

* :math:`\psi = k\pi`, :math:`c = -b` (rotation about :math:`x`): centres, small oscillations of
  angular frequency :math:`\sqrt{b(a+b)}/(1-b)` in :math:`\phi`;
* :math:`\psi = \pi/2 + k\pi`, :math:`c = 0` (rotation about :math:`y`): saddles, with
  :math:`v \simeq \pm\sqrt{ab}\,(\psi - \pi/2)` on the separatrix, i.e. the Lyapunov exponent
  :math:`\sqrt{ab}` per radian of :math:`\phi` behind :math:`\epsilon \simeq e^{-\sqrt{ab}
  \Delta\phi/2}` (main text).

The curves :math:`v = \pm(a + b\cos^2\psi)/(1 - b\cos^2\psi)` (:math:`c = a`) bound the phase
space; they are the image of the rotation about :math:`z`, where :math:`\theta = 0` and the
angle :math:`\psi` is not defined (:func:`boundary`).

Everything here is vectorised numpy in double precision, for plotting.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from riemann_tre.core.errors import ParameterError
from riemann_tre.geometry.params import Parameters, alpha_beta, regime_of

__all__ = [
    "FixedPoint",
    "PhaseCurve",
    "boundary",
    "c_from_point",
    "dpsi_dphi",
    "fixed_points",
    "phase_trajectory",
    "separatrix",
]


def ab_floats(a: Any, b: Any) -> tuple[float, float]:
    """``(a, b)`` as floats, validated: ``a > 0`` and ``0 < b < 1`` (else ParameterError)."""
    try:
        A, B = float(a), float(b)
    except (TypeError, ValueError) as exc:
        raise ParameterError(f"a and b must be real numbers, got a = {a!r}, b = {b!r}") from exc
    if not (np.isfinite(A) and A > 0):
        raise ParameterError(f"a must be > 0 (a = I_y/I_z - 1), got a = {a}")
    if not (np.isfinite(B) and 0 < B < 1):
        raise ParameterError(f"b must satisfy 0 < b < 1 (b = 1 - I_y/I_x), got b = {b}")
    return A, B


def dpsi_dphi(a: Any, b: Any, c: Any, psi: Any, sign: int = 1) -> np.ndarray:
    r"""The branch ``sign`` (+1 or -1) of Eq. (1), :math:`v(\psi)`, vectorised.

    NaN where :math:`c + b\cos^2\psi < 0` (outside the real range of an oscillating curve).

    Examples
    --------
    >>> round(float(dpsi_dphi(12, 0.05, 0.0, 0.0)), 6)  # separatrix, psi = 0: sqrt((a+b)b)/(1-b)
    0.817062
    """
    A, B = ab_floats(a, b)
    if sign not in (1, -1):
        raise ParameterError(f"sign must be +1 or -1, got {sign!r}")
    C2 = np.cos(np.asarray(psi, dtype=float)) ** 2
    rad = (A + B * C2) * (float(c) + B * C2)
    with np.errstate(invalid="ignore"):
        return sign * np.sqrt(np.where(rad >= 0, rad, np.nan)) / (1 - B * C2)


def c_from_point(a: Any, b: Any, psi0: Any, v0: Any, *, strict: bool = True) -> Any:
    r"""The trajectory parameter through the point :math:`(\psi_0, v_0)`, Eq. :eq:`c-of-point`.

    Parameters
    ----------
    a, b : number
    psi0, v0 : number or array_like
        Initial angle and :math:`d\psi/d\phi` (broadcast together).
    strict : bool
        When true, raise if some :math:`c` is outside :math:`(-b, a)`; otherwise return NaN
        there.

    Raises
    ------
    ParameterError
        ``c`` outside the open interval ``(-b, a)`` (the point lies on or beyond the boundary
        :math:`c = a`, or is a centre :math:`c = -b`), with ``strict=True``.

    Examples
    --------
    >>> round(float(c_from_point(12, 0.05, 0.0, 0.5)), 6)  # inside the separatrix loop
    -0.031276
    """
    A, B = ab_floats(a, b)
    C2 = np.cos(np.asarray(psi0, dtype=float)) ** 2
    v = np.asarray(v0, dtype=float)
    c = v * v * (1 - B * C2) ** 2 / (A + B * C2) - B * C2
    bad = ~((c > -B) & (c < A))
    if np.any(bad):
        if strict:
            cb = np.atleast_1d(c)[np.atleast_1d(bad)][0]
            raise ParameterError(
                f"the point (psi0, dpsi/dphi) = ({psi0}, {v0}) gives c = {cb:.6g}, outside "
                f"-b < c < a = ({-B:.6g}, {A:.6g})"
            )
        c = np.where(bad, np.nan, c)
    return c[()] if c.ndim == 0 else c


@dataclass(frozen=True)
class PhaseCurve:
    r"""A sampled trajectory of the reduced phase space.

    Attributes
    ----------
    a, b, c : float
    regime : str
    psi, v : ndarray
        The curve. Oscillating: the closed loop around :math:`\psi = k\pi` (upper half, then
        lower half back, both ends included). Otherwise: the branch of sign ``branch`` over the
        sampled :math:`\psi` window (NaN where not real, for a user-supplied grid).
    branch : int
        +1 or -1 for a single branch, 0 for a closed loop.
    psi0, v0 : float or None
        The initial point, when the curve was started from one.
    """

    a: float
    b: float
    c: float
    regime: str
    psi: np.ndarray
    v: np.ndarray
    branch: int
    psi0: float | None = None
    v0: float | None = None

    def mirror(self) -> PhaseCurve:
        """The curve with :math:`v \\to -v` (the other branch of Eq. 1)."""
        return PhaseCurve(self.a, self.b, self.c, self.regime, self.psi, -self.v, -self.branch,
                          self.psi0, None if self.v0 is None else -self.v0)


def _loop(A: float, B: float, c: float, center: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    psi_m = np.arccos(np.sqrt(alpha_beta(A, B, c)[1]))  # cos^2(psi_m) = beta
    s = np.linspace(0.0, 2 * np.pi, n)
    psi = center - psi_m * np.cos(s)  # dense near the turning points, where dv/dpsi is infinite
    C2 = np.cos(psi) ** 2
    rad = np.maximum((A + B * C2) * (c + B * C2), 0.0)
    v = np.sign(np.sin(s)) * np.sqrt(rad) / (1 - B * C2)
    v[0] = v[-1] = 0.0
    return psi, v


def phase_trajectory(
    p: Parameters | tuple[Any, Any],
    psi: Any = None,
    dpsi_dphi: Any = None,
    *,
    n: int = 401,
) -> PhaseCurve:
    r"""Sample a trajectory of Eq. (1) in the plane :math:`(\psi, d\psi/d\phi)` (Fig. 2).

    Two ways to name the trajectory:

    * ``p`` is :class:`~riemann_tre.geometry.params.Parameters`: the curve of ``p.c``. ``psi`` is an
      optional grid (the upper branch is evaluated on it, NaN where not real); without it the
      whole curve is sampled (the loop around 0, or the branch ``v > 0`` over
      :math:`[-\pi, \pi]`). ``dpsi_dphi`` must then be ``None``.
    * ``p = (a, b)`` and a point ``psi = psi0``, ``dpsi_dphi = v0``: ``c`` is found from
      Eq. :eq:`c-of-point`; the loop around the nearest :math:`k\pi` (oscillating) or the branch
      of the sign of ``v0`` over :math:`[k\pi - \pi, k\pi + \pi]` (rotating) is sampled.

    Parameters
    ----------
    p : Parameters or tuple (a, b)
    psi : float or array_like, optional
    dpsi_dphi : float, optional
    n : int
        Number of samples, >= 3.

    Returns
    -------
    PhaseCurve

    Raises
    ------
    ParameterError
        Inconsistent arguments, or a point with ``c`` outside ``(-b, a)``. The separatrix
        ``c = 0`` is sampled as a branch, like a rotating curve.

    Examples
    --------
    >>> cur = phase_trajectory((12, 0.05), 0.0, 0.5)
    >>> cur.regime, round(cur.c, 6)
    ('oscillating', -0.031276)
    >>> bool(np.allclose(c_from_point(12, 0.05, cur.psi, cur.v), cur.c))
    True
    """
    if not (isinstance(n, int) and n >= 3):
        raise ParameterError(f"n must be an integer >= 3, got {n!r}")
    psi0 = v0 = None
    if isinstance(p, Parameters):
        if dpsi_dphi is not None:
            raise ParameterError(
                "c is already fixed by the Parameters; to start from a point (psi0, dpsi/dphi) "
                "pass p = (a, b)"
            )
        A, B = ab_floats(p.a, p.b)
        c = float(p.c)
        branch = 1
        if psi is not None:
            grid = np.asarray(psi, dtype=float)
            return PhaseCurve(A, B, c, p.regime, grid, dpsi_dphi_grid(A, B, c, grid), 1)
        center = 0.0
    else:
        try:
            a, b = p
        except (TypeError, ValueError) as exc:
            raise ParameterError(f"p must be Parameters or a pair (a, b), got {p!r}") from exc
        A, B = ab_floats(a, b)
        if psi is None or dpsi_dphi is None:
            raise ParameterError("with p = (a, b) give the initial point psi and dpsi_dphi")
        psi0, v0 = float(psi), float(dpsi_dphi)
        c = float(c_from_point(A, B, psi0, v0))
        center = float(np.pi * np.round(psi0 / np.pi))
        branch = 1 if v0 >= 0 else -1
    regime = regime_of(c)
    if regime == "oscillating":
        grid, v = _loop(A, B, c, center, n)
        branch = 0
    else:
        grid = np.linspace(center - np.pi, center + np.pi, n)
        v = dpsi_dphi_grid(A, B, c, grid) * branch
    return PhaseCurve(A, B, c, regime, grid, v, branch, psi0, v0)


def dpsi_dphi_grid(a: float, b: float, c: float, psi: np.ndarray) -> np.ndarray:
    """:func:`dpsi_dphi` (upper branch) without re-validation, for internal grids."""
    C2 = np.cos(psi) ** 2
    rad = (a + b * C2) * (c + b * C2)
    with np.errstate(invalid="ignore"):
        return np.sqrt(np.where(rad >= 0, rad, np.nan)) / (1 - b * C2)


def separatrix(a: Any, b: Any, psi: Any) -> np.ndarray:
    r"""The upper branch of the separatrix :math:`c = 0`,
    :math:`v = |\cos\psi|\sqrt{b(a + b\cos^2\psi)}/(1 - b\cos^2\psi)` (the lower one is
    :math:`-v`).

    Examples
    --------
    >>> v = separatrix(12, 0.05, np.pi / 2 + np.array([1e-6]))
    >>> bool(abs(v[0] / 1e-6 - np.sqrt(12 * 0.05)) < 1e-6)  # slope sqrt(ab) at the saddle
    True
    """
    A, B = ab_floats(a, b)
    C2 = np.cos(np.asarray(psi, dtype=float)) ** 2
    return np.sqrt(C2) * np.sqrt(B * (A + B * C2)) / (1 - B * C2)


def boundary(a: Any, b: Any, psi: Any) -> np.ndarray:
    r"""The upper boundary :math:`c = a` of the phase space,
    :math:`v = (a + b\cos^2\psi)/(1 - b\cos^2\psi)` (rotation about the z-axis)."""
    A, B = ab_floats(a, b)
    C2 = np.cos(np.asarray(psi, dtype=float)) ** 2
    return (A + B * C2) / (1 - B * C2)


@dataclass(frozen=True)
class FixedPoint:
    r"""A fixed point of the reduced phase space.

    Attributes
    ----------
    psi, v : float
    kind : str
        ``"centre"`` (stable) or ``"saddle"`` (unstable).
    c : float
        The trajectory parameter of the point: ``-b`` (centre) or ``0`` (saddle).
    axis : str
        The principal axis of the corresponding stationary rotation.
    rate : float
        Centre: angular frequency in :math:`\phi` of small oscillations,
        :math:`\sqrt{b(a+b)}/(1-b)`; saddle: the Lyapunov exponent :math:`\sqrt{ab}`.
    """

    psi: float
    v: float
    kind: str
    c: float
    axis: str
    rate: float

    @property
    def stable(self) -> bool:
        return self.kind == "centre"


def fixed_points(
    a: Any, b: Any, psi_min: float = -np.pi, psi_max: float = np.pi
) -> list[FixedPoint]:
    r"""The fixed points with :math:`\psi \in [\psi_{min}, \psi_{max}]`, ordered by :math:`\psi`.

    Examples
    --------
    >>> [(round(f.psi, 4), f.kind) for f in fixed_points(12, 0.05, -2, 2)]
    [(-1.5708, 'saddle'), (0.0, 'centre'), (1.5708, 'saddle')]
    """
    A, B = ab_floats(a, b)
    if not psi_min <= psi_max:
        raise ParameterError(f"need psi_min <= psi_max, got [{psi_min}, {psi_max}]")
    out = []
    half = np.pi / 2
    for k in range(int(np.floor(psi_min / half)) - 1, int(np.ceil(psi_max / half)) + 2):
        x = k * half
        if not psi_min <= x <= psi_max:
            continue
        if k % 2 == 0:
            out.append(FixedPoint(x, 0.0, "centre", -B, "x", float(np.sqrt(B * (A + B)) / (1 - B))))
        else:
            out.append(FixedPoint(x, 0.0, "saddle", 0.0, "y", float(np.sqrt(A * B))))
    return out

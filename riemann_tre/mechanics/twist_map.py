r"""The twist map of Fig. 7: :math:`(\psi_0,\ d\psi/d\phi|_0) \mapsto \Delta\psi` after
:math:`\Delta\phi = 2\pi`, on whole numpy grids at once.

Setting (Eq. 1 and Sup. Sec. II)
--------------------------------
Along a trajectory of the free rigid body :math:`\psi` is a function of :math:`\phi` with

.. math::
    :label: twist-eq1

    \frac{d\phi}{d\psi} = \pm g(\psi), \qquad
    g(\psi) = \frac{1 - b\cos^2\psi}{\sqrt{(a + b\cos^2\psi)(c + b\cos^2\psi)}},

and the trajectory through :math:`(\psi_0, v_0 = d\psi/d\phi|_0)` has

.. math::
    :label: twist-c

    c = v_0^2\,\frac{(1 - b\cos^2\psi_0)^2}{a + b\cos^2\psi_0} - b\cos^2\psi_0 .

With :math:`x = \cos^2\psi`, :math:`g\,d\psi = -\tfrac12\,\omega` on :math:`0 \le \psi \le
\pi/2` (Eq. 4), so the time of flight in :math:`\phi` from :math:`\psi = 0` is

.. math::
    :label: twist-Phi

    \Phi(\psi) = \int_0^\psi g = \tfrac12\,\operatorname{sign}(\psi)\,F(\cos^2\psi),
    \qquad |\psi| \le \tfrac{\pi}{2}, \qquad F(u) = \int_u^1\omega \ \text{(Eq. 5)},

evaluated in double precision by :func:`riemann_tre.integrals.carlson.F_double` (Carlson).

Rotating trajectories (:math:`c \ge 0`)
    :math:`\psi` is monotone (direction :math:`\operatorname{sign} v_0`). :math:`\Phi` extends
    to all :math:`\psi` by :math:`\Phi(\psi + \pi) = \Phi(\psi) + 2H`, with the quarter-period
    piece :math:`H = \tfrac12 F(0)`. Then :math:`\psi_f` solves
    :math:`\Phi(\psi_f) = \Phi(\psi_0) + \operatorname{sign}(v_0)\,\Delta\phi`: the whole
    half-periods are counted, the remainder is inverted on :math:`[-\pi/2, \pi/2]`. On the
    separatrix :math:`c = 0`, :math:`H = \infty` and :math:`\psi` never passes a saddle.

Oscillating trajectories (:math:`-b < c < 0`)
    :math:`\psi` oscillates about :math:`k\pi` between the turning points
    :math:`\pm\psi_t`, :math:`\cos^2\psi_t = \beta = -c/b`. The pendulum variable
    :math:`\chi` of :math:`\sin(\psi - k\pi) = \sin\psi_t\sin\chi` removes the square-root
    singularity of :math:`g` at the turning points:

    .. math::

        \cos^2\psi = \beta + (1-\beta)\cos^2\chi, \qquad
        \frac{d\Phi}{d\chi} = \frac{1 - b\cos^2\psi}{\sqrt{b\,(a + b\cos^2\psi)}\,|\cos\psi|},

    finite and positive. The phase :math:`\tau \in [-Q, 3Q)` (period :math:`4Q`, quarter
    period :math:`Q = \tfrac12 F(\beta)`) runs up through :math:`[-Q, Q]` and down through
    :math:`[Q, 3Q]`; after :math:`\Delta\phi` it is :math:`\tau_0 + \Delta\phi` reduced mod
    :math:`4Q`, and the turning points need no special treatment.

The inversions :math:`\Phi = t` are done by a safeguarded vector Newton iteration (bisection
whenever a Newton step leaves the bracket), with the analytic derivative above; :math:`\Phi` is
convex on :math:`[0, \pi/2]` in both variables, so the iteration converges from any start.

:func:`twist_ode` integrates the Euler-angle system of Sup. Sec. II in :math:`\phi` (no
square root, no sign flips at the turning points), an independent check:

.. math::
    :label: twist-ode

    \frac{d\psi}{d\phi} = \frac{(a + b\cos^2\psi)\cos\theta}{1 - b\cos^2\psi}, \qquad
    \frac{d\theta}{d\phi} = \frac{b\sin\theta\sin\psi\cos\psi}{1 - b\cos^2\psi},

obtained from Eq. (S2) divided by :math:`\dot\phi = (J/I_y)(1 - b\cos^2\psi)` with
:math:`I_y/I_x = 1 - b`, :math:`I_y/I_z = a + 1`;
:math:`\cos\theta_0 = v_0(1 - b\cos^2\psi_0)/(a + b\cos^2\psi_0)`.

Examples
--------
The symmetric TRE trajectory of Theorem 1 for the racket (Table S1), from
:math:`\psi_0 = -\pi/2 + \epsilon`, ends at :math:`\pi/2 - \epsilon`:

>>> import numpy as np
>>> from riemann_tre.mechanics.twist_map import twist_grid, twist_ode
>>> d = twist_grid(12.54, 0.06, np.array([-1.2]), np.array([0.8]))
>>> bool(abs(d[0] - twist_ode(12.54, 0.06, -1.2, 0.8)) < 1e-8)
True
"""

from __future__ import annotations

from typing import Any

import numpy as np

from riemann_tre.core.errors import ConvergenceError, ParameterError
from riemann_tre.geometry.params import alpha_beta
from riemann_tre.integrals.carlson import F_double
from riemann_tre.mechanics.phase_space import ab_floats

__all__ = [
    "flight_time",
    "initial_c",
    "phase_curve",
    "separatrix_v",
    "twist_grid",
    "twist_ode",
]

_HALF_PI = 0.5 * np.pi


def initial_c(a: Any, b: Any, psi0: Any, v0: Any) -> np.ndarray:
    r"""The trajectory parameter :math:`c` through :math:`(\psi_0, v_0)`, Eq. :eq:`twist-c`.

    Vectorised; no range check (``c >= a`` means the point is outside the phase space).

    Examples
    --------
    >>> bool(abs(initial_c(12, 0.05, np.pi / 2, 0.0)) < 1e-30)  # the saddle: on the separatrix
    True
    """
    A, B = ab_floats(a, b)
    x0 = np.cos(np.asarray(psi0, dtype=float)) ** 2
    v = np.asarray(v0, dtype=float)
    return v * v * (1 - B * x0) ** 2 / (A + B * x0) - B * x0


def separatrix_v(a: Any, b: Any, psi: Any) -> np.ndarray:
    r"""The upper branch :math:`v \ge 0` of the separatrix :math:`c = 0` of Eq. (1),
    :math:`v = |\cos\psi|\sqrt{b(a + b\cos^2\psi)}/(1 - b\cos^2\psi)` (Fig. 2, red)."""
    A, B = ab_floats(a, b)
    cs = np.abs(np.cos(np.asarray(psi, dtype=float)))
    x = cs * cs
    return cs * np.sqrt(B * (A + B * x)) / (1 - B * x)


def phase_curve(a: Any, b: Any, c: float, n: int = 400,
                center: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    r"""Sample one trajectory of the reduced phase space (Fig. 2), Eq. (1).

    Parameters
    ----------
    a, b : float
    c : float
        ``-b < c < 0``: the closed oscillating loop about :math:`\psi = ` ``center``,
        parametrised by the pendulum variable :math:`\chi \in [0, 2\pi]` (smooth through the
        turning points). ``c >= 0``: the upper branch :math:`v > 0` over
        :math:`\psi \in [\text{center} - \pi, \text{center} + \pi]` (the lower one is
        :math:`-v`).
    n : int
        Number of samples.

    Returns
    -------
    psi, v : ndarray

    Examples
    --------
    >>> psi, v = phase_curve(12, 0.05, -0.02)
    >>> bool(np.allclose(initial_c(12, 0.05, psi, v), -0.02))
    True
    """
    A, B = ab_floats(a, b)
    c = float(c)
    if not -B < c < A:
        raise ParameterError(f"c must satisfy -b < c < a = ({-B}, {A}), got c = {c}")
    if c < 0:
        beta = alpha_beta(A, B, c)[1]
        chi = np.linspace(0.0, 2 * np.pi, n)
        r = np.arcsin(np.sqrt(1 - beta) * np.sin(chi))
        x = beta + (1 - beta) * np.cos(chi) ** 2
        v = np.sqrt((A + B * x) * (B + c)) * np.cos(chi) / (1 - B * x)
        return center + r, v
    psi = np.linspace(center - np.pi, center + np.pi, n)
    x = np.cos(psi) ** 2
    return psi, np.sqrt((A + B * x) * (c + B * x)) / (1 - B * x)


def flight_time(a: Any, b: Any, c: Any, psi: Any) -> np.ndarray:
    r""":math:`\Phi(\psi) = \int_0^\psi g`, Eq. :eq:`twist-Phi`, for :math:`|\psi| \le \pi/2`
    on a rotating trajectory or :math:`|\psi| \le \psi_t` on an oscillating one.

    Examples
    --------
    >>> from riemann_tre.integrals.carlson import F_double
    >>> bool(np.isclose(flight_time(12.54, 0.06, 0.01, np.pi / 2), F_double(12.54, 0.06,
    ...      0.01, 0.0) / 2))
    True
    """
    A, B = ab_floats(a, b)
    psi = np.asarray(psi, dtype=float)
    return 0.5 * np.sign(psi) * _F(A, B, c, np.cos(psi) ** 2)


def _F(a: float, b: float, c: Any, u: Any) -> np.ndarray:
    # F_double, quiet where it returns NaN (the centres, beta = 1; handled by the callers)
    with np.errstate(invalid="ignore", divide="ignore"):
        return F_double(a, b, c, u)


# --- the vectorised inversion -------------------------------------------------------------
def _solve_half(A: float, B: float, c: np.ndarray, beta: np.ndarray, t: np.ndarray,
                top: np.ndarray, osc: bool, *, tol: float = 1e-14, floor: float = 1e-10,
                maxiter: int = 200) -> np.ndarray:
    r"""Solve :math:`\tfrac12 F(u(y)) = t` for :math:`y \in [0, \pi/2]`, elementwise.

    ``osc=False``: :math:`u = \cos^2 y` (``y`` is :math:`\psi`); ``osc=True``:
    :math:`u = \beta + (1-\beta)\cos^2 y` (``y`` is :math:`\chi`). ``top`` is the value at
    :math:`y = \pi/2` (``H`` or ``Q``, possibly ``inf``); ``0 <= t <= top``.
    """
    y = np.where(np.isfinite(top) & (top > 0), _HALF_PI * np.clip(t / top, 0.0, 1.0), 0.0)
    lo = np.zeros_like(y)
    hi = np.full_like(y, _HALF_PI)
    out = np.full_like(y, np.nan)
    idx = np.arange(y.size)
    # end points of the bracket solve exactly
    done_hi = t >= top
    out[done_hi] = _HALF_PI
    done_lo = t <= 0
    out[done_lo] = 0.0
    act = ~(done_hi | done_lo)
    idx, y, lo, hi = idx[act], y[act], lo[act], hi[act]
    c, beta, t = c[act], beta[act], t[act]
    prev = np.full_like(y, np.inf)  # |previous Newton step|
    for _ in range(maxiter):
        if idx.size == 0:
            return out
        cy2 = np.cos(y) ** 2
        u = np.clip(beta + (1 - beta) * cy2, beta, 1.0) if osc else cy2
        f = 0.5 * _F(A, B, c, u) - t
        with np.errstate(divide="ignore", invalid="ignore"):
            if osc:
                d = (1 - B * u) / np.sqrt(B * u * (A + B * u))
            else:
                d = (1 - B * u) / np.sqrt((A + B * u) * (c + B * u))
        pos = f > 0
        hi = np.where(pos, y, hi)
        lo = np.where(pos, lo, y)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = f / d
        newton = y - step
        astep = np.abs(step)
        # converged: a tiny step, or a step that stopped shrinking at the rounding floor of F
        small = np.isfinite(step) & ((astep <= tol) | ((astep <= floor) & (astep > 0.5 * prev)))
        bad = ~np.isfinite(newton) | (newton < lo) | (newton > hi)
        mid = 0.5 * (lo + hi)
        y_new = np.where(bad, mid, newton)
        conv = small | (hi - lo <= tol) | (f == 0)
        res = np.where(small, newton, np.where(f == 0, y, mid))
        out[idx[conv]] = np.clip(res[conv], 0.0, _HALF_PI)
        keep = ~conv
        idx, y, lo, hi = idx[keep], y_new[keep], lo[keep], hi[keep]
        c, beta, t = c[keep], beta[keep], t[keep]
        prev = np.where(bad, np.inf, astep)[keep]
    raise ConvergenceError(
        f"twist_grid: the Newton-bisection inversion did not converge at {idx.size} points "
        f"in {maxiter} iterations"
    )


def twist_grid(a: Any, b: Any, psi0: Any, v0: Any, dphi: float = 2 * np.pi, *,
               absolute: bool = False) -> np.ndarray:
    r"""The twist :math:`\Delta\psi = \psi_f - \psi_0` after :math:`\Delta\phi` = ``dphi``
    (Fig. 7), vectorised over whole grids of initial conditions.

    Parameters
    ----------
    a, b : float
        The body, :math:`a = I_y/I_z - 1 > 0`, :math:`0 < b = 1 - I_y/I_x < 1`.
    psi0, v0 : array_like
        Initial :math:`\psi_0` and :math:`v_0 = d\psi/d\phi` at :math:`\phi = 0`, broadcast
        together (e.g. the two arrays of ``np.meshgrid``).
    dphi : float
        The rotation :math:`\Delta\phi` of the handle, :math:`2\pi` in Fig. 7.
    absolute : bool
        Return :math:`|\Delta\psi|` (the quantity contoured in Fig. 7).

    Returns
    -------
    ndarray
        :math:`\Delta\psi` with the broadcast shape; NaN where :math:`c \ge a` (outside the
        phase space, :math:`|\cos\theta_0| > 1`). The fixed points give 0.

    Notes
    -----
    See the module docstring: :math:`\phi(\psi)` piecewise from :math:`F` (Eq. 5) with the
    quarter-period pieces :math:`\tfrac12 F(\max(0, \beta))`, then a safeguarded vector Newton
    inversion. Accuracy about :math:`10^{-13}` in :math:`\psi` away from the separatrix;
    on it the problem itself is ill-conditioned (:math:`c` is a difference of two terms).

    Examples
    --------
    >>> psi0, v0 = np.meshgrid(np.linspace(-3, 3, 4), np.linspace(-1, 1, 3))
    >>> twist_grid(12.54, 0.06, psi0, v0).shape
    (3, 4)
    """
    A, B = ab_floats(a, b)
    psi0, v0 = np.broadcast_arrays(np.asarray(psi0, dtype=float), np.asarray(v0, dtype=float))
    shape = psi0.shape
    psi0, v0 = psi0.ravel(), v0.ravel()
    dphi = float(dphi)
    x0 = np.cos(psi0) ** 2
    c = v0 * v0 * (1 - B * x0) ** 2 / (A + B * x0) - B * x0
    m = np.pi * np.round(psi0 / np.pi)
    r0 = psi0 - m  # in [-pi/2, pi/2]
    out = np.full(psi0.shape, np.nan)

    valid = np.isfinite(c) & (c < A)
    rot = valid & (c >= 0)
    osc = valid & (c < 0)

    # --- rotating and separatrix: psi monotone -------------------------------------------
    if np.any(rot):
        cr, rr, vr = c[rot], r0[rot], v0[rot]
        fixed = (cr == 0) & (vr == 0)  # the saddle
        H = 0.5 * _F(A, B, cr, 0.0)  # inf on the separatrix
        tau0 = 0.5 * np.sign(rr) * _F(A, B, cr, np.cos(rr) ** 2)
        tau_f = tau0 + np.sign(vr) * dphi
        with np.errstate(invalid="ignore", divide="ignore"):
            k = np.where(np.isfinite(H), np.round(tau_f / (2 * H)), 0.0)
            res = np.where(k == 0, tau_f, tau_f - 2 * k * H)
        y = _solve_half(A, B, cr, np.zeros_like(cr), np.abs(res), H, False)
        d = k * np.pi + np.sign(res) * y - rr
        out[rot] = np.where(fixed, 0.0, d)

    # --- oscillating: turning points at cos^2 psi = beta ---------------------------------
    if np.any(osc):
        co, ro, vo = c[osc], r0[osc], v0[osc]
        beta = -co / B  # as inside F_double, so that F(beta) is exactly the turning point
        omb = 1 - beta
        centre = omb <= 0
        st = np.sqrt(np.maximum(omb, 0.0))  # sin psi_t
        with np.errstate(invalid="ignore", divide="ignore"):
            s_chi0 = np.clip(np.where(centre, 0.0, np.sin(ro) / st), -1.0, 1.0)
        chi0 = np.arcsin(s_chi0)
        u0 = np.clip(beta + omb * np.cos(chi0) ** 2, beta, 1.0)
        Q = 0.5 * _F(A, B, co, beta)
        phi0 = 0.5 * np.sign(chi0) * _F(A, B, co, u0)
        s = np.where(vo != 0, np.sign(vo), -np.sign(ro))
        tau0 = np.where(s > 0, phi0, 2 * Q - phi0)
        with np.errstate(invalid="ignore"):
            tau = np.mod(tau0 + dphi + Q, 4 * Q) - Q  # in [-Q, 3Q)
        t = np.where(tau <= Q, tau, 2 * Q - tau)  # in [-Q, Q]
        ok = ~centre & np.isfinite(t)
        chi = np.zeros_like(t)
        if np.any(ok):
            chi[ok] = _solve_half(A, B, co[ok], beta[ok], np.abs(t[ok]), Q[ok], True)
            chi[ok] *= np.sign(t[ok])
        r_f = np.arcsin(np.clip(st * np.sin(chi), -1.0, 1.0))
        out[osc] = np.where(centre, 0.0, r_f - ro)

    out = out.reshape(shape)
    return np.abs(out) if absolute else out


def twist_ode(a: Any, b: Any, psi0: float, v0: float, dphi: float = 2 * np.pi,
              rtol: float = 1e-10, *, atol: float | None = None,
              absolute: bool = False) -> float:
    r""":math:`\Delta\psi` after :math:`\Delta\phi` by direct integration of the Euler-angle
    system :eq:`twist-ode` in :math:`\phi` (scipy ``solve_ivp``, DOP853): the independent
    check of :func:`twist_grid`.

    Parameters
    ----------
    a, b : float
    psi0, v0 : float
        Initial :math:`\psi_0` and :math:`d\psi/d\phi|_0`.
    dphi : float
    rtol, atol : float
        Tolerances of the integrator (``atol`` defaults to ``rtol / 100``).
    absolute : bool
        Return :math:`|\Delta\psi|`.

    Raises
    ------
    ParameterError
        If the point is outside the phase space (:math:`|\cos\theta_0| \ge 1`).

    Examples
    --------
    >>> abs(twist_ode(12.54, 0.06, 0.0, 0.0)) < 1e-12  # a centre does not move
    True
    """
    from scipy.integrate import solve_ivp

    A, B = ab_floats(a, b)
    psi0, v0 = float(psi0), float(v0)
    x0 = np.cos(psi0) ** 2
    cth = v0 * (1 - B * x0) / (A + B * x0)
    if not -1 < cth < 1:
        raise ParameterError(
            f"(psi0, dpsi/dphi) = ({psi0}, {v0}) is outside the phase space: "
            f"cos(theta0) = {cth:.6g}"
        )
    th0 = float(np.arccos(cth))

    def rhs(_phi: float, y: np.ndarray) -> list[float]:
        th, ps = y
        cp, sp = np.cos(ps), np.sin(ps)
        den = 1 - B * cp * cp
        return [B * np.sin(th) * sp * cp / den, (A + B * cp * cp) * np.cos(th) / den]

    sol = solve_ivp(rhs, (0.0, float(dphi)), [th0, psi0], method="DOP853", rtol=rtol,
                    atol=rtol / 100 if atol is None else atol)
    if not sol.success:  # pragma: no cover - DOP853 does not fail on this smooth system
        raise ConvergenceError(f"twist_ode: solve_ivp failed: {sol.message}")
    d = float(sol.y[1, -1] - psi0)
    return abs(d) if absolute else d

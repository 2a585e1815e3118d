r"""Euler's equations of the free rigid body in the Euler angles of Sup. Sec. II.

Conventions
-----------
The space axis :math:`Z` is along the conserved angular momentum :math:`\mathbf J`, and the
body components are (Sup. Sec. II)

.. math::

    J_x = -J\sin\theta\cos\psi,\qquad J_y = J\sin\theta\sin\psi,\qquad J_z = J\cos\theta,

with :math:`\Omega_k = J_k/I_k` and :math:`I_x > I_y > I_z`. In the body frame
:math:`d\mathbf J/dt + \boldsymbol\Omega\times\mathbf J = 0`, i.e.

.. math::
    :label: euler-body

    \frac{d\mathbf J}{dt} = \mathbf J \times \boldsymbol\Omega ,

and the Euler angles obey the system of Sup. Sec. II

.. math::
    :label: euler-angles

    \dot\theta = J\Big(\frac1{I_y}-\frac1{I_x}\Big)\sin\theta\sin\psi\cos\psi,\quad
    \dot\phi = J\Big(\frac{\sin^2\psi}{I_y}+\frac{\cos^2\psi}{I_x}\Big),\quad
    \dot\psi = J\Big(\frac1{I_z}-\frac{\sin^2\psi}{I_y}-\frac{\cos^2\psi}{I_x}\Big)\cos\theta .

:func:`riemann_tre.mechanics.eq1.derive_eq1` checks symbolically that :eq:`euler-angles`
follows from :eq:`euler-body` and the kinematics :math:`\boldsymbol\Omega = \dot\phi\,\mathbf
Z + \dot\theta\,\mathbf N + \dot\psi\,\mathbf z`, and derives Eq. (1) (sympy, in its own
module so that the numerical functions here do not import sympy).

Period of the body-frame motion
-------------------------------
With :math:`x = \cos^2\psi`, :math:`I_y/I_z = 1 + a`, :math:`I_y/I_x = 1 - b` one finds
:math:`\dot\psi = (J/I_y)(a + bx)\cos\theta`, :math:`\cos^2\theta = (c + bx)/(a + bx)` and
:math:`(a + bx)(c + bx) = b^2 (x-\alpha)(x-\beta)`, hence

.. math::
    :label: time-element

    \Big(\frac{dx}{dt}\Big)^2 = 4\Big(\frac{Jb}{I_y}\Big)^2 P(x),\qquad
    \frac{d\phi}{dt} = \frac{J}{I_y}(1 - bx),\qquad
    P(x) = x(x-\beta)(1-x)(x-\alpha).

Over one period of :math:`\mathbf J(t)` the variable :math:`x` sweeps the interval
:math:`[u_0, 1]`, :math:`u_0 = \max(0, \beta)`, four times (rotating, :math:`c > 0`:
:math:`\psi` advances by :math:`2\pi`; oscillating, :math:`c < 0`: :math:`\psi` swings
:math:`-\psi_m \to \psi_m \to -\psi_m` with :math:`\cos^2\psi_m = \beta`). Each sweep takes
the same time and the same :math:`\Delta\phi = \tfrac12\int_{u_0}^1\omega`, so

.. math::
    :label: period

    T = \frac{2 I_y}{J b}\int_{u_0}^1 \frac{dx}{\sqrt{P(x)}}, \qquad
    \Delta\phi = 2\int_{u_0}^1 \omega = 2F(u_0), \qquad
    \Delta\psi = \begin{cases} 2\pi\,\mathrm{sign}(J_z) & c > 0\\ 0 & c < 0 \end{cases}.

The integrals are Carlson forms (the Moebius reduction of :mod:`riemann_tre.integrals.carlson`):
:math:`\int_{u}^1 dx/\sqrt P = 2C R_F(q_0, q_\beta, q_\alpha)` and
:math:`\int_u^1\omega = C[\tfrac{2(1-b)}{b}R_F + \tfrac23(1-u)R_J(q_0,q_\beta,q_\alpha,1)]` with
:math:`q_r = (u-r)/(1-r)`, :math:`C = \sqrt{(1-u)/((1-\beta)(1-\alpha))}`. At :math:`u = u_0`
all of them are rational in :math:`(a, b, c)`; the one that vanishes is set to an exact 0 so
that Arb does not see a ball straddling the branch point.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Literal

import flint
import mpmath
import numpy as np

from riemann_tre.core.errors import ConvergenceError, DomainError, ParameterError
from riemann_tre.core.numbers import ball_result, to_mpf
from riemann_tre.core.precision import resolve_dps, working_dps
from riemann_tre.core.result import Result
from riemann_tre.geometry.params import Parameters
from riemann_tre.integrals.carlson import rf_real, rj_real
from riemann_tre.mechanics.body import Body, c_from_momentum, exact

__all__ = [
    "PeriodResult",
    "ReturnTime",
    "Trajectory",
    "integrate_body",
    "period",
    "return_time",
]

arb = flint.arb
acb = flint.acb


# Helpers ----------------------------------------------------------------------------------------
def _as_body(body_or_moments: Body | Sequence[Any]) -> Body:
    if isinstance(body_or_moments, Body):
        return body_or_moments
    try:
        vals = list(body_or_moments)
    except TypeError as exc:
        raise ParameterError(
            f"expected a Body or three moments of inertia, got {body_or_moments!r}"
        ) from exc
    if len(vals) != 3:
        raise ParameterError(f"expected three moments of inertia, got {len(vals)}: {vals!r}")
    return Body.from_moments(*vals)


def _principal_J(body: Body, J0: Sequence[Any]) -> tuple[Fraction, Fraction, Fraction]:
    """J0 (input ordering) as exact principal components, validated (non-zero, physical)."""
    c_from_momentum(body, J0)
    Jx, Jy, Jz = body.to_principal([exact(v) for v in J0])
    return Jx, Jy, Jz


def _check_periodic(body: Body, c: Fraction, J0: Sequence[Any]) -> None:
    if c == 0:
        raise DomainError(
            f"J0 = {tuple(J0)!r} lies on the separatrix c = 2 I_y H/J^2 - 1 = 0: the motion "
            "tends to the unstable rotation about the y-axis and the period is infinite "
            "(logarithmic divergence, Eq. 6)"
        )
    if c == -body.b or c == body.a:
        axis = "x (largest moment)" if c == -body.b else "z (smallest moment)"
        raise DomainError(
            f"J0 = {tuple(J0)!r} is along the principal axis {axis}: a stationary rotation, "
            "the body-frame motion has no period"
        )


# Time integration -------------------------------------------------------------------------------
@dataclass(frozen=True)
class Trajectory:
    r"""A time integration of :eq:`euler-body` with :math:`\phi(t)` and :math:`\psi(t)`.

    Attributes
    ----------
    t : ndarray
        Times (``float`` for scipy, ``mpmath.mpf`` objects for mpmath).
    J : ndarray, shape (n, 3)
        :math:`(J_x, J_y, J_z)` in the *principal* axes (use :meth:`J_input` for the input
        ordering of the body).
    theta, phi, psi : ndarray
        The Euler angles; :math:`\phi(0) = 0`; :math:`\psi` is continuous (integrated, not
        reduced mod :math:`2\pi`), :math:`\psi(0) = \operatorname{atan2}(J_y, -J_x)`.
    method : str
    dps : int or None
    body : Body
    drift : dict
        Largest relative drift of the invariants :math:`|\mathbf J|^2` and :math:`2H` along the
        returned samples (the error evidence of the integration).
    """

    t: np.ndarray
    J: np.ndarray
    theta: np.ndarray
    phi: np.ndarray
    psi: np.ndarray
    method: str
    dps: int | None
    body: Body
    drift: dict[str, Any] = field(default_factory=dict, compare=False)

    def J_input(self) -> np.ndarray:
        """``J`` with its columns in the input ordering of the body."""
        out = np.empty_like(self.J)
        for k, i in enumerate(self.body.axes):
            out[:, i] = self.J[:, k]
        return out


def _rhs_factory(I: Sequence[Any], Jmod: Any) -> Any:
    Ix, Iy, Iz = I

    def rhs(y: Sequence[Any]) -> list[Any]:
        Jx, Jy, Jz = y[0], y[1], y[2]
        wx, wy, wz = Jx / Ix, Jy / Iy, Jz / Iz
        perp2 = Jx * Jx + Jy * Jy
        s = (Jy * Jy / Iy + Jx * Jx / Ix) / perp2  # sin^2/I_y + cos^2/I_x
        return [
            Jy * wz - Jz * wy,  # (J x Omega)_x
            Jz * wx - Jx * wz,
            Jx * wy - Jy * wx,
            Jmod * s,  # phi'
            Jz * (1 / Iz - s),  # psi' = J cos(theta)(1/I_z - s)
        ]

    return rhs


def _initial_state(J0: Any, sqrt: Any, atan2: Any, acos: Any) -> tuple[Any, Any, Any]:
    Jx, Jy, Jz = J0
    Jmod = sqrt(Jx * Jx + Jy * Jy + Jz * Jz)
    if Jx == 0 and Jy == 0:
        raise DomainError(
            "J0 is along the z-axis (theta = 0): the Euler angles phi, psi are singular there"
        )
    return Jmod, atan2(Jy, -Jx), acos(Jz / Jmod)


def integrate_body(
    I: Body | Sequence[Any],
    J0: Sequence[Any],
    t_final: Any,
    *,
    method: Literal["scipy", "mpmath"] = "scipy",
    dps: int | None = None,
    rtol: float = 1e-12,
    t_eval: Sequence[Any] | None = None,
    n_points: int = 201,
) -> Trajectory:
    r"""Integrate Euler's equations :eq:`euler-body` with :math:`\phi(t)`, :math:`\psi(t)`.

    The state is :math:`(J_x, J_y, J_z, \phi, \psi)` with :math:`\dot\phi` and :math:`\dot\psi`
    of :eq:`euler-angles` written in the body components
    (:math:`\sin^2\psi = J_y^2/(J_x^2+J_y^2)`, :math:`J\cos\theta = J_z`), so :math:`\psi` is
    continuous by construction; :math:`\theta = \arccos(J_z/J)`.

    Parameters
    ----------
    I : Body or sequence of 3 numbers
        The body, or three moments in any order.
    J0 : sequence of 3 numbers
        Initial angular momentum in the body axes of the ordering of ``I``. Must not be along
        the z-axis (where :math:`\phi` and :math:`\psi` are undefined).
    t_final : number
        Final time, > 0.
    method : {"scipy", "mpmath"}
        ``"scipy"``: ``solve_ivp`` with DOP853 in double precision (``rtol``, ``atol = rtol``
        times the scale of each variable). ``"mpmath"``: ``mpmath.odefun`` (Taylor series) at
        ``dps`` digits plus guard digits, tolerance the working epsilon.
    dps : int, optional
        Digits for ``method="mpmath"`` (default 30); not allowed with ``"scipy"``.
    rtol : float
        Relative tolerance of the scipy integrator, in ``[1e-14, 1e-3]``.
    t_eval : sequence, optional
        Increasing sample times in ``[0, t_final]``; default ``n_points`` equally spaced.
    n_points : int

    Returns
    -------
    Trajectory

    Examples
    --------
    >>> tr = integrate_body((3, 2, 1), (0.1, 1.0, 0.3), 1.0, n_points=3)
    >>> [round(float(v), 6) for v in tr.phi]
    [0.0, 0.260512, 0.518635]
    """
    body = _as_body(I)
    if method not in ("scipy", "mpmath"):
        raise ParameterError(f"method must be 'scipy' or 'mpmath', got {method!r}")
    if method == "scipy" and dps is not None:
        raise ParameterError(f"dps applies to method='mpmath' only, got dps = {dps}")
    if not (isinstance(rtol, (int, float)) and 1e-14 <= rtol <= 1e-3):
        raise ParameterError(f"rtol must be a float in [1e-14, 1e-3], got {rtol!r}")
    Jp = _principal_J(body, J0)
    tf = exact(t_final, "t_final")
    if not tf > 0:
        raise ParameterError(f"t_final must be > 0, got {t_final}")
    if t_eval is None:
        if not (isinstance(n_points, int) and n_points >= 2):
            raise ParameterError(f"n_points must be an integer >= 2, got {n_points!r}")
        times: list[Any] = [tf * k / (n_points - 1) for k in range(n_points)]
    else:
        times = [exact(v, "t_eval") for v in t_eval]
        if not times or any(u > v for u, v in zip(times, times[1:], strict=False)):
            raise ParameterError("t_eval must be a non-empty increasing sequence")
        if times[0] < 0 or times[-1] > tf:
            raise ParameterError(f"t_eval must lie in [0, t_final] = [0, {t_final}]")

    if method == "scipy":
        return _integrate_scipy(body, Jp, tf, times, rtol)
    return _integrate_mpmath(body, Jp, times, resolve_dps(dps))


def _drift(J: np.ndarray, I: Sequence[Any], abs_: Any) -> dict[str, Any]:
    J2 = J[:, 0] ** 2 + J[:, 1] ** 2 + J[:, 2] ** 2
    H2 = J[:, 0] ** 2 / I[0] + J[:, 1] ** 2 / I[1] + J[:, 2] ** 2 / I[2]
    return {
        "J^2": max(abs_(v - J2[0]) for v in J2) / J2[0],
        "2H": max(abs_(v - H2[0]) for v in H2) / H2[0],
    }


def _integrate_scipy(
    body: Body, Jp: Sequence[Fraction], tf: Fraction, times: list[Fraction], rtol: float
) -> Trajectory:
    from scipy.integrate import solve_ivp

    I = tuple(float(v) for v in body.moments)
    J0 = np.array([float(v) for v in Jp])
    Jmod, psi0, theta0 = _initial_state(J0, np.sqrt, np.arctan2, np.arccos)
    f = _rhs_factory(I, Jmod)
    y0 = np.array([*J0, 0.0, psi0])
    t_final = float(tf)
    scale = np.array([Jmod, Jmod, Jmod, 1.0, 1.0])
    sol = solve_ivp(lambda t, y: f(y), (0.0, t_final), y0, method="DOP853", rtol=rtol,
                    atol=rtol * scale, t_eval=np.array([float(v) for v in times]))
    if not sol.success:
        raise ConvergenceError(f"solve_ivp (DOP853) failed: {sol.message}")
    Y = sol.y.T
    J = Y[:, :3].copy()
    theta = np.arccos(np.clip(J[:, 2] / Jmod, -1.0, 1.0))
    return Trajectory(sol.t, J, theta, Y[:, 3].copy(), Y[:, 4].copy(), "scipy-DOP853", None,
                      body, _drift(J, I, abs))


def _mpmath_system(body: Body, Jp: Sequence[Fraction]
                   ) -> tuple[tuple[Any, ...], list[Any], Any, Any, Any, Any]:
    """``(I, J0, |J|, psi0, theta0, rhs)`` at the current mpmath precision, from the exact
    inputs."""
    I = tuple(to_mpf(v) for v in body.moments)
    J0 = [to_mpf(v) for v in Jp]
    Jmod, psi0, theta0 = _initial_state(J0, mpmath.sqrt, mpmath.atan2, mpmath.acos)
    return I, J0, Jmod, psi0, theta0, _rhs_factory(I, Jmod)


def _integrate_mpmath(body: Body, Jp: Sequence[Fraction], times: list[Fraction],
                      dps: int) -> Trajectory:
    with working_dps(dps):
        I, J0, Jmod, psi0, theta0, f = _mpmath_system(body, Jp)
        sol = mpmath.odefun(lambda t, y: f(y), 0, [*J0, mpmath.mpf(0), psi0])
        ts = [mpmath.mpf(v.numerator) / v.denominator for v in times]
        Y = [sol(t) for t in ts]
        J = np.array([[y[0], y[1], y[2]] for y in Y], dtype=object)
        theta = np.array([mpmath.acos(y[2] / Jmod) for y in Y], dtype=object)
        phi = np.array([y[3] for y in Y], dtype=object)
        psi = np.array([y[4] for y in Y], dtype=object)
        drift = _drift(J, I, abs)
        t_arr = np.array(ts, dtype=object)
    return Trajectory(t_arr, J, theta, phi, psi, "mpmath-odefun-taylor", dps, body, drift)


# Closed-form period -----------------------------------------------------------------------------
@dataclass(frozen=True)
class PeriodResult:
    r"""Period of the body-frame motion and the angle increments over one period (Eq. period).

    Attributes
    ----------
    T : Result
        The period of :math:`\mathbf J(t)` in the body frame.
    dphi : Result
        :math:`\Delta\phi = 2F(\max(0, \beta))` over one period.
    dpsi : Result
        :math:`\Delta\psi`: :math:`2\pi\,\mathrm{sign}(J_z)` (rotating) or 0 (oscillating), exact.
    c : Fraction
        The trajectory parameter (exact).
    parameters : Parameters
    regime : str
    """

    T: Result
    dphi: Result
    dpsi: Result
    c: Fraction
    parameters: Parameters
    regime: str


def _farb(q: Fraction) -> flint.arb:
    return arb(q.numerator) / q.denominator if q.denominator != 1 else arb(q.numerator)


def complete_integrals_arb(a: Fraction, b: Fraction, c: Fraction) -> tuple[flint.arb, flint.arb]:
    r"""Arb balls of :math:`K = \int_{u_0}^1 dx/\sqrt{P}` and :math:`\Phi = \int_{u_0}^1\omega`,
    :math:`u_0 = \max(0, \beta)`, at the current flint precision, from exact ``a, b, c``
    (:math:`c \ne 0`). The vanishing Moebius argument is an exact 0.

    This repeats the reduction of :func:`riemann_tre.integrals.carlson.F_arb` on purpose: the
    Moebius
    arguments are formed in exact rational arithmetic (e.g. :math:`q_\alpha = (a-c)/(a+b)`),
    which keeps every digit near the stable axis :math:`c \to -b`, where the Arb route loses
    them to the cancellation in :math:`1 - \beta` (tests/test_euler.py, small oscillations).
    """
    if c > 0:  # u0 = 0
        u = Fraction(0)
        q0, qb, qa = Fraction(0), c / (b + c), a / (a + b)
    else:  # u0 = beta = -c/b
        u = -c / b
        q0, qb, qa = u, Fraction(0), (a - c) / (a + b)
    C2 = (1 - u) / ((1 + c / b) * (1 + a / b))
    C = _farb(C2).sqrt()
    Q0, Qb, Qa = _farb(q0), _farb(qb), _farb(qa)
    rf = rf_real(Q0, Qb, Qa)
    K = 2 * C * rf
    Phi = C * (2 * _farb((1 - b) / b) * rf + 2 * _farb(1 - u) / 3 * rj_real(Q0, Qb, Qa, arb(1)))
    return K, Phi


def period(body_or_moments: Body | Sequence[Any], J0_vector: Sequence[Any], *,
           dps: int | None = None) -> PeriodResult:
    r"""Closed-form period :math:`T` and :math:`\Delta\phi`, :math:`\Delta\psi` per period.

    .. math::

        T = \frac{2 I_y}{J b}\int_{\max(0,\beta)}^1\frac{dx}{\sqrt{P(x)}}
          = \frac{4 I_y C}{J b} R_F(q_0, q_\beta, q_\alpha),\qquad
        \Delta\phi = 2\int_{\max(0,\beta)}^1\omega,

    evaluated in Arb balls from the exact inputs (module docstring, Eq. :eq:`period`).

    Parameters
    ----------
    body_or_moments : Body or sequence of 3 numbers
    J0_vector : sequence of 3 numbers
        A point of the trajectory: angular momentum in the body axes of the input ordering.
    dps : int, optional
        Digits (default 30); the returned errors are rigorous Arb radii below
        ``10**-dps * max(1, |value|)``.

    Returns
    -------
    PeriodResult

    Raises
    ------
    DomainError
        On the separatrix ``c = 0`` (infinite period) or for a stationary rotation about the
        x- or z-axis.

    Examples
    --------
    >>> r = period((3, 2, 1), ("1.0", "0.2", "0.1"), dps=20)
    >>> r.regime, r.c, str(r.dpsi.value)
    ('oscillating', Fraction(-97, 315), '0.0')
    >>> print(mpmath.nstr(r.T.value, 15))
    18.8527383506507
    """
    dps = resolve_dps(dps)
    body = _as_body(body_or_moments)
    c = c_from_momentum(body, J0_vector)
    _check_periodic(body, c, J0_vector)
    Jx, Jy, Jz = _principal_J(body, J0_vector)
    a, b = body.a, body.b
    p = body.parameters(c)
    J2 = Jx * Jx + Jy * Jy + Jz * Jz
    with working_dps(dps):
        K, Phi = complete_integrals_arb(a, b, c)
        T = 2 * _farb(body.Iy / b) * K / _farb(J2).sqrt()
        res_T = ball_result(T, dps, "carlson-arb", {"formula": "T = 2 I_y/(J b) int dx/sqrt(P)"})
        res_phi = ball_result(2 * Phi, dps, "carlson-arb", {"formula": "dphi = 2 F(max(0, beta))"})
        if c > 0:
            sign = 1 if Jz > 0 else -1
            dpsi = Result(sign * 2 * mpmath.pi, mpmath.mpf(0), dps, "exact", True,
                          {"formula": "2 pi sign(J_z), rotating"})
        else:
            dpsi = Result(mpmath.mpf(0), mpmath.mpf(0), dps, "exact", True,
                          {"formula": "0, oscillating"})
    return PeriodResult(res_T, res_phi, dpsi, c, p, p.regime)


@dataclass(frozen=True)
class ReturnTime:
    r"""The first return of :math:`\mathbf J(t)` found by time integration (:func:`return_time`):
    the time ``T``, the precession ``dphi`` and spin ``dpsi`` over it (floats for scipy, mpf for
    mpmath), ``J_return`` (principal axes) and the ``method``."""

    T: Any
    dphi: Any
    dpsi: Any
    J_return: Any
    method: str


def return_time(
    body_or_moments: Body | Sequence[Any],
    J0_vector: Sequence[Any],
    *,
    method: Literal["scipy", "mpmath"] = "scipy",
    dps: int | None = None,
    rtol: float = 1e-13,
    t_max: Any = None,
) -> ReturnTime:
    r"""The first return time of :math:`\mathbf J(t)` measured by time integration.

    The return is the first upward zero, after the downward one, of
    :math:`g(t) = (\mathbf J(t) - \mathbf J_0)\cdot\dot{\mathbf J}(0)`: scipy event location
    (DOP853) or, for ``method="mpmath"``, a scan of the ``odefun`` solution on 64 points and
    ``mpmath.findroot`` (bisection-type solver) in the bracket. An independent check of
    :func:`period`.

    Parameters
    ----------
    t_max : number, optional
        End of the search window; default ``1.5`` times the closed-form period (used only as a
        window).

    Returns
    -------
    ReturnTime
    """
    body = _as_body(body_or_moments)
    c = c_from_momentum(body, J0_vector)
    _check_periodic(body, c, J0_vector)
    Jp = _principal_J(body, J0_vector)
    if t_max is None:
        t_max = 1.5 * float(period(body, J0_vector, dps=15).T.value)
    if method == "scipy":
        if dps is not None:
            raise ParameterError(f"dps applies to method='mpmath' only, got dps = {dps}")
        return _return_scipy(body, Jp, float(t_max), rtol)
    if method != "mpmath":
        raise ParameterError(f"method must be 'scipy' or 'mpmath', got {method!r}")
    return _return_mpmath(body, Jp, t_max, resolve_dps(dps))


def _return_scipy(body: Body, Jp: Sequence[Fraction], t_max: float, rtol: float) -> ReturnTime:
    from scipy.integrate import solve_ivp

    I = tuple(float(v) for v in body.moments)
    J0 = np.array([float(v) for v in Jp])
    Jmod, psi0, _ = _initial_state(J0, np.sqrt, np.arctan2, np.arccos)
    f = _rhs_factory(I, Jmod)
    v0 = np.array(f(J0)[:3])

    def g(t: float, y: np.ndarray) -> float:
        return float(np.dot(y[:3] - J0, v0))

    up = lambda t, y: g(t, y)  # noqa: E731
    up.direction = 1  # type: ignore[attr-defined]
    down = lambda t, y: g(t, y)  # noqa: E731
    down.direction = -1  # type: ignore[attr-defined]
    scale = np.array([Jmod, Jmod, Jmod, 1.0, 1.0])
    sol = solve_ivp(lambda t, y: f(y), (0.0, t_max), np.array([*J0, 0.0, psi0]),
                    method="DOP853", rtol=rtol, atol=rtol * scale, events=(up, down),
                    dense_output=True)
    downs = sol.t_events[1]
    if len(downs) == 0:
        raise ConvergenceError(f"no return of J(t) found before t_max = {t_max}")
    ups = [t for t in sol.t_events[0] if t > downs[0]]
    if not ups:
        raise ConvergenceError(f"no return of J(t) found before t_max = {t_max}")
    T = float(ups[0])
    y = sol.sol(T)
    return ReturnTime(T, float(y[3]), float(y[4] - psi0), y[:3], "scipy-dop853-events")


def _return_mpmath(body: Body, Jp: Sequence[Fraction], t_max: Any, dps: int) -> ReturnTime:
    with working_dps(dps):
        I, J0, Jmod, psi0, _, f = _mpmath_system(body, Jp)
        v0 = f(J0)[:3]
        sol = mpmath.odefun(lambda t, y: f(y), 0, [*J0, mpmath.mpf(0), psi0])

        def g(t: Any) -> Any:
            y = sol(t)
            return mpmath.fsum((y[k] - J0[k]) * v0[k] for k in range(3))

        tm = mpmath.mpf(t_max)
        grid = [tm * k / 64 for k in range(1, 65)]
        vals = [g(t) for t in grid]
        bracket = None
        seen_down = False
        for k in range(1, len(grid)):
            if vals[k - 1] > 0 >= vals[k]:
                seen_down = True
            elif seen_down and vals[k - 1] <= 0 < vals[k]:
                bracket = (grid[k - 1], grid[k])
                break
        if bracket is None:
            raise ConvergenceError(f"no return of J(t) found before t_max = {t_max}")
        T = mpmath.findroot(g, bracket, solver="anderson")
        y = sol(T)
        return ReturnTime(+T, +y[3], y[4] - psi0, [+v for v in y[:3]], "mpmath-odefun-findroot")

r"""The function :math:`h = h_1 + h_2` of Eq. (5) and Sup. Sec. III, and its bounds.

Equation numbers count the numbered displays of the main text: (3) is :math:`\omega`
(label ``omega``), (4) the bounds of Theorem 1 (``eqth``), (5) the decomposition of
:math:`F` (``eqF``).

Definitions
-----------
With :math:`\alpha = -a/b`, :math:`\beta = -c/b` and :math:`x - \alpha = \frac{a}{b}(1 - x/\alpha)`,
the form :math:`\omega` of Eq. (3) is
:math:`\omega = \frac{1}{\sqrt{ab}}\frac{g(x)}{\sqrt{x(x-\beta)}}dx` with

.. math::

    g(x) = \frac{1 - bx}{\sqrt{(1-x)(1 + bx/a)}}, \qquad
    d(x) = \frac{1}{\sqrt{x(x-\beta)}} - \frac{1}{x},

so that :math:`F(u) = \int_u^1\omega` splits as (Eq. 5 and Sup. Sec. III)

.. math::

    F(u) = \frac{h(u)}{\sqrt{ab}} - \frac{\ln u}{\sqrt{ab}}, \qquad h = h_1 + h_2,\qquad
    h_1(u) = \int_u^1 d(x)\,g(x)\,dx, \qquad h_2(u) = \int_u^1 \frac{g(x) - 1}{x}\,dx .

:func:`h` evaluates :math:`h = \sqrt{ab}\,F + \ln u` from the Carlson form of :math:`F`
(rigorous Arb balls); :func:`h1` and :func:`h2` evaluate the two integrals by tanh-sinh
quadrature, so :math:`h_1 + h_2 = h` is a check of two independent routes.

Substitutions (no endpoint singularity is left to the quadrature)
-------------------------------------------------------------------
With :math:`r = \beta/x` and :math:`k(r) = 1/(\sqrt{1-r}\,(1 + \sqrt{1-r}))`,
:math:`d(x) = (r/x)\,k(r)` has no cancellation. The interval :math:`[u, 1]` is cut at
:math:`x_m = (1 + u)/2`:

* :math:`x \in [x_m, 1]`: :math:`x = 1 - s^2` removes :math:`1/\sqrt{1-x}`;
  :math:`g(x)\,dx = 2(1 - bx)/\sqrt{1 + bx/a}\;ds`.
* :math:`h_1`, :math:`c < 0`, :math:`x \in [u, 4\beta]`: :math:`v = \sqrt{1 - \beta/x}` removes
  :math:`1/\sqrt{x - \beta}`: :math:`d(x)\,dx = 2\,dv/(1 + v)` (whence
  :math:`\int_u^1 d = 2\ln\frac{1+\sqrt{1-\beta}}{1+\sqrt{1-\beta/u}}`, :func:`kernel_integral`).
* :math:`h_1`, the rest of :math:`[u, x_m]`: :math:`w = \beta/x`, :math:`d(x)\,dx = -k(w)\,dw`;
  the integrand :math:`k(w)\,g(\beta/w)` is bounded, and the part of the interval where
  :math:`g(\beta/w)` varies fast has length :math:`O(|\beta|)`. For :math:`c > 0` and
  :math:`u < |\beta|/2`, :math:`x = e^t`, :math:`x\,d(x) = r\,k(r)`, in pieces of length 8.
* :math:`h_2`: :math:`(g - 1)/x = \frac{(1 - 2b - b/a) + x(b^2 + b/a)}{D(N + D)}` with
  :math:`N = 1 - bx`, :math:`D = \sqrt{(1-x)(1+bx/a)}` (no cancellation at small ``x``).

On the separatrix :math:`c = 0`, :math:`d \equiv 0` and :math:`h_1 \equiv 0` exactly.

Bounds (Sup. Sec. III)
----------------------
.. math::

    |h_1| \le \frac{2\ln(1+\sqrt2)}{\sqrt{1-u_0}}, \qquad |h_2| \le 2\ln 2, \qquad
    |h| \le M(u_0) = \frac{2\ln(1+\sqrt2)}{\sqrt{1-u_0}} + 2\ln 2, \qquad m = M(1/2) \simeq 3.879,

claimed on :math:`|\beta| < u \le u_0`. :func:`scan_bounds` locates the suprema numerically and
:func:`threshold_ab` turns "for :math:`ab` large enough" into a number on a grid.

What the numbers say (pinned in ``tests/test_hfunction.py``)
-------------------------------------------------------------
* The three bounds hold with margin in the regime of Theorem 1 (racket, :math:`u_0 = 1/2`,
  :math:`c = -b e^{-2\pi\sqrt{ab}-m}/10`: :math:`\sup|h| = 2.6480 < m = 3.879`), and for
  :math:`b = 1/2` at every :math:`ab \in [0.5, 1000]`. They fail only for small :math:`ab`
  (:math:`b = 1/2`: :math:`|h_2| \le 2\ln 2` from :math:`ab \approx 0.027`, :math:`|h| \le m`
  from :math:`ab \approx 0.001`).
* The proof has gaps the statements survive: :math:`g \le 1/\sqrt{1-u_0}` is used on
  :math:`[u, 1]` but holds only on :math:`[0, u_0]` (:func:`bound_h1_corrected` repairs it);
  the intermediate bound :func:`paper_kernel_bound` is false for :math:`c < 0`; the pointwise
  :math:`h_2` majorant needs :math:`a \ge b/(2(1-b))` (:func:`h2_majorant_check`), not
  ":math:`ab` large"; the paper's :math:`1 + xa/b` should read :math:`1 + xb/a`.
* Proposition 1's :math:`h' \le -1/2` for :math:`c \le 0` is false
  (:math:`h'(0^+) = b + b/(2a) - 1/2` on the separatrix, :func:`h_prime_sup`).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Literal, cast

import flint
import mpmath
import numpy as np
from scipy.optimize import minimize_scalar

from riemann_tre.core.errors import DomainError, ParameterError, PrecisionError
from riemann_tre.core.numbers import ball_meets_tolerance, ball_result
from riemann_tre.core.precision import GUARD_DIGITS, resolve_dps, working_dps
from riemann_tre.core.result import Result
from riemann_tre.geometry.params import Parameters, to_mpf
from riemann_tre.integrals.carlson import (
    F_arb,
    arb_to_mpf,
    check_u,
    params_arb,
    regime,
    to_arb,
)

__all__ = [
    "BoundScan",
    "M",
    "Sup",
    "Threshold",
    "ThresholdRow",
    "bound_h1",
    "bound_h1_corrected",
    "bound_h2",
    "h",
    "h1",
    "h2",
    "h2_majorant_check",
    "h_limit_zero",
    "h_prime",
    "h_prime_sup",
    "kernel_integral",
    "m",
    "paper_kernel_bound",
    "scan_bounds",
    "theorem_c",
    "threshold_ab",
]

Which = Literal["h", "h1", "h2"]
_WHICH: tuple[Which, ...] = ("h", "h1", "h2")
#: Default precision of the bound scans (the sups are compared with bounds to a few digits).
SCAN_DPS = 20
#: Length of the pieces in the logarithmic variable ``t = ln x``.
_PIECE = 8


def _exact(x: Any) -> Fraction:
    """An exact rational for an int, float, decimal string, Fraction or mpmath real."""
    if isinstance(x, Fraction):
        return x
    if isinstance(x, int | float | str):
        return Fraction(x.strip() if isinstance(x, str) else x)
    v = x if isinstance(x, mpmath.mpf) else mpmath.mpf(x)
    num, den = mpmath.libmp.to_rational(v._mpf_)
    return Fraction(int(num), int(den))


# ----------------------------------------------------------------------------------------
# Bounds: M(u0), m, bound_h1, bound_h2
# ----------------------------------------------------------------------------------------
def _u0_arb(u0: Any) -> flint.arb:
    with working_dps(30):
        v = to_mpf(u0, "u0")
    if not 0 < v < 1:
        raise DomainError(f"u0 must lie in the open interval ]0, 1[, got u0 = {u0}")
    return to_arb(u0)


def _exact_result(ball: flint.arb, dps: int, method: str) -> Result:
    mid, rad = arb_to_mpf(ball)
    return Result(mid, rad, dps, method, True)


def bound_h1(u0: Any, *, dps: int | None = None) -> Result:
    r"""The paper's bound on :math:`h_1`: :math:`\frac{2\ln(1+\sqrt2)}{\sqrt{1-u_0}}`.

    Parameters
    ----------
    u0 : number
        :math:`0 < u_0 < 1` (:class:`DomainError` otherwise).
    dps : int, optional

    Returns
    -------
    Result
        Rigorous (Arb), ``method="closed-form"``.

    Examples
    --------
    >>> mpmath.nstr(bound_h1("0.5", dps=10).value, 10)
    '2.492900961'
    """
    dps = resolve_dps(dps)
    u0b = _u0_arb(u0)
    with working_dps(dps):
        two = flint.arb(2)
        return _exact_result(2 * (1 + two.sqrt()).log() / (1 - u0b).sqrt(), dps, "closed-form")


def bound_h2(u0: Any = None, *, dps: int | None = None) -> Result:
    r"""The paper's bound on :math:`h_2`: :math:`2\ln 2` (independent of :math:`u_0`).

    ``u0``, when given, is only validated (so that all three bounds take the same arguments).

    Examples
    --------
    >>> mpmath.nstr(bound_h2(dps=10).value, 10)
    '1.386294361'
    """
    dps = resolve_dps(dps)
    if u0 is not None:
        _u0_arb(u0)
    with working_dps(dps):
        return _exact_result(2 * flint.arb(2).log(), dps, "closed-form")


def M(u0: Any, *, dps: int | None = None) -> Result:
    r""":math:`M(u_0) = \frac{2\ln(1+\sqrt2)}{\sqrt{1-u_0}} + 2\ln 2` for :math:`u_0\in\,]0,1[`.

    The bound on :math:`|h_{a,b,c}|` on :math:`]|\beta|, u_0]` of Sup. Sec. III, used in
    Theorem 1 (with :math:`u_0 = 1/2`, :math:`m = M(1/2) \simeq 3.879`).

    Raises
    ------
    DomainError
        Unless :math:`0 < u_0 < 1`.

    Examples
    --------
    >>> mpmath.nstr(M("0.5", dps=12).value, 12)
    '3.87919532168'
    """
    dps = resolve_dps(dps)
    u0b = _u0_arb(u0)
    with working_dps(dps):
        two = flint.arb(2)
        ball = 2 * (1 + two.sqrt()).log() / (1 - u0b).sqrt() + 2 * two.log()
        return _exact_result(ball, dps, "closed-form")


def m(*, dps: int | None = None) -> Result:
    r""":math:`m = M(1/2) = 2\sqrt2\ln(1+\sqrt2) + 2\ln 2 \simeq 3.879` (Theorem 1).

    Examples
    --------
    >>> mpmath.nstr(m(dps=10).value, 4)
    '3.879'
    """
    return M(Fraction(1, 2), dps=dps)


def bound_h1_corrected(p: Parameters, u0: Any, *, dps: int | None = None) -> Result:
    r"""A proven bound on :math:`\sup_{]|\beta|, u_0]}|h_1|` that closes the gap of Sup. Sec. III.

    The paper bounds :math:`g(x) \le 1/\sqrt{1-u_0}` on the whole of :math:`[u, 1]`, but this
    holds only for :math:`x \le u_0` (:math:`g \to \infty` at :math:`x = 1`). Splitting at
    :math:`u_0` and using :math:`g(x) \le 1/\sqrt{1-x}` and that :math:`|d|` decreases on
    :math:`[u_0, 1]`:

    .. math::

        |h_1(u)| \le \frac{1}{\sqrt{1-u_0}}\sup_{u}\Big|\int_u^{u_0} d\Big|
            + 2\sqrt{1-u_0}\,|d(u_0)|, \qquad
        \sup_u\Big|\int_u^{u_0} d\Big| =
        \begin{cases} 2\ln(1+\sqrt{1-\beta/u_0}), & c < 0,\\
        2\ln\frac{1+\sqrt2}{1+\sqrt{1-\beta/u_0}}, & c > 0. \end{cases}

    Both terms are below the paper's :math:`2\ln(1+\sqrt2)/\sqrt{1-u_0}` for small
    :math:`|\beta|`, so the paper's :math:`h_1` bound is true in the regime of Theorem 1 even
    though its proof is not.
    """
    dps = resolve_dps(dps)
    u0b = _u0_arb(u0)
    with working_dps(dps):
        a, b, c = params_arb(p)
        beta = -c / b
        if p.regime == "separatrix":
            return Result(mpmath.mpf(0), mpmath.mpf(0), dps, "h1 = 0 on c = 0", True)
        if abs(beta) >= u0b:
            raise DomainError("the interval ]|beta|, u0[ is empty")
        sq = (1 - beta / u0b).sqrt()
        if p.regime == "oscillating":
            head = 2 * (1 + sq).log()
        else:
            head = 2 * ((1 + flint.arb(2).sqrt()) / (1 + sq)).log()
        d_u0 = abs((1 / sq - 1) / u0b)
        ball = head / (1 - u0b).sqrt() + 2 * (1 - u0b).sqrt() * d_u0
        return _exact_result(ball, dps, "closed-form (split at u0)")


# ----------------------------------------------------------------------------------------
# The kernel integral of the heuristic proof and the paper's intermediate bound
# ----------------------------------------------------------------------------------------
def kernel_integral(p: Parameters, u: Any, *, dps: int | None = None) -> Result:
    r""":math:`\int_u^1 d(x)\,dx = 2\ln\frac{1+\sqrt{1-\beta}}{1+\sqrt{1-\beta/u}}` (main text,
    heuristic proof; Sup. Sec. III), for :math:`u \ge \max(\beta, 0)`, :math:`u > 0`.

    Examples
    --------
    >>> mpmath.nstr(kernel_integral(Parameters(12, "0.06", "-0.001"), "0.3", dps=15).value, 15)
    '0.019989116843158'
    """
    dps = resolve_dps(dps)
    _check_h_domain(p, u, allow_zero=False)
    r = _kernel_integral(p, u, dps, dps)
    if r.error > mpmath.mpf(10) ** (-dps) * max(1, abs(r.value)):
        # u at (or next to) beta: the square root costs half the digits; redo at twice them.
        r = _kernel_integral(p, u, dps, 2 * dps + 10)
        if r.error > mpmath.mpf(10) ** (-dps) * max(1, abs(r.value)):
            raise PrecisionError("kernel_integral: Arb radius too large")
    return r


def _kernel_integral(p: Parameters, u: Any, dps: int, work: int) -> Result:
    with working_dps(work):
        a, b, c = params_arb(p)
        beta = -c / b
        ub = to_arb(u)
        inner = (ub - beta) / ub
        if inner < 0:
            raise DomainError(f"u = {u} is below beta")
        # At u = beta the ball of 1 - beta/u straddles 0: enclose sqrt(max(0, .)) by [-s, s].
        sq = inner.sqrt() if inner > 0 else flint.arb(0).union(inner.upper().sqrt())
        ball = 2 * ((1 + (1 - beta).sqrt()) / (1 + sq)).log()
        return _exact_result(ball, dps, "closed-form")


def paper_kernel_bound(p: Parameters, *, dps: int | None = None) -> Result:
    r"""The paper's intermediate bound
    :math:`2\ln\frac{1+\sqrt{1+|\beta|}}{1+\sqrt{1-|\beta|}}` on :math:`|\int_u^1 d|`
    (Sup. Sec. III, before :math:`\le 2\ln(1+\sqrt2)`).

    For :math:`c < 0` it is :math:`O(\beta)` while :math:`\int_\beta^1 d = 2\ln(1+\sqrt{1-\beta})
    \to 2\ln 2`: this intermediate inequality is false (the final :math:`2\ln(1+\sqrt2)` is true).
    """
    dps = resolve_dps(dps)
    with working_dps(dps):
        a, b, c = params_arb(p)
        ab = abs(c / b)
        if ab > 1:
            raise DomainError("|beta| > 1")
        ball = 2 * ((1 + (1 + ab).sqrt()) / (1 + (1 - ab).sqrt())).log()
        return _exact_result(ball, dps, "closed-form")


# ----------------------------------------------------------------------------------------
# h by Carlson (fast path) and h'
# ----------------------------------------------------------------------------------------
def _check_h_domain(p: Parameters, u: Any, *, allow_zero: bool) -> Any:
    """Validate ``u`` (``max(beta, 0) <= u <= 1``; ``u > 0`` unless ``allow_zero``)."""
    with working_dps(50):
        uu = to_mpf(u, "u")
        beta = p.beta
        lo = max(beta, mpmath.mpf(0))
        if not lo <= uu <= 1:
            raise DomainError(
                f"u = {u} is outside the real domain: need max(0, beta) = "
                f"{mpmath.nstr(lo, 8)} <= u <= 1"
            )
        if uu == 0 and not allow_zero:
            raise DomainError("u = 0 is not allowed here (ln u); see h_limit_zero for c = 0")
    return u


def _h_arb(p: Parameters, u: Any) -> flint.arb:
    """:math:`\\sqrt{ab}F(u) + \\ln u` as a ball at the current flint precision."""
    a, b, c = params_arb(p)
    ub = to_arb(u)
    return (a * b).sqrt() * F_arb(p, ub) + ub.log()


def _h_ball(p: Parameters, u: Any, dps: int) -> flint.arb:
    """``_h_arb`` at ``dps`` digits; at ``u = beta`` (c < 0) the Carlson argument
    :math:`q_\\beta = 0` is a ball around 0 and costs half the digits: redo at twice the
    precision."""
    with working_dps(dps):
        ball = _h_arb(p, u)
        if ball_meets_tolerance(ball, dps):
            return ball
    with working_dps(2 * dps + 10):
        return _h_arb(p, u)


def _h_at_beta(p: Parameters, dps: int) -> flint.arb:
    """:math:`h(\beta)` for ``c < 0`` with ``u = beta`` the exact ball of ``-c/b`` (the Carlson
    argument :math:`q_\beta` is then a ball around 0 that costs half the digits: use twice the
    precision)."""
    with working_dps(2 * dps + 10):
        a, b, c = params_arb(p)
        return _h_arb(p, -c / b)


def h(p: Parameters, u: Any, *, dps: int | None = None) -> Result:
    r""":math:`h_{a,b,c}(u) = \sqrt{ab}\,F_{a,b,c}(u) + \ln u` (Eq. 5), rigorous (Carlson/Arb).

    Parameters
    ----------
    p : Parameters
    u : number
        :math:`\max(0,\beta) \le u \le 1`, :math:`u > 0`.
    dps : int, optional

    Returns
    -------
    Result
        ``method="carlson-arb"``, ``rigorous=True``.

    Examples
    --------
    >>> mpmath.nstr(h(Parameters("12.54", "0.06", "-0.001"), "0.3", dps=15).value, 15)
    '1.14455191692223'
    """
    dps = resolve_dps(dps)
    check_u(p, u)  # the domain of F (cached regime, float fast path), then u > 0 for ln u
    if _is_zero(u):
        raise DomainError("u = 0 is not allowed here (ln u); see h_limit_zero for c = 0")
    at_beta = (regime(p) == "oscillating" and _maybe_beta(p, u)
               and _exact(u) == -_exact(p.c_in) / _exact(p.b_in))
    if at_beta:
        ball = _h_at_beta(p, dps)
    else:
        with working_dps(dps):
            ball = _h_arb(p, u)
            ok = ball_meets_tolerance(ball, dps)
        if not ok:
            ball = _h_ball(p, u, dps)  # next to beta: redo at twice the precision
    with working_dps(dps):
        # ball_result covers the rounding of the midpoint (the ball may come from 2 dps + 10)
        return ball_result(ball, dps, "carlson-arb")


def _maybe_beta(p: Parameters, u: Any) -> bool:
    """A cheap float test before the exact one: can ``u`` be exactly beta?"""
    try:
        fu, fb = float(u), -float(p.c_in) / float(p.b_in)
    except (TypeError, ValueError):
        return True
    return abs(fu - fb) <= 1e-12 * abs(fb)


def _is_zero(u: Any) -> bool:
    if isinstance(u, int | float | Fraction):
        return u == 0
    with working_dps(15):
        return bool(to_mpf(u, "u") == 0)


def h_limit_zero(p: Parameters, *, dps: int | None = None) -> Result:
    r"""The separatrix limit :math:`h(0^+)`, by quadrature.

    On :math:`c = 0`, :math:`h_1 \equiv 0` and
    :math:`h(0^+) = h_2(0) = \int_0^1\frac{1}{x}\Big[\frac{1-bx}{\sqrt{(1-x)(1+bx/a)}}
    - 1\Big]dx`.

    Tends to :math:`2\ln 2` as :math:`b \to 0`. For :math:`c \ne 0` there is no such limit in
    the paper's region (:class:`DomainError`).
    """
    if p.regime != "separatrix":
        raise DomainError(f"h(0+) is the separatrix limit; c = {p.c_in} != 0")
    r = h2(p, 0, dps=dps)
    return Result(r.value, r.error, r.dps, "limit u->0+: h2(0), " + r.method, False, r.extra)


def h_prime(p: Parameters, u: Any, *, dps: int | None = None) -> Result:
    r""":math:`h'(u) = \frac1u - \frac{1}{\sqrt{u(u+c/b)}}\frac{1-bu}{\sqrt{(1-u)(1+ub/a)}}`
    (Sup. Sec. III), rigorous (Arb), for :math:`\max(0,\beta) < u < 1`.

    Examples
    --------
    >>> mpmath.nstr(h_prime(Parameters(12, "0.5", 0), "0.25", dps=10).value, 10)
    '-0.02056568826'
    """
    dps = resolve_dps(dps)
    _check_h_domain(p, u, allow_zero=False)
    with working_dps(60):
        uu = to_mpf(u)
        if uu >= 1 or uu <= p.beta:
            raise DomainError(f"h'(u) needs max(0, beta) < u < 1, got u = {u}")
    with working_dps(dps):
        a, b, c = params_arb(p)
        ub = to_arb(u)
        ball = 1 / ub - (1 - b * ub) / ((ub * (ub + c / b)).sqrt()
                                        * ((1 - ub) * (1 + ub * b / a)).sqrt())
        mid, rad = arb_to_mpf(ball)
        if not ball.is_finite() or rad > mpmath.mpf(10) ** (-dps) * max(1, abs(mid)):
            raise PrecisionError("h': Arb radius too large")
        return Result(+mid, rad, dps, "closed-form-arb", True)


# ----------------------------------------------------------------------------------------
# h1 and h2 by quadrature
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class _Consts:
    """(a, b, beta) and the h2 numerator coefficients at the current precision."""

    a: Any
    b: Any
    beta: Any
    regime: str
    q0: Any
    q1: Any

    @classmethod
    def of(cls, p: Parameters) -> _Consts:
        a, b = p.a, p.b
        return cls(a, b, p.beta, p.regime, 1 - 2 * b - b / a, b * b + b / a)


def _g(k: _Consts, x: Any) -> Any:
    return (1 - k.b * x) / mpmath.sqrt((1 - x) * (1 + k.b * x / k.a))


def _k(r: Any) -> Any:
    s = mpmath.sqrt(1 - r)
    return 1 / (s * (1 + s))


def _q(k: _Consts, x: Any) -> Any:
    """(g(x) - 1)/x without cancellation."""
    n = 1 - k.b * x
    d = mpmath.sqrt((1 - x) * (1 + k.b * x / k.a))
    return (k.q0 + x * k.q1) / (d * (n + d))


def _quad(f: Callable[[Any], Any], pts: Sequence[Any]) -> tuple[Any, Any]:
    val, err = mpmath.quad(f, list(pts), method="tanh-sinh", error=True)
    return val, err


def _pieces(lo: Any, hi: Any, length: float) -> list[Any]:
    n = max(1, math.ceil(float(hi - lo) / length))
    return [lo + (hi - lo) * i / n for i in range(n + 1)]


def _h1_value(k: _Consts, u: Any, delta: Any = None) -> tuple[Any, Any]:
    r"""h1(u) and the quadrature's own error estimate, at the current precision.

    ``delta`` is :math:`u - \beta` when known more accurately than ``u - k.beta`` (from exact
    inputs): next to :math:`\beta` the value depends on :math:`\sqrt{u - \beta}`.
    """
    if k.regime == "separatrix" or u == 1:
        return mpmath.mpf(0), mpmath.mpf(0)
    beta = k.beta
    xm = (1 + u) / 2
    total = err = mpmath.mpf(0)
    if k.regime == "oscillating":
        x_a = min(4 * beta, xm)
        if u < x_a:  # v = sqrt(1 - beta/x): d dx = 2 dv/(1 + v), x = beta/(1 - v^2)
            v_lo = mpmath.sqrt((u - beta if delta is None else delta) / u)
            v_hi = mpmath.sqrt((x_a - beta) / x_a)
            val, e = _quad(lambda v: 2 * _g(k, beta / (1 - v * v)) / (1 + v), [v_lo, v_hi])
            total, err = total + val, err + e
        x_lo = max(u, x_a)
    else:
        x_b = min(-beta / 2, xm)
        if u < x_b:  # t = ln x: x d(x) = r k(r), r = beta/x
            def ft(t: Any) -> Any:
                x = mpmath.exp(t)
                r = beta / x
                return r * _k(r) * _g(k, x)

            val, e = _quad(ft, _pieces(mpmath.log(u), mpmath.log(x_b), _PIECE))
            total, err = total + val, err + e
        x_lo = max(u, x_b)
    if x_lo < xm:  # w = beta/x: d dx = -k(w) dw
        val, e = _quad(lambda w: _k(w) * _g(k, beta / w), [beta / x_lo, beta / xm])
        total, err = total - val, err + e

    def fs(s: Any) -> Any:  # x = 1 - s^2
        x = 1 - s * s
        r = beta / x
        return (r / x) * _k(r) * 2 * (1 - k.b * x) / mpmath.sqrt(1 + k.b * x / k.a)

    val, e = _quad(fs, [0, mpmath.sqrt(1 - xm)])
    return total + val, err + e


def _h2_value(k: _Consts, u: Any, delta: Any = None) -> tuple[Any, Any]:
    """h2(u) and the quadrature's own error estimate, at the current precision."""
    if u == 1:
        return mpmath.mpf(0), mpmath.mpf(0)
    xm = (1 + u) / 2
    v1, e1 = _quad(lambda x: _q(k, x), [u, xm])

    def fs(s: Any) -> Any:  # x = 1 - s^2: (g - 1)/x dx = [2(1-bx)/sqrt(1+bx/a) - 2s]/x ds
        x = 1 - s * s
        return (2 * (1 - k.b * x) / mpmath.sqrt(1 + k.b * x / k.a) - 2 * s) / x

    v2, e2 = _quad(fs, [0, mpmath.sqrt(1 - xm)])
    return v1 + v2, e1 + e2


def _two_precisions(
    p: Parameters, u: Any, dps: int, core: Callable[[_Consts, Any, Any], tuple[Any, Any]],
    name: str,
) -> Result:
    vals = []
    # u - beta = u + c/b exactly from the exact inputs (no cancellation next to beta).
    dq = _exact(u) + _exact(p.c_in) / _exact(p.b_in)
    for guard in (GUARD_DIGITS, 2 * GUARD_DIGITS):
        with working_dps(dps, guard=guard):
            uu = to_mpf(u, "u")
            delta = mpmath.mpf(dq.numerator) / dq.denominator
            vals.append(core(_Consts.of(p), uu, delta))
    with working_dps(dps, guard=2 * GUARD_DIGITS):
        (lo, elo), (hi, ehi) = vals
        error = abs(hi - lo) + abs(ehi)
        tol = mpmath.mpf(10) ** (-dps) * max(1, abs(hi))
        if error > tol:
            raise PrecisionError(
                f"{name}: error estimate {mpmath.nstr(error, 3)} exceeds the tolerance for "
                f"{dps} digits"
            )
        return Result(+hi, error, dps, "tanh-sinh (substitutions x=1-s^2, v, w)", False,
                      {"quad_error_lo": elo, "quad_error_hi": ehi, "value_lo": lo})


def h1(p: Parameters, u: Any, *, dps: int | None = None) -> Result:
    r""":math:`h_1(u) = \int_u^1\Big(\frac{1}{\sqrt{x(x-\beta)}} - \frac1x\Big)
    \frac{1-bx}{\sqrt{(1-x)(1-x/\alpha)}}\,dx` (Sup. Sec. III), by quadrature.

    Substitutions of the module docstring; the error is the difference of the values at
    ``dps + 10`` and ``dps + 20`` working digits plus mpmath's estimate of the latter.
    Exactly 0 on the separatrix.

    Parameters
    ----------
    p : Parameters
    u : number
        :math:`\max(0, \beta) \le u \le 1`, :math:`u > 0` (``u = beta`` is allowed for
        ``c < 0``: the square-root singularity is removed by :math:`v = \sqrt{1-\beta/x}`).
    dps : int, optional

    Raises
    ------
    PrecisionError
        When the two precisions disagree beyond :math:`10^{-dps}\max(1, |h_1|)`.

    Examples
    --------
    >>> mpmath.nstr(h1(Parameters("12.54", "0.06", "-0.001"), "0.3", dps=15).value, 15)
    '0.0328622593668379'
    """
    dps = resolve_dps(dps)
    _check_h_domain(p, u, allow_zero=p.regime == "separatrix")
    if p.regime == "separatrix":
        return Result(mpmath.mpf(0), mpmath.mpf(0), dps, "exact: d(x) = 0 on c = 0", True)
    return _two_precisions(p, u, dps, _h1_value, "h1")


def h2(p: Parameters, u: Any, *, dps: int | None = None) -> Result:
    r""":math:`h_2(u) = \int_u^1\frac{dx}{x}\Big[\frac{1-bx}{\sqrt{(1-x)(1-x/\alpha)}} - 1\Big]`
    (Sup. Sec. III), by quadrature, for :math:`0 \le u \le 1` (the integrand is regular at 0).

    Error as in :func:`h1`.

    Examples
    --------
    >>> mpmath.nstr(h2(Parameters("12.54", "0.06", "-0.001"), "0.3", dps=15).value, 15)
    '1.11168965755539'
    """
    dps = resolve_dps(dps)
    with working_dps(50):
        uu = to_mpf(u, "u")
    if not 0 <= uu <= 1:
        raise DomainError(f"h2 needs 0 <= u <= 1, got u = {u}")
    return _two_precisions(p, u, dps, _h2_value, "h2")


# ----------------------------------------------------------------------------------------
# Locating suprema
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Sup:
    r"""The located supremum of :math:`|f|` (or of :math:`f`) over an open interval.

    Attributes
    ----------
    value : mpmath.mpf
        :math:`\sup|f|` (or :math:`\sup f` for :func:`h_prime_sup`).
    signed : mpmath.mpf
        :math:`f` at the point where the sup is reached.
    at : mpmath.mpf
        That point ``u`` (an endpoint when the sup is a limit there).
    where : str
        ``"interior"``, ``"lower end"`` or ``"upper end"``.
    attained : bool
        False when the sup is the limit at an open endpoint of the interval.
    evaluations : int
        Number of evaluations of ``f`` spent.
    """

    value: Any
    signed: Any
    at: Any
    where: str
    attained: bool
    evaluations: int

    def __str__(self) -> str:
        lim = "" if self.attained else " (limit, not attained)"
        return (f"{mpmath.nstr(self.value, 10)} at u = {mpmath.nstr(self.at, 8)} "
                f"[{self.where}{lim}]")


def _locate_sup(
    f: Callable[[Any], Any], lo: Any, hi: Any, n: int, *, lo_value: Any = None,
    tiny: Any = None, use_abs: bool = True, xatol: float = 1e-9,
) -> tuple[Sup, list[tuple[float, float]]]:
    """Log-spaced grid over ``[lo, hi]`` (``[tiny, hi]`` plus the limit ``lo_value`` at
    ``lo = 0``), then bounded Brent in ``ln u`` on the bracket around the best grid point.

    Both ends are open; the values there are the limits (``f`` is continuous up to them).
    """
    key = abs if use_abs else (lambda y: y)
    start = tiny if lo == 0 else lo
    lstart, lhi = mpmath.log(start), mpmath.log(hi)
    us = [mpmath.exp(lstart + (lhi - lstart) * i / (n - 1)) for i in range(n)]
    us[0], us[-1] = start, hi
    ys = [f(x) for x in us]
    count = n
    pts: list[tuple[Any, Any]] = list(zip(us, ys))
    if lo == 0:
        pts.insert(0, (mpmath.mpf(0), lo_value))
    samples = [(float(x), float(y)) for x, y in pts]
    i_best = max(range(len(pts)), key=lambda i: key(pts[i][1]))
    best_u, best_y = pts[i_best]
    # Bracket in ln u among the positive grid points around the best one.
    j = max(0, us.index(best_u)) if best_u != 0 else 0
    ja, jb = max(0, j - 1), min(n - 1, j + 1)
    la, lb = float(mpmath.log(us[ja])), float(mpmath.log(us[jb]))
    evals = [0]

    def obj(lu: float) -> float:
        evals[0] += 1
        y = f(mpmath.exp(mpmath.mpf(lu)))
        return -float(key(y))

    if lb > la:
        res = minimize_scalar(obj, bounds=(la, lb), method="bounded",
                              options={"xatol": xatol * max(1.0, abs(la), abs(lb))})
        count += evals[0]
        u_star = mpmath.exp(mpmath.mpf(res.x))
        if start < u_star < hi:
            y_star = f(u_star)
            count += 1
            if key(y_star) > key(best_y):
                best_u, best_y = u_star, y_star
    if best_u == lo:
        where, attained = "lower end", False
    elif best_u == hi:
        where, attained = "upper end", False
    else:
        where, attained = "interior", True
    return Sup(key(best_y), best_y, best_u, where, attained, count), samples


@dataclass(frozen=True)
class BoundScan:
    r"""Suprema of :math:`|h|, |h_1|, |h_2|` over :math:`]|\beta|, u_0[` against the bounds.

    Attributes
    ----------
    params : Parameters
    u0 : Any
    interval : tuple
        ``(|beta|, u0)`` (``(0, u0)`` on the separatrix).
    dps : int
        Working digits of the scan (values are good to several digits less; see ``method``).
    sup_h, sup_h1, sup_h2 : Sup or None
        ``None`` for the functions not scanned.
    bound_h, bound_h1, bound_h2 : mpmath.mpf
        :math:`M(u_0)`, :math:`2\ln(1+\sqrt2)/\sqrt{1-u_0}`, :math:`2\ln 2`.
    bound_h1_corrected : mpmath.mpf
        :func:`bound_h1_corrected` (a proven bound on :math:`|h_1|`).
    holds_h, holds_h1, holds_h2 : bool or None
        ``sup <= bound``.
    method : dict
        How each function was evaluated.
    seconds : float
        Wall time of the scan.
    samples : dict
        ``which -> [(u, f(u)), ...]`` on the grid (floats), for plots.
    """

    params: Parameters
    u0: Any
    interval: tuple[Any, Any]
    dps: int
    sup_h: Sup | None
    sup_h1: Sup | None
    sup_h2: Sup | None
    bound_h: Any
    bound_h1: Any
    bound_h2: Any
    bound_h1_corrected: Any
    holds_h: bool | None
    holds_h1: bool | None
    holds_h2: bool | None
    method: dict[str, str]
    seconds: float
    samples: dict[str, list[tuple[float, float]]] = field(default_factory=dict, repr=False)

    def sup(self, which: Which) -> Sup | None:
        return {"h": self.sup_h, "h1": self.sup_h1, "h2": self.sup_h2}[which]

    def bound(self, which: Which) -> Any:
        return {"h": self.bound_h, "h1": self.bound_h1, "h2": self.bound_h2}[which]

    def holds(self, which: Which) -> bool | None:
        return {"h": self.holds_h, "h1": self.holds_h1, "h2": self.holds_h2}[which]

    def summary(self) -> str:
        lines = [f"{self.params}, u0 = {self.u0}, interval ]{mpmath.nstr(self.interval[0], 5)}, "
                 f"{mpmath.nstr(self.interval[1], 5)}[, {self.seconds:.2f} s"]
        for w in _WHICH:
            s = self.sup(w)
            if s is not None:
                lines.append(f"  sup|{w}| = {s}  bound {mpmath.nstr(self.bound(w), 6)}"
                             f"  holds={self.holds(w)}")
        return "\n".join(lines)


def _check_which(which: Sequence[str]) -> tuple[Which, ...]:
    for w in which:
        if w not in _WHICH:
            raise ParameterError(f"which must be among 'h', 'h1', 'h2'; got {w!r}")
    return tuple(cast(Which, w) for w in which)


def scan_bounds(
    p: Parameters, u0: Any, *, dps: int | None = None, grid: int = 33,
    which: Sequence[Which] = ("h", "h1", "h2"),
) -> BoundScan:
    r"""Locate :math:`\sup|h|`, :math:`\sup|h_1|`, :math:`\sup|h_2|` over
    :math:`]|\beta|, u_0[` and compare them with :math:`M(u_0)`, :math:`2\ln(1+\sqrt2)/\sqrt{1-u_0}`
    and :math:`2\ln 2` (Sup. Sec. III).

    A log-spaced grid of ``grid`` points from :math:`|\beta|` to :math:`u_0` (from
    :math:`10^{-12}` on the separatrix, with the limit :math:`u \to 0^+` added), then a
    bounded Brent search in :math:`\ln u` on the bracket of the best grid point. The
    endpoint values are limits (the interval is open) and are reported as such. :math:`h` is
    evaluated by Carlson (:func:`F_arb`), :math:`h_1` and :math:`h_2` by their own quadrature
    at the working precision of ``dps`` (default 20) digits, single pass.

    Parameters
    ----------
    p : Parameters
    u0 : number
        :math:`|\beta| < u_0 < 1`.
    dps : int, optional
        Default :data:`SCAN_DPS` = 20.
    grid : int
        Number of grid points (>= 3).
    which : sequence of {"h", "h1", "h2"}

    Returns
    -------
    BoundScan

    Examples
    --------
    >>> s = scan_bounds(Parameters("12.54", "0.06", "-1e-8"), "0.5", grid=9, which=("h",))
    >>> s.holds_h, mpmath.nstr(s.sup_h.value, 6), s.sup_h.where
    (True, '2.64801', 'lower end')
    """
    dps = SCAN_DPS if dps is None else resolve_dps(dps)
    whiches = _check_which(which)
    if isinstance(grid, bool) or not isinstance(grid, int) or grid < 3:
        raise ParameterError(f"grid must be an integer >= 3, got {grid!r}")
    _u0_arb(u0)
    t0 = time.perf_counter()
    with working_dps(dps):
        u0m = to_mpf(u0, "u0")
        k = _Consts.of(p)
        lo = abs(k.beta)
        if lo >= u0m:
            raise DomainError(
                f"the interval ]|beta|, u0[ is empty: |beta| = {mpmath.nstr(lo, 8)} >= u0 = {u0}"
            )
        sep = p.regime == "separatrix"
        tiny = mpmath.mpf(10) ** -12
        sups: dict[str, Sup] = {}
        samples: dict[str, list[tuple[float, float]]] = {}
        methods: dict[str, str] = {}
        for w in whiches:
            if w == "h":
                def f(x: Any) -> Any:
                    ball = _h_arb(p, x)
                    if not ball.is_finite():
                        raise PrecisionError("h: non-finite Arb ball in the scan")
                    return arb_to_mpf(ball)[0]
                lo_value = None
                if sep:
                    lo_value = _h2_value(k, mpmath.mpf(0))[0]
                elif p.regime == "oscillating":
                    lo_value = arb_to_mpf(_h_at_beta(p, dps))[0]
                methods[w] = "carlson-arb (h(0+) = h2(0) by quadrature on c = 0)"
                f_lo = f if lo_value is None or sep else _with_lo(f, lo, lo_value)
                s, smp = _locate_sup(f_lo, lo, u0m, grid, lo_value=lo_value, tiny=tiny)
            elif w == "h1":
                if sep:
                    zero = mpmath.mpf(0)
                    s = Sup(zero, zero, zero, "lower end", False, 0)
                    smp = []
                    methods[w] = "exact: h1 = 0 on c = 0"
                else:
                    s, smp = _locate_sup(lambda x: _h1_value(k, x)[0], lo, u0m, grid)
                    methods[w] = f"tanh-sinh, single pass at {dps}+{GUARD_DIGITS} digits"
            else:
                def f2(x: Any) -> Any:
                    return _h2_value(k, x)[0]

                lo_value = f2(mpmath.mpf(0)) if sep else None
                s, smp = _locate_sup(f2, lo, u0m, grid, lo_value=lo_value, tiny=tiny)
                methods[w] = f"tanh-sinh, single pass at {dps}+{GUARD_DIGITS} digits"
            sups[w] = s
            samples[w] = smp
    bounds = {"h": M(u0, dps=dps).value, "h1": bound_h1(u0, dps=dps).value,
              "h2": bound_h2(u0, dps=dps).value}
    b1c = bound_h1_corrected(p, u0, dps=dps).value
    holds = {w: (bool(sups[w].value <= bounds[w]) if w in sups else None)
             for w in _WHICH}
    return BoundScan(
        p, u0, (lo, u0m), dps, sups.get("h"), sups.get("h1"), sups.get("h2"),
        bounds["h"], bounds["h1"], bounds["h2"], b1c, holds["h"], holds["h1"], holds["h2"],
        methods, time.perf_counter() - t0, samples,
    )


def _with_lo(f: Callable[[Any], Any], lo: Any, lo_value: Any) -> Callable[[Any], Any]:
    """``f`` with its value at the endpoint ``lo`` replaced by the accurate limit."""

    def g(x: Any) -> Any:
        return lo_value if x == lo else f(x)

    return g


def h_prime_sup(
    p: Parameters, u0: Any, *, dps: int | None = None, grid: int = 65,
) -> Sup:
    r""":math:`\sup h'` over :math:`]|\beta|, u_0[` (signed, not absolute), located as in
    :func:`scan_bounds`.

    The proof of Proposition 1 claims :math:`h' \le -1/2` there for :math:`c \le 0`; on the
    separatrix :math:`h'(0^+) = b + b/(2a) - 1/2 > -1/2`, and for small :math:`c < 0` the sup
    is close to that value.
    """
    dps = SCAN_DPS if dps is None else resolve_dps(dps)
    _u0_arb(u0)
    with working_dps(dps):
        u0m = to_mpf(u0, "u0")
        a, b, c = params_arb(p)
        lo = abs(p.beta)
        if lo >= u0m:
            raise DomainError("the interval ]|beta|, u0[ is empty")

        def f(x: Any) -> Any:
            if x == lo and p.regime == "oscillating":
                return mpmath.ninf
            ub = to_arb(x)
            ball = 1 / ub - (1 - b * ub) / ((ub * (ub + c / b)).sqrt()
                                            * ((1 - ub) * (1 + ub * b / a)).sqrt())
            return arb_to_mpf(ball)[0]

        lo_value = None
        if p.regime == "separatrix":
            lo_value = p.b + p.b / (2 * p.a) - mpmath.mpf(1) / 2
        s, _ = _locate_sup(f, lo, u0m, grid, lo_value=lo_value,
                           tiny=mpmath.mpf(10) ** -12, use_abs=False)
        return s


def h2_majorant_check(p: Parameters, n: int = 20001) -> tuple[bool, float, float]:
    r"""Check, on a grid in double precision, the pointwise majorant of the :math:`h_2` bound:

    .. math::

        \Big|\frac{1-bx}{\sqrt{(1-x)(1+bx/a)}} - 1\Big| \le \frac{1}{\sqrt{1-x}} - 1,
        \qquad 0 < x < 1,

    (Sup. Sec. III, "valid for :math:`ab` large enough"). The upper side always holds; the lower
    side is :math:`\varphi(x) = \frac{1-bx}{\sqrt{1+bx/a}} + 1 - 2\sqrt{1-x} \ge 0`, whose slope
    at 0 is :math:`1 - b - b/(2a)`: it fails near 0 whenever :math:`b(1 + 1/(2a)) > 1`.

    Numerically the minimum of :math:`\varphi(x)/x` is at :math:`x = 0`, so the majorant holds
    exactly when :math:`a \ge b/(2(1-b))`, i.e. :math:`ab \ge b^2/(2(1-b))`: a condition on
    :math:`a` for fixed :math:`b` that grows without bound as :math:`b \to 1`.

    Returns
    -------
    (holds, x_worst, min_phi_scaled)
        ``min_phi_scaled`` is :math:`\min_{[0,1]} \varphi(x)/x` (value :math:`1 - b - b/(2a)` at
        0; negative when the majorant fails).
    """
    with working_dps(20):
        a, b = float(p.a), float(p.b)
    x = np.concatenate([[0.0], np.geomspace(1e-12, 1e-3, 200), np.linspace(1e-3, 1.0, n)])
    # phi(x)/x without cancellation: 2/(1 + sqrt(1-x)) + (b^2 x - 2b - b/a) / (S (1 - bx + S)).
    S = np.sqrt(1 + b * x / a)
    scaled = 2 / (1 + np.sqrt(1 - x)) + (b * b * x - 2 * b - b / a) / (S * (1 - b * x + S))
    i = int(np.argmin(scaled))
    return bool(scaled[i] >= 0), float(x[i]), float(scaled[i])


# ----------------------------------------------------------------------------------------
# Thresholds in ab
# ----------------------------------------------------------------------------------------
def theorem_c(b: Any, u0: Any = Fraction(1, 2), factor: Any = Fraction(1, 10),
              sign: int = -1) -> Callable[[Any], Any]:
    r"""The family :math:`c(ab) = \mathrm{sign}\cdot\mathrm{factor}\cdot b\,
    e^{-2\pi\sqrt{ab} - M(u_0)}` inside the hypothesis :math:`|c| < b e^{-2\pi\sqrt{ab}-M(u_0)}`
    of Theorem 1 / Proposition 1 (``factor < 1``).

    The returned callable takes :math:`ab` and returns ``c`` as an exact ``Fraction`` (the
    binary value of a 40-digit evaluation), so that every later computation sees the same ``c``.
    """
    if sign not in (-1, 1):
        raise ParameterError("sign must be -1 or 1")
    Mu0 = M(u0, dps=40).value

    def c_of_ab(ab: Any) -> Any:
        with working_dps(40):
            ab_m, b_m = to_mpf(ab, "ab"), to_mpf(b, "b")
            c = sign * to_mpf(factor) * b_m * mpmath.exp(-2 * mpmath.pi * mpmath.sqrt(ab_m) - Mu0)
            return _exact(c)

    return c_of_ab


@dataclass(frozen=True)
class ThresholdRow:
    """One grid point of :func:`threshold_ab`."""

    ab: Any
    a: Any
    c: Any
    sup: Any
    bound: Any
    holds: bool
    where: str


@dataclass(frozen=True)
class Threshold:
    """Smallest ``ab`` of the grid from which the bound holds at every larger grid point.

    ``threshold`` is ``None`` when the bound fails at the largest grid point; ``rows`` is the
    evidence, one :class:`ThresholdRow` per grid point.
    """

    which: str
    b: Any
    u0: Any
    threshold: Any
    rows: list[ThresholdRow]
    seconds: float

    @property
    def holds_everywhere(self) -> bool:
        return all(r.holds for r in self.rows)




def threshold_ab(
    b: Any, c_of_ab: Callable[[Any], Any], u0: Any, which: Which, ab_grid: Sequence[Any],
    *, dps: int | None = None, grid: int = 25,
) -> Threshold:
    r"""Turn "for :math:`ab` large enough" into a number: for the family
    :math:`(a, b, c) = (ab/b,\, b,\, c(ab))` over ``ab_grid``, scan the bound ``which`` and
    return the smallest grid ``ab`` from which it holds at every larger grid point.

    Parameters
    ----------
    b : number
        Fixed :math:`0 < b < 1`; :math:`a = ab/b` exactly.
    c_of_ab : callable
        ``ab -> c`` (e.g. :func:`theorem_c`, or ``lambda ab: 0``).
    u0 : number
    which : {"h", "h1", "h2"}
    ab_grid : sequence of numbers (sorted increasingly here)
    dps, grid
        Passed to :func:`scan_bounds`.

    Returns
    -------
    Threshold
    """
    (w,) = _check_which([which])
    if len(ab_grid) == 0:
        raise ParameterError("ab_grid is empty")
    t0 = time.perf_counter()
    rows = []
    bq = _exact(b)
    for ab in sorted(ab_grid, key=lambda v: _exact(v)):
        abq = _exact(ab)
        if abq <= 0:
            raise ParameterError(f"ab must be > 0, got {ab}")
        c = c_of_ab(ab)
        p = Parameters(abq / bq, b, c)
        s = scan_bounds(p, u0, dps=dps, grid=grid, which=(w,))
        sup = s.sup(w)
        assert sup is not None
        rows.append(ThresholdRow(ab, abq / bq, c, sup.value, s.bound(w), bool(s.holds(w)),
                                 sup.where))
    threshold = None
    for r in reversed(rows):
        if not r.holds:
            break
        threshold = r.ab
    return Threshold(w, b, u0, threshold, rows, time.perf_counter() - t0)

r"""The function :math:`h = h_1 + h_2` of Eq. (5) and Sup. Sec. III, and its derivative.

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
  :math:`\int_u^1 d = 2\ln\frac{1+\sqrt{1-\beta}}{1+\sqrt{1-\beta/u}}`, :func:`kernel_integral`,
  the formula of :mod:`riemann_tre.integrals.kernel`).
* :math:`h_1`, the rest of :math:`[u, x_m]`: :math:`w = \beta/x`, :math:`d(x)\,dx = -k(w)\,dw`;
  the integrand :math:`k(w)\,g(\beta/w)` is bounded, and the part of the interval where
  :math:`g(\beta/w)` varies fast has length :math:`O(|\beta|)`. For :math:`c > 0` and
  :math:`u < |\beta|/2`, :math:`x = e^t`, :math:`x\,d(x) = r\,k(r)`, in pieces of length 8.
* :math:`h_2`: :math:`(g - 1)/x = \frac{(1 - 2b - b/a) + x(b^2 + b/a)}{D(N + D)}` with
  :math:`N = 1 - bx`, :math:`D = \sqrt{(1-x)(1+bx/a)}` (no cancellation at small ``x``).

On the separatrix :math:`c = 0`, :math:`d \equiv 0` and :math:`h_1 \equiv 0` exactly.

The bounds of Sup. Sec. III are in :mod:`riemann_tre.hfunction.bounds`, the located suprema and
the thresholds in :math:`ab` in :mod:`riemann_tre.hfunction.scan`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import flint
import mpmath

from riemann_tre.core.errors import DomainError, PrecisionError
from riemann_tre.core.numbers import ball_meets_tolerance, ball_result, to_arb
from riemann_tre.core.precision import GUARD_DIGITS, resolve_dps, working_dps
from riemann_tre.core.result import Result
from riemann_tre.geometry.params import Parameters, to_mpf
from riemann_tre.integrals.carlson import (
    F_arb,
    check_u,
    params_arb,
    regime,
)
from riemann_tre.integrals.kernel import kernel_integral_of_root

__all__ = [
    "QuadConstants",
    "exact",
    "h",
    "h1",
    "h1_single_pass",
    "h2",
    "h2_single_pass",
    "h_arb",
    "h_arb_at_beta",
    "h_limit_zero",
    "h_prime",
    "h_prime_arb",
    "kernel_integral",
]

#: Length of the pieces in the logarithmic variable ``t = ln x``.
_PIECE = 8


def exact(x: Any) -> Fraction:
    """An exact rational for an int, float, decimal string, Fraction or mpmath real.

    >>> exact("0.06"), exact(0.5), exact(mpmath.mpf(3) / 4)
    (Fraction(3, 50), Fraction(1, 2), Fraction(3, 4))
    """
    if isinstance(x, Fraction):
        return x
    if isinstance(x, int | float | str):
        return Fraction(x.strip() if isinstance(x, str) else x)
    v = x if isinstance(x, mpmath.mpf) else mpmath.mpf(x)
    num, den = mpmath.libmp.to_rational(v._mpf_)
    return Fraction(int(num), int(den))



# ----------------------------------------------------------------------------------------
# The kernel integral of the heuristic proof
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
    ball = _kernel_integral(p, u, dps)
    if not ball_meets_tolerance(ball, dps):
        # u at (or next to) beta: the square root costs half the digits; redo at twice them.
        ball = _kernel_integral(p, u, 2 * dps + 10)
    with working_dps(dps):
        return ball_result(ball, dps, "closed-form")


def _kernel_integral(p: Parameters, u: Any, work: int) -> flint.arb:
    with working_dps(work):
        a, b, c = params_arb(p)
        beta = -c / b
        ub = to_arb(u)
        inner = (ub - beta) / ub
        if inner < 0:
            raise DomainError(f"u = {u} is below beta")
        # At u = beta the ball of 1 - beta/u straddles 0: enclose sqrt(max(0, .)) by [-s, s].
        sq = inner.sqrt() if inner > 0 else flint.arb(0).union(inner.upper().sqrt())
        return kernel_integral_of_root(beta, sq, sqrt=flint.arb.sqrt, log=flint.arb.log)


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


def h_arb(p: Parameters, u: Any) -> flint.arb:
    """:math:`\\sqrt{ab}F(u) + \\ln u` as a ball at the current flint precision."""
    a, b, c = params_arb(p)
    ub = to_arb(u)
    return (a * b).sqrt() * F_arb(p, ub) + ub.log()


def _h_ball(p: Parameters, u: Any, dps: int) -> flint.arb:
    """``h_arb`` at ``dps`` digits; at ``u = beta`` (c < 0) the Carlson argument
    :math:`q_\\beta = 0` is a ball around 0 and costs half the digits: redo at twice the
    precision."""
    with working_dps(dps):
        ball = h_arb(p, u)
        if ball_meets_tolerance(ball, dps):
            return ball
    with working_dps(2 * dps + 10):
        return h_arb(p, u)


def h_arb_at_beta(p: Parameters, dps: int) -> flint.arb:
    r""":math:`h(\beta)` for ``c < 0`` with ``u = beta`` the exact ball of ``-c/b`` (the Carlson
    argument :math:`q_\beta` is then a ball around 0 that costs half the digits: use twice the
    precision)."""
    with working_dps(2 * dps + 10):
        a, b, c = params_arb(p)
        return h_arb(p, -c / b)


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
               and exact(u) == -exact(p.c_in) / exact(p.b_in))
    if at_beta:
        ball = h_arb_at_beta(p, dps)
    else:
        with working_dps(dps):
            ball = h_arb(p, u)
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
    the paper's region (:class:`~riemann_tre.core.errors.DomainError`).
    """
    if p.regime != "separatrix":
        raise DomainError(f"h(0+) is the separatrix limit; c = {p.c_in} != 0")
    r = h2(p, 0, dps=dps)
    return Result(r.value, r.error, r.dps, "limit u->0+: h2(0), " + r.method, False, r.extra)


def h_prime_arb(p: Parameters, ub: flint.arb) -> flint.arb:
    r""":math:`h'(u)` (Sup. Sec. III) as a ball at the current flint precision, for a ball
    :math:`u` in :math:`]\max(0,\beta), 1[` (not validated; see :func:`h_prime`)."""
    a, b, c = params_arb(p)
    return 1 / ub - (1 - b * ub) / ((ub * (ub + c / b)).sqrt()
                                    * ((1 - ub) * (1 + ub * b / a)).sqrt())


def h_prime(p: Parameters, u: Any, *, dps: int | None = None) -> Result:
    r""":math:`h'(u) = \frac1u - \frac{1}{\sqrt{u(u+c/b)}}\frac{1-bu}{\sqrt{(1-u)(1+ub/a)}}`
    (Sup. Sec. III), rigorous (Arb), for :math:`\max(0,\beta) < u < 1`.

    For small :math:`u` the two terms cancel (each is about :math:`1/u`); the ball is then
    recomputed with the :math:`\log_{10}(1/u)` digits lost added.

    Examples
    --------
    >>> mpmath.nstr(h_prime(Parameters(12, "0.5", 0), "0.25", dps=10).value, 10)
    '-0.02056568826'

    On the separatrix :math:`h'(0^+) = b - 1/2 + b/(2a)` (here :math:`0.00125`):

    >>> mpmath.nstr(h_prime(Parameters(200, "0.5", 0), "1e-12", dps=20).value, 15)
    '0.001249999999875'
    """
    dps = resolve_dps(dps)
    _check_h_domain(p, u, allow_zero=False)
    with working_dps(60):
        uu = to_mpf(u)
        if uu >= 1 or uu <= p.beta:
            raise DomainError(f"h'(u) needs max(0, beta) < u < 1, got u = {u}")
    # 1/u and the second term cancel for small u (h' stays O(1)): redo with the digits lost.
    extra = max(0, -int(mpmath.floor(mpmath.log10(uu)))) if uu < 1 else 0
    for work in (dps, dps + extra + GUARD_DIGITS):
        with working_dps(work):
            ball = h_prime_arb(p, to_arb(u))
        ok = ball_meets_tolerance(ball, dps)
        if ok or not extra:
            break
    if not ok:
        raise PrecisionError("h': Arb radius too large")
    with working_dps(dps):
        return ball_result(ball, dps, "closed-form-arb")


# ----------------------------------------------------------------------------------------
# h1 and h2 by quadrature
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class QuadConstants:
    """(a, b, beta) and the h2 numerator coefficients at the current precision (the input of
    :func:`h1_single_pass` and :func:`h2_single_pass`)."""

    a: Any
    b: Any
    beta: Any
    regime: str
    q0: Any
    q1: Any

    @classmethod
    def of(cls, p: Parameters) -> QuadConstants:
        """The constants of ``p`` at the current mpmath precision."""
        a, b = p.a, p.b
        return cls(a, b, p.beta, p.regime, 1 - 2 * b - b / a, b * b + b / a)


def _g(k: QuadConstants, x: Any) -> Any:
    return (1 - k.b * x) / mpmath.sqrt((1 - x) * (1 + k.b * x / k.a))


def _k(r: Any) -> Any:
    s = mpmath.sqrt(1 - r)
    return 1 / (s * (1 + s))


def _q(k: QuadConstants, x: Any) -> Any:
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


def h1_single_pass(k: QuadConstants, u: Any, delta: Any = None) -> tuple[Any, Any]:
    r"""h1(u) and the quadrature's own error estimate, at the current precision (one pass;
    :func:`h1` compares two precisions).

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


def h2_single_pass(k: QuadConstants, u: Any, delta: Any = None) -> tuple[Any, Any]:
    """h2(u) and the quadrature's own error estimate, at the current precision (one pass;
    :func:`h2` compares two precisions)."""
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
    p: Parameters, u: Any, dps: int, core: Callable[[QuadConstants, Any, Any], tuple[Any, Any]],
    name: str,
) -> Result:
    vals = []
    # u - beta = u + c/b exactly from the exact inputs (no cancellation next to beta).
    dq = exact(u) + exact(p.c_in) / exact(p.b_in)
    for guard in (GUARD_DIGITS, 2 * GUARD_DIGITS):
        with working_dps(dps, guard=guard):
            uu = to_mpf(u, "u")
            delta = mpmath.mpf(dq.numerator) / dq.denominator
            vals.append(core(QuadConstants.of(p), uu, delta))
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
    return _two_precisions(p, u, dps, h1_single_pass, "h1")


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
    return _two_precisions(p, u, dps, h2_single_pass, "h2")

r"""Periods of :math:`\omega` over the cycles of :mod:`riemann_tre.geometry.cycles`.

Three independent routes to the period over :math:`\delta`:

* path integration of the chain (tanh-sinh, :func:`riemann_tre.integrals.quadrature.integrate`);
* the periodic trapezoidal rule on the circle (:func:`circle_period_trapezoid`), which converges
  exponentially because the integrand is analytic and periodic in the angle;
* the closed form :math:`\oint_\delta\omega = 2i\,S` with :math:`S` the Carlson half period over
  the gap between :math:`\beta` and 0 (:func:`riemann_tre.integrals.carlson.gap_half_period`).

As :math:`c \to 0` the gap closes on the pole and :math:`\oint_\delta\omega \to 2\pi i/\sqrt{ab}`
(:func:`delta_period_limit`); :math:`k = \frac{1}{2\pi i}\oint_\delta\omega` is the coefficient of
:math:`-\ln u` in :math:`F` (Sup. Sec. III).

Examples
--------
The racket of Table 1 just above the separatrix: the closed form and the trapezoidal rule on
the circle :math:`|x| = 0.1` (which separates :math:`\{\beta, 0\}` from :math:`\{\alpha, 1\}`)
agree to all 20 digits, and the period is already close to its limit
:math:`2\pi i/\sqrt{ab} = 7.24361692687820824\ldots\,i`:

>>> import mpmath
>>> from riemann_tre.geometry.params import Parameters
>>> p = Parameters("12.54", "0.06", "0.001")
>>> print(mpmath.nstr(delta_period(p, dps=20).value.imag, 20))
7.2174579458544292158
>>> print(mpmath.nstr(circle_period_trapezoid(p, "0.1", dps=20).value.imag, 20))
7.2174579458544292158
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

import flint
import mpmath

from riemann_tre.core.errors import ConvergenceError, DomainError
from riemann_tre.core.numbers import arb_to_mpf, to_arb
from riemann_tre.core.precision import resolve_dps, working_dps
from riemann_tre.core.result import Result
from riemann_tre.geometry.cycles import Chain, delta, sigma
from riemann_tre.geometry.params import Parameters, alpha_beta
from riemann_tre.geometry.paths import Arc
from riemann_tre.geometry.sheets import sheet_pieces
from riemann_tre.integrals.carlson import BETA, F, gap_half_period, regime
from riemann_tre.integrals.quadrature import integrate, omega

acb = flint.acb


def chain_period(p: Parameters, chain: Chain, *, dps: int | None = None,
                 beta: Any = None) -> Result:
    """:math:`\\int_{chain}\\omega` by path integration of every piece."""
    dps = resolve_dps(dps)
    with working_dps(dps):
        total, err = mpmath.mpf(0), mpmath.mpf(0)
        for path, sheet in chain.pieces:
            r = integrate(p, omega(p), path, sheet, dps=dps, beta=beta)
            total += r.value
            err += r.error
        return Result(+total, +err, dps, "tanh-sinh path integral", False,
                      {"cycle": chain.name})


def circle_period_trapezoid(p: Parameters, radius: Any, turns: int = 1, *,
                            dps: int | None = None, beta: Any = None) -> Result:
    r"""The integral of :math:`\omega` over ``turns`` turns of :math:`|x| = r` from the upper
    sheet at :math:`x = r`, by the periodic trapezoidal rule.

    The sheet flips at each cut crossing; the lifted integrand is analytic and periodic over
    the closed loop, so the rule converges exponentially (like :math:`\rho^{-N}` with
    :math:`\rho` the ratio of the circle to the nearest branch point, inside or out). Nodes sit
    at the angles :math:`2\pi\,turns\,(1/3 + j)/N`: never on a cut, and each doubling of ``N``
    reuses the previous nodes. ``N`` doubles until two levels agree; the error is their
    difference. The node values are computed in python-flint (Arb), which is several times
    faster than mpmath at high precision.
    """
    dps = resolve_dps(dps)
    with working_dps(dps) as work:
        b = p.beta if beta is None else mpmath.mpmathify(beta)
        n_max = _trapezoid_node_limit(p, radius, turns, b, work)
        arc = Arc(0, radius, 0, turns)
        parts = sheet_pieces(p, arc, 1, b)
        if parts[-1].sheet != 1:
            raise DomainError(
                f"{turns} turn(s) of |x| = {radius} end on the other sheet: not a closed cycle, "
                "so the periodic trapezoidal rule does not apply (use an even number of turns)"
            )
        cross = []  # parameter intervals and their sheets
        acc = mpmath.mpf(0)
        for sp in parts:
            assert isinstance(sp.piece, Arc)
            length = abs(mpmath.mpmathify(sp.piece.sweep)) / abs(mpmath.mpf(turns))
            cross.append((acc, acc + length, sp.sheet))
            acc += length
        tol = mpmath.mpf(10) ** (-work + 3)
        A, B, Bt = p.arb()
        alpha_b, beta_b = alpha_beta(A, B, Bt)
        alpha = acb(alpha_b)
        beta_a = acb(beta_b) if beta is None else _to_acb(b)
        r_a = acb(to_arb(radius))
        b_a = acb(B)
        n0 = 16 * turns
        offset = flint.fmpq(1, 3 * n0)  # s0 * N is never an integer: no node on a crossing

        def node(t: flint.fmpq) -> flint.acb:  # t in units of the whole loop, mod 1
            if t >= 1:
                t -= 1
            tm = mpmath.mpf(int(t.p)) / int(t.q)
            sheet = next(sh for lo, hi, sh in cross if lo <= tm <= hi)
            z = r_a * acb(2 * turns * t).exp_pi_i()
            y = z * (1 - beta_a / z).sqrt() * (z - alpha).sqrt() * (1 - z).sqrt()
            val = (1 - b_a * z) / b_a * z / y
            return val if sheet == 1 else -val

        n = n0
        total = sum((node(offset + flint.fmpq(j, n)) for j in range(n)), acb(0))
        prev = None
        factor = 2 * acb.pi() * acb(0, 1) * turns
        while n <= n_max:
            cur = _acb_to_mpc(total * factor / n)
            if prev is not None and abs(cur - prev) <= tol * max(1, abs(cur)):
                err = abs(cur - prev) + tol * max(1, abs(cur))
                return Result(+cur, +err, dps, "periodic trapezoid (Arb nodes)", False,
                              {"nodes": n})
            prev = cur
            # level 2n = level n plus the midpoints
            total += sum((node(offset + flint.fmpq(2 * j + 1, 2 * n)) for j in range(n)), acb(0))
            n *= 2
        raise ConvergenceError(f"trapezoid on |x| = {radius} did not converge with {n_max} "
                               "nodes")


#: Most nodes :func:`circle_period_trapezoid` may be predicted to need at up to 40 working
#: digits before it refuses up front (scaled by :math:`\sqrt{40/\mathrm{work}}` above, as a
#: node costs more). Two levels agree once a level is accurate, so the rule stops at 2 to 4
#: times the prediction: at most :math:`2^{17}` nodes, about 7 s of CPU at 30 digits, against
#: about 60 s for the :math:`2^{20}` nodes it used to spend before refusing; beyond
#: :math:`2^{17}` nodes the rounding of the sum also nears the tolerance.
TRAPEZOID_NODE_BUDGET = 2**15
#: Hard cap on the nodes of :func:`circle_period_trapezoid`.
TRAPEZOID_MAX_NODES = 2**20


def trapezoid_nodes_needed(p: Parameters, radius: Any, turns: int = 1, beta: Any = None,
                           digits: int | None = None) -> Any:
    r"""The number of nodes the periodic trapezoidal rule on ``turns`` turns of
    :math:`|x| = r` needs for ``digits`` digits (default: the working precision), from its
    geometric rate.

    The lifted integrand is analytic in the annulus between the nearest branch points inside
    and outside the circle: :math:`|\beta| < |x| < \min(1, |\alpha|)` for
    :math:`r > |\beta|`, and :math:`0 < |x| < |\beta|` for an even number of turns inside
    :math:`|\beta|` (where :math:`\sqrt x` is single-valued in :math:`w = x^{1/2}`). With
    :math:`\rho = \min(r/r_{in}, r_{out}/r)` the error of ``N`` nodes over ``turns`` turns
    decays like :math:`\rho^{-N/turns}`, so
    :math:`N \approx turns \cdot digits \cdot \ln 10 / \ln\rho` (``inf`` when the circle
    lies on a branch point at the working precision)."""
    with working_dps(mpmath.mp.dps, guard=0):
        b = p.beta if beta is None else mpmath.mpmathify(beta)
        r = abs(mpmath.mpmathify(radius))
        nb = abs(b)
        if r > nb:
            inner, outer = nb, min(mpmath.mpf(1), abs(p.alpha))
        else:
            inner, outer = mpmath.mpf(0), nb
        rho = outer / r if inner == 0 else min(r / inner, outer / r)
        if not rho > 1:
            return mpmath.inf
        d = mpmath.mp.dps if digits is None else digits
        return turns * d * mpmath.log(10) / mpmath.log(rho)


def _trapezoid_node_limit(p: Parameters, radius: Any, turns: int, beta: Any, work: int) -> int:
    """The node cap of one :func:`circle_period_trapezoid` call: refuse up front (a
    :class:`ConvergenceError` within milliseconds) when the rule would need more than
    :data:`TRAPEZOID_NODE_BUDGET` nodes, else allow a margin of 8 over the prediction (capped
    at :data:`TRAPEZOID_MAX_NODES`), so that a wrong prediction does not cost a minute."""
    need = trapezoid_nodes_needed(p, radius, turns, beta, work)
    budget = int(TRAPEZOID_NODE_BUDGET * min(1, math.sqrt(40 / work)))
    if not need <= budget:
        if need == mpmath.inf:
            what, close = "infinitely many", "lies on a branch point at this precision"
        else:
            gap = mpmath.expm1(turns * work * mpmath.log(10) / need)  # rho - 1
            what = f"about {mpmath.nstr(need, 2)}"
            close = (f"passes within a factor 1 + {mpmath.nstr(gap, 2)} of the nearest branch "
                     "point")
        raise ConvergenceError(
            f"the periodic trapezoid on |x| = {radius} would need {what} nodes for {work} "
            f"digits (at most {budget} are allowed): the circle {close}; choose a radius well "
            "inside the annulus, or use the closed form of the delta period (Carlson)")
    cap = 16 * turns
    while cap < 8 * need and cap < TRAPEZOID_MAX_NODES:
        cap *= 2
    return max(cap, 64 * turns)


def _to_acb(z: Any) -> flint.acb:
    z = mpmath.mpmathify(z)
    if isinstance(z, mpmath.mpc):
        return acb(to_arb(z.real), to_arb(z.imag))
    return acb(to_arb(z))


def _acb_to_mpc(z: flint.acb) -> Any:
    re, _ = arb_to_mpf(z.real)
    im, _ = arb_to_mpf(z.imag)
    return mpmath.mpc(re, im)


def circle_integral_arb(b: flint.arb, alpha: flint.arb, beta: flint.arb, R: flint.arb,
                        turns: int = 1, *, outside: bool = True) -> flint.acb:
    r"""An Arb enclosure of :math:`\int\omega` along ``turns`` counter-clockwise turns of
    :math:`x = Re^{i\theta}` from :math:`\theta = 0`, on the sheet where :math:`\omega > 0` at
    :math:`x = R` (``acb.integral``), at flint's precision.

    The continuation is written in closed form: :math:`\sqrt{x(x-\beta)} = x\sqrt{1 -
    \beta/x}` when ``outside`` (:math:`R > |\beta|`: :math:`\operatorname{Re}(1 - \beta/x) >
    0`), else :math:`\sqrt R\,e^{i\theta/2}\sqrt{x - \beta}` (:math:`R < |\beta|`,
    :math:`\beta < 0`: :math:`\operatorname{Re}(x - \beta) > 0`); :math:`\sqrt{1-x}\sqrt{x -
    \alpha}` for :math:`R < \min(1, |\alpha|)`. Each root is Arb's principal one with the
    ``analytic`` flag, so that a ball touching a cut is refused and subdivided. ``beta`` may be
    a ball: the result then encloses the integral for every :math:`\beta` in it. The caller
    checks the conditions on :math:`R`."""
    i, sqrt_r = flint.acb(0, 1), R.sqrt()

    def integrand(th: flint.acb, analytic: bool) -> flint.acb:
        x = R * (i * th).exp()
        if outside:
            s = x * (1 - beta / x).sqrt(analytic=analytic)
        else:
            s = sqrt_r * (i * th / 2).exp() * (x - beta).sqrt(analytic=analytic)
        q = (1 - x).sqrt(analytic=analytic) * (x - alpha).sqrt(analytic=analytic)
        return (1 - b * x) / (b * s * q) * i * x  # omega/dx * dx/dtheta

    return flint.acb.integral(integrand, 0, 2 * turns * flint.arb.pi())


def delta_period_uniform(a: Any, b: Any, beta_max: Any, *, dps: int | None = None) -> Result:
    r"""One enclosure of :math:`\Pi_\delta = \oint_\delta\omega` valid for **every** ``c``
    with :math:`|c/b| \le` ``beta_max``, :math:`c = 0` included (where it is the residue value
    :math:`2\pi i/\sqrt{ab}`): :func:`circle_integral_arb` on the fixed circle
    :math:`|x| = \min(1, |\alpha|)/2` with :math:`\beta` the ball :math:`[-\beta_{max},
    \beta_{max}]`. The integrand is continuous in :math:`(\beta, x)` there, so
    :math:`\Pi_\delta` is continuous in ``c`` at 0, and the enclosure's distance to
    :math:`2\pi i/\sqrt{ab}` bounds :math:`|\Pi_\delta(c) - 2\pi i/\sqrt{ab}|` on the whole
    range.

    For the racket, every :math:`|c/b| \le 10^{-6}` has :math:`\Pi_\delta` within
    :math:`3 \cdot 10^{-5}` of :math:`2\pi i/\sqrt{ab} = 7.24361692688i`:

    >>> r = delta_period_uniform("12.54", "0.06", "1e-6", dps=20)
    >>> print(mpmath.nstr(r.value.imag, 12), r.rigorous, r.error < 3e-5)
    7.24361693075 True True
    """
    from riemann_tre.core.numbers import ball_result

    dps = resolve_dps(dps)
    with working_dps(dps + 5):
        A, B, E = to_arb(a), to_arb(b), to_arb(beta_max)
        alpha = -A / B
        R = (flint.arb(1) if alpha < -1 else -alpha) / 2
        if not (E >= 0 and E < R / 2):
            raise DomainError(f"beta_max must satisfy 0 <= beta_max < min(1, |alpha|)/4, got "
                              f"{beta_max}")
        ball = circle_integral_arb(B, alpha, flint.arb(0, E.upper()), R)
        with working_dps(dps):
            # the width is that of the family over the beta ball, not a precision: dps 0
            r = ball_result(ball, 0, "acb.integral on |x| = min(1, |alpha|)/2, beta a ball",
                            {"beta_max": beta_max, "radius": R.mid().str()})
            return dataclasses.replace(r, dps=dps)


def delta_period(p: Parameters, *, dps: int | None = None) -> Result:
    r"""Closed form :math:`\oint_\delta\omega = 2i\,S` (Carlson, rigorous); ``c = 0`` gives the
    residue value :math:`2\pi i/\sqrt{ab}`."""
    s = gap_half_period(p, dps=dps)
    with working_dps(s.dps):
        return Result(2j * s.value, 2 * s.error, s.dps, "2i S, carlson-arb", True)


def sigma_period(p: Parameters, *, dps: int | None = None) -> Result:
    r""":math:`\oint_\sigma\omega = 2\int_{\max(0,\beta)}^1 \omega = 2F(\max(0,\beta))`."""
    if regime(p) == "separatrix":
        raise DomainError("sigma is not defined on the separatrix c = 0")
    lower = 0 if regime(p) == "rotating" else BETA
    f = F(p, lower, dps=dps)
    with working_dps(f.dps):
        return Result(2 * f.value, 2 * f.error, f.dps, "2 F(max(0, beta)), carlson-arb", True)


def sigma_period_duplication(p: Parameters, *, dps: int | None = None) -> Result:
    r""":math:`\oint_\sigma\omega = 2F(m_2)`, :math:`m_2 = \max(0, \beta)`, by Carlson's
    duplication (Arb's :math:`R_F`, :math:`R_J`), rigorous: the check of :func:`sigma_period`
    (one AGM, :func:`riemann_tre.integrals.carlson.complete_rf_rj`) by another algorithm, for
    :math:`|\beta|` so small that the path route (:func:`sigma_period_by_path`) is out of
    reach.

    Eq. :eq:`S-carlson` of :mod:`riemann_tre.integrals.carlson` over the gap
    :math:`[r_1, r_2] = [m_2, 1]`, whose other roots are :math:`m_1 = \min(0, \beta)` and
    :math:`\alpha`:

    .. math::

        \oint_\sigma\omega = 2\Bigl[\frac{2(1-b)}{bD}R_F(0, p_m, p_\alpha)
            + \frac{2(1-m_2)}{3D}R_J(0, p_m, p_\alpha, 1)\Bigr],\quad
        D = \sqrt{(1-m_1)(1-\alpha)},\ p_m = \frac{|\beta|}{1-m_1},\
        p_\alpha = \frac{m_2-\alpha}{1-\alpha}.

    Every argument is a product or quotient of the balls of :math:`\alpha, \beta` (no
    difference of nearly equal numbers: :math:`m_2 - m_1 = |\beta|` is taken as such), so the
    route keeps its digits as :math:`\beta \to 0`, where :math:`R_F(0, p_m, p_\alpha)` grows
    like :math:`\frac12\ln(16 p_\alpha/p_m)/\sqrt{p_\alpha}`; while the ratio of the
    smallest to the largest argument is small, Carlson's duplication takes its square root at
    each step, as an AGM does (measured: milliseconds at 15 and 100 digits from ``c = 0.5`` down
    to ``c = 1e-1000``).

    Examples
    --------
    At :math:`c = -10^{-300}` the two algorithms agree to all 20 digits:

    >>> p = Parameters("12.54", "0.06", "-1e-300")
    >>> print(mpmath.nstr(sigma_period_duplication(p, dps=20).value, 20))
    1592.3500376434335472
    >>> print(mpmath.nstr(sigma_period(p, dps=20).value, 20))
    1592.3500376434335472
    """
    from riemann_tre.core.numbers import ball_meets_tolerance, ball_result
    from riemann_tre.integrals.carlson import carlson_constants, rf_real, rj_real

    reg = regime(p)
    if reg == "separatrix":
        raise DomainError("sigma is not defined on the separatrix c = 0")
    dps = resolve_dps(dps)
    ball = None
    for extra in (0, dps + 10, 3 * dps + 40):  # c next to -b: 1 - beta cancels, climb
        with working_dps(dps + extra):
            k = carlson_constants(p)
            zero = flint.arb(0)
            m1, m2 = (k.beta, zero) if reg == "rotating" else (zero, k.beta)
            one_m1, one_m2 = (k.one_beta, flint.arb(1)) if reg == "rotating" else (
                flint.arb(1), k.one_beta)
            D = (one_m1 * k.one_alpha).sqrt()
            pm = abs(k.beta) / one_m1
            pa = (m2 - k.alpha) / k.one_alpha
            one = flint.arb(1)
            rf, rj = rf_real(zero, pm, pa), rj_real(zero, pm, pa, one)
            ball = 2 * (k.k1 / D * rf + 2 * one_m2 / (3 * D) * rj)
            if ball_meets_tolerance(ball, dps):
                break
    assert ball is not None
    with working_dps(dps):
        return ball_result(ball, dps, "2 F(max(0, beta)), carlson duplication (arb)")


def k_coefficient(p: Parameters, *, dps: int | None = None) -> Result:
    r""":math:`k = \frac{1}{2\pi i}\oint_\delta\omega = S/\pi` (Sup. Sec. III)."""
    s = gap_half_period(p, dps=dps)
    with working_dps(s.dps):
        return Result(s.value / mpmath.pi, s.error / mpmath.pi, s.dps, "S/pi, carlson-arb", True)


@dataclass(frozen=True)
class PeriodLimit:
    r""":math:`\oint_\delta\omega` against its ``c -> 0`` limit (:func:`delta_period_limit`)."""

    period: Result
    limit: Any
    difference: Any
    rate: Any  # |difference| / |c| (0 on the separatrix)


def delta_period_limit(p: Parameters, *, dps: int | None = None) -> PeriodLimit:
    r"""Compare :math:`\oint_\delta\omega` with its ``c -> 0`` limit :math:`2\pi i/\sqrt{ab}`.

    Returns the period, the limit, their difference and ``difference / |c|`` (the rate).
    """
    per = delta_period(p, dps=dps)
    with working_dps(per.dps):
        lim = 2j * mpmath.pi / p.sqrt_ab
        diff = per.value - lim
        rate = abs(diff) / abs(p.c) if p.c != 0 else mpmath.mpf(0)
        return PeriodLimit(per, lim, diff, rate)


def delta_period_by_path(p: Parameters, u: Any, *, dps: int | None = None) -> Result:
    """:math:`\\oint_\\delta\\omega` by tanh-sinh path integration on the circle of radius ``u``."""
    return chain_period(p, delta(p, u), dps=dps)


#: Smallest :math:`|\beta|` at which :func:`sigma_period_by_path` is used as the check of the
#: sigma period (``riemann-tre period --cycle basis``). Below it the lower end of
#: :math:`[\max(0, \beta), 1]` has the other branch point of the gap :math:`|\beta|` away:
#: the graded tanh-sinh knots grow like :math:`\log(1/|\beta|)` (seconds per decade of
#: :math:`c` on a loaded machine) and near :math:`|\beta| = 10^{-40}` the two precisions no
#: longer agree at 15 digits, so :func:`sigma_period_duplication` (milliseconds at any
#: :math:`\beta`) is the check there.
SIGMA_PATH_MIN_BETA = mpmath.mpf("1e-12")


def sigma_path_in_reach(p: Parameters) -> bool:
    """Whether :func:`sigma_period_by_path` is the check of the sigma period of ``p``
    (:data:`SIGMA_PATH_MIN_BETA`), decided from ``beta`` at 20 digits."""
    with working_dps(20, guard=0):
        return bool(abs(p.beta) >= SIGMA_PATH_MIN_BETA)


def sigma_period_by_path(p: Parameters, *, dps: int | None = None) -> Result:
    """:math:`\\oint_\\sigma\\omega` by path integration along the segment and back."""
    with working_dps(dps):  # beta, an end point of sigma, is rounded at the working precision
        chain = sigma(p)
    return chain_period(p, chain, dps=dps)

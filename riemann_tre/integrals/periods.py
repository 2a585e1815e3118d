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
        while n <= 2**20:
            cur = _acb_to_mpc(total * factor / n)
            if prev is not None and abs(cur - prev) <= tol * max(1, abs(cur)):
                err = abs(cur - prev) + tol * max(1, abs(cur))
                return Result(+cur, +err, dps, "periodic trapezoid (Arb nodes)", False,
                              {"nodes": n})
            prev = cur
            # level 2n = level n plus the midpoints
            total += sum((node(offset + flint.fmpq(2 * j + 1, 2 * n)) for j in range(n)), acb(0))
            n *= 2
        raise ConvergenceError(f"trapezoid on |x| = {radius} did not converge with 2^20 nodes")


def _to_acb(z: Any) -> flint.acb:
    z = mpmath.mpmathify(z)
    if isinstance(z, mpmath.mpc):
        return acb(to_arb(z.real), to_arb(z.imag))
    return acb(to_arb(z))


def _acb_to_mpc(z: flint.acb) -> Any:
    re, _ = arb_to_mpf(z.real)
    im, _ = arb_to_mpf(z.imag)
    return mpmath.mpc(re, im)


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


def sigma_period_by_path(p: Parameters, *, dps: int | None = None) -> Result:
    """:math:`\\oint_\\sigma\\omega` by path integration along the segment and back."""
    with working_dps(dps):  # beta, an end point of sigma, is rounded at the working precision
        chain = sigma(p)
    return chain_period(p, chain, dps=dps)

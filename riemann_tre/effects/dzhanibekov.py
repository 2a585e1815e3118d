r"""The Dzhanibekov effect (Eq. 6, Sup. Sec. IV): the precession before a flip.

For a rotating trajectory (``c > 0``) started next to the unstable axis, the flip of
:math:`\psi` from :math:`-\pi/2` to :math:`\pi/2` takes

.. math::

    \Delta\phi(c) = \int_0^1\omega = F(0) = \frac{1}{\sqrt{ab}}\left[h_{a,b}(c) - \ln c\right],

and the paper approximates it by (Sup. Eq. phiapp)
:math:`\Delta\phi \simeq \frac{1}{\sqrt{ab}}\left[\ln\frac{4b}{c} + 2\ln 2\right]`
(evaluated in ``paper_checks.formulas``, not here). The exact constant of the logarithmic
asymptote,

.. math::

    L_{a,b} = \lim_{c\to 0}\left[\sqrt{ab}\,\Delta\phi(c) + \ln c\right] = \ln(4b) + h_0,\qquad
    h_0 = \int_0^1\frac{1}{x}\left[\frac{1 - bx}{\sqrt{(1-x)(1 + bx/a)}} - 1\right]dx,

shows how good the approximation is: it replaces :math:`h_0` by :math:`2\ln 2` (the value at
:math:`b \to 0`).
"""

from __future__ import annotations

from typing import Any

import flint
import mpmath

from riemann_tre.core.errors import DomainError
from riemann_tre.core.numbers import ball_result
from riemann_tre.core.precision import resolve_dps, working_dps
from riemann_tre.core.result import Result
from riemann_tre.geometry.params import Parameters
from riemann_tre.integrals.carlson import F, F_arb, regime


def flip_precession(p: Parameters, *, dps: int | None = None) -> Result:
    r""":math:`\Delta\phi(c) = F(0) = \int_0^1\omega` for ``c > 0`` (rigorous, Carlson/Arb)."""
    if regime(p) != "rotating":
        raise DomainError(
            f"the Dzhanibekov flip needs a rotating trajectory, c > 0 (got c = {p.c_in})"
        )
    return F(p, 0, dps=dps)


def h0_truncation_bound(a: flint.arb, b: flint.arb, u: flint.arb) -> flint.arb:
    r"""A rigorous bound of :math:`\left|\int_0^u g - \kappa u\right|` for the integrand
    :math:`g(x) = [f(x) - 1]/x` of :math:`h_0`, :math:`f(x) = (1 - bx)(1-x)^{-1/2}
    (1 + tx)^{-1/2}`, :math:`t = b/a`, :math:`\kappa = g(0) = \tfrac12 - b - \tfrac{b}{2a}`.

    The Taylor coefficients of :math:`(1-x)^{-1/2}` lie in :math:`(0, 1]` and those of
    :math:`(1+tx)^{-1/2}` are at most :math:`t^n` in size, so those of their product are at
    most :math:`(n+1)m^n`, :math:`m = \max(1, t)`, and those of :math:`f` at most
    :math:`c_n = (n+1)m^n + b\,n\,m^{n-1}`. With :math:`\int_0^u g = \sum_{n\ge1}
    f_n u^n/n` and :math:`f_1 = \kappa`,

    .. math::

        \left|\int_0^u g - \kappa u\right| \le \sum_{n\ge2}\frac{c_n u^n}{n}
        \le \left(\tfrac32 + \tfrac{b}{m}\right)\frac{(mu)^2}{1 - mu}
        \qquad (mu < 1).

    >>> from riemann_tre.core.precision import working_dps
    >>> with working_dps(20):
    ...     print(h0_truncation_bound(flint.arb(1), flint.arb("0.5"), flint.arb("1e-3")))
    [2.00200200200200200200200200200e-6 +/- 3.00e-36]
    """
    m = (b / a).max(flint.arb(1))
    mu = m * u
    if not mu < 1:
        raise ValueError("h0_truncation_bound needs m u < 1")
    return (flint.arb(3) / 2 + b / m) * mu * mu / (1 - mu)


def _h0_ball(p: Parameters, dps: int) -> flint.arb:
    """:math:`h_0` as a ball at the current precision, for ``dps`` digits (see :func:`h0`)."""
    a, b, _ = p.arb()
    m = (b / a).max(flint.arb(1))
    u = flint.arb(10) ** (-(dps // 2 + 8)) / m.upper()
    f = F_arb(p, u)
    kappa = flint.arb(1) / 2 - b - b / (2 * a)
    t = h0_truncation_bound(a, b, u)
    return (a * b).sqrt() * f + u.log() + kappa * u + t * flint.arb(0, 1)


def h0(a: Any, b: Any, *, dps: int | None = None) -> Result:
    r""":math:`h_0 = \lim_{u\to0}[\sqrt{ab}\,F_{a,b,0}(u) + \ln u] = \int_0^1 g`
    (module docstring), rigorous.

    :math:`\sqrt{ab}F_{a,b,0}(u) + \ln u = \int_u^1 g` (Eq. 5 on the separatrix), so
    :math:`h_0` is that Carlson ball (Arb) at a tiny ``u`` plus :math:`\int_0^u g`, taken as
    :math:`\kappa u` with the rigorous truncation bound of :func:`h0_truncation_bound`
    added to the radius; ``u`` is chosen so that the bound is about
    :math:`10^{-\mathrm{dps}-16}`.

    >>> print(h0("2.92", "0.097", dps=20))
    1.1617213647941420106 (+/- 4.4e-20, carlson-arb + truncation bound)
    """
    dps = resolve_dps(dps)
    p = Parameters(a, b, 0)
    with working_dps(dps + 5):
        ball = _h0_ball(p, dps)
    with working_dps(dps):
        return ball_result(ball, dps, "carlson-arb + truncation bound")


def log_constant(a: Any, b: Any, *, dps: int | None = None) -> Result:
    r""":math:`L_{a,b} = \ln(4b) + h_0`, the exact constant of the asymptote, rigorous.

    >>> print(log_constant("2.92", "0.097", dps=20))
    0.21497142543527839954 (+/- 9.6e-22, carlson-arb + truncation bound)
    """
    dps = resolve_dps(dps)
    p = Parameters(a, b, 0)
    with working_dps(dps + 5):
        ball = (4 * p.arb()[1]).log() + _h0_ball(p, dps)
    with working_dps(dps):
        return ball_result(ball, dps, "carlson-arb + truncation bound")


def turns_before_flip(p: Parameters, *, dps: int | None = None) -> Result:
    r"""Number of turns about the intermediate axis during one flip, :math:`\Delta\phi/2\pi`."""
    r = flip_precession(p, dps=dps)
    with working_dps(r.dps):
        return Result(r.value / (2 * mpmath.pi), r.error / (2 * mpmath.pi), r.dps, r.method,
                      r.rigorous)

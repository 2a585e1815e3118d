r"""The Dzhanibekov effect (Eq. 7, Sup. Sec. IV): the precession before a flip.

For a rotating trajectory (``c > 0``) started next to the unstable axis, the flip of
:math:`\psi` from :math:`-\pi/2` to :math:`\pi/2` takes

.. math::

    \Delta\phi(c) = \int_0^1\omega = F(0) = \frac{1}{\sqrt{ab}}\left[h_{a,b}(c) - \ln c\right],

and the paper approximates it by (Sup. Eq. phiapp)
:math:`\Delta\phi \simeq \frac{1}{\sqrt{ab}}\left[\ln\frac{4b}{c} + 2\ln 2\right]`. The exact
constant of the logarithmic asymptote,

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
from riemann_tre.integrals.carlson import F, regime


def flip_precession(p: Parameters, *, dps: int | None = None) -> Result:
    r""":math:`\Delta\phi(c) = F(0) = \int_0^1\omega` for ``c > 0`` (rigorous, Carlson/Arb)."""
    if regime(p) != "rotating":
        raise DomainError(
            f"the Dzhanibekov flip needs a rotating trajectory, c > 0 (got c = {p.c_in})"
        )
    return F(p, 0, dps=dps)


def paper_approximation(p: Parameters, *, dps: int | None = None) -> Result:
    r""":math:`\frac{1}{\sqrt{ab}}[\ln(4b/c) + 2\ln 2]` (Sup. Sec. IV and VI), in Arb from the
    exact ``a, b, c`` (``c > 0``).

    >>> print(paper_approximation(Parameters("2.92", "0.097", "1e-8"), dps=12))
    35.4380307352 (+/- 4.08e-21, closed form, arb)
    """
    dps = resolve_dps(dps)
    with working_dps(dps):
        a, b, c = p.arb()
        v = ((4 * b / c).log() + 2 * flint.arb(2).log()) / (a * b).sqrt()
        return ball_result(v, dps, "closed form, arb")


def h0(a: Any, b: Any, *, dps: int | None = None) -> Result:
    r""":math:`h_0 = \lim_{u\to0}[\sqrt{ab}\,F_{a,b,0}(u) + \ln u]` (module docstring).

    Evaluated from the Carlson :math:`F` on the separatrix at a tiny ``u`` with the first-order
    correction :math:`\kappa u`, :math:`\kappa = \tfrac12 - b - \tfrac{b}{2a}` (the slope of the
    integrand at 0), so the truncation error is :math:`O(u^2)`; ``u`` is chosen so that this is
    below :math:`10^{-dps-5}`.
    """
    dps = resolve_dps(dps)
    p = Parameters(a, b, 0)
    with working_dps(dps):
        u = mpmath.mpf(10) ** (-(dps // 2 + 8))
    f = F(p, u, dps=dps + 5)
    with working_dps(dps + 5):
        kappa = mpmath.mpf(1) / 2 - p.b - p.b / (2 * p.a)
        val = p.sqrt_ab * f.value + mpmath.log(u) + kappa * u
        err = p.sqrt_ab * f.error + 10 * u**2
        return Result(val, err, dps, "separatrix F at tiny u + first-order correction", False)


def log_constant(a: Any, b: Any, *, dps: int | None = None) -> Result:
    r""":math:`L_{a,b} = \ln(4b) + h_0`, the exact constant of the asymptote."""
    r = h0(a, b, dps=dps)
    with working_dps(r.dps):
        return Result(mpmath.log(4 * mpmath.mpf(b)) + r.value, r.error, r.dps,
                      "ln(4b) + h0", False)


def turns_before_flip(p: Parameters, *, dps: int | None = None) -> Result:
    r"""Number of turns about the intermediate axis during one flip, :math:`\Delta\phi/2\pi`."""
    r = flip_precession(p, dps=dps)
    with working_dps(r.dps):
        return Result(r.value / (2 * mpmath.pi), r.error / (2 * mpmath.pi), r.dps, r.method,
                      r.rigorous)
